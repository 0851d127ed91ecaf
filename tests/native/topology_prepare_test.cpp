// prepare() on literal meshes: every rule of docs/algorithm.md §1.2–1.6 on the
// smallest mesh that exercises it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "generate/generate.h"
#include "mesh/halfedges.h"
#include "topology/prepare.h"

namespace toricut {
namespace {

Mesh tetrahedron(double dx = 0) {
  Mesh m;
  m.positions = {0 + dx, 0, 0, 1 + dx, 0, 0, 0 + dx, 1, 0, 0 + dx, 0, 1};
  m.triangles = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};  // outward
  return m;
}

Mesh cube() {
  Mesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  m.triangles = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
  return m;
}

void flipFace(Mesh& m, size_t t) { std::swap(m.triangles[3 * t + 1], m.triangles[3 * t + 2]); }

double signedVolume(const Mesh& m) {
  double v = 0;
  for (size_t t = 0; t < m.numTriangles(); ++t)
    v += dot(m.position(m.corner(t, 0)), cross(m.position(m.corner(t, 1)), m.position(m.corner(t, 2))));
  return v / 6;
}

// Grid strip of n quads along x, two triangles each, optionally closed into a
// ring (annulus) or a Moebius strip (last column glued with a half twist).
Mesh strip(int n, bool close, bool twist) {
  Mesh m;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * pi * i / n;
    for (int s = 0; s < 2; ++s) {
      const double w = s == 0 ? -0.3 : 0.3;
      const double tw = twist ? a / 2 : 0;
      const double r = 1 + w * std::cos(tw);
      m.positions.insert(m.positions.end(), {r * std::cos(a), r * std::sin(a), w * std::sin(tw)});
    }
  }
  const int cols = close ? n : n - 1;
  for (int i = 0; i < cols; ++i) {
    int a0 = 2 * i, a1 = 2 * i + 1;
    int b0 = 2 * ((i + 1) % n), b1 = 2 * ((i + 1) % n) + 1;
    if (close && twist && i == n - 1) std::swap(b0, b1);
    m.triangles.insert(m.triangles.end(), {a0, b0, b1, a0, b1, a1});
  }
  return m;
}

TEST(Prepare, TetrahedronIsOneGenusZeroSphereUnchanged) {
  PreparedMesh p;
  ASSERT_TRUE(prepare(tetrahedron(), p).ok());
  ASSERT_EQ(p.components.size(), 1u);
  EXPECT_EQ(p.components[0].numVertices, 4);
  EXPECT_EQ(p.components[0].numEdges, 6);
  EXPECT_EQ(p.components[0].numFaces, 4);
  EXPECT_EQ(p.components[0].euler, 2);
  EXPECT_EQ(p.components[0].genus, 0);
  EXPECT_EQ(p.flippedFaces, 0);
  EXPECT_EQ(p.mesh.triangles, tetrahedron().triangles);
}

TEST(Prepare, InwardCubeIsFlippedOutward) {
  Mesh m = cube();
  for (size_t t = 0; t < m.numTriangles(); ++t) flipFace(m, t);
  ASSERT_LT(signedVolume(m), 0);
  PreparedMesh p;
  ASSERT_TRUE(prepare(m, p).ok());
  EXPECT_EQ(p.flippedFaces, 12);
  EXPECT_NEAR(signedVolume(p.mesh), 1.0, 1e-12);
}

TEST(Prepare, InconsistentlyOrientedCubeIsReorientedConsistentlyAndOutward) {
  Mesh m = cube();
  flipFace(m, 0);
  flipFace(m, 7);
  flipFace(m, 8);
  Halfedges he;
  ASSERT_EQ(buildHalfedges(m, he).code, Code::NonOrientable);  // the raw input is inconsistent
  PreparedMesh p;
  ASSERT_TRUE(prepare(m, p).ok());
  EXPECT_EQ(p.flippedFaces, 3);
  EXPECT_TRUE(buildHalfedges(p.mesh, he).ok());
  EXPECT_NEAR(signedVolume(p.mesh), 1.0, 1e-12);
  EXPECT_EQ(p.components[0].genus, 0);
}

TEST(Prepare, InwardOpenBoxIsFlippedOutwardUsingTheConedHole) {
  Mesh m = cube();
  m.triangles.resize(m.triangles.size() - 6);  // drop the x = 0 side: one boundary loop
  for (size_t t = 0; t < m.numTriangles(); ++t) flipFace(m, t);
  PreparedMesh p;
  ASSERT_TRUE(prepare(m, p).ok());
  EXPECT_EQ(p.flippedFaces, 10);
  EXPECT_EQ(p.components[0].boundaryLoops, 1);
  EXPECT_EQ(p.components[0].genus, 0);
  // Outward: the bottom face (z = 0) now points down.
  const Vec3 a = p.mesh.position(p.mesh.corner(0, 0)), b = p.mesh.position(p.mesh.corner(0, 1)),
             c = p.mesh.position(p.mesh.corner(0, 2));
  EXPECT_LT(cross(b - a, c - a)[2], 0);
}

TEST(Prepare, FarFromOriginTheOutwardTestStillWorks) {
  Mesh m = cube();
  for (size_t i = 0; i < m.positions.size(); ++i) m.positions[i] += 1e8;
  for (size_t t = 0; t < m.numTriangles(); ++t) flipFace(m, t);
  PreparedMesh p;
  ASSERT_TRUE(prepare(m, p).ok());
  EXPECT_EQ(p.flippedFaces, 12);
}

TEST(Prepare, GeneratedTorusHasGenusOne) {
  PreparedMesh p;
  ASSERT_TRUE(prepare(makeTorus(2.0, 0.6, 24, 8), p).ok());
  ASSERT_EQ(p.components.size(), 1u);
  EXPECT_EQ(p.components[0].euler, 0);
  EXPECT_EQ(p.components[0].genus, 1);
  EXPECT_EQ(p.components[0].boundaryLoops, 0);
  EXPECT_EQ(p.flippedFaces, 0);
}

TEST(Prepare, MoebiusStripIsNonOrientable) {
  const Status s = [] {
    PreparedMesh p;
    return prepare(strip(12, true, true), p);
  }();
  EXPECT_EQ(s.code, Code::NonOrientable);
  EXPECT_NE(s.message.find("face"), std::string::npos);
}

TEST(Prepare, AnnulusHasTwoBoundaryLoopsAndGenusZero) {
  PreparedMesh p;
  ASSERT_TRUE(prepare(strip(12, true, false), p).ok());
  ASSERT_EQ(p.components.size(), 1u);
  EXPECT_EQ(p.components[0].boundaryLoops, 2);
  EXPECT_EQ(p.components[0].euler, 0);
  EXPECT_EQ(p.components[0].genus, 0);
}

TEST(Prepare, OpenStripIsADiskWithOneBoundaryLoop) {
  PreparedMesh p;
  ASSERT_TRUE(prepare(strip(6, false, false), p).ok());
  EXPECT_EQ(p.components[0].boundaryLoops, 1);
  EXPECT_EQ(p.components[0].euler, 1);
  EXPECT_EQ(p.components[0].genus, 0);
}

TEST(Prepare, ThreeTrianglesOnOneEdgeAreRejectedNamingTheEdge) {
  Mesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1};
  m.triangles = {0, 1, 2, 1, 0, 3, 0, 1, 4};
  PreparedMesh p;
  const Status s = prepare(m, p);
  EXPECT_EQ(s.code, Code::NonManifoldEdge);
  EXPECT_NE(s.message.find("edge 0-1"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("faces 0, 1, 2"), std::string::npos) << s.message;
}

TEST(Prepare, TwoSidedPairIsDroppedWhenWhatRemainsIsAManifold) {
  Mesh m = tetrahedron();
  m.triangles.insert(m.triangles.end(), {0, 1, 2});  // face 0 reversed: a two-sided sheet with face 0
  PreparedMesh p;
  const Status s = prepare(m, p);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(p.droppedTwoSided, 2);
  EXPECT_EQ(p.firstTwoSidedPair, std::make_pair(0, 4));
  EXPECT_EQ(p.mesh.numTriangles(), 3u);  // the tetrahedron without face 0: a disk
  ASSERT_EQ(p.components.size(), 1u);
  EXPECT_EQ(p.components[0].boundaryLoops, 1);
  EXPECT_EQ(p.components[0].genus, 0);
  EXPECT_EQ(p.components[0].repaired.twoSidedFaces, 2);
  for (int32_t t : p.inputTriangle) EXPECT_TRUE(t != 0 && t != 4) << "a face of the pair survived";
  bool warned = false;
  for (const std::string& w : p.warnings) warned = warned || w.find("faces 0 and 4") != std::string::npos;
  EXPECT_TRUE(warned) << "the warning names the pair";
}

TEST(Prepare, TwoSidedPairIsRefusedWithTheFacesNamedWhenWhatRemainsIsNotAManifold) {
  Mesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 5, 5, 5, 6, 5, 5, 5, 6, 5};
  m.triangles = {0, 1, 2, 1, 0, 3, 0, 1, 4, 5, 6, 7, 5, 7, 6};  // edge 0-1 in three faces; faces 3, 4 a pair
  PreparedMesh p;
  const Status s = prepare(m, p);
  EXPECT_EQ(s.code, Code::NonManifoldEdge);
  EXPECT_NE(s.message.find("edge 0-1"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("faces 3 and 4"), std::string::npos) << s.message;
}

TEST(Prepare, TwoFacePillowLeavesNothing) {
  Mesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  m.triangles = {0, 1, 2, 0, 2, 1};
  PreparedMesh p;
  const Status s = prepare(m, p);
  EXPECT_EQ(s.code, Code::EmptyInput);
  EXPECT_NE(s.message.find("faces 0 and 1"), std::string::npos) << s.message;
}

TEST(Prepare, RepairsAreCountedPerComponent) {
  // Two tetrahedra far apart; the second gets a face that repeats a vertex and a duplicate.
  Mesh m = tetrahedron();
  const size_t n = m.numVertices();
  for (size_t i = 0; i < 3 * n; ++i) m.positions.push_back(m.positions[i] + (i % 3 == 0 ? 10.0 : 0.0));
  const size_t nt = m.numTriangles();
  for (size_t i = 0; i < 3 * nt; ++i) m.triangles.push_back(m.triangles[i] + int32_t(n));
  m.triangles.insert(m.triangles.end(), {int32_t(n), int32_t(n), int32_t(n + 1)});
  m.triangles.insert(m.triangles.end(), m.triangles.begin() + 3 * nt, m.triangles.begin() + 3 * nt + 3);
  PreparedMesh p;
  ASSERT_TRUE(prepare(m, p).ok());
  ASSERT_EQ(p.components.size(), 2u);
  EXPECT_EQ(p.components[0].repaired.degenerateFaces + p.components[0].repaired.duplicateFaces, 0);
  EXPECT_EQ(p.components[1].repaired.degenerateFaces, 1);
  EXPECT_EQ(p.components[1].repaired.duplicateFaces, 1);
  EXPECT_EQ(p.droppedDetached, 0);
}

TEST(Prepare, GenusZeroIsTheSharedDecisionNotAPreparationFailure) {
  PreparedMesh p;
  EXPECT_TRUE(prepare(tetrahedron(), p).ok());
  const Status s = prepareForDecomposition(tetrahedron(), p);
  EXPECT_EQ(s.code, Code::GenusZero);
  EXPECT_EQ(p.components.size(), 1u) << "the prepared mesh is still filled in";
}

TEST(Prepare, DegenerateAndDuplicateFacesAreDroppedAndMapped) {
  Mesh m = tetrahedron();
  m.triangles.insert(m.triangles.begin(), {1, 1, 2});  // input 0: repeated vertex
  m.triangles.insert(m.triangles.end(), {2, 1, 0});    // input 5: rotated copy of input 1
  PreparedMesh p;
  ASSERT_TRUE(prepare(m, p).ok());
  EXPECT_EQ(p.droppedDegenerate, 1);
  EXPECT_EQ(p.droppedDuplicate, 1);
  EXPECT_EQ(p.inputTriangle, (std::vector<int32_t>{1, 2, 3, 4}));
  EXPECT_EQ(p.components[0].genus, 0);
}

TEST(Prepare, TwoTetrahedraSharingAVertexAreSplitIntoTwoComponents) {
  Mesh a = tetrahedron(), b = tetrahedron(-1);
  // Mirror b so that it touches a only at vertex 0 (the origin): x -> -x keeps it
  // outward only if the faces are reversed too.
  Mesh m = a;
  for (size_t v = 0; v < b.numVertices(); ++v) {
    if (v == 0) continue;
    m.positions.insert(m.positions.end(), {-(b.positions[3 * v] + 1), b.positions[3 * v + 1], b.positions[3 * v + 2]});
  }
  auto id = [](int32_t v) { return v == 0 ? 0 : v + 3; };
  for (size_t t = 0; t < b.numTriangles(); ++t)
    m.triangles.insert(m.triangles.end(), {id(b.corner(t, 0)), id(b.corner(t, 2)), id(b.corner(t, 1))});
  PreparedMesh p;
  ASSERT_TRUE(prepare(m, p).ok());
  EXPECT_EQ(p.splitVertices, 1);
  ASSERT_EQ(p.components.size(), 2u);
  EXPECT_EQ(p.mesh.numVertices(), 8u);
  for (const ComponentInfo& c : p.components) {
    EXPECT_EQ(c.numVertices, 4);
    EXPECT_EQ(c.genus, 0);
  }
  EXPECT_EQ(p.vertexOrigin[0], 0);
  EXPECT_EQ(p.vertexOrigin[1], 0);  // the copy follows its original
  EXPECT_EQ(p.flippedFaces, 0);
  EXPECT_EQ(p.componentOf, (std::vector<int32_t>{0, 0, 0, 0, 1, 1, 1, 1}));
}

TEST(Prepare, ComponentsAreNumberedBySmallestInputTriangle) {
  Mesh a = tetrahedron(), b = tetrahedron(5);
  Mesh m;
  m.positions = b.positions;
  m.positions.insert(m.positions.end(), a.positions.begin(), a.positions.end());
  // Interleave: triangle 0 from the second shell (vertices 4..7), then the first.
  for (size_t t = 0; t < 4; ++t) {
    m.triangles.insert(m.triangles.end(), {a.corner(t, 0) + 4, a.corner(t, 1) + 4, a.corner(t, 2) + 4});
    m.triangles.insert(m.triangles.end(), {b.corner(t, 0), b.corner(t, 1), b.corner(t, 2)});
  }
  PreparedMesh p;
  ASSERT_TRUE(prepare(m, p).ok());
  EXPECT_EQ(p.componentOf, (std::vector<int32_t>{0, 1, 0, 1, 0, 1, 0, 1}));
}

TEST(Prepare, UnreferencedVerticesAreCompactedAndInputUntouched) {
  Mesh m = tetrahedron();
  m.positions.insert(m.positions.begin(), {9, 9, 9});  // vertex 0 unused
  for (int32_t& v : m.triangles) ++v;
  const Mesh copy = m;
  PreparedMesh p;
  ASSERT_TRUE(prepare(m, p).ok());
  EXPECT_EQ(p.mesh.numVertices(), 4u);
  EXPECT_EQ(p.vertexOrigin, (std::vector<int32_t>{1, 2, 3, 4}));
  EXPECT_EQ(m.positions, copy.positions);
  EXPECT_EQ(m.triangles, copy.triangles);
}

TEST(Prepare, OutOfRangeIndexIsRejected) {
  Mesh m = tetrahedron();
  m.triangles[5] = 17;
  PreparedMesh p;
  EXPECT_EQ(prepare(m, p).code, Code::IndexOutOfRange);
}

TEST(Prepare, OnlyDegenerateFacesIsEmptyInput) {
  Mesh m;
  m.positions = {0, 0, 0, 1, 0, 0};
  m.triangles = {0, 1, 1};
  PreparedMesh p;
  EXPECT_EQ(prepare(m, p).code, Code::EmptyInput);
}

TEST(Prepare, IsDeterministic) {
  Mesh m = makeTorus(2.0, 0.6, 16, 6);
  for (size_t t = 0; t < m.numTriangles(); t += 3) flipFace(m, t);
  PreparedMesh p1, p2;
  ASSERT_TRUE(prepare(m, p1).ok());
  ASSERT_TRUE(prepare(m, p2).ok());
  EXPECT_EQ(p1.mesh.triangles, p2.mesh.triangles);
  EXPECT_EQ(p1.flippedFaces, p2.flippedFaces);
  EXPECT_EQ(p1.components[0].genus, 1);
}

}  // namespace
}  // namespace toricut

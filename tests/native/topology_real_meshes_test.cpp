// prepare() and diagnose() on real meshes from libcgal-demo (read with
// core/io): the counts below were checked independently (Euler formula on the
// raw OFF data, and the sign of the normals at the extreme faces).
#include <gtest/gtest.h>

#include <vector>

#include "io/read.h"
#include "mesh/halfedges.h"
#include "support/fixtures.h"
#include "topology/prepare.h"
#include "topology/report.h"

namespace toricut {
namespace {

struct Loaded {
  Mesh mesh;
  ReadInfo info;
};

Loaded load(const std::string& path) {
  Loaded l;
  const Status s = readMeshFile(path, ReadOptions{}, l.mesh, l.info);
  EXPECT_TRUE(s.ok()) << path << ": " << s.message;
  return l;
}

// The prepared mesh is an oriented 2-manifold: halfedges build, and the fan walk
// around every vertex reaches all of its corners (one fan per vertex).
void expectOrientedManifold(const PreparedMesh& p) {
  Halfedges he;
  ASSERT_TRUE(buildHalfedges(p.mesh, he).ok());
  std::vector<int32_t> corners(p.mesh.numVertices(), 0);
  for (int32_t v : p.mesh.triangles) ++corners[v];
  for (size_t v = 0; v < p.mesh.numVertices(); ++v) {
    int32_t walked = 0;
    forEachOutgoing(he, static_cast<int32_t>(v), [&](int32_t) { ++walked; });
    ASSERT_EQ(walked, corners[v]) << "vertex " << v << " has more than one fan";
  }
}

double signedVolume(const Mesh& m) {
  double v = 0;
  const Vec3 r = m.position(0);
  for (size_t t = 0; t < m.numTriangles(); ++t)
    v += dot(m.position(m.corner(t, 0)) - r, cross(m.position(m.corner(t, 1)) - r, m.position(m.corner(t, 2)) - r));
  return v / 6;
}

TEST(RealMeshes, EightHasGenusTwo) {
  const std::string path = testing::cgalMesh("eight.off");
  TORICUT_REQUIRE_CGAL(path);
  const Loaded l = load(path);
  PreparedMesh p;
  ASSERT_TRUE(prepare(l.mesh, p).ok());
  ASSERT_EQ(p.components.size(), 1u);
  EXPECT_EQ(p.components[0].genus, 2);
  EXPECT_EQ(p.components[0].boundaryLoops, 0);
  EXPECT_EQ(p.flippedFaces, 0);
  expectOrientedManifold(p);
  const Report r = diagnose(l.mesh, l.info);
  EXPECT_TRUE(r.decomposable);
  EXPECT_EQ(r.genus, 2);
}

TEST(RealMeshes, CheeseHasGenus133) {
  const std::string path = testing::cgalMesh("cheese.off");
  TORICUT_REQUIRE_CGAL(path);
  const Loaded l = load(path);
  PreparedMesh p;
  ASSERT_TRUE(prepare(l.mesh, p).ok());
  ASSERT_EQ(p.components.size(), 1u);
  EXPECT_EQ(p.components[0].genus, 133);
  EXPECT_EQ(p.components[0].euler, -264);
  expectOrientedManifold(p);
}

TEST(RealMeshes, BoeingIsInconsistentlyOrientedAndGetsReorientedOutward) {
  const std::string path = testing::cgalMesh("boeing.off");
  TORICUT_REQUIRE_CGAL(path);
  const Loaded l = load(path);
  Halfedges he;
  EXPECT_EQ(buildHalfedges(l.mesh, he).code, Code::NonOrientable);  // as read
  const Report r = diagnose(l.mesh, l.info);
  EXPECT_FALSE(r.consistentlyOriented);
  EXPECT_TRUE(r.orientable);
  EXPECT_GT(r.inconsistentEdges, 0);
  PreparedMesh p;
  ASSERT_TRUE(prepare(l.mesh, p).ok());
  EXPECT_GT(p.flippedFaces, 0);
  EXPECT_EQ(r.flippedFaces, p.flippedFaces);
  expectOrientedManifold(p);
  EXPECT_GT(signedVolume(p.mesh), 0);
  ASSERT_EQ(p.components.size(), 1u);
  EXPECT_EQ(p.components[0].genus, 10);
}

TEST(RealMeshes, CowHasOneNonManifoldVertexThatIsSplit) {
  const std::string path = testing::cgalMesh("cow.off");
  TORICUT_REQUIRE_CGAL(path);
  const Loaded l = load(path);
  const Report r = diagnose(l.mesh, l.info);
  EXPECT_EQ(r.nonManifoldVertices, 1);
  EXPECT_EQ(r.nonManifoldEdges, 0);
  EXPECT_EQ(r.euler, 1);  // welded: the pinch vertex counted once
  PreparedMesh p;
  ASSERT_TRUE(prepare(l.mesh, p).ok());
  EXPECT_EQ(p.splitVertices, 1);
  EXPECT_EQ(p.mesh.numVertices(), l.mesh.numVertices() + 1);
  ASSERT_EQ(p.components.size(), 1u);
  EXPECT_EQ(p.components[0].euler, 2);
  EXPECT_EQ(p.components[0].genus, 0);
  expectOrientedManifold(p);
  EXPECT_EQ(r.reasonCode, Code::GenusZero);
}

TEST(RealMeshes, DoubleTorusWithThreeHolesHasThreeBoundaryLoopsAndIsFlippedOutward) {
  const std::string path = testing::cgalMesh("double-torus-3-holes.off");
  TORICUT_REQUIRE_CGAL(path);
  const Loaded l = load(path);
  PreparedMesh p;
  ASSERT_TRUE(prepare(l.mesh, p).ok());
  ASSERT_EQ(p.components.size(), 1u);
  EXPECT_EQ(p.components[0].boundaryLoops, 3);
  EXPECT_EQ(p.components[0].genus, 2);
  // The file is consistently oriented but inward (its extreme faces point in).
  EXPECT_EQ(p.flippedFaces, static_cast<int32_t>(l.mesh.numTriangles()));
  expectOrientedManifold(p);
  const Report r = diagnose(l.mesh, l.info);
  EXPECT_EQ(r.boundaryLoops, 3);
  EXPECT_TRUE(r.consistentlyOriented);
  EXPECT_TRUE(r.decomposable);
}

TEST(RealMeshes, Knot2IsTwoComponentsOfGenusOne) {
  const std::string path = testing::cgalMesh("knot2.off");
  TORICUT_REQUIRE_CGAL(path);
  const Loaded l = load(path);
  PreparedMesh p;
  ASSERT_TRUE(prepare(l.mesh, p).ok());
  ASSERT_EQ(p.components.size(), 2u);
  EXPECT_EQ(p.components[0].genus, 1);
  EXPECT_EQ(p.components[1].genus, 1);
  EXPECT_EQ(p.components[0].numFaces, 5760);
  EXPECT_EQ(p.components[1].numFaces, 5760);
  expectOrientedManifold(p);
}

}  // namespace
}  // namespace toricut

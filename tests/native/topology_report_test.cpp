// diagnose() / reportToJson() on literal meshes: the report is computed for
// every input, including the ones prepare() refuses, and agrees with prepare()
// where both apply.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "generate/generate.h"
#include "topology/prepare.h"
#include "topology/report.h"

namespace toricut {
namespace {

Mesh tetrahedron() {
  Mesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  m.triangles = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  return m;
}

Mesh cube() {
  Mesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  m.triangles = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
  return m;
}

Mesh moebius(int n) {
  Mesh m;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * pi * i / n;
    for (int s = 0; s < 2; ++s) {
      const double w = s == 0 ? -0.3 : 0.3;
      const double r = 1 + w * std::cos(a / 2);
      m.positions.insert(m.positions.end(), {r * std::cos(a), r * std::sin(a), w * std::sin(a / 2)});
    }
  }
  for (int i = 0; i < n; ++i) {
    int a0 = 2 * i, a1 = 2 * i + 1, b0 = 2 * ((i + 1) % n), b1 = 2 * ((i + 1) % n) + 1;
    if (i == n - 1) std::swap(b0, b1);
    m.triangles.insert(m.triangles.end(), {a0, b0, b1, a0, b1, a1});
  }
  return m;
}

Report diagnoseOnly(const Mesh& m) { return diagnose(m, ReadInfo{}); }

TEST(Report, TorusIsDecomposableWithGenusOne) {
  const Report r = diagnoseOnly(makeTorus(2.0, 0.6, 24, 8));
  EXPECT_EQ(r.vertices, 24 * 8);
  EXPECT_EQ(r.edges, 3 * 24 * 8);
  EXPECT_EQ(r.faces, 2 * 24 * 8);
  EXPECT_EQ(r.euler, 0);
  ASSERT_TRUE(r.genusDefined);
  EXPECT_EQ(r.genus, 1);
  EXPECT_TRUE(r.decomposable);
  EXPECT_EQ(r.reasonCode, Code::Ok);
  EXPECT_TRUE(r.flippedFacesDefined);
  EXPECT_EQ(r.flippedFaces, 0);
}

TEST(Report, TetrahedronIsGenusZeroNothingToDecompose) {
  const Report r = diagnoseOnly(tetrahedron());
  EXPECT_FALSE(r.decomposable);
  EXPECT_EQ(r.reasonCode, Code::GenusZero);
  EXPECT_EQ(r.reason, "genus 0: nothing to decompose");
  ASSERT_TRUE(r.hasBoundingBox);
  EXPECT_EQ(r.boundingBoxMin, (Vec3{0, 0, 0}));
  EXPECT_EQ(r.boundingBoxMax, (Vec3{1, 1, 1}));
}

TEST(Report, ThreeFacesOnOneEdgeLeaveGenusUndefinedWithTheEdgeNamed) {
  Mesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1};
  m.triangles = {0, 1, 2, 1, 0, 3, 0, 1, 4};
  const Report r = diagnoseOnly(m);
  EXPECT_EQ(r.nonManifoldEdges, 1);
  ASSERT_EQ(r.firstNonManifoldEdges.size(), 1u);
  EXPECT_EQ(r.firstNonManifoldEdges[0], (std::array<int32_t, 2>{0, 1}));
  EXPECT_EQ(r.nonManifoldVertices, 2);  // both ends of the edge
  ASSERT_EQ(r.components.size(), 1u);
  EXPECT_FALSE(r.components[0].genusDefined);
  EXPECT_NE(r.components[0].genusUndefinedReason.find("edge 0-1"), std::string::npos);
  EXPECT_FALSE(r.genusDefined);
  EXPECT_FALSE(r.decomposable);
  EXPECT_EQ(r.reasonCode, Code::NonManifoldEdge);
  EXPECT_NE(r.reason.find("1 edge is shared by more than two faces (first: edge 0-1"), std::string::npos) << r.reason;
}

TEST(Report, MoebiusStripIsReportedNotOrientableWithOneBoundaryLoop) {
  const Report r = diagnoseOnly(moebius(12));
  EXPECT_FALSE(r.orientable);
  EXPECT_TRUE(r.orientabilityDefined);
  EXPECT_FALSE(r.consistentlyOriented);
  EXPECT_EQ(r.boundaryLoops, 1);
  EXPECT_EQ(r.euler, 0);
  EXPECT_FALSE(r.genusDefined);
  EXPECT_FALSE(r.flippedFacesDefined);
  EXPECT_EQ(r.reasonCode, Code::NonOrientable);
  EXPECT_NE(r.components[0].genusUndefinedReason.find("not orientable"), std::string::npos);
}

TEST(Report, InconsistentCubeIsOrientableButWasInconsistentlyOriented) {
  Mesh m = cube();
  std::swap(m.triangles[1], m.triangles[2]);
  const Report r = diagnoseOnly(m);
  EXPECT_TRUE(r.orientable);
  EXPECT_FALSE(r.consistentlyOriented);
  EXPECT_EQ(r.inconsistentEdges, 3);
  EXPECT_TRUE(r.flippedFacesDefined);
  EXPECT_EQ(r.flippedFaces, 1);
  EXPECT_EQ(r.genus, 0);
}

TEST(Report, BowTieIsCountedAsNonManifoldVertexAndSplit) {
  Mesh m = tetrahedron();
  m.positions.insert(m.positions.end(), {-1, 0, 0, 0, -1, 0, 0, 0, -1});
  m.triangles.insert(m.triangles.end(), {0, 4, 5, 0, 6, 4, 0, 5, 6, 4, 6, 5});
  const Report r = diagnoseOnly(m);
  EXPECT_EQ(r.nonManifoldVertices, 1);
  EXPECT_EQ(r.firstNonManifoldVertices, (std::vector<int32_t>{0}));
  EXPECT_EQ(r.splitVertices, 1);
  EXPECT_EQ(r.vertices, 7);
  EXPECT_EQ(r.euler, 3);  // welded, before the split
  ASSERT_EQ(r.components.size(), 2u);
  EXPECT_EQ(r.components[0].euler, 2);
  EXPECT_EQ(r.components[1].euler, 2);
  EXPECT_EQ(r.genus, 0);
}

TEST(Report, DegenerateZeroAreaDuplicateAndUnreferencedAreCountedSeparately) {
  Mesh m = tetrahedron();
  m.positions.insert(m.positions.end(), {0.5, 0, 0, 7, 7, 7});  // 4: on edge 0-1; 5: unused
  m.triangles.insert(m.triangles.end(), {2, 2, 3,               // repeated vertex
                                         0, 2, 1,               // duplicate of face 0
                                         0, 4, 1});             // zero area (collinear); makes edges 0-1 triple
  const Report r = diagnoseOnly(m);
  EXPECT_EQ(r.degenerateFaces, 1);
  EXPECT_EQ(r.duplicateFaces, 1);
  EXPECT_EQ(r.zeroAreaFaces, 1);
  EXPECT_EQ(r.unreferencedVertices, 1);
  EXPECT_EQ(r.inputTriangles, 7);
  EXPECT_EQ(r.faces, 5);
}

TEST(Report, TwoFacePillowIsDroppedAsAPairLeavingNothing) {
  Mesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  m.triangles = {0, 1, 2, 0, 2, 1};
  const Report r = diagnoseOnly(m);
  EXPECT_EQ(r.oppositeDuplicateFaces, 1);
  EXPECT_EQ(r.twoSidedFaces, 2);
  EXPECT_EQ(r.faces, 0);
  EXPECT_TRUE(r.components.empty());
  EXPECT_FALSE(r.decomposable);
  EXPECT_EQ(r.reasonCode, Code::EmptyInput);
}

TEST(Report, PerComponentCountsEqualPrepareOnGeneratedMeshes) {
  for (const Mesh& m : {makeTorusChain(3, 16), makeHolePlate(2, 2, 1), makeTorus(2.0, 0.6, 12, 6)}) {
    const Report r = diagnoseOnly(m);
    PreparedMesh p;
    ASSERT_TRUE(prepare(m, p).ok());
    ASSERT_EQ(r.components.size(), p.components.size());
    int64_t genus = 0;
    for (size_t c = 0; c < p.components.size(); ++c) {
      EXPECT_EQ(r.components[c].vertices, p.components[c].numVertices);
      EXPECT_EQ(r.components[c].edges, p.components[c].numEdges);
      EXPECT_EQ(r.components[c].faces, p.components[c].numFaces);
      EXPECT_EQ(r.components[c].boundaryLoops, p.components[c].boundaryLoops);
      EXPECT_EQ(r.components[c].genus, p.components[c].genus);
      genus += p.components[c].genus;
    }
    EXPECT_EQ(r.genus, genus);
    EXPECT_GE(r.genus, 1);
  }
}

TEST(ReportJson, SchemaFieldsHaveTheDocumentedTypes) {
  ReadInfo info;
  info.format = "obj";
  info.fileVertices = 768;
  const nlohmann::json j = nlohmann::json::parse(reportToJson(diagnoseOnly(makeTorus(2.0, 0.6, 24, 8)), info));
  EXPECT_EQ(j["ok"], true);
  EXPECT_EQ(j["input"]["format"], "obj");
  EXPECT_EQ(j["input"]["fileVertices"], 768);
  EXPECT_EQ(j["genus"], 1);
  EXPECT_EQ(j["componentCount"], 1);
  EXPECT_EQ(j["components"][0]["genus"], 1);
  EXPECT_FALSE(j["components"][0].contains("genusUndefinedReason"));
  EXPECT_EQ(j["decomposable"], true);
  EXPECT_EQ(j["reasonCode"], "ok");
  EXPECT_TRUE(j["boundingBox"]["min"].is_array());
  EXPECT_EQ(j["nonManifoldEdges"]["count"], 0);
  EXPECT_TRUE(j["warnings"].is_array());
}

TEST(ReportJson, UndefinedGenusIsNullWithAReason) {
  const nlohmann::json j = nlohmann::json::parse(reportToJson(diagnoseOnly(moebius(10)), ReadInfo{}));
  EXPECT_TRUE(j["genus"].is_null());
  EXPECT_TRUE(j["components"][0]["genus"].is_null());
  EXPECT_TRUE(j["components"][0]["genusUndefinedReason"].is_string());
  EXPECT_TRUE(j["flippedFaces"].is_null());
  EXPECT_EQ(j["reasonCode"], "non_orientable");
  EXPECT_EQ(j["orientable"], false);
}

TEST(ReportJson, OrientabilityOfANonManifoldComponentIsNull) {
  Mesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1};
  m.triangles = {0, 1, 2, 1, 0, 3, 0, 1, 4};
  const nlohmann::json j = nlohmann::json::parse(reportToJson(diagnoseOnly(m), ReadInfo{}));
  EXPECT_TRUE(j["orientable"].is_null());
  EXPECT_TRUE(j["components"][0]["orientable"].is_null());
}

TEST(ReportJson, EmptyMeshHasNoBoundingBoxAndIsNotDecomposable) {
  const Report r = diagnoseOnly(Mesh{});
  EXPECT_EQ(r.reasonCode, Code::EmptyInput);
  const nlohmann::json j = nlohmann::json::parse(reportToJson(r, ReadInfo{}));
  EXPECT_TRUE(j["boundingBox"].is_null());
  EXPECT_EQ(j["componentCount"], 0);
  EXPECT_EQ(j["decomposable"], false);
}

TEST(ReportJson, IsDeterministic) {
  const Mesh m = makeTorusChain(2, 16);
  EXPECT_EQ(reportToJson(diagnoseOnly(m), ReadInfo{}), reportToJson(diagnoseOnly(m), ReadInfo{}));
}

}  // namespace
}  // namespace toricut

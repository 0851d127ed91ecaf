// weldVertices: exact (bit patterns, -0 == +0) and tolerance (grid + union-find) welding.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "generate/generate.h"
#include "io/read.h"

namespace toricut {
namespace {

// A cube as 6 separate quads (24 vertices, each face with its own corners),
// the way exporters with per-face normals write it.
std::string separateQuadCubeObj() {
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  const int corners[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                             {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  std::string v, f;
  int next = 1;
  for (const auto& face : faces) {
    f += "f";
    for (int c : face) {
      v += "v " + std::to_string(corners[c][0]) + " " + std::to_string(corners[c][1]) + " " +
           std::to_string(corners[c][2]) + "\n";
      f += " " + std::to_string(next++);
    }
    f += "\n";
  }
  return v + f;
}

TEST(IoWeld, CubeWrittenAsSixSeparateQuadsWeldsToEightVertices) {
  const std::string text = separateQuadCubeObj();
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readMesh(reinterpret_cast<const uint8_t*>(text.data()), text.size(), "c.obj", {}, m, info).ok());
  EXPECT_EQ(info.fileVertices, 24);
  EXPECT_EQ(info.mergedVertices, 16);
  EXPECT_EQ(m.numVertices(), 8u);
  EXPECT_EQ(m.numTriangles(), 12u);
  EXPECT_TRUE(info.warnings.empty());
  // Every undirected edge of a closed cube is shared by exactly two triangles.
  std::vector<std::pair<int, int>> edges;
  for (size_t t = 0; t < m.numTriangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = m.corner(t, k), b = m.corner(t, (k + 1) % 3);
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size(); i += 2) {
    ASSERT_EQ(edges[i], edges[i + 1]);
    if (i + 2 < edges.size()) {
      EXPECT_NE(edges[i], edges[i + 2]);
    }
  }
}

TEST(IoWeld, IdsFollowFirstAppearanceAndRemapPointsToThem) {
  Mesh soup;
  soup.positions = {5, 5, 5, 1, 0, 0, 5, 5, 5, 0, 1, 0, 1, 0, 0};
  soup.triangles = {0, 1, 3, 2, 4, 3};
  Mesh welded;
  std::vector<int32_t> remap;
  EXPECT_EQ(weldVertices(soup, 0, welded, &remap), 2);
  EXPECT_EQ(remap, (std::vector<int32_t>{0, 1, 0, 2, 1}));
  EXPECT_EQ(welded.positions, (std::vector<double>{5, 5, 5, 1, 0, 0, 0, 1, 0}));
  EXPECT_EQ(welded.triangles, (std::vector<int32_t>{0, 1, 2, 0, 1, 2}));
}

TEST(IoWeld, NegativeZeroWeldsWithPositiveZero) {
  Mesh soup;
  soup.positions = {0.0, 1, 2, -0.0, 1, 2};
  Mesh welded;
  EXPECT_EQ(weldVertices(soup, 0, welded), 1);
  EXPECT_EQ(welded.numVertices(), 1u);
}

TEST(IoWeld, ExactWeldKeepsNearbyVerticesApartAndToleranceMergesThem) {
  Mesh soup;
  soup.positions = {0, 0, 0, 1e-9, 0, 0, 1, 1, 1, 1, 1, 1 + 1e-7};
  Mesh exact, loose;
  EXPECT_EQ(weldVertices(soup, 0, exact), 0);
  EXPECT_EQ(weldVertices(soup, 1e-8, loose), 1);
  EXPECT_EQ(loose.numVertices(), 3u);
  EXPECT_EQ(loose.position(0), (Vec3{0, 0, 0}));  // the first-appearing vertex represents its group
  EXPECT_EQ(weldVertices(soup, 1e-6, loose), 2);
}

TEST(IoWeld, ToleranceMergesAcrossGridCellBoundariesAndTransitively) {
  Mesh soup;
  // 0.99 and 1.01 lie in different cells of size 0.5 (cells 1 and 2) but within 0.5 of each other;
  // 1.4 is within 0.5 of 1.01 only, and joins the same group through it.
  soup.positions = {0.99, 0, 0, 1.01, 0, 0, 1.4, 0, 0, 3, 0, 0};
  Mesh welded;
  std::vector<int32_t> remap;
  EXPECT_EQ(weldVertices(soup, 0.5, welded, &remap), 2);
  EXPECT_EQ(remap, (std::vector<int32_t>{0, 0, 0, 1}));
}

TEST(IoWeld, ToleranceWeldInReadMeshWarnsThatSheetsCanFuse) {
  const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1e-12\nf 1 2 3\nf 4 3 2\n";
  Mesh m;
  ReadInfo info;
  ReadOptions options;
  options.weldTolerance = 1e-9;
  ASSERT_TRUE(readMesh(reinterpret_cast<const uint8_t*>(text.data()), text.size(), "w.obj", options, m, info).ok());
  EXPECT_EQ(info.mergedVertices, 1);
  ASSERT_EQ(info.warnings.size(), 1u);
  EXPECT_NE(info.warnings[0].find("fuse"), std::string::npos);
}

TEST(IoWeld, UnreferencedVerticesAreKept) {
  const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 7 7 7\nf 1 2 3\n";
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readMesh(reinterpret_cast<const uint8_t*>(text.data()), text.size(), "u.obj", {}, m, info).ok());
  EXPECT_EQ(m.numVertices(), 4u);
}

TEST(IoWeld, WeldingAWeldedMeshChangesNothingAndAGeneratedTorusSurvivesExactAndTinyTolerance) {
  const Mesh torus = makeTorus();
  Mesh exact, loose;
  EXPECT_EQ(weldVertices(torus, 0, exact), 0);
  EXPECT_EQ(exact.positions, torus.positions);
  EXPECT_EQ(exact.triangles, torus.triangles);
  EXPECT_EQ(weldVertices(torus, 1e-9, loose), 0);
  EXPECT_EQ(loose.triangles, torus.triangles);
}

TEST(IoWeld, AliasedOutputIsSafe) {
  Mesh m;
  m.positions = {0, 0, 0, 0, 0, 0, 1, 0, 0};
  m.triangles = {0, 1, 2};
  EXPECT_EQ(weldVertices(m, 0, m), 1);
  EXPECT_EQ(m.triangles, (std::vector<int32_t>{0, 0, 1}));
}

}  // namespace
}  // namespace toricut

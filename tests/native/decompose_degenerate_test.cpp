// Degenerate geometry through the whole pipeline (docs/robustness.md):
// near-zero length edges, exactly zero-area triangles, caps, coincident
// vertices merged by welding (their faces dropped) and needle triangles (a
// CAD-like plate stretched 200:1). Curvature and heat geodesics stay finite,
// decompose() succeeds and its independent certificate accepts the result. Also
// the decompose entries of the malformed corpus (tests/corpus/expected.txt).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "curvature/curvature.h"
#include "decompose/decompose.h"
#include "generate/generate.h"
#include "geodesics/heat.h"
#include "io/read.h"
#include "mesh/halfedges.h"
#include "support/fixtures.h"

namespace toricut {
namespace {

// Picks triangles far apart (no shared vertex, nor neighbouring vertex) so
// that the local edits below never interact: every 'step'-th eligible one.
std::vector<int32_t> separatedTriangles(const Mesh& mesh, int step) {
  std::vector<std::set<int32_t>> neighbours(mesh.numVertices());
  for (size_t t = 0; t < mesh.numTriangles(); ++t)
    for (int i = 0; i < 3; ++i) neighbours[mesh.corner(t, i)].insert(mesh.corner(t, (i + 1) % 3));
  std::vector<uint8_t> used(mesh.numVertices(), 0);
  std::vector<int32_t> out;
  for (size_t t = 0; t < mesh.numTriangles(); t += size_t(step)) {
    bool free = true;
    for (int i = 0; i < 3; ++i) {
      const int32_t v = mesh.corner(t, i);
      if (used[v]) free = false;
      for (int32_t w : neighbours[v])
        if (used[w]) free = false;
    }
    if (!free) continue;
    for (int i = 0; i < 3; ++i) {
      used[mesh.corner(t, i)] = 1;
      for (int32_t w : neighbours[mesh.corner(t, i)]) used[w] = 1;
    }
    out.push_back(int32_t(t));
  }
  return out;
}

void setPosition(Mesh& mesh, int32_t v, const Vec3& p) {
  for (int i = 0; i < 3; ++i) mesh.positions[3 * size_t(v) + i] = p[i];
}

Mesh basePlate() { return makeHolePlate(2, 3, 2); }

// Vertex b of each chosen triangle moved to one ulp (in x) from vertex a:
// an edge of length ~1e-16, two slivers of ~zero area, welding keeps them apart.
Mesh withZeroLengthEdges() {
  Mesh mesh = basePlate();
  for (int32_t t : separatedTriangles(mesh, 7)) {
    Vec3 p = mesh.position(size_t(mesh.corner(t, 0)));
    p[0] = std::nextafter(p[0], 1e9);
    setPosition(mesh, mesh.corner(t, 1), p);
  }
  return mesh;
}

// Vertex c of each chosen triangle put exactly on the midpoint of edge ab:
// a triangle of area exactly 0 with three distinct vertices.
Mesh withZeroAreaTriangles(double offset) {
  Mesh mesh = basePlate();
  for (int32_t t : separatedTriangles(mesh, 5)) {
    const Vec3 a = mesh.position(size_t(mesh.corner(t, 0))), b = mesh.position(size_t(mesh.corner(t, 1)));
    Vec3 m = 0.5 * (a + b);
    m[2] += offset;  // offset > 0: a cap (angle near 180 degrees) instead of a flat triangle
    setPosition(mesh, mesh.corner(t, 2), m);
  }
  return mesh;
}

// Vertex b of each chosen triangle put exactly on vertex a, then welded: the
// two faces of edge ab become degenerate and are dropped (label -2).
Mesh withCoincidentVerticesWelded(int32_t& dropped) {
  Mesh soup = basePlate();
  const std::vector<int32_t> chosen = separatedTriangles(soup, 11);
  for (int32_t t : chosen) setPosition(soup, soup.corner(t, 1), soup.position(size_t(soup.corner(t, 0))));
  Mesh welded;
  weldVertices(soup, 0, welded);
  dropped = 0;
  for (size_t t = 0; t < welded.numTriangles(); ++t) {
    const int32_t a = welded.corner(t, 0), b = welded.corner(t, 1), c = welded.corner(t, 2);
    if (a == b || b == c || a == c) ++dropped;
  }
  return welded;
}

// Needles: the plate stretched 200:1 along x, every triangle long and thin.
Mesh withNeedles() {
  Mesh mesh = basePlate();
  for (size_t v = 0; v < mesh.numVertices(); ++v) mesh.positions[3 * v] *= 200;
  return mesh;
}

// Triangles whose area is at most `maxArea` (twice the area, from the cross product).
int countSmallTriangles(const Mesh& mesh, double maxArea) {
  int count = 0;
  for (size_t t = 0; t < mesh.numTriangles(); ++t) {
    const Vec3 a = mesh.position(size_t(mesh.corner(t, 0)));
    count +=
        0.5 * norm(cross(mesh.position(size_t(mesh.corner(t, 1))) - a, mesh.position(size_t(mesh.corner(t, 2))) - a)) <=
        maxArea;
  }
  return count;
}

void expectFiniteWeights(const Mesh& mesh) {
  Halfedges he;
  ASSERT_TRUE(buildHalfedges(mesh, he).ok());
  const Curvature curvature = computeCurvature(mesh, he);
  for (size_t v = 0; v < mesh.numVertices(); ++v) {
    ASSERT_TRUE(std::isfinite(curvature.kMin[v]) && std::isfinite(curvature.kMax[v])) << "vertex " << v;
    ASSERT_TRUE(std::isfinite(curvature.confidence[v])) << "vertex " << v;
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(std::isfinite(curvature.normal[v][i])) << "vertex " << v;
  }
  HeatGeodesics heat;
  ASSERT_TRUE(heat.build(mesh, he).ok());
  const std::vector<double> distance = heat.distance({0, int32_t(mesh.numVertices() / 2)});
  ASSERT_EQ(distance.size(), mesh.numVertices());
  for (size_t v = 0; v < distance.size(); ++v)
    ASSERT_TRUE(std::isfinite(distance[v]) && distance[v] >= 0) << "vertex " << v << ": " << distance[v];
}

void expectCertifiedGenusTwo(const Mesh& mesh, int32_t droppedFaces) {
  DecomposeResult result;
  const Status status = decompose(mesh, DecomposeOptions{}, result);
  ASSERT_TRUE(status.ok()) << codeName(status.code) << ": " << status.message;
  EXPECT_TRUE(result.certificate.ok);
  for (const std::string& failure : result.certificate.failures) ADD_FAILURE() << failure;
  EXPECT_EQ(result.genus, 2);
  EXPECT_EQ(result.numParts, 2);
  int32_t dropped = 0;
  for (int32_t label : result.labels) dropped += label == -2;
  EXPECT_EQ(dropped, droppedFaces * (1 << (2 * result.refinementLevels)));
}

TEST(DecomposeDegenerate, NearZeroLengthEdgesKeepWeightsFiniteAndResultCertified) {
  const Mesh mesh = withZeroLengthEdges();
  ASSERT_GE(countSmallTriangles(mesh, 1e-12), 10);
  expectFiniteWeights(mesh);
  expectCertifiedGenusTwo(mesh, 0);
}

TEST(DecomposeDegenerate, ZeroAreaTrianglesKeepWeightsFiniteAndResultCertified) {
  const Mesh mesh = withZeroAreaTriangles(0);
  ASSERT_GE(countSmallTriangles(mesh, 0), 10);
  expectFiniteWeights(mesh);
  expectCertifiedGenusTwo(mesh, 0);
}

TEST(DecomposeDegenerate, CapsKeepWeightsFiniteAndResultCertified) {
  const Mesh mesh = withZeroAreaTriangles(1e-9);
  ASSERT_EQ(countSmallTriangles(mesh, 0), 0);
  ASSERT_GE(countSmallTriangles(mesh, 1e-8), 10);
  expectFiniteWeights(mesh);
  expectCertifiedGenusTwo(mesh, 0);
}

TEST(DecomposeDegenerate, CoincidentVerticesWeldedDropTheirFacesAndResultIsCertified) {
  int32_t dropped = 0;
  const Mesh mesh = withCoincidentVerticesWelded(dropped);
  ASSERT_GT(dropped, 0);
  expectCertifiedGenusTwo(mesh, dropped);
}

TEST(DecomposeDegenerate, NeedleTrianglesKeepWeightsFiniteAndResultCertified) {
  const Mesh mesh = withNeedles();
  expectFiniteWeights(mesh);
  expectCertifiedGenusTwo(mesh, 0);
}

// The corpus lines with stage "decompose": read, then decompose gives the code.
TEST(DecomposeDegenerate, CorpusDecomposeEntriesGiveTheirExpectedCodes) {
  const std::string self = __FILE__;  // tests/native/..., compiled with its absolute path
  const std::string dir = self.substr(0, self.find_last_of('/')) + "/../corpus";
  std::ifstream in(dir + "/expected.txt");
  ASSERT_TRUE(in.good());
  std::string line;
  int checked = 0;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string file, stage, expect;
    if (!(fields >> file >> stage >> expect) || stage != "decompose") continue;
    const std::vector<uint8_t> bytes = testing::readBytes(dir + "/" + file);
    Mesh mesh;
    ReadInfo info;
    ASSERT_TRUE(readMesh(bytes.data(), bytes.size(), file, ReadOptions{}, mesh, info).ok()) << file;
    DecomposeResult result;
    const Status status = decompose(mesh, DecomposeOptions{}, result);
    EXPECT_EQ(codeName(status.code), expect) << file << ": " << status.message;
    EXPECT_FALSE(status.message.empty() && !status.ok()) << file << ": a failure says why";
    if (status.ok()) {
      EXPECT_TRUE(result.certificate.ok) << file;
    }
    ++checked;
  }
  EXPECT_GE(checked, 4);
}

}  // namespace
}  // namespace toricut

// partTopology on literal face sets whose cut-open topology is known by hand:
// a disk, an annulus, a one-holed torus, two triangles touching at a vertex and
// a pinched annulus (a strip whose ends meet at one vertex), where only the
// wedge (vertex copy per fan) count gives the right Euler characteristic.
#include <gtest/gtest.h>

#include <vector>

#include "generate/generate.h"
#include "mesh/halfedges.h"
#include "topology/face_topology.h"

namespace toricut {
namespace {

// An n x n grid of unit quads in the plane z = 0, each split by its diagonal,
// counter-clockwise seen from +z. Quad (i, j) owns triangles 2(j n + i) and +1.
Mesh gridDisk(int n) {
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.positions.insert(m.positions.end(), {double(i), double(j), 0.0});
  auto v = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.triangles.insert(m.triangles.end(), {v(i, j), v(i + 1, j), v(i + 1, j + 1)});
      m.triangles.insert(m.triangles.end(), {v(i, j), v(i + 1, j + 1), v(i, j + 1)});
    }
  return m;
}

std::vector<uint8_t> quads(int n, const std::vector<std::pair<int, int>>& cells) {
  std::vector<uint8_t> in(2 * n * n, 0);
  for (auto [i, j] : cells) in[2 * (j * n + i)] = in[2 * (j * n + i) + 1] = 1;
  return in;
}

struct Fixture {
  Mesh mesh;
  Halfedges he;
  explicit Fixture(Mesh m) : mesh(std::move(m)) { EXPECT_TRUE(buildHalfedges(mesh, he).ok()); }
};

TEST(PartTopology, WholeGridIsADisk) {
  Fixture f(gridDisk(2));
  const PartTopology t = partTopology(f.mesh, f.he, std::vector<uint8_t>(8, 1));
  EXPECT_EQ(t.vertices, 9);
  EXPECT_EQ(t.edges, 16);
  EXPECT_EQ(t.faces, 8);
  EXPECT_EQ(t.euler(), 1);
  EXPECT_EQ(t.boundaryLoops, 1);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.genus(), 0);
}

TEST(PartTopology, RingOfQuadsIsAnAnnulus) {
  Fixture f(gridDisk(3));
  const auto in = quads(3, {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}});
  const PartTopology t = partTopology(f.mesh, f.he, in);
  EXPECT_EQ(t.faces, 16);
  EXPECT_EQ(t.vertices, 16);
  EXPECT_EQ(t.edges, 32);
  EXPECT_EQ(t.euler(), 0);
  EXPECT_EQ(t.boundaryLoops, 2);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.genus(), 0);
}

TEST(PartTopology, TorusMinusOneFaceIsAOneHoledTorus) {
  Fixture f(makeTorus(2.0, 0.6, 12, 8));
  std::vector<uint8_t> in(f.mesh.numTriangles(), 1);
  const PartTopology closed = partTopology(f.mesh, f.he, in);
  EXPECT_EQ(closed.euler(), 0);
  EXPECT_EQ(closed.boundaryLoops, 0);
  EXPECT_EQ(closed.genus(), 1);
  in[5] = 0;
  const PartTopology holed = partTopology(f.mesh, f.he, in);
  EXPECT_EQ(holed.euler(), -1);
  EXPECT_EQ(holed.boundaryLoops, 1);
  EXPECT_EQ(holed.components, 1);
  EXPECT_EQ(holed.genus(), 1);
  EXPECT_EQ(holed.faces, static_cast<int32_t>(f.mesh.numTriangles()) - 1);
}

TEST(PartTopology, TrianglesTouchingAtAVertexAreTwoDisks) {
  Fixture f(gridDisk(2));
  // Triangle 0 of quad (0,0) and triangle 7 of quad (1,1) share only vertex (1,1).
  std::vector<uint8_t> in(8, 0);
  in[0] = in[7] = 1;
  const PartTopology t = partTopology(f.mesh, f.he, in);
  EXPECT_EQ(t.vertices, 6);  // the shared vertex counts once per fan
  EXPECT_EQ(t.edges, 6);
  EXPECT_EQ(t.components, 2);
  EXPECT_EQ(t.boundaryLoops, 2);
  EXPECT_EQ(t.euler(), 2);
  EXPECT_EQ(t.genus(), 0);
}

TEST(PartTopology, PinchedAnnulusCutOpenIsADisk) {
  // A strip of quads from (1,1) around to (2,2); its two ends touch only at grid
  // vertex (2,2). Without wedges it would count as an annulus (chi = 0).
  Fixture f(gridDisk(4));
  const auto in = quads(4, {{1, 1}, {0, 1}, {0, 2}, {0, 3}, {1, 3}, {2, 3}, {2, 2}});
  const PartTopology t = partTopology(f.mesh, f.he, in);
  EXPECT_EQ(t.faces, 14);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.boundaryLoops, 1);
  EXPECT_EQ(t.euler(), 1);
  EXPECT_EQ(t.genus(), 0);
  // The wedge count: 7 quads in a path have 2*8 = 16 lattice vertices, plus the pinch copy.
  EXPECT_EQ(t.vertices, 16);
}

}  // namespace
}  // namespace toricut

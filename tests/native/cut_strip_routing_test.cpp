// Joint routing of handle strips (negotiated congestion): strips that one at a
// time would block each other end up pairwise apart (no shared vertex).
#include <gtest/gtest.h>

#include <set>

#include "cut/strip_routing.h"
#include "mesh/halfedges.h"

using namespace toricut;

namespace {

// A flat nx x ny grid of cells, two triangles each: cell (x, y) holds faces
// 2(y nx + x) and 2(y nx + x) + 1.
struct Grid {
  int nx, ny;
  Mesh mesh;
  Halfedges he;
  Grid(int nx_, int ny_) : nx(nx_), ny(ny_) {
    auto v = [&](int x, int y) { return y * (nx + 1) + x; };
    for (int y = 0; y <= ny; ++y)
      for (int x = 0; x <= nx; ++x) mesh.positions.insert(mesh.positions.end(), {double(x), double(y), 0.0});
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
        mesh.triangles.insert(mesh.triangles.end(),
                              {v(x, y), v(x + 1, y), v(x + 1, y + 1), v(x, y), v(x + 1, y + 1), v(x, y + 1)});
    EXPECT_TRUE(buildHalfedges(mesh, he).ok());
  }
  int row(int32_t f) const { return f / 2 / nx; }
  std::vector<int32_t> cell(int x, int y) const { return {2 * (y * nx + x), 2 * (y * nx + x) + 1}; }
  std::vector<int32_t> column(int x) const {
    std::vector<int32_t> out;
    for (int y = 0; y < ny; ++y)
      for (int32_t f : cell(x, y)) out.push_back(f);
    return out;
  }
  std::set<int32_t> vertices(const std::vector<int32_t>& strip) const {
    std::set<int32_t> out;
    for (int32_t f : strip)
      for (int c = 0; c < 3; ++c) out.insert(mesh.corner(f, c));
    return out;
  }
};

// Net 0 may go anywhere and the bottom row is cheapest for it; net 1 must stay
// in the bottom row. Routed first, net 0 takes the bottom row and walls net 1 out.
StripRouting routeTwo(const Grid& grid, int maxRounds) {
  std::vector<StripNet> nets(2);
  nets[0] = {grid.column(0), grid.column(grid.nx - 1)};
  nets[1] = {grid.cell(0, 0), grid.cell(grid.nx - 1, 0)};
  return routeStripsApart(
      grid.mesh, grid.he, nets, {0, 1}, [&](int32_t k, int32_t f) { return k == 0 || grid.row(f) == 0; },
      [&](int32_t, int32_t h) { return 1.0 + grid.row(faceOf(grid.he.twin[h])); }, maxRounds);
}

}  // namespace

TEST(StripRouting, StripsThatBlockEachOtherOneAtATimeEndUpApart) {
  const Grid grid(12, 6);
  const StripRouting r = routeTwo(grid, 30);
  EXPECT_EQ(r.contested, 0);
  ASSERT_FALSE(r.strips[0].empty());
  ASSERT_FALSE(r.strips[1].empty());
  const std::set<int32_t> a = grid.vertices(r.strips[0]), b = grid.vertices(r.strips[1]);
  for (int32_t v : b) EXPECT_EQ(a.count(v), 0u) << "vertex " << v << " is on both strips";
  for (int32_t f : r.strips[1]) EXPECT_EQ(grid.row(f), 0);
  // Each strip still joins its two ends.
  EXPECT_EQ(r.strips[0].front() / 2 % grid.nx, 0);  // sorted faces: a first-column face comes first
  const std::set<int32_t> s1(r.strips[1].begin(), r.strips[1].end());
  EXPECT_TRUE(s1.count(grid.cell(0, 0)[0]) || s1.count(grid.cell(0, 0)[1]));
  EXPECT_TRUE(s1.count(grid.cell(grid.nx - 1, 0)[0]) || s1.count(grid.cell(grid.nx - 1, 0)[1]));
}

TEST(StripRouting, WithoutNegotiationTheFirstStripWinsAndTheOtherIsDropped) {
  const Grid grid(12, 6);
  const StripRouting r = routeTwo(grid, 0);
  EXPECT_GT(r.contested, 0);
  EXPECT_FALSE(r.strips[0].empty());
  EXPECT_TRUE(r.strips[1].empty());
}

TEST(StripRouting, ANetWithNoPathStaysEmptyAndDoesNotBlockTheOthers) {
  const Grid grid(8, 4);
  std::vector<StripNet> nets(2);
  nets[0] = {grid.column(0), grid.column(grid.nx - 1)};
  nets[1] = {grid.cell(0, 0), grid.cell(grid.nx - 1, 0)};
  const StripRouting r = routeStripsApart(
      grid.mesh, grid.he, nets, {0, 1}, [&](int32_t k, int32_t f) { return k == 0 || f % 2 == 0; },
      [](int32_t, int32_t) { return 1.0; });
  EXPECT_FALSE(r.strips[0].empty());
  EXPECT_TRUE(r.strips[1].empty());  // even faces alone are not edge-connected
  EXPECT_EQ(r.contested, 0);
}

TEST(StripRouting, StripsInNeighbouringRowsAreFaceDisjointButNotApart) {
  const Grid grid(10, 2);  // two rows of cells: they share the middle vertex row
  std::vector<StripNet> nets(2);
  nets[0] = {grid.column(0), grid.column(grid.nx - 1)};
  nets[1] = {grid.cell(0, 1), grid.cell(grid.nx - 1, 1)};
  auto allowed = [&](int32_t k, int32_t f) { return k == 0 || grid.row(f) == 1; };
  auto cost = [](int32_t, int32_t) { return 1.0; };
  const StripRouting byFace = routeStripsApart(grid.mesh, grid.he, nets, {0, 1}, allowed, cost, 30, StripsApart::ByFace);
  EXPECT_EQ(byFace.contested, 0);
  ASSERT_FALSE(byFace.strips[0].empty());
  ASSERT_FALSE(byFace.strips[1].empty());
  for (int32_t f : byFace.strips[0]) EXPECT_EQ(grid.row(f), 0);
  const StripRouting byVertex = routeStripsApart(grid.mesh, grid.he, nets, {0, 1}, allowed, cost, 30);
  EXPECT_GT(byVertex.contested, 0);
  EXPECT_TRUE(byVertex.strips[0].empty() != byVertex.strips[1].empty());  // only one is kept
}

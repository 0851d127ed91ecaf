// splitIntoTori on hole plates with the hole loops as terminals, checked with
// an independent count written here (edge map, fans, boundary permutation), not
// with the library's own partTopology.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <array>
#include <map>
#include <numeric>
#include <set>
#include <vector>

#include "cut/split.h"
#include "generate/generate.h"
#include "mesh/halfedges.h"

namespace toricut {
namespace {

// ---- Independent topology of one label class (algorithm.md §7.3) ----------

struct ClassCount {
  int faces = 0, components = 0, chi = 0, boundaryLoops = 0;
  int genus() const { return (2 * components - chi - boundaryLoops) / 2; }
};

ClassCount countClass(const Mesh& m, const std::vector<int32_t>& label, int32_t which) {
  ClassCount out;
  std::vector<int> faces;
  for (size_t f = 0; f < label.size(); ++f)
    if (label[f] == which) faces.push_back(static_cast<int>(f));
  out.faces = static_cast<int>(faces.size());
  // Undirected edge -> faces of the class on it.
  std::map<std::pair<int, int>, std::vector<int>> edgeFaces;
  for (int f : faces)
    for (int i = 0; i < 3; ++i) {
      const int a = m.corner(f, i), b = m.corner(f, (i + 1) % 3);
      edgeFaces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  // Union-find over faces for components; over (vertex, face) corners for wedges.
  std::map<int, int> parent;
  std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  for (int f : faces) parent[f] = f;
  std::map<std::pair<int, int>, std::pair<int, int>> cornerParent;  // (v, f) -> representative (v, f')
  std::function<std::pair<int, int>(std::pair<int, int>)> findCorner = [&](std::pair<int, int> c) {
    auto& p = cornerParent[c];
    if (p == c) return c;
    return p = findCorner(p);
  };
  for (int f : faces)
    for (int i = 0; i < 3; ++i) cornerParent[{m.corner(f, i), f}] = {m.corner(f, i), f};
  int interiorEdges = 0;
  for (const auto& [e, fs] : edgeFaces) {
    if (fs.size() != 2) continue;
    ++interiorEdges;
    parent[find(fs[0])] = find(fs[1]);
    for (int v : {e.first, e.second}) cornerParent[findCorner({v, fs[0]})] = findCorner({v, fs[1]});
  }
  std::set<int> roots;
  for (int f : faces) roots.insert(find(f));
  out.components = static_cast<int>(roots.size());
  std::set<std::pair<int, int>> wedges;
  for (const auto& [c, p] : cornerParent) wedges.insert(findCorner(c));
  out.chi = static_cast<int>(wedges.size()) - static_cast<int>(edgeFaces.size()) + out.faces;
  // Boundary: directed edges a->b of class faces whose edge has one class face;
  // wedge(a) -> wedge(b) is a permutation, its cycles are the boundary loops.
  std::map<std::pair<int, int>, std::pair<int, int>> next;
  for (int f : faces)
    for (int i = 0; i < 3; ++i) {
      const int a = m.corner(f, i), b = m.corner(f, (i + 1) % 3);
      if (edgeFaces[{std::min(a, b), std::max(a, b)}].size() != 1) continue;
      next[findCorner({a, f})] = findCorner({b, f});
    }
  std::set<std::pair<int, int>> seen;
  for (const auto& [start, unused] : next) {
    if (seen.count(start)) continue;
    ++out.boundaryLoops;
    for (auto w = start; !seen.count(w); w = next[w]) seen.insert(w);
  }
  return out;
}

// ---- Terminals: the loop of hole-wall vertices nearest z = 0 ----------------

struct Plate {
  Mesh mesh;
  Halfedges he;
  std::vector<std::vector<int32_t>> terminals;
  std::vector<std::array<double, 2>> holeCentre;
};

bool joined(const Mesh& m, const Halfedges& he, int32_t a, int32_t b) {
  bool found = false;
  forEachOutgoing(he, a, [&](int32_t h) { found = found || headVertex(m, h) == b; });
  return found;
}

// Holes of makeGridPlate/makeHolePlate: cell (2c+1, 2r+1) of a (2cols+1) x (2rows+1)
// cell plate centred on the origin.
Plate plateWithTerminals(Mesh mesh, int rows, int cols) {
  Plate p;
  p.mesh = std::move(mesh);
  EXPECT_TRUE(buildHalfedges(p.mesh, p.he).ok());
  const double x0 = 0.5 * (2 * cols + 1), y0 = 0.5 * (2 * rows + 1);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double cx = 2 * c + 1.5 - x0, cy = 2 * r + 1.5 - y0;
      std::vector<int32_t> wall;
      double bestZ = 1e9;
      for (size_t v = 0; v < p.mesh.numVertices(); ++v) {
        const Vec3 q = p.mesh.position(v);
        if (std::abs(std::max(std::abs(q[0] - cx), std::abs(q[1] - cy)) - 0.5) > 1e-9) continue;
        wall.push_back(static_cast<int32_t>(v));
        bestZ = std::min(bestZ, std::abs(q[2]));
      }
      std::vector<int32_t> loop;
      for (int32_t v : wall)
        if (std::abs(std::abs(p.mesh.position(v)[2]) - bestZ) < 1e-9 &&
            (bestZ < 1e-9 || p.mesh.position(v)[2] > 0))
          loop.push_back(v);
      std::sort(loop.begin(), loop.end(), [&](int32_t a, int32_t b) {
        const Vec3 qa = p.mesh.position(a), qb = p.mesh.position(b);
        return std::atan2(qa[1] - cy, qa[0] - cx) < std::atan2(qb[1] - cy, qb[0] - cx);
      });
      for (size_t k = 0; k < loop.size(); ++k)
        EXPECT_TRUE(joined(p.mesh, p.he, loop[k], loop[(k + 1) % loop.size()]))
            << "hole (" << r << "," << c << ") loop vertices " << loop[k] << " and " << loop[(k + 1) % loop.size()];
      p.terminals.push_back(loop);
      p.holeCentre.push_back({cx, cy});
    }
  return p;
}

SplitInput lengthCapacities(const Plate& p) {
  SplitInput in;
  in.mesh = &p.mesh;
  in.halfedges = &p.he;
  in.capacity.resize(p.he.numEdges());
  for (int32_t e = 0; e < p.he.numEdges(); ++e)
    in.capacity[e] = norm(p.mesh.position(edgeTail(p.mesh, p.he, e)) - p.mesh.position(edgeHead(p.mesh, p.he, e)));
  in.uncuttable.assign(p.he.numEdges(), 0);
  in.terminals = p.terminals;
  return in;
}

// Every face labelled, g classes, each connected, genus 1, holding its terminal's star.
void expectTori(const Plate& p, const SplitResult& r) {
  const int g = static_cast<int>(p.terminals.size());
  ASSERT_EQ(r.faceLabel.size(), p.mesh.numTriangles());
  for (int32_t l : r.faceLabel) ASSERT_TRUE(l >= 0 && l < g) << "label " << l;
  for (int k = 0; k < g; ++k) {
    const ClassCount c = countClass(p.mesh, r.faceLabel, k);
    EXPECT_GT(c.faces, 0) << "part " << k;
    EXPECT_EQ(c.components, 1) << "part " << k;
    EXPECT_EQ(c.genus(), 1) << "part " << k << " chi " << c.chi << " b " << c.boundaryLoops;
    EXPECT_GE(c.boundaryLoops, 1) << "part " << k;
    for (int32_t v : p.terminals[k])
      forEachOutgoing(p.he, v, [&](int32_t h) {
        EXPECT_EQ(r.faceLabel[faceOf(h)], k) << "terminal " << k << " face " << faceOf(h);
      });
  }
}

class HolePlateSplit : public ::testing::TestWithParam<int> {};

TEST_P(HolePlateSplit, EveryPartIsAConnectedTorusHoldingItsTerminal) {
  const int holes = GetParam();
  const Plate p = plateWithTerminals(makeHolePlate(holes, 4, 2), 1, holes);
  SplitResult r;
  const Status st = splitIntoTori(lengthCapacities(p), r);
  ASSERT_TRUE(st.ok()) << st.message;
  expectTori(p, r);
  EXPECT_GE(r.stats.maxFlows, holes - 1);
}

INSTANTIATE_TEST_SUITE_P(Holes, HolePlateSplit, ::testing::Values(2, 3, 5));

TEST_P(HolePlateSplit, PaperAlgorithmWithoutReservedHandlesOrBatchesGivesTori) {
  // The plain corrected Algorithm 2 (strip found at split time, one cut at a time).
  const int holes = GetParam();
  const Plate p = plateWithTerminals(makeHolePlate(holes, 4, 2), 1, holes);
  SplitInput in = lengthCapacities(p);
  in.reserveHandles = false;
  in.batch = false;
  SplitResult r;
  const Status st = splitIntoTori(in, r);
  ASSERT_TRUE(st.ok()) << st.message;
  expectTori(p, r);
  EXPECT_EQ(r.stats.maxFlows, holes - 1 + r.stats.growthRounds);
}

TEST(HolePlateSplit, ChainCutsLieInTheBarsBetweenConsecutiveHoles) {
  const int holes = 4;
  const Plate p = plateWithTerminals(makeHolePlate(holes, 4, 2), 1, holes);
  SplitResult r;
  ASSERT_TRUE(splitIntoTori(lengthCapacities(p), r).ok());
  expectTori(p, r);
  // Each cut chain lies within one bar: x between the walls of holes c and c+1.
  ASSERT_FALSE(r.cuts.empty());
  std::set<int> barsUsed;
  for (const auto& chain : r.cuts) {
    double lo = 1e9, hi = -1e9;
    for (int32_t v : chain) {
      lo = std::min(lo, p.mesh.position(v)[0]);
      hi = std::max(hi, p.mesh.position(v)[0]);
    }
    int bar = -1;
    for (int c = 0; c + 1 < holes; ++c)
      if (lo >= p.holeCentre[c][0] + 0.5 - 1e-9 && hi <= p.holeCentre[c + 1][0] - 0.5 + 1e-9) bar = c;
    EXPECT_GE(bar, 0) << "cut with x in [" << lo << ", " << hi << "] is not inside a bar between holes";
    barsUsed.insert(bar);
  }
  EXPECT_EQ(static_cast<int>(barsUsed.size()), holes - 1);
  // Parts are ordered along x like their holes: every face of part c lies left of hole c+1.
  for (size_t f = 0; f < p.mesh.numTriangles(); ++f) {
    const int c = r.faceLabel[f];
    const double x = p.mesh.position(p.mesh.corner(f, 0))[0];
    if (c + 1 < holes) {
      EXPECT_LT(x, p.holeCentre[c + 1][0]) << "face " << f;
    }
    if (c > 0) {
      EXPECT_GT(x, p.holeCentre[c - 1][0]) << "face " << f;
    }
  }
}

TEST(HolePlateSplit, LabelsAreDeterministic) {
  const Plate p = plateWithTerminals(makeHolePlate(3, 4, 2), 1, 3);
  SplitResult a, b;
  ASSERT_TRUE(splitIntoTori(lengthCapacities(p), a).ok());
  ASSERT_TRUE(splitIntoTori(lengthCapacities(p), b).ok());
  EXPECT_EQ(a.faceLabel, b.faceLabel);
  EXPECT_EQ(a.cuts, b.cuts);
}

TEST(HolePlateSplit, DisjointModeStillGivesTori) {
  const Plate p = plateWithTerminals(makeGridPlate(2, 2, 4, 2), 2, 2);
  SplitInput in = lengthCapacities(p);
  in.disjoint = true;
  SplitResult r;
  const Status st = splitIntoTori(in, r);
  ASSERT_TRUE(st.ok()) << st.message;
  expectTori(p, r);
}

TEST(HolePlateSplit, TwoByTwoGridSplitsOneCutAtATime) {
  const Plate p = plateWithTerminals(makeGridPlate(2, 2, 4, 2), 2, 2);
  SplitInput in = lengthCapacities(p);
  in.reserveHandles = false;
  in.batch = false;
  SplitResult r;
  const Status st = splitIntoTori(in, r);
  ASSERT_TRUE(st.ok()) << st.message;
  expectTori(p, r);
}

TEST(HolePlateSplit, TouchingModeSplitsTheTwoByTwoGrid) {
  const Plate p = plateWithTerminals(makeGridPlate(2, 2, 4, 2), 2, 2);
  SplitResult r;
  const Status st = splitIntoTori(lengthCapacities(p), r);
  ASSERT_TRUE(st.ok()) << st.message;
  expectTori(p, r);
}

TEST(HolePlateSplit, TerminalsWithOverlappingStarsAreRejected) {
  Plate p = plateWithTerminals(makeHolePlate(2, 4, 2), 1, 2);
  SplitInput in = lengthCapacities(p);
  in.terminals[1] = in.terminals[0];
  SplitResult r;
  const Status st = splitIntoTori(in, r);
  EXPECT_EQ(st.code, Code::InvalidArgument);
  EXPECT_NE(st.message.find("terminals 0 and 1"), std::string::npos) << st.message;
}

TEST(HolePlateSplit, WrongTerminalCountIsRejected) {
  Plate p = plateWithTerminals(makeHolePlate(3, 4, 2), 1, 3);
  SplitInput in = lengthCapacities(p);
  in.terminals.pop_back();
  SplitResult r;
  EXPECT_EQ(splitIntoTori(in, r).code, Code::InvalidArgument);
}

}  // namespace
}  // namespace toricut

namespace toricut {
namespace {

struct GridCase {
  int rows, cols, s, nz;
};

class GridPlateSplit : public ::testing::TestWithParam<GridCase> {};

TEST_P(GridPlateSplit, EveryHoleGetsItsOwnTorus) {
  const GridCase gc = GetParam();
  const Plate p = plateWithTerminals(makeGridPlate(gc.rows, gc.cols, gc.s, gc.nz), gc.rows, gc.cols);
  SplitResult r;
  const auto t0 = std::chrono::steady_clock::now();
  const Status st = splitIntoTori(lengthCapacities(p), r);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("grid %dx%d s=%d nz=%d: %zu faces, split %.3f s, %d max-flows (%lld nodes), %d growth rounds, %d retries\n",
              gc.rows, gc.cols, gc.s, gc.nz, p.mesh.numTriangles(), seconds, r.stats.maxFlows, r.stats.flowNodes,
              r.stats.growthRounds, r.stats.retries);
  ASSERT_TRUE(st.ok()) << st.message;
  expectTori(p, r);
}

INSTANTIATE_TEST_SUITE_P(Grids, GridPlateSplit,
                         ::testing::Values(GridCase{4, 4, 4, 2}, GridCase{8, 8, 6, 2}, GridCase{8, 8, 19, 4}));

// The last resort: with no max-flow allowed at all, every torus is cut off as
// its seed (band + a strip apart from the other bands and the region's border).
class SeedCutSplit : public ::testing::TestWithParam<GridCase> {};

// The grid's split input with no max-flow budget (and so no batches either).
SplitInput noFlowBudget(const Plate& p) {
  SplitInput in = lengthCapacities(p);
  in.maxFlowsPerRegion = 0;
  in.batch = false;
  return in;
}

TEST_P(SeedCutSplit, SeedCutsAloneGiveOneTorusPerHole) {
  const GridCase gc = GetParam();
  const Plate p = plateWithTerminals(makeGridPlate(gc.rows, gc.cols, gc.s, gc.nz), gc.rows, gc.cols);
  SplitInput in = noFlowBudget(p);
  in.seedCutFallback = true;
  SplitResult r;
  const Status st = splitIntoTori(in, r);
  ASSERT_TRUE(st.ok()) << st.message;
  expectTori(p, r);
  EXPECT_EQ(r.stats.maxFlows, 0);
  EXPECT_EQ(r.stats.seedCuts, gc.rows * gc.cols - 1);
}

TEST_P(SeedCutSplit, WithoutAnyFallbackNoFlowBudgetMeansFailure) {
  const GridCase gc = GetParam();
  const Plate p = plateWithTerminals(makeGridPlate(gc.rows, gc.cols, gc.s, gc.nz), gc.rows, gc.cols);
  SplitInput in = noFlowBudget(p);
  in.seedFillFallback = false;
  SplitResult r;
  EXPECT_EQ(splitIntoTori(in, r).code, Code::SplitFailed);
}

// The fallback after that: the whole surface becomes the geodesic-Voronoi
// cells of the seeds, which has genus 1 per cell by topology alone.
TEST_P(SeedCutSplit, VoronoiCellsOfTheSeedsAreOneTorusPerHole) {
  const GridCase gc = GetParam();
  const Plate p = plateWithTerminals(makeGridPlate(gc.rows, gc.cols, gc.s, gc.nz), gc.rows, gc.cols);
  SplitInput in = noFlowBudget(p);
  ASSERT_TRUE(in.seedFillFallback);
  SplitResult r;
  const Status st = splitIntoTori(in, r);
  ASSERT_TRUE(st.ok()) << st.message;
  expectTori(p, r);
  EXPECT_EQ(r.stats.maxFlows, 0);
  EXPECT_EQ(r.stats.seedCuts, 0);
  EXPECT_EQ(r.stats.seedFills, gc.rows * gc.cols);
}

INSTANTIATE_TEST_SUITE_P(Grids, SeedCutSplit,
                         ::testing::Values(GridCase{1, 2, 4, 2}, GridCase{3, 3, 4, 2}, GridCase{4, 4, 6, 2}));

}  // namespace
}  // namespace toricut

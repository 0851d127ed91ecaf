// Properties every procedural mesh must have: closed, consistently and outward
// oriented, edge- and vertex-manifold, welded, connected, with the expected
// genus — counted here from the triangles with code independent of core/.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include "generate/generate.h"

namespace toricut {
namespace {

struct Topology {
  bool closedAndOriented = true;  // every directed edge once, and its reverse once
  bool vertexManifold = true;     // the faces around every vertex form one fan
  bool noDegenerateFaces = true;
  bool allVerticesUsed = true;
  bool distinctPositions = true;
  int components = 0;
  long long euler = 0;
  double signedVolume = 0;
  std::string firstDefect;
};

Topology countTopology(const Mesh& m) {
  Topology t;
  const size_t nv = m.numVertices(), nf = m.numTriangles();
  std::map<std::pair<int32_t, int32_t>, int> directed;
  std::vector<int> used(nv, 0);
  for (size_t f = 0; f < nf; ++f) {
    const int32_t a = m.corner(f, 0), b = m.corner(f, 1), c = m.corner(f, 2);
    if (a == b || b == c || c == a) {
      t.noDegenerateFaces = false;
      if (t.firstDefect.empty()) t.firstDefect = "degenerate face " + std::to_string(f);
    }
    for (int i = 0; i < 3; ++i) {
      ++directed[{m.corner(f, i), m.corner(f, (i + 1) % 3)}];
      used[m.corner(f, i)] = 1;
    }
    const std::array<double, 3> p = m.position(a), q = m.position(b), r = m.position(c);
    t.signedVolume +=
        (p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) + p[2] * (q[0] * r[1] - q[1] * r[0])) /
        6.0;
  }
  long long edges = 0;
  for (const auto& kv : directed) {
    const auto rev = directed.find({kv.first.second, kv.first.first});
    if (kv.second != 1 || rev == directed.end() || rev->second != 1) {
      if (t.closedAndOriented)
        t.firstDefect = "directed edge " + std::to_string(kv.first.first) + "->" + std::to_string(kv.first.second) +
                        " used " + std::to_string(kv.second) + " times, reverse " +
                        std::to_string(rev == directed.end() ? 0 : rev->second);
      t.closedAndOriented = false;
    }
    if (kv.first.first < kv.first.second) ++edges;
  }
  for (size_t v = 0; v < nv; ++v)
    if (!used[v]) t.allVerticesUsed = false;
  // One fan per vertex: around v, face (v, b, c) maps b -> c; a single cycle covers all faces at v.
  std::vector<std::vector<std::pair<int32_t, int32_t>>> fan(nv);
  for (size_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) fan[m.corner(f, i)].push_back({m.corner(f, (i + 1) % 3), m.corner(f, (i + 2) % 3)});
  for (size_t v = 0; v < nv && t.closedAndOriented; ++v) {
    if (fan[v].empty()) continue;
    std::map<int32_t, int32_t> next(fan[v].begin(), fan[v].end());
    int32_t start = fan[v][0].first, cur = start;
    size_t steps = 0;
    do {
      const auto it = next.find(cur);
      if (it == next.end()) break;
      cur = it->second;
      ++steps;
    } while (cur != start && steps <= fan[v].size());
    if (steps != fan[v].size() || next.size() != fan[v].size()) {
      if (t.vertexManifold) t.firstDefect = "vertex " + std::to_string(v) + " has more than one fan";
      t.vertexManifold = false;
    }
  }
  // Face components through shared edges (union-find over vertices is enough: a
  // closed vertex-manifold surface is connected iff its vertex graph is).
  std::vector<int32_t> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int32_t(int32_t)> find = [&](int32_t x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  for (size_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) parent[find(m.corner(f, i))] = find(m.corner(f, (i + 1) % 3));
  for (size_t v = 0; v < nv; ++v)
    if (used[v] && find(static_cast<int32_t>(v)) == static_cast<int32_t>(v)) ++t.components;
  std::vector<std::array<double, 3>> pos(nv);
  for (size_t v = 0; v < nv; ++v) pos[v] = m.position(v);
  std::sort(pos.begin(), pos.end());
  t.distinctPositions = std::adjacent_find(pos.begin(), pos.end()) == pos.end();
  t.euler = static_cast<long long>(nv) - edges + static_cast<long long>(nf);
  return t;
}

struct Case {
  std::string name;
  std::function<Mesh()> make;
  int genus;
};

std::vector<Case> allCases() {
  return {
      {"torus_default", [] { return makeTorus(); }, 1},
      {"torus_coarse", [] { return makeTorus(2.0, 0.6, 3, 3); }, 1},
      {"torus_fine", [] { return makeTorus(3.0, 1.0, 97, 31); }, 1},
      {"plate_1", [] { return makeHolePlate(1); }, 1},
      {"plate_2", [] { return makeHolePlate(2); }, 2},
      {"plate_3_coarse", [] { return makeHolePlate(3, 1, 1); }, 3},
      {"plate_5_fine", [] { return makeHolePlate(5, 6, 3, 0.3); }, 5},
      {"grid_2x2", [] { return makeGridPlate(2, 2); }, 4},
      {"grid_3x1", [] { return makeGridPlate(3, 1, 2, 2); }, 3},
      {"grid_8x8", [] { return makeGridPlate(8, 8); }, 64},
      {"chain_1", [] { return makeTorusChain(1); }, 1},
      {"chain_2_coarse", [] { return makeTorusChain(2, 12); }, 2},
      {"chain_3", [] { return makeTorusChain(3); }, 3},
      {"chain_5_fine", [] { return makeTorusChain(5, 64); }, 5},
      {"trefoil_default", [] { return makeTrefoil(); }, 1},
      {"trefoil_coarse", [] { return makeTrefoil(60, 6, 0.3); }, 1},
      {"rings_default", [] { return makeLinkedRings(); }, 2},
      {"rings_coarse", [] { return makeLinkedRings(12); }, 2},
      {"rings_fine", [] { return makeLinkedRings(81); }, 2},
      {"dumbbell_default", [] { return makeDumbbell(); }, 2},
      {"dumbbell_coarse", [] { return makeDumbbell(12); }, 2},
      {"dumbbell_fine", [] { return makeDumbbell(64); }, 2},
  };
}

class EveryGenerator : public ::testing::TestWithParam<Case> {};

TEST_P(EveryGenerator, IsAClosedOutwardManifoldSurfaceOfTheExpectedGenus) {
  const Mesh m = GetParam().make();
  ASSERT_GT(m.numTriangles(), 0u);
  const Topology t = countTopology(m);
  EXPECT_TRUE(t.closedAndOriented) << t.firstDefect;
  EXPECT_TRUE(t.vertexManifold) << t.firstDefect;
  EXPECT_TRUE(t.noDegenerateFaces) << t.firstDefect;
  EXPECT_TRUE(t.allVerticesUsed);
  EXPECT_TRUE(t.distinctPositions);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.euler, 2 - 2 * GetParam().genus);
  EXPECT_GT(t.signedVolume, 0.0);
}

TEST_P(EveryGenerator, IsDeterministic) {
  const Mesh a = GetParam().make(), b = GetParam().make();
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.triangles, b.triangles);
}

TEST_P(EveryGenerator, NoiseMovesPositionsButKeepsTopology) {
  const Mesh m = GetParam().make();
  const Mesh n = addNoise(m, 0.05, 7);
  EXPECT_EQ(n.triangles, m.triangles);
  ASSERT_EQ(n.positions.size(), m.positions.size());
  size_t moved = 0;
  for (size_t i = 0; i < m.positions.size(); ++i) moved += n.positions[i] != m.positions[i];
  EXPECT_GT(moved, m.positions.size() * 9 / 10);
  const Topology t = countTopology(n);
  EXPECT_TRUE(t.closedAndOriented && t.vertexManifold && t.distinctPositions);
  EXPECT_EQ(t.euler, 2 - 2 * GetParam().genus);
  EXPECT_EQ(addNoise(m, 0.05, 7).positions, n.positions);  // fixed seed
  EXPECT_NE(addNoise(m, 0.05, 8).positions, n.positions);
}

TEST_P(EveryGenerator, SubdivisionQuadruplesFacesAndKeepsGenus) {
  const Mesh m = GetParam().make();
  const Mesh s = subdivide(m);
  EXPECT_EQ(s.numTriangles(), 4 * m.numTriangles());
  const Topology t = countTopology(s);
  EXPECT_TRUE(t.closedAndOriented && t.vertexManifold && t.distinctPositions && t.allVerticesUsed);
  EXPECT_EQ(t.euler, 2 - 2 * GetParam().genus);
  EXPECT_NEAR(t.signedVolume, countTopology(m).signedVolume, 1e-9 * std::fabs(t.signedVolume));
}

INSTANTIATE_TEST_SUITE_P(Generators, EveryGenerator, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(GridPlate, BenchmarkSizeHasGenus64AndAbout370kTriangles) {
  const Mesh m = makeGridPlate(8, 8, 19, 4);
  EXPECT_GT(m.numTriangles(), 330000u);
  EXPECT_LT(m.numTriangles(), 400000u);
  const Topology t = countTopology(m);
  EXPECT_TRUE(t.closedAndOriented && t.vertexManifold && t.distinctPositions);
  EXPECT_EQ(t.euler, 2 - 2 * 64);
}

TEST(HolePlate, VolumeIsSolidCellsTimesThickness) {
  // 3 holes: 7 x 3 cells minus 3 holes = 18 unit cells, thickness 2h = 1.
  EXPECT_NEAR(countTopology(makeHolePlate(3, 2, 1, 0.5)).signedVolume, 18.0, 1e-9);
}

TEST(Dumbbell, IsExactlyMirrorSymmetricAboutXZero) {
  const Mesh m = makeDumbbell();
  std::vector<std::array<double, 3>> pos, mirrored;
  for (size_t v = 0; v < m.numVertices(); ++v) {
    const auto p = m.position(v);
    pos.push_back(p);
    mirrored.push_back({-p[0] + 0.0, p[1], p[2]});  // + 0.0 maps -0 to +0
  }
  for (auto& p : pos) p[0] += 0.0;
  std::sort(pos.begin(), pos.end());
  std::sort(mirrored.begin(), mirrored.end());
  EXPECT_EQ(pos, mirrored);
}

TEST(Dumbbell, BridgeIsLongerThanTheTori) {
  const Mesh m = makeDumbbell();
  // Vertices near x = 0 exist (the tube's middle ring) and none of a torus is there.
  double minAbsX = 1e9, maxAbsX = 0;
  for (size_t v = 0; v < m.numVertices(); ++v) {
    minAbsX = std::min(minAbsX, std::fabs(m.position(v)[0]));
    maxAbsX = std::max(maxAbsX, std::fabs(m.position(v)[0]));
  }
  EXPECT_EQ(minAbsX, 0.0);
  EXPECT_GT(maxAbsX, 8.0);
}

TEST(Generate, DefaultsMatchTheAdvertisedGenus) {
  for (const GeneratorInfo& info : generatorKinds()) {
    Mesh m;
    const Status s = generate(info.kind, {}, m);
    ASSERT_TRUE(s.ok()) << info.kind << ": " << s.message;
    EXPECT_EQ(countTopology(m).euler, 2 - 2 * info.genus) << info.kind;
    EXPECT_FALSE(info.help.empty());
  }
}

TEST(Generate, NamedParametersReachTheGenerator) {
  Mesh m;
  ASSERT_TRUE(generate("grid", {{{"rows", 3}, {"cols", 4}, {"s", 2}}}, m).ok());
  EXPECT_EQ(countTopology(m).euler, 2 - 2 * 12);
  ASSERT_TRUE(generate("chain", {{{"k", 4}, {"resolution", 16}}}, m).ok());
  EXPECT_EQ(countTopology(m).euler, 2 - 2 * 4);
  Mesh coarse, fine;
  ASSERT_TRUE(generate("torus", {{{"resolution", 12}}}, coarse).ok());
  ASSERT_TRUE(generate("torus", {{{"resolution", 60}}}, fine).ok());
  EXPECT_GT(fine.numTriangles(), coarse.numTriangles());
  ASSERT_TRUE(generate("plate", {{{"holes", 2}, {"subdivide", 1}}}, m).ok());
  EXPECT_EQ(m.numTriangles(), 4 * makeHolePlate(2).numTriangles());
  ASSERT_TRUE(generate("plate", {{{"holes", 2}, {"noise", 0.05}}}, m).ok());
  EXPECT_EQ(m.triangles, makeHolePlate(2).triangles);
  EXPECT_NE(m.positions, makeHolePlate(2).positions);
}

TEST(Generate, UnknownKindIsRejected) {
  Mesh m;
  const Status s = generate("klein", {}, m);
  EXPECT_EQ(s.code, Code::InvalidArgument);
  EXPECT_NE(s.message.find("torus"), std::string::npos);
}

TEST(Generate, NonIntegerOrOutOfRangeParametersAreRejectedByName) {
  Mesh m;
  Status s = generate("plate", {{{"holes", 2.5}}}, m);
  EXPECT_EQ(s.code, Code::InvalidArgument);
  EXPECT_NE(s.message.find("holes"), std::string::npos);
  s = generate("torus", {{{"R", 1.0}, {"r", 2.0}}}, m);
  EXPECT_EQ(s.code, Code::InvalidArgument);
  s = generate("chain", {{{"k", 0}}}, m);
  EXPECT_EQ(s.code, Code::InvalidArgument);
  s = generate("trefoil", {{{"noise", -1}}}, m);
  EXPECT_EQ(s.code, Code::InvalidArgument);
}

TEST(Generate, HugeRequestsAreTooLargeNotAllocated) {
  Mesh m;
  const Status s = generate("grid", {{{"rows", 200}, {"cols", 200}, {"s", 200}}}, m);
  EXPECT_EQ(s.code, Code::TooLarge);
  EXPECT_EQ(m.numTriangles(), 0u);
}

}  // namespace
}  // namespace toricut

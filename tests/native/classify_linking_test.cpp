// Linking numbers (exact segment formula and crossing count), push-offs, the
// linking matrix on a torus mesh, handle / tunnel classification, integer rank.
//
// Sign convention found and pinned here: lk = (1/4 pi) double integral of
// (r1 - r2) . (dr1 x dr2) / |r1 - r2|^3 gives -1 for the Hopf pair
// A = unit circle in the xy plane (ccw about +z), B = (1 + cos t, 0, sin t).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "classify/linking.h"
#include "generate/generate.h"
#include "mesh/halfedges.h"

namespace toricut {
namespace {

constexpr double kPi = 3.14159265358979323846;

Polyline sample(int n, const std::function<Vec3(double)>& f) {
  Polyline p;
  for (int i = 0; i < n; ++i) p.push_back(f(2 * kPi * i / n));
  return p;
}

Polyline hopfA(int n = 64) {
  return sample(n, [](double t) { return Vec3{std::cos(t), std::sin(t), 0}; });
}
Polyline hopfB(int n = 64) {
  return sample(n, [](double t) { return Vec3{1 + std::cos(t), 0, std::sin(t)}; });
}

TEST(Linking, HopfPairHasLinkingNumberMinusOne) {
  const double lk = linkingNumber(hopfA(), hopfB());
  EXPECT_NEAR(lk, -1.0, 1e-9);  // exact for the polygons, which are linked
  int64_t crossings = 0;
  ASSERT_TRUE(crossingLinkingNumber(hopfA(), hopfB(), 7, crossings));
  EXPECT_EQ(crossings, -1);
  // Reversing one curve flips the sign; the number is symmetric.
  Polyline reversed = hopfB();
  std::reverse(reversed.begin(), reversed.end());
  EXPECT_NEAR(linkingNumber(hopfA(), reversed), 1.0, 1e-9);
  EXPECT_NEAR(linkingNumber(hopfB(), hopfA()), -1.0, 1e-9);
}

TEST(Linking, UnlinkedCirclesWithOverlappingBoxesHaveLinkingNumberZero) {
  // B passes through A's disk twice in opposite directions.
  const Polyline b = sample(48, [](double t) { return Vec3{0.5 * std::cos(t), 0, 0.5 * std::sin(t)}; });
  EXPECT_NEAR(linkingNumber(hopfA(), b), 0.0, 1e-9);
  int64_t crossings = 5;
  ASSERT_TRUE(crossingLinkingNumber(hopfA(), b, 3, crossings));
  EXPECT_EQ(crossings, 0);
  // Far apart (disjoint boxes): exactly zero.
  const Polyline far = sample(48, [](double t) { return Vec3{5 + std::cos(t), 0, std::sin(t)}; });
  EXPECT_EQ(linkingNumber(hopfA(), far), 0.0);
}

TEST(Linking, TorusLinkT24HasLinkingNumberTwo) {
  // T(2,4): two (1,2) curves on a torus (R = 2, r = 1), shifted by half a tube turn.
  auto component = [](double shift) {
    return sample(400, [shift](double t) {
      const double theta = 2 * t + shift;
      return Vec3{(2 + std::cos(theta)) * std::cos(t), (2 + std::cos(theta)) * std::sin(t), std::sin(theta)};
    });
  };
  const double lk = linkingNumber(component(0), component(kPi));
  EXPECT_NEAR(std::fabs(lk), 2.0, 1e-6);
  int64_t crossings = 0;
  ASSERT_TRUE(crossingLinkingNumber(component(0), component(kPi), 11, crossings));
  EXPECT_EQ(static_cast<double>(crossings), std::round(lk));
  EXPECT_EQ(static_cast<double>(roundedLinkingNumber(component(0), component(kPi))), std::round(lk));
}

TEST(Linking, RoundedLinkingNumberMatchesTheRoundedGaussSum) {
  EXPECT_EQ(roundedLinkingNumber(hopfA(), hopfB()), -1);  // 64 x 64 segment pairs: crossing counts
  EXPECT_EQ(roundedLinkingNumber(hopfB(), hopfA()), -1);
  EXPECT_EQ(roundedLinkingNumber(hopfA(8), hopfB(8)), -1);  // 64 pairs: the Gauss sum
  const Polyline far = sample(48, [](double t) { return Vec3{5 + std::cos(t), 0, std::sin(t)}; });
  EXPECT_EQ(roundedLinkingNumber(hopfA(), far), 0);
}

// A square's rim in z = 0 and a square loop in the plane y = 0.5 whose bottom
// side lies in z = dz: at dz = 0 it passes through the first rim at (1, 0.5, 0)
// (no vertex there on either), and pulled up (dz > 0) or down (dz < 0) it is
// unlinked or linked once.
Polyline squareRim(int perSide, const std::function<Vec3(double, double)>& at) {
  Polyline p;
  const double corners[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i < perSide; ++i) {
      const double t = static_cast<double>(i) / perSide;
      p.push_back(at(corners[side][0] + t * (corners[side + 1][0] - corners[side][0]),
                     corners[side][1] + t * (corners[side + 1][1] - corners[side][1])));
    }
  return p;
}

TEST(LinkingMatrix, CurvesThatMeetCountAsTheMeanOfBothWaysApartAndAreNotTrusted) {
  const Polyline rim = squareRim(17, [](double x, double y) { return Vec3{x, y, 0}; });
  auto loop = [](double dz) { return squareRim(17, [dz](double x, double y) { return Vec3{0.5 + x, 0.5, dz + y}; }); };
  const Polyline far = squareRim(17, [](double x, double y) { return Vec3{x + 10, y, 0}; });
  auto entry = [&](const Polyline& b, double& error) {
    std::vector<PushOffs> offs(2);
    offs[0].outward = rim, offs[0].inward = far;  // only L[0][1] = lk(rim, b) is not 0
    offs[1].outward = far, offs[1].inward = b;
    return linkingMatrix(offs, &error)[0][1];
  };
  double up = 1, down = 1, meet = 0;
  const int32_t unlinked = entry(loop(0.01), up), linked = entry(loop(-0.01), down);
  EXPECT_EQ(unlinked, 0);
  EXPECT_EQ(std::abs(linked), 1);
  EXPECT_EQ(up, 0.0);
  EXPECT_EQ(down, 0.0);
  // Meeting: the mean of 0 and +-1, rounded away from zero, flagged as 0.5.
  EXPECT_EQ(entry(loop(0.0), meet), linked);
  EXPECT_EQ(meet, 0.5);
  EXPECT_EQ(roundedLinkingNumber(rim, loop(0.0)), linked);
}

TEST(Linking, SegmentPairFormulaMatchesRiemannSumOfTheGaussIntegral) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  for (int trial = 0; trial < 6; ++trial) {
    Vec3 p[4];
    for (auto& x : p) x = {coord(rng), coord(rng), coord(rng)};
    p[2] = p[2] + Vec3{0, 0, 1.5};  // keep the segments apart so the sum converges fast
    p[3] = p[3] + Vec3{0, 0, 1.5};
    const int n = 400;
    double sum = 0;
    const Vec3 d1 = (1.0 / n) * (p[1] - p[0]), d2 = (1.0 / n) * (p[3] - p[2]);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const Vec3 r1 = p[0] + (i + 0.5) * d1, r2 = p[2] + (j + 0.5) * d2;
        const Vec3 r = r1 - r2;
        const double len = norm(r);
        sum += dot(r, cross(d1, d2)) / (len * len * len);
      }
    sum /= 4 * kPi;
    EXPECT_NEAR(segmentPairLinking(p[0], p[1], p[2], p[3]), sum, 1e-5 + 1e-4 * std::fabs(sum)) << "trial " << trial;
  }
}

TEST(Linking, CrossingCountAgreesWithGaussSumOnRandomTangledPolygons) {
  std::mt19937 rng(9);
  std::normal_distribution<double> step(0.0, 0.4);
  int nonzero = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Polyline a, b;
    Vec3 x{0, 0, 0}, y{0.3, 0, 0};
    for (int i = 0; i < 30; ++i) {
      a.push_back(x);
      b.push_back(y);
      x = x + Vec3{step(rng), step(rng), step(rng)};
      y = y + Vec3{step(rng), step(rng), step(rng)};
    }
    const double lk = linkingNumber(a, b);
    EXPECT_LT(std::fabs(lk - std::round(lk)), 1e-6) << "trial " << trial;
    int64_t crossings = 0;
    ASSERT_TRUE(crossingLinkingNumber(a, b, 100 + trial, crossings));
    EXPECT_EQ(crossings, static_cast<int64_t>(std::round(lk))) << "trial " << trial;
    EXPECT_EQ(roundedLinkingNumber(a, b), static_cast<int64_t>(std::round(lk))) << "trial " << trial;
    nonzero += crossings != 0;
  }
  EXPECT_GT(nonzero, 3);  // the sample really contains linked pairs
}

// Torus with vertex (i, j) = i * nv + j: longitude angle 2 pi i / nu, tube angle 2 pi j / nv.
struct TorusMesh {
  Mesh mesh;
  Halfedges he;
  std::vector<Vec3> normals;
  int nu, nv;
  std::vector<int32_t> meridian(int i) const {
    std::vector<int32_t> c;
    for (int j = 0; j < nv; ++j) c.push_back(i * nv + j);
    return c;
  }
  std::vector<int32_t> longitude(int j) const {
    std::vector<int32_t> c;
    for (int i = 0; i < nu; ++i) c.push_back(i * nv + j);
    return c;
  }
};

TorusMesh torus(double R, double r, int nu, int nv) {
  TorusMesh t;
  t.nu = nu;
  t.nv = nv;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * kPi * i / nu, v = 2 * kPi * j / nv;
      t.mesh.positions.insert(t.mesh.positions.end(), {(R + r * std::cos(v)) * std::cos(u),
                                                       (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
      t.normals.push_back({std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v)});
    }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      t.mesh.triangles.insert(t.mesh.triangles.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.mesh.triangles.insert(t.mesh.triangles.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  EXPECT_TRUE(buildHalfedges(t.mesh, t.he).ok());
  return t;
}

void expectAntisymmetricPartIsOmega(const std::vector<std::vector<int32_t>>& L) {
  ASSERT_EQ(L.size(), 2u);
  const int d01 = L[0][1] - L[1][0];
  EXPECT_EQ(std::abs(d01), 1) << "L - L^T must be +-[[0,1],[-1,0]]";
}

TEST(LinkingMatrix, TorusMeridianIsHandleAndOuterLongitudeIsTunnel) {
  for (int scale : {1, 6}) {  // scale 6: long cycles take the crossing-count path
    const TorusMesh t = torus(2.0, 0.6, 48 * scale, scale == 1 ? 16 : 48);
    const std::vector<std::vector<int32_t>> cycles = {t.meridian(0), t.longitude(0)};
    double err = -1;
    const auto L = linkingMatrix(t.mesh, t.he, t.normals, cycles, &err);
    EXPECT_EQ(L[0][0], 0);
    EXPECT_EQ(L[1][0], 0);  // meridian: zero column
    EXPECT_EQ(L[1][1], 0);  // longitude: zero row
    EXPECT_EQ(std::abs(L[0][1]), 1);
    expectAntisymmetricPartIsOmega(L);
    EXPECT_GE(err, 0.0);
    EXPECT_LT(err, 0.05);
    const auto kinds = classifyCycles(L);
    EXPECT_EQ(kinds[0], CycleKind::Handle) << "scale " << scale;
    EXPECT_EQ(kinds[1], CycleKind::Tunnel) << "scale " << scale;
    std::vector<std::vector<int64_t>> L64 = {{L[0][0], L[0][1]}, {L[1][0], L[1][1]}};
    EXPECT_EQ(integerRank(L64), 1);  // rank L = g
  }
}

TEST(LinkingMatrix, GeneratorTorusLoopsFoundFromPositionsClassifyCorrectly) {
  // makeTorus's own mesh; loops and normals derived from positions only.
  const double R = 2.0, r = 0.6;
  const Mesh m = makeTorus(R, r, 48, 16);
  Halfedges he;
  ASSERT_TRUE(buildHalfedges(m, he).ok());
  std::vector<Vec3> normals;
  std::vector<std::pair<double, int32_t>> meridian, longitude;  // (sort angle, vertex)
  for (size_t v = 0; v < m.numVertices(); ++v) {
    const Vec3 p = m.position(v);
    const double u = std::atan2(p[1], p[0]);
    const Vec3 core{R * std::cos(u), R * std::sin(u), 0};
    normals.push_back(normalized(p - core));
    if (std::fabs(u) < 1e-9) meridian.push_back({std::atan2(p[2], std::hypot(p[0], p[1]) - R), int32_t(v)});
    if (std::fabs(p[2]) < 1e-9 && std::hypot(p[0], p[1]) > R) longitude.push_back({u, int32_t(v)});
  }
  ASSERT_EQ(meridian.size(), 16u);
  ASSERT_EQ(longitude.size(), 48u);
  std::sort(meridian.begin(), meridian.end());
  std::sort(longitude.begin(), longitude.end());
  std::vector<int32_t> mc, lc;
  for (const auto& x : meridian) mc.push_back(x.second);
  for (const auto& x : longitude) lc.push_back(x.second);
  const auto L = linkingMatrix(m, he, normals, {mc, lc});
  const auto kinds = classifyCycles(L);
  EXPECT_EQ(kinds[0], CycleKind::Handle);
  EXPECT_EQ(kinds[1], CycleKind::Tunnel);
  EXPECT_EQ(std::abs(L[0][1] - L[1][0]), 1);
}

TEST(LinkingMatrix, InnerLongitudeIsTunnelAndTiltedCycleIsNeither) {
  const TorusMesh t = torus(2.0, 0.6, 48, 16);
  // (i, i mod nv) walks the triangulation's diagonals: one turn around the axis
  // and three around the tube, homologous to longitude + 3 meridians.
  std::vector<int32_t> tilted;
  for (int i = 0; i < t.nu; ++i) tilted.push_back(i * t.nv + i % t.nv);
  const auto L = linkingMatrix(t.mesh, t.he, t.normals, {t.meridian(5), t.longitude(8), tilted});
  const auto kinds = classifyCycles(L);
  EXPECT_EQ(kinds[0], CycleKind::Handle);
  EXPECT_EQ(kinds[1], CycleKind::Tunnel);
  EXPECT_EQ(kinds[2], CycleKind::Neither);
  EXPECT_EQ(std::abs(L[2][1]), 3) << "tilted+ winds three times around the core";
  // L - L^T = +-Omega for the pair (meridian, tilted), which cross once.
  EXPECT_EQ(std::abs(L[0][2] - L[2][0]), 1);
  EXPECT_EQ(L[0][1] - L[1][0], L[0][2] - L[2][0]);  // same sign: both cross the meridian once the same way
}

TEST(PushOff, OffsetIsAFifthOfTheShortestIncidentEdgeAlongTheNormal) {
  const TorusMesh t = torus(2.0, 0.6, 48, 16);
  const std::vector<int32_t> cycle = t.meridian(0);
  const PushOffs p = pushOff(t.mesh, t.he, t.normals, cycle);
  ASSERT_EQ(p.outward.size(), cycle.size());
  for (size_t k = 0; k < cycle.size(); ++k) {
    const int32_t v = cycle[k];
    double minEdge = 1e300;
    forEachOutgoing(t.he, v, [&](int32_t h) {
      minEdge = std::min(minEdge, norm(t.mesh.position(headVertex(t.mesh, h)) - t.mesh.position(v)));
    });
    const Vec3 expectedOut = t.mesh.position(v) + 0.2 * minEdge * t.normals[v];
    const Vec3 expectedIn = t.mesh.position(v) - 0.2 * minEdge * t.normals[v];
    EXPECT_LT(norm(p.outward[k] - expectedOut), 1e-12);
    EXPECT_LT(norm(p.inward[k] - expectedIn), 1e-12);
  }
}

TEST(PushOff, FoldedVertexNormalIsReplacedByBestIncidentFaceNormal) {
  // A flat hexagonal fan around vertex 0 in the z = 0 plane (faces ccw from +z),
  // with a given normal tilted below the plane of some faces.
  Mesh m;
  m.positions = {0, 0, 0};
  for (int k = 0; k < 6; ++k) m.positions.insert(m.positions.end(), {std::cos(k * kPi / 3), std::sin(k * kPi / 3), 0});
  for (int k = 0; k < 6; ++k) m.triangles.insert(m.triangles.end(), {0, 1 + k, 1 + (k + 1) % 6});
  Halfedges he;
  ASSERT_TRUE(buildHalfedges(m, he).ok());
  std::vector<Vec3> normals(m.numVertices(), Vec3{0, 0, 1});
  normals[0] = normalized(Vec3{0.3, 0.1, -0.2});  // points below the fan: folded
  const PushOffs p = pushOff(m, he, normals, {0});
  EXPECT_GT(p.outward[0][2], 0.0);
  EXPECT_LT(p.inward[0][2], 0.0);
  EXPECT_NEAR(std::fabs(p.outward[0][2]), 0.2, 1e-12);  // 0.2 * edge length 1, along +z
  // The base point lies inside the chosen face (not at the vertex), so the rung leaves through it.
  EXPECT_GT(std::hypot(p.outward[0][0], p.outward[0][1]), 0.1);
  EXPECT_LT(std::hypot(p.outward[0][0], p.outward[0][1]), 0.7);
}

// Two parallel unit grids (n x n cells, edge 1): the bottom one at z = 0, a
// second sheet at height `gap` above it, both facing +z.
Mesh twoSheets(int n, double gap) {
  Mesh m;
  for (int sheet = 0; sheet < 2; ++sheet) {
    const int32_t base = static_cast<int32_t>(m.numVertices());
    for (int y = 0; y <= n; ++y)
      for (int x = 0; x <= n; ++x) m.positions.insert(m.positions.end(), {double(x), double(y), sheet * gap});
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const int32_t a = base + y * (n + 1) + x;
        m.triangles.insert(m.triangles.end(), {a, a + 1, a + n + 2, a, a + n + 2, a + n + 1});
      }
  }
  return m;
}

TEST(PushOff, OffsetThatWouldPierceANearbySheetIsHalvedUntilClear) {
  const int n = 6;
  const Mesh m = twoSheets(n, 0.1);
  Halfedges he;
  ASSERT_TRUE(buildHalfedges(m, he).ok());
  const std::vector<Vec3> normals(m.numVertices(), Vec3{0, 0, 1});
  // A square loop of bottom-sheet vertices around the cell (2..4, 2..4).
  auto id = [&](int x, int y) { return y * (n + 1) + x; };
  const std::vector<int32_t> cycle = {id(2, 2), id(3, 2), id(4, 2), id(4, 3), id(4, 4), id(3, 4), id(2, 4), id(2, 3)};
  const SurfaceIndex index(m);
  const PushOffs p = pushOff(m, he, normals, cycle, index);
  EXPECT_EQ(p.unresolved, 0);
  for (const Vec3& q : p.outward) {
    EXPECT_GT(q[2], 0.0);
    EXPECT_LT(q[2], 0.1);  // 0.2 would pierce the upper sheet; 0.05 after two halvings
  }
  for (const Vec3& q : p.inward) EXPECT_LT(q[2], 0.0);
  // A sheet closer than eps / 64 cannot be cleared: reported, not hidden.
  const Mesh tight = twoSheets(n, 1e-4);
  Halfedges heTight;
  ASSERT_TRUE(buildHalfedges(tight, heTight).ok());
  const SurfaceIndex tightIndex(tight);
  EXPECT_EQ(pushOff(tight, heTight, normals, cycle, tightIndex).unresolved, static_cast<int>(cycle.size()));
  // Without an index only the local pre-check runs: the full 0.2 offset, which pierces.
  EXPECT_NEAR(pushOff(m, he, normals, cycle).outward[0][2], 0.2, 1e-12);
}

TEST(Classify, ZeroRowIsTunnelZeroColumnIsHandleBothZeroIsNeither) {
  const std::vector<std::vector<int32_t>> L = {{0, 1, 0}, {0, 0, 0}, {0, 0, 0}};
  const auto kinds = classifyCycles(L);
  EXPECT_EQ(kinds[0], CycleKind::Handle);   // column 0 zero, row 0 not
  EXPECT_EQ(kinds[1], CycleKind::Tunnel);   // row 1 zero, column 1 not
  EXPECT_EQ(kinds[2], CycleKind::Neither);  // null-homologous
}

TEST(IntegerRank, SmallMatricesAndRankDeficiency) {
  EXPECT_EQ(integerRank({}), 0);
  EXPECT_EQ(integerRank({{0, 0}, {0, 0}}), 0);
  EXPECT_EQ(integerRank({{0, 1}, {-1, 0}}), 2);
  EXPECT_EQ(integerRank({{1, 2, 3}, {2, 4, 6}, {1, 0, 1}}), 2);
  EXPECT_EQ(integerRank({{0, 0, 1}, {0, 0, 2}}), 1);
  EXPECT_EQ(integerRank({{2, 4}, {1, 2}, {3, 7}}), 2);
}

TEST(IntegerRank, ExactBeyondSixtyFourBitMinors) {
  // B (40 x 20) * C (20 x 40) has rank 20 exactly; Bareiss minors reach ~1e60.
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> digit(-9, 9);
  std::vector<std::vector<int64_t>> B(40, std::vector<int64_t>(20)), C(20, std::vector<int64_t>(40));
  for (auto& row : B)
    for (auto& x : row) x = digit(rng);
  for (auto& row : C)
    for (auto& x : row) x = digit(rng);
  std::vector<std::vector<int64_t>> P(40, std::vector<int64_t>(40, 0));
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j)
      for (int k = 0; k < 20; ++k) P[i][j] += B[i][k] * C[k][j];
  EXPECT_EQ(integerRank(P), 20);
  EXPECT_EQ(integerRank(B), 20);
}

}  // namespace
}  // namespace toricut

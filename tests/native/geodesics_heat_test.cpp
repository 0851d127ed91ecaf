// Heat-method geodesic distance against exact great-circle distance on a
// sphere, against edge Dijkstra on a torus, and its robustness properties.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <queue>
#include <utility>

#include "geodesics/heat.h"
#include "mesh/halfedges.h"
#include "support/shapes.h"

namespace toricut {
namespace {

constexpr double kPi = 3.14159265358979323846;

using toricut::testing::icosphere;
using toricut::testing::torus;

std::vector<double> dijkstra(const Mesh& m, int32_t source) {
  std::vector<std::vector<std::pair<int32_t, double>>> adj(m.numVertices());
  for (size_t f = 0; f < m.numTriangles(); ++f)
    for (int i = 0; i < 3; ++i) {
      const int32_t a = m.corner(f, i), b = m.corner(f, (i + 1) % 3);
      const double l = norm(m.position(a) - m.position(b));
      adj[a].push_back({b, l});
      adj[b].push_back({a, l});
    }
  std::vector<double> d(m.numVertices(), 1e300);
  using Item = std::pair<double, int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  d[source] = 0;
  q.push({0, source});
  while (!q.empty()) {
    const auto [dv, v] = q.top();
    q.pop();
    if (dv > d[v]) continue;
    for (const auto& [w, l] : adj[v])
      if (dv + l < d[w]) d[w] = dv + l, q.push({d[w], w});
  }
  return d;
}

double meanEdge(const Mesh& m) {
  double s = 0;
  for (size_t f = 0; f < m.numTriangles(); ++f)
    for (int i = 0; i < 3; ++i) s += norm(m.position(m.corner(f, i)) - m.position(m.corner(f, (i + 1) % 3)));
  return s / (3.0 * m.numTriangles());
}

HeatGeodesics buildHeat(const Mesh& m) {
  Halfedges he;
  EXPECT_TRUE(buildHalfedges(m, he).ok());
  HeatGeodesics heat;
  const Status st = heat.build(m, he);
  EXPECT_TRUE(st.ok()) << st.message;
  return heat;
}

TEST(HeatGeodesics, SphereDistanceMatchesGreatCircleArcWithinTenPercent) {
  const Mesh m = icosphere(1.0, 5);
  const HeatGeodesics heat = buildHeat(m);
  const std::vector<double> d = heat.distance({0});
  ASSERT_EQ(d.size(), m.numVertices());
  EXPECT_EQ(d[0], 0.0);
  const double h = meanEdge(m);
  const Vec3 s = m.position(0);
  double worst = 0, meanRel = 0;
  int counted = 0;
  for (size_t v = 0; v < m.numVertices(); ++v) {
    const double exact = std::acos(std::clamp(dot(s, m.position(v)), -1.0, 1.0));
    ASSERT_TRUE(std::isfinite(d[v]));
    ASSERT_GE(d[v], 0.0);
    if (exact < 3 * h) {
      EXPECT_LT(std::fabs(d[v] - exact), 1.5 * h);  // near the source: absolute, in edge lengths
      continue;
    }
    const double rel = std::fabs(d[v] - exact) / exact;
    worst = std::max(worst, rel);
    meanRel += rel;
    ++counted;
  }
  meanRel /= counted;
  EXPECT_LT(worst, 0.10);
  EXPECT_LT(meanRel, 0.03);
}

// Reference geodesic distance on the torus grid: Dijkstra over a 7x7 stencil of
// parameter-space steps (di, dj), each weighted by the length of the straight
// parameter segment measured with the torus metric (ds^2 = (R + r cos v)^2 du^2 +
// r^2 dv^2, midpoint rule). Many directions and exact metric: within ~1%.
std::vector<double> torusReference(double R, double r, int nu, int nv, int32_t source) {
  const int reach = 3;
  std::vector<double> d(static_cast<size_t>(nu) * nv, 1e300);
  using Item = std::pair<double, int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  d[source] = 0;
  q.push({0, source});
  while (!q.empty()) {
    const auto [dv, v] = q.top();
    q.pop();
    if (dv > d[v]) continue;
    const int i = v / nv, j = v % nv;
    for (int di = -reach; di <= reach; ++di)
      for (int dj = -reach; dj <= reach; ++dj) {
        if (di == 0 && dj == 0) continue;
        const double du = 2 * kPi * di / nu, dvv = 2 * kPi * dj / nv;
        double len = 0;
        const int steps = 8;
        for (int k = 0; k < steps; ++k) {
          const double tube = 2 * kPi * j / nv + (k + 0.5) / steps * dvv;
          len += std::hypot((R + r * std::cos(tube)) * du, r * dvv) / steps;
        }
        const int32_t w = ((i + di + nu) % nu) * nv + (j + dj + nv) % nv;
        if (dv + len < d[w]) d[w] = dv + len, q.push({d[w], w});
      }
  }
  return d;
}

TEST(HeatGeodesics, TorusDistanceAgreesWithReferenceGeodesicsWithinTenPercent) {
  const double R = 2.0, r = 0.6;
  const int nu = 96, nv = 32;
  const Mesh m = torus(R, r, nu, nv);
  const HeatGeodesics heat = buildHeat(m);
  const double h = meanEdge(m);
  for (int32_t source : {0, 16, 40 * 32 + 7}) {
    const std::vector<double> d = heat.distance({source});
    const std::vector<double> ref = torusReference(R, r, nu, nv, source);
    const std::vector<double> edges = dijkstra(m, source);
    double worst = 0, mean = 0;
    int counted = 0;
    for (size_t v = 0; v < m.numVertices(); ++v) {
      if (ref[v] < 4 * h) continue;
      const double rel = std::fabs(d[v] - ref[v]) / ref[v];
      worst = std::max(worst, rel);
      mean += rel;
      ++counted;
      // Edge paths zig-zag on this grid (up to ~40% over the geodesic); chords are a
      // little shorter than arcs, so heat may exceed them only slightly.
      EXPECT_LT(d[v], 1.05 * edges[v]) << v;
    }
    EXPECT_LT(worst, 0.10) << "source " << source;
    EXPECT_LT(mean / counted, 0.03) << "source " << source;
  }
}

TEST(HeatGeodesics, DistanceIncreasesAwayFromTheSource) {
  const Mesh m = icosphere(1.0, 5);
  const HeatGeodesics heat = buildHeat(m);
  const std::vector<double> d = heat.distance({0});
  const double h = meanEdge(m);
  const Vec3 s = m.position(0);
  std::vector<std::pair<double, double>> byExact;  // (exact, heat)
  for (size_t v = 0; v < m.numVertices(); ++v)
    byExact.push_back({std::acos(std::clamp(dot(s, m.position(v)), -1.0, 1.0)), d[v]});
  std::sort(byExact.begin(), byExact.end());
  // Every vertex farther (by more than 2 edge lengths, exactly) than another
  // must also be farther by the heat distance.
  size_t lag = 0;
  double maxBefore = -1;
  int violations = 0;
  for (const auto& [exact, value] : byExact) {
    while (byExact[lag].first < exact - 2 * h) maxBefore = std::max(maxBefore, byExact[lag++].second);
    if (maxBefore >= value) ++violations;
  }
  EXPECT_EQ(violations, 0);
}

TEST(HeatGeodesics, MultiSourceDistanceIsTheMinimumOfSingleSourceDistances) {
  const Mesh m = torus(2.0, 0.6, 96, 32);
  const HeatGeodesics heat = buildHeat(m);
  const std::vector<int32_t> sources = {0, 30 * 32 + 16, 70 * 32 + 8};
  const std::vector<double> multi = heat.distance(sources);
  std::vector<double> best(m.numVertices(), 1e300);
  for (int32_t s : sources) {
    const std::vector<double> single = heat.distance({s});
    for (size_t v = 0; v < best.size(); ++v) best[v] = std::min(best[v], single[v]);
  }
  const double h = meanEdge(m);
  double worst = 0;
  for (size_t v = 0; v < best.size(); ++v) worst = std::max(worst, std::fabs(multi[v] - best[v]));
  for (int32_t s : sources) EXPECT_EQ(multi[s], 0.0);
  EXPECT_LT(worst, 1.5 * h);  // the heat method smooths the min near Voronoi boundaries
}

TEST(HeatGeodesics, SeveralComponentsUnusedVertexAndDegenerateFaceStayFinite) {
  Mesh m = icosphere(1.0, 3);
  const Mesh other = torus(2.0, 0.6, 24, 8);
  const int32_t offset = static_cast<int32_t>(m.numVertices());
  for (size_t i = 0; i < other.positions.size(); ++i) m.positions.push_back(other.positions[i] + (i % 3 == 0 ? 10 : 0));
  for (int32_t t : other.triangles) m.triangles.push_back(t + offset);
  // A zero-area face: split face 0 at its own first corner's position.
  {
    const int32_t a = m.corner(0, 0), b = m.corner(0, 1), c = m.corner(0, 2);
    const int32_t d = static_cast<int32_t>(m.numVertices());
    const Vec3 pa = m.position(a);
    m.positions.insert(m.positions.end(), pa.begin(), pa.end());
    m.triangles[2] = d;
    m.triangles.insert(m.triangles.end(), {b, c, d, c, a, d});
  }
  m.positions.insert(m.positions.end(), {50.0, 50.0, 50.0});  // unused vertex
  const int32_t unused = static_cast<int32_t>(m.numVertices()) - 1;
  const HeatGeodesics heat = buildHeat(m);
  const std::vector<double> d = heat.distance({5});
  ASSERT_EQ(d.size(), m.numVertices());
  double maxSphere = 0;
  for (int32_t v = 0; v < offset; ++v) {
    ASSERT_TRUE(std::isfinite(d[v]));
    ASSERT_GE(d[v], 0.0);
    maxSphere = std::max(maxSphere, d[v]);
  }
  EXPECT_EQ(d[5], 0.0);
  EXPECT_NEAR(maxSphere, kPi, 0.1 * kPi);
  for (int32_t v = offset; v < offset + static_cast<int32_t>(other.numVertices()); ++v) EXPECT_EQ(d[v], maxSphere);
  EXPECT_EQ(d[unused], maxSphere);
  // Sources on both components: each gets its own zero.
  const std::vector<double> both = heat.distance({5, offset + 3});
  EXPECT_EQ(both[offset + 3], 0.0);
  for (double x : both) EXPECT_TRUE(std::isfinite(x) && x >= 0);
  EXPECT_GT(both[offset + 3 + 12 * 8], 1.0);  // far side of the torus, ~pi R away
}

TEST(HeatGeodesics, BuildRejectsMeshWithoutTriangles) {
  Mesh m;
  m.positions = {0, 0, 0, 1, 0, 0};
  Halfedges he;
  ASSERT_TRUE(buildHalfedges(m, he).ok());
  HeatGeodesics heat;
  EXPECT_EQ(heat.build(m, he).code, Code::NoTriangles);
  EXPECT_TRUE(heat.distance({0}).empty());
}

}  // namespace
}  // namespace toricut

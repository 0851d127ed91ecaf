// The generated surfaces are embedded: no two triangles that share no vertex
// intersect (separating-axis test on every pair whose bounding boxes overlap).
// Linking-number classification is only meaningful on embedded surfaces.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "generate/generate.h"

namespace toricut {
namespace {

using P = std::array<double, 3>;

P sub(const P& a, const P& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
P crs(const P& a, const P& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dt(const P& a, const P& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// True when some axis strictly separates the triangles (touching counts as intersecting).
bool separated(const std::array<P, 3>& s, const std::array<P, 3>& t) {
  std::vector<P> axes = {crs(sub(s[1], s[0]), sub(s[2], s[0])), crs(sub(t[1], t[0]), sub(t[2], t[0]))};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) axes.push_back(crs(sub(s[(i + 1) % 3], s[i]), sub(t[(j + 1) % 3], t[j])));
  // Coplanar pairs: all edge-edge axes are parallel to the normal, so add the in-plane edge normals.
  for (int i = 0; i < 3; ++i) {
    axes.push_back(crs(axes[0], sub(s[(i + 1) % 3], s[i])));
    axes.push_back(crs(axes[1], sub(t[(i + 1) % 3], t[i])));
  }
  for (const P& a : axes) {
    if (dt(a, a) < 1e-30) continue;
    double smin = 1e300, smax = -1e300, tmin = 1e300, tmax = -1e300;
    for (int i = 0; i < 3; ++i) {
      smin = std::min(smin, dt(a, s[i]));
      smax = std::max(smax, dt(a, s[i]));
      tmin = std::min(tmin, dt(a, t[i]));
      tmax = std::max(tmax, dt(a, t[i]));
    }
    if (smax < tmin || tmax < smin) return true;
  }
  return false;
}

int countIntersectingPairs(const Mesh& m) {
  const size_t nf = m.numTriangles();
  std::vector<std::array<P, 3>> tri(nf);
  std::vector<std::array<double, 6>> box(nf);
  for (size_t f = 0; f < nf; ++f) {
    box[f] = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
    for (int i = 0; i < 3; ++i) {
      tri[f][i] = m.position(m.corner(f, i));
      for (int c = 0; c < 3; ++c) {
        box[f][c] = std::min(box[f][c], tri[f][i][c]);
        box[f][3 + c] = std::max(box[f][3 + c], tri[f][i][c]);
      }
    }
  }
  // Sweep along x: sort by box min x, compare while the boxes can still overlap.
  std::vector<size_t> order(nf);
  for (size_t f = 0; f < nf; ++f) order[f] = f;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return box[a][0] < box[b][0]; });
  int hits = 0;
  for (size_t i = 0; i < nf; ++i) {
    const size_t f = order[i];
    for (size_t j = i + 1; j < nf && box[order[j]][0] <= box[f][3]; ++j) {
      const size_t g = order[j];
      bool overlap = true;
      for (int c = 1; c < 3; ++c) overlap = overlap && box[f][c] <= box[g][3 + c] && box[g][c] <= box[f][3 + c];
      if (!overlap) continue;
      bool shares = false;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) shares = shares || m.corner(f, a) == m.corner(g, b);
      if (!shares && !separated(tri[f], tri[g])) ++hits;
    }
  }
  return hits;
}

struct Case {
  std::string name;
  std::function<Mesh()> make;
};

class EveryGeneratorEmbedding : public ::testing::TestWithParam<Case> {};

TEST_P(EveryGeneratorEmbedding, HasNoSelfIntersections) { EXPECT_EQ(countIntersectingPairs(GetParam().make()), 0); }

INSTANTIATE_TEST_SUITE_P(Generators, EveryGeneratorEmbedding,
                         ::testing::Values(Case{"torus", [] { return makeTorus(); }},
                                           Case{"plate", [] { return makeHolePlate(3); }},
                                           Case{"grid", [] { return makeGridPlate(2, 2); }},
                                           Case{"chain", [] { return makeTorusChain(3); }},
                                           Case{"chain_coarse", [] { return makeTorusChain(2, 12); }},
                                           Case{"trefoil", [] { return makeTrefoil(); }},
                                           Case{"trefoil_coarse", [] { return makeTrefoil(60, 6, 0.3); }},
                                           Case{"rings", [] { return makeLinkedRings(); }},
                                           Case{"rings_coarse", [] { return makeLinkedRings(12); }},
                                           Case{"dumbbell", [] { return makeDumbbell(); }},
                                           Case{"dumbbell_coarse", [] { return makeDumbbell(12); }}),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(EmbeddingCheck, DetectsTwoCrossingTori) {
  // Control: two overlapping tori do intersect, so the check above can fail.
  Mesh a = makeTorus(), b = makeTorus();
  const int32_t offset = static_cast<int32_t>(a.numVertices());
  for (size_t v = 0; v < b.numVertices(); ++v) b.positions[3 * v] += 1.0;
  a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
  for (int32_t i : b.triangles) a.triangles.push_back(i + offset);
  EXPECT_GT(countIntersectingPairs(a), 0);
}

}  // namespace
}  // namespace toricut

#include "cycles/fundamental_cycles.h"

#include "cycles/tighten.h"
#include "mesh/portable_math.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>

namespace toricut {

namespace {
constexpr double kHalfPi = 1.57079632679489661923;

double edgeLength(const Mesh& mesh, const Halfedges& he, int32_t e) {
  return norm(mesh.position(edgeHead(mesh, he, e)) - mesh.position(edgeTail(mesh, he, e)));
}

// Angle in [0, pi/2] between the edge direction projected to v's tangent plane and the line field at v.
double angleAt(const Curvature& k, const std::vector<Vec3>& d, int32_t v, const Vec3& edgeDir) {
  const Vec3& n = k.normal[v];
  const Vec3 t = normalized(edgeDir - dot(edgeDir, n) * n);
  const double c = std::fabs(dot(t, d[v]));
  return portableAcos(c);
}

int32_t firstRealVertex(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& virtualVertex) {
  for (int32_t v = 0; v < static_cast<int32_t>(mesh.numVertices()); ++v)
    if (!virtualVertex[v] && he.vertexHalfedge[v] >= 0) return v;
  return 0;
}
}  // namespace

double cycleLength(const Mesh& mesh, const Cycle& c) {
  double len = 0;
  for (size_t i = 0; i < c.size(); ++i) len += norm(mesh.position(c[(i + 1) % c.size()]) - mesh.position(c[i]));
  return len;
}

std::vector<double> directionWeights(const Mesh& mesh, const Halfedges& he, const Curvature& k,
                                     const std::vector<Vec3>& d, double delta) {
  const int32_t ne = he.numEdges();
  std::vector<double> len(ne), w(ne);
  double mean = 0;
  for (int32_t e = 0; e < ne; ++e) mean += (len[e] = edgeLength(mesh, he, e));
  mean = ne ? mean / ne : 1.0;
  if (!(mean > 0)) mean = 1.0;
  for (int32_t e = 0; e < ne; ++e) {
    const int32_t a = edgeTail(mesh, he, e), b = edgeHead(mesh, he, e);
    const Vec3 dir = mesh.position(b) - mesh.position(a);
    const double theta = (angleAt(k, d, a, dir) + angleAt(k, d, b, dir)) / (2 * kHalfPi);
    const double conf = 0.5 * (k.confidence[a] + k.confidence[b]);
    // Floor the length so zero-length edges still cost something: paths stay finite and positive.
    w[e] = std::max(len[e] / mean, 1e-6) * (delta + conf * theta);
  }
  return w;
}

double cycleAlignment(const Mesh& mesh, const Halfedges& he, const Curvature& k, const std::vector<Vec3>& d,
                      const Cycle& c) {
  double num = 0, den = 0;
  for (size_t i = 0; i < c.size(); ++i) {
    const int32_t a = c[i], b = c[(i + 1) % c.size()];
    const Vec3 dir = mesh.position(b) - mesh.position(a);
    const double l = norm(dir);
    const double theta = (angleAt(k, d, a, dir) + angleAt(k, d, b, dir)) / (2 * kHalfPi);
    num += l * 0.5 * (k.confidence[a] + k.confidence[b]) * theta;
    den += l;
  }
  return den > 0 ? num / den : 1.0;
}

FundamentalCycles computeFundamentalCycles(const Mesh& mesh, const Halfedges& he,
                                           const std::vector<uint8_t>& virtualVertex, const Curvature& curvature,
                                           const HomologyCoords& coords, const SurfaceIndex& index,
                                           const CycleOptions& options, std::unique_ptr<TreeCotree> tree) {
  FundamentalCycles out;
  const int32_t rank = coords.rank();
  if (rank == 0) return out;
  // Push-offs per cycle: the memorised good cycles recur in every iteration's
  // basis, and a push-off depends on the vertex list alone.
  std::map<Cycle, PushOffs> pushed;
  auto pushOffsOf = [&](const std::vector<Cycle>& cycles) {  // pointers into `pushed` (its nodes stay put)
    std::vector<const PushOffs*> offs;
    offs.reserve(cycles.size());
    for (const Cycle& c : cycles) {
      auto it = pushed.find(c);
      if (it == pushed.end()) it = pushed.emplace(c, pushOff(mesh, he, curvature.normal, c, index)).first;
      offs.push_back(&it->second);
    }
    return offs;
  };

  std::vector<Cycle> good, last;
  Gf2Span span;
  {  // the rounds' weights and tree-cotree are freed before the tightening
    std::vector<double> wMin = directionWeights(mesh, he, curvature, curvature.dMin, options.delta);
    std::vector<double> wMax = directionWeights(mesh, he, curvature, curvature.dMax, options.delta);
    double meanW = 0;
    for (double x : wMin) meanW += x;
    meanW /= std::max<size_t>(1, wMin.size());
    if (!tree) tree = std::make_unique<TreeCotree>(mesh, he, virtualVertex);
    TreeCotree& tc = *tree;
    const int32_t root = firstRealVertex(mesh, he, virtualVertex);
    for (int it = 0; it < std::max(1, options.maxIterations); ++it) {
      out.iterations = it + 1;
      // Paper: alternate min / max curvature weights; memorised good cycles get
      // (near) zero weight so the tree reproduces them.
      // The weights are changed in place for the run and restored after it (no copy per round).
      std::vector<double>& w = (it % 2 == 0) ? wMin : wMax;
      std::vector<std::pair<int32_t, double>> saved;
      for (const Cycle& c : good)
        for (int32_t e : cycleEdges(mesh, he, c))
          if (e >= 0) saved.emplace_back(e, w[e]), w[e] = 1e-9 * meanW;
      const std::vector<int32_t> gens = tc.run(w, root);
      for (auto r = saved.rbegin(); r != saved.rend(); ++r) w[r->first] = r->second;
      last.clear();
      for (int32_t e : gens) last.push_back(tc.generatorCycle(e));
      // Only a cycle that may join the good set needs its kind: one outside the
      // span so far, aligned well enough with d_min (as a tunnel) or d_max (as a
      // handle). The memorised good cycles recur in every basis and are in the
      // span, so their pairs with each other are skipped (docs/benchmark.md,
      // "Profile").
      const size_t k = last.size();
      std::vector<double> sMin(k), sMax(k);
      std::vector<uint8_t> needed(k, 0);
      for (size_t i = 0; i < k; ++i) {
        sMin[i] = cycleAlignment(mesh, he, curvature, curvature.dMin, last[i]);
        sMax[i] = cycleAlignment(mesh, he, curvature, curvature.dMax, last[i]);
        needed[i] = (sMin[i] <= options.goodAlignment || sMax[i] <= options.goodAlignment) &&
                    span.independent(coords.coords(last[i]));
      }
      const auto L = linkingMatrix(pushOffsOf(last), nullptr, &needed);
      const auto kinds = classifyCycles(L);
      std::vector<std::pair<double, int32_t>> order;
      for (int32_t i = 0; i < static_cast<int32_t>(k); ++i) {
        if (!needed[i] || kinds[i] == CycleKind::Neither) continue;
        const double s = kinds[i] == CycleKind::Tunnel ? sMin[i] : sMax[i];
        if (s <= options.goodAlignment) order.push_back({s, i});
      }
      std::sort(order.begin(), order.end());
      for (const auto& [s, i] : order)
        if (span.add(coords.coords(last[i]))) good.push_back(last[i]);
      if (span.size() == rank) break;
    }
    tree.reset();
  }
  out.goodCycles = static_cast<int>(good.size());
  // Completion from the last basis, shortest first (always possible: it spans H1).
  std::vector<int32_t> idx(last.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::vector<double> len(last.size());
  for (size_t i = 0; i < last.size(); ++i) len[i] = cycleLength(mesh, last[i]);
  std::stable_sort(idx.begin(), idx.end(), [&](int32_t a, int32_t b) { return len[a] < len[b]; });
  for (int32_t i : idx) {
    if (span.size() == rank) break;
    if (span.add(coords.coords(last[i]))) good.push_back(last[i]);
  }
  // Tightening keeps each loop's homotopy class, so the set stays a basis and
  // every loop keeps its kind; it makes tunnels hug their holes
  // (docs/algorithm.md §3.8).
  if (options.tighten) {
    CycleTightener tightener(mesh, he, virtualVertex);
    for (Cycle& c : good) c = tightener.tighten(c);
  }
  out.cycles = std::move(good);
  // The push-offs are kept: terminal selection links its candidates against them.
  for (const PushOffs* p : pushOffsOf(out.cycles)) out.pushOffs.push_back(*p);
  out.linking = linkingMatrix(out.pushOffs, &out.maxRoundingError);
  out.kinds = classifyCycles(out.linking);
  for (size_t i = 0; i < out.cycles.size(); ++i) {
    const auto& d = out.kinds[i] == CycleKind::Tunnel ? curvature.dMin : curvature.dMax;
    out.alignment.push_back(cycleAlignment(mesh, he, curvature, d, out.cycles[i]));
  }
  return out;
}

}  // namespace toricut

// Negotiated-congestion routing of handle strips (PathFinder: L. McMurchie and
// C. Ebeling, "PathFinder: a negotiation-based performance-driven router for
// FPGAs", FPGA 1995), used for the seeds of the paper's Algorithm 2 (§5.1-5.2);
// see strip_routing.h.
#include "cut/strip_routing.h"

#include <algorithm>
#include <limits>

#include "cut/dual_dijkstra.h"

namespace toricut {

StripRouting routeStripsApart(const Mesh& mesh, const Halfedges& he, const std::vector<StripNet>& nets,
                              const std::vector<int32_t>& order,
                              const std::function<bool(int32_t, int32_t)>& allowed,
                              const std::function<double(int32_t, int32_t)>& cost, int maxRounds,
                              StripsApart apart) {
  const size_t n = nets.size();
  const bool byVertex = apart == StripsApart::ByVertex;
  const size_t numResources = byVertex ? mesh.numVertices() : mesh.numTriangles();
  StripRouting out;
  out.strips.assign(n, {});
  DualPathSearch search(he);
  std::vector<int32_t> use(numResources, 0);       // strips on each vertex (face)
  std::vector<double> history(numResources, 0.0);  // rounds each was contested
  std::vector<std::vector<int32_t>> vertices(n);   // per net: the vertices (faces) its strip holds
  double presentFactor = 0.5;
  auto faceFactor = [&](int32_t f) {
    if (!byVertex) return (1.0 + history[f]) * (1.0 + presentFactor * use[f]);
    double h = 0.0, p = 0.0;
    for (int c = 0; c < 3; ++c) {
      const int32_t v = mesh.corner(f, c);
      h += history[v];
      p += use[v];
    }
    return (1.0 + h) * (1.0 + presentFactor * p);
  };
  auto ripUp = [&](int32_t k) {
    for (int32_t v : vertices[k]) --use[v];
    vertices[k].clear();
    out.strips[k].clear();
  };
  auto route = [&](int32_t k) {
    std::vector<int32_t> strip;
    const bool found = search.shortestPath(
        nets[k].from, nets[k].to, [&](int32_t f) { return allowed(k, f); },
        [&](int32_t h) { return cost(k, h) * faceFactor(faceOf(he.twin[h])); }, strip, nullptr);
    if (!found) return;
    for (int32_t f : strip)
      if (byVertex)
        for (int c = 0; c < 3; ++c) vertices[k].push_back(mesh.corner(f, c));
      else
        vertices[k].push_back(f);
    std::sort(vertices[k].begin(), vertices[k].end());
    vertices[k].erase(std::unique(vertices[k].begin(), vertices[k].end()), vertices[k].end());
    for (int32_t v : vertices[k]) ++use[v];
    out.strips[k] = std::move(strip);
  };
  auto contested = [&](int32_t k) {
    return std::any_of(vertices[k].begin(), vertices[k].end(), [&](int32_t v) { return use[v] > 1; });
  };

  for (int32_t k : order) route(k);
  // Hopeless instances (more strips than the passages hold) stop once the
  // number of shared vertices has not improved for kPatience rounds.
  constexpr int kPatience = 8;
  int best = std::numeric_limits<int>::max(), stalled = 0;
  for (out.rounds = 0; out.rounds < maxRounds; ++out.rounds) {
    int shared = 0;
    for (size_t v = 0; v < use.size(); ++v)
      if (use[v] > 1) {
        history[v] += 1.0;
        ++shared;
      }
    if (shared == 0) break;
    if (shared < best) {
      best = shared;
      stalled = 0;
    } else if (++stalled >= kPatience) {
      break;
    }
    presentFactor *= 1.6;
    for (int32_t k : order)
      if (!out.strips[k].empty() && contested(k)) {
        ripUp(k);
        route(k);
      }
  }
  out.contested = static_cast<int>(std::count_if(use.begin(), use.end(), [](int32_t u) { return u > 1; }));
  if (out.contested > 0) {  // keep the strips that are apart, first come first kept
    std::vector<uint8_t> taken(numResources, 0);
    for (int32_t k : order) {
      const bool free = std::none_of(vertices[k].begin(), vertices[k].end(), [&](int32_t v) { return taken[v]; });
      if (!free) {
        out.strips[k].clear();
        continue;
      }
      for (int32_t v : vertices[k]) taken[v] = 1;
    }
  }
  return out;
}

}  // namespace toricut

#include "decompose/loop_distance.h"

#include <limits>
#include <queue>
#include <tuple>

namespace toricut {

LoopDistances twoNearestLoopDistances(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& isVirtual,
                                      const std::vector<std::vector<int32_t>>& loops) {
  const int32_t nv = static_cast<int32_t>(mesh.numVertices());
  const double inf = std::numeric_limits<double>::infinity();
  LoopDistances out;
  out.d1.assign(nv, inf);
  out.d2.assign(nv, inf);
  out.nearest.assign(nv, -1);
  auto real = [&](int32_t v) { return v >= 0 && v < nv && !(v < static_cast<int32_t>(isVirtual.size()) && isVirtual[v]); };

  // Vertex graph of the real edges (CSR).
  std::vector<int32_t> start(nv + 1, 0);
  const int32_t ne = he.numEdges();
  for (int32_t e = 0; e < ne; ++e) {
    const int32_t a = edgeTail(mesh, he, e), b = edgeHead(mesh, he, e);
    if (real(a) && real(b)) ++start[a + 1], ++start[b + 1];
  }
  for (int32_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<int32_t> adj(start[nv]);
  std::vector<double> w(start[nv]);
  {
    std::vector<int32_t> fill(start.begin(), start.end() - 1);
    for (int32_t e = 0; e < ne; ++e) {
      const int32_t a = edgeTail(mesh, he, e), b = edgeHead(mesh, he, e);
      if (!real(a) || !real(b)) continue;
      const double l = norm(mesh.position(b) - mesh.position(a));
      adj[fill[a]] = b, w[fill[a]++] = l;
      adj[fill[b]] = a, w[fill[b]++] = l;
    }
  }

  using Item = std::tuple<double, int32_t, int32_t>;  // distance, vertex, loop
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  for (size_t i = 0; i < loops.size(); ++i)
    for (int32_t v : loops[i])
      if (real(v)) heap.emplace(0.0, v, static_cast<int32_t>(i));
  std::vector<int32_t> second(nv, -1);  // loop that settled d2
  while (!heap.empty()) {
    const auto [d, v, loop] = heap.top();
    heap.pop();
    if (out.nearest[v] < 0) {
      out.nearest[v] = loop, out.d1[v] = d;
    } else if (second[v] < 0 && out.nearest[v] != loop) {
      second[v] = loop, out.d2[v] = d;
    } else {
      continue;
    }
    for (int32_t k = start[v]; k < start[v + 1]; ++k) {
      const int32_t u = adj[k];
      if (second[u] >= 0 || out.nearest[u] == loop) continue;
      heap.emplace(d + w[k], u, loop);
    }
  }
  return out;
}

}  // namespace toricut

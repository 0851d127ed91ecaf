#include "decompose/loop_distance.h"

#include <algorithm>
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
  auto real = [&](int32_t v) {
    return v >= 0 && v < nv && !(v < static_cast<int32_t>(isVirtual.size()) && isVirtual[v]);
  };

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
  // Per vertex, the two smallest entries (distance, loop) of distinct loops
  // pushed so far. An entry (d, u, loop) can only settle u if fewer than two
  // entries of u with other loops, and none of its own loop, come before it in
  // the heap's order: when two of distinct loops come first, u is settled twice
  // before it is popped; when one of its loop comes first, u is settled by that
  // loop or by two others. Such entries are not pushed, which leaves the
  // settled distances, loops and their order as they were (docs/benchmark.md,
  // "Second round, outside the seeds"); without this every relaxation was pushed.
  struct Best {
    double d1 = std::numeric_limits<double>::infinity(), d2 = std::numeric_limits<double>::infinity();
    int32_t l1 = -1, l2 = -1;
  };
  std::vector<Best> best(nv);
  auto before = [](double da, int32_t la, double db, int32_t lb) { return da < db || (da == db && la < lb); };
  auto useless = [&](const Best& b, double d, int32_t loop) {
    if (b.l2 >= 0 && !before(d, loop, b.d2, b.l2)) return true;  // two other (or its own) loops come first
    return b.l1 == loop && !before(d, loop, b.d1, b.l1);         // its own loop comes first
  };
  auto note = [&](Best& b, double d, int32_t loop) {
    if (loop == b.l1) {
      b.d1 = std::min(b.d1, d);
    } else if (loop == b.l2) {
      b.d2 = std::min(b.d2, d);
      if (before(b.d2, b.l2, b.d1, b.l1)) std::swap(b.d1, b.d2), std::swap(b.l1, b.l2);
    } else if (b.l1 < 0 || before(d, loop, b.d1, b.l1)) {
      b.d2 = b.d1, b.l2 = b.l1;
      b.d1 = d, b.l1 = loop;
    } else if (b.l2 < 0 || before(d, loop, b.d2, b.l2)) {
      b.d2 = d, b.l2 = loop;
    }
  };
  for (size_t i = 0; i < loops.size(); ++i)
    for (int32_t v : loops[i])
      if (real(v)) note(best[v], 0.0, static_cast<int32_t>(i));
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
      const double du = d + w[k];
      if (useless(best[u], du, loop)) continue;
      note(best[u], du, loop);
      heap.emplace(du, u, loop);
    }
  }
  return out;
}

}  // namespace toricut

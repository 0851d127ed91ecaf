// Multi-source Dijkstra on the dual graph of a triangle mesh (faces are nodes,
// adjacent across an edge). Used for the seeds' strips (docs/algorithm.md §6.1)
// and for the geodesic-Voronoi windows of Algorithm 2 among the seeds (§6.5).
// Reusable: scratch arrays are sized to the mesh once and only the faces a run
// touched are reset by the next run, so a small search costs O(its area).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "mesh/halfedges.h"

namespace toricut {

class DualDijkstra {
 public:
  explicit DualDijkstra(const Halfedges& he)
      : he_(he),
        dist_(he.twin.size() / 3, std::numeric_limits<double>::infinity()),
        pred_(he.twin.size() / 3, -1),
        label_(he.twin.size() / 3, -1) {}

  // Sources start at distance 0 with their label. allowed(f) filters the faces
  // the search may enter (sources are always kept); cost(h) >= 0 is the price of
  // crossing halfedge h from faceOf(h) into faceOf(twin(h)). The run stops when
  // stop(f) holds for a settled face and returns it (or -1 if none). Ties are
  // broken by face index, so the result is deterministic.
  template <class Allowed, class Cost, class Stop>
  int32_t run(const std::vector<int32_t>& sources, const std::vector<int32_t>& sourceLabel, Allowed&& allowed,
              Cost&& cost, Stop&& stop) {
    for (int32_t f : touched_) {
      dist_[f] = std::numeric_limits<double>::infinity();
      pred_[f] = -1;
      label_[f] = -1;
    }
    touched_.clear();
    using Item = std::pair<double, int32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    for (size_t k = 0; k < sources.size(); ++k) {
      const int32_t f = sources[k];
      if (dist_[f] == 0.0) continue;
      if (dist_[f] == std::numeric_limits<double>::infinity()) touched_.push_back(f);
      dist_[f] = 0.0;
      label_[f] = sourceLabel.empty() ? 0 : sourceLabel[k];
      heap.emplace(0.0, f);
    }
    while (!heap.empty()) {
      const auto [d, f] = heap.top();
      heap.pop();
      if (d > dist_[f]) continue;
      if (stop(f)) return f;
      for (int i = 0; i < 3; ++i) {
        const int32_t h = 3 * f + i;
        const int32_t t = he_.twin[h];
        if (t < 0) continue;
        const int32_t g = faceOf(t);
        if (!allowed(g)) continue;
        const double nd = d + cost(h);
        if (nd < dist_[g]) {
          if (dist_[g] == std::numeric_limits<double>::infinity()) touched_.push_back(g);
          dist_[g] = nd;
          pred_[g] = f;
          label_[g] = label_[f];
          heap.emplace(nd, g);
        }
      }
    }
    return -1;
  }

  double dist(int32_t f) const { return dist_[f]; }
  int32_t pred(int32_t f) const { return pred_[f]; }    // -1 at a source or unreached face
  int32_t label(int32_t f) const { return label_[f]; }  // label of the nearest source, -1 if unreached

 private:
  const Halfedges& he_;
  std::vector<double> dist_;
  std::vector<int32_t> pred_, label_;
  std::vector<int32_t> touched_;
};

}  // namespace toricut

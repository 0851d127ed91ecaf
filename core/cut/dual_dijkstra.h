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

namespace toricut {

// Shortest dual path from any face of A to any face of B (bidirectional
// Dijkstra: both searches stop once their radii sum to the best meeting
// found, so a path of length L explores two balls of radius ~L/2 instead of
// one of radius L). Same conventions as DualDijkstra: allowed(f) filters the
// faces (A and B faces that fail it are dropped), cost(h) is the price of the
// forward step faceOf(h) -> faceOf(twin(h)). Ties break by face index.
class DualPathSearch {
 public:
  explicit DualPathSearch(const Halfedges& he) : he_(he), forward_(he), backward_(he) {}

  template <class Allowed, class Cost>
  bool shortestPath(const std::vector<int32_t>& a, const std::vector<int32_t>& b, Allowed&& allowed, Cost&& cost,
                    std::vector<int32_t>& path, double* length) {
    path.clear();
    std::vector<int32_t> sa, sb;
    for (int32_t f : a)
      if (allowed(f)) sa.push_back(f);
    for (int32_t f : b)
      if (allowed(f)) sb.push_back(f);
    if (sa.empty() || sb.empty()) return false;
    const double inf = std::numeric_limits<double>::infinity();
    double best = inf;
    int32_t meetF = -1, meetB = -1;  // forward face, backward face of the best meeting (may be equal)
    // Meeting test when a face is settled by one side: the face itself, and
    // every step to a neighbour the other side has reached.
    auto meetForward = [&](int32_t f) {
      if (backward_.dist(f) < inf && forward_.dist(f) + backward_.dist(f) < best) {
        best = forward_.dist(f) + backward_.dist(f);
        meetF = meetB = f;
      }
      for (int i = 0; i < 3; ++i) {
        const int32_t h = 3 * f + i, t = he_.twin[h];
        if (t < 0) continue;
        const int32_t g = faceOf(t);
        if (backward_.dist(g) < inf && allowed(g)) {
          const double d = forward_.dist(f) + cost(h) + backward_.dist(g);
          if (d < best) {
            best = d;
            meetF = f;
            meetB = g;
          }
        }
      }
    };
    auto meetBackward = [&](int32_t g) {
      if (forward_.dist(g) < inf && forward_.dist(g) + backward_.dist(g) < best) {
        best = forward_.dist(g) + backward_.dist(g);
        meetF = meetB = g;
      }
      for (int i = 0; i < 3; ++i) {
        const int32_t h = 3 * g + i, t = he_.twin[h];
        if (t < 0) continue;
        const int32_t f = faceOf(t);
        if (forward_.dist(f) < inf && allowed(f)) {
          const double d = forward_.dist(f) + cost(t) + backward_.dist(g);
          if (d < best) {
            best = d;
            meetF = f;
            meetB = g;
          }
        }
      }
    };
    forward_.start(sa);
    backward_.start(sb);
    for (int32_t f : sa) meetForward(f);
    while (true) {
      const double tf = forward_.topDist(), tb = backward_.topDist();
      if (tf == inf && tb == inf) break;
      if (tf + tb >= best) break;
      if (tf <= tb) {
        const int32_t f = forward_.settleNext(allowed, cost, /*reverse=*/false);
        if (f >= 0) meetForward(f);
      } else {
        const int32_t g = backward_.settleNext(allowed, cost, /*reverse=*/true);
        if (g >= 0) meetBackward(g);
      }
    }
    if (meetF < 0) return false;
    if (length) *length = best;
    for (int32_t f = meetF; f >= 0; f = forward_.pred(f)) path.push_back(f);
    for (int32_t g = meetB; g >= 0; g = backward_.pred(g))
      if (g != meetF) path.push_back(g);
    std::sort(path.begin(), path.end());
    path.erase(std::unique(path.begin(), path.end()), path.end());
    return true;
  }

 private:
  // One direction of the search, settled one face at a time.
  class Side {
   public:
    explicit Side(const Halfedges& he)
        : he_(he),
          dist_(he.twin.size() / 3, std::numeric_limits<double>::infinity()),
          pred_(he.twin.size() / 3, -1),
          done_(he.twin.size() / 3, 0) {}
    void start(const std::vector<int32_t>& sources) {
      for (int32_t f : touched_) {
        dist_[f] = std::numeric_limits<double>::infinity();
        pred_[f] = -1;
        done_[f] = 0;
      }
      touched_.clear();
      heap_ = {};
      for (int32_t f : sources) {
        if (dist_[f] == 0.0) continue;
        touched_.push_back(f);
        dist_[f] = 0.0;
        heap_.emplace(0.0, f);
      }
    }
    double topDist() {
      while (!heap_.empty() && (done_[heap_.top().second] || heap_.top().first > dist_[heap_.top().second])) heap_.pop();
      return heap_.empty() ? std::numeric_limits<double>::infinity() : heap_.top().first;
    }
    // Settles the nearest face and relaxes its neighbours; reverse = the
    // backward search, whose step g -> f pays the forward price of f -> g.
    template <class Allowed, class Cost>
    int32_t settleNext(Allowed&& allowed, Cost&& cost, bool reverse) {
      if (topDist() == std::numeric_limits<double>::infinity()) return -1;
      const auto [d, f] = heap_.top();
      heap_.pop();
      done_[f] = 1;
      for (int i = 0; i < 3; ++i) {
        const int32_t h = 3 * f + i, t = he_.twin[h];
        if (t < 0) continue;
        const int32_t g = faceOf(t);
        if (done_[g] || !allowed(g)) continue;
        const double nd = d + (reverse ? cost(t) : cost(h));
        if (nd < dist_[g]) {
          if (dist_[g] == std::numeric_limits<double>::infinity()) touched_.push_back(g);
          dist_[g] = nd;
          pred_[g] = f;
          heap_.emplace(nd, g);
        }
      }
      return f;
    }
    double dist(int32_t f) const { return dist_[f]; }
    int32_t pred(int32_t f) const { return pred_[f]; }

   private:
    using Item = std::pair<double, int32_t>;
    const Halfedges& he_;
    std::vector<double> dist_;
    std::vector<int32_t> pred_;
    std::vector<uint8_t> done_;
    std::vector<int32_t> touched_;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap_;
  };

  const Halfedges& he_;
  Side forward_, backward_;
};

}  // namespace toricut

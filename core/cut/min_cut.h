// Minimum s-t cut on (a window of) the dual graph of a triangle mesh with
// Boost.Graph's boykov_kolmogorov_max_flow (Boykov & Kolmogorov, PAMI 2004),
// as set up in docs/algorithm.md §6.5: faces are nodes, every mesh
// edge between two node faces gives two opposite arcs of the edge's capacity
// that are each other's reverse, s -> source faces and sink faces -> t carry an
// "infinite" capacity. Capacities are int64 so the cut is exact and identical
// on every platform (docs/algorithm.md §14).
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/halfedges.h"
#include "mesh/mesh.h"

namespace toricut {

enum class FlowRole : uint8_t { Free = 0, Source = 1, Sink = 2 };

struct MinCutResult {
  int64_t flow = 0;
  bool finite = true;               // false: every cut crosses an infinite arc (no valid split)
  std::vector<int32_t> sourceSide;  // global face ids reachable from s in the residual graph
};

// Reusable solver: keeps its index maps and arc arrays between solves, so a
// solve costs O(window), not O(mesh).
class DualMinCut {
 public:
  DualMinCut(const Mesh& mesh, const Halfedges& he);

  // nodes: distinct face ids of the flow graph; role[k] for nodes[k].
  // edgeCapacity(e) for an edge whose two faces are nodes: > 0, or < 0 for an
  // uncuttable edge (gets the infinite capacity).
  // P_s is the canonical minimal source set: faces reached from s over arcs
  // with positive residual (not BK's colour map, which is not canonical).
  template <class EdgeCapacity>
  void solve(const std::vector<int32_t>& nodes, const std::vector<FlowRole>& role, EdgeCapacity&& edgeCapacity,
             MinCutResult& out);

 private:
  void run(const std::vector<int32_t>& nodes, const std::vector<FlowRole>& role, MinCutResult& out);

  const Halfedges& he_;
  std::vector<int32_t> localOf_;  // per face: index in `nodes`, -1 otherwise (reset after each solve)
  std::vector<int32_t> heArc_;    // per halfedge: its arc in the current graph
  std::vector<int64_t> edgeCap_;  // per arc (face arcs first as built), filled by solve()
  std::vector<int32_t> arcHalfedge_;
};

template <class EdgeCapacity>
void DualMinCut::solve(const std::vector<int32_t>& nodes, const std::vector<FlowRole>& role,
                       EdgeCapacity&& edgeCapacity, MinCutResult& out) {
  for (size_t k = 0; k < nodes.size(); ++k) localOf_[nodes[k]] = static_cast<int32_t>(k);
  // Face arcs in node order, so the arc list is sorted by source for the CSR graph.
  edgeCap_.clear();
  arcHalfedge_.clear();
  for (int32_t f : nodes) {
    for (int i = 0; i < 3; ++i) {
      const int32_t h = 3 * f + i;
      const int32_t t = he_.twin[h];
      if (t < 0 || localOf_[faceOf(t)] < 0) continue;
      heArc_[h] = static_cast<int32_t>(arcHalfedge_.size());
      arcHalfedge_.push_back(h);
      edgeCap_.push_back(edgeCapacity(he_.edge[h]));
    }
  }
  run(nodes, role, out);
  for (int32_t f : nodes) localOf_[f] = -1;
}

}  // namespace toricut

// Weighted tree-cotree decomposition (Eppstein 2003; greedy loops of Erickson &
// Whittlesey 2005), the building block of the paper's Algorithm 1 (§4.1-4.2):
// a primal shortest-path tree T from a root, a dual maximum spanning tree C of
// the remaining edges under the loop weight sigma(e) = d(u) + w(e) + d(v), and the
// 2g leftover edges, each closing one generator loop of H1 (trimmed at the
// lowest common ancestor).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "mesh/halfedges.h"
#include "mesh/mesh.h"

namespace toricut {

using Cycle = std::vector<int32_t>;  // closed vertex loop: the last vertex connects to the first

// The graphs are built once per surface and reused for every weighting.
class TreeCotree {
 public:
  // `virtualVertex[v]` marks cone apexes (input holes): their spokes are never
  // tree paths (huge weight) nor generator edges (taken into the cotree first).
  // Faces with forbidden[f] (optional) are treated as absent: their edges get no
  // dual arcs and their vertices only what the remaining faces give.
  TreeCotree(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& virtualVertex);
  ~TreeCotree();

  // Runs Dijkstra from `root` under `weight` (per edge, > 0) and Kruskal on the
  // dual. forcedGenerator[e] (optional, may be empty) pushes e last in the cotree
  // order, so it stays a generator edge whenever it can. Returns the generator
  // edges (2g on a closed connected surface), in increasing sigma order.
  std::vector<int32_t> run(const std::vector<double>& weight, int32_t root,
                           const std::vector<uint8_t>& forcedGenerator = {});

  // The simple loop closed by generator edge e of the last run().
  Cycle generatorCycle(int32_t e) const;
  const std::vector<double>& distance() const { return dist_; }
  const std::vector<int32_t>& parentEdge() const { return parentEdge_; }

 private:
  struct Graphs;  // the Boost CSR primal graph and the interior edges, built once (kept out of this header)
  const Mesh& mesh_;
  const Halfedges& he_;
  std::unique_ptr<Graphs> graphs_;
  std::vector<double> dist_;
  std::vector<int32_t> parentEdge_, parentVertex_;
  mutable std::vector<int32_t> stamp_;
  mutable int32_t stampId_ = 0;
};

// Edge between two adjacent vertices, or -1.
int32_t findEdge(const Mesh& mesh, const Halfedges& he, int32_t a, int32_t b);
// Undirected edge ids of a closed loop; -1 entries where consecutive vertices are not adjacent.
std::vector<int32_t> cycleEdges(const Mesh& mesh, const Halfedges& he, const Cycle& c);

}  // namespace toricut

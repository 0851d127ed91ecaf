#include "cycles/tree_cotree.h"

#include <algorithm>
#include <limits>
#include <utility>

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/property_map/function_property_map.hpp>
#include <boost/property_map/property_map.hpp>

#include "mesh/disjoint_sets.h"

namespace toricut {

namespace {
// Directed CSR graph with both arcs of every edge (Dijkstra), 32-bit vertex and
// arc indices (half the memory of Boost's size_t default). The dual is only the
// list of interior edges (Kruskal sorts it, see run()).
using Csr = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, boost::no_property,
                                               boost::no_property, uint32_t, uint32_t>;
}  // namespace

struct TreeCotree::Graphs {
  Csr primal;
  std::vector<int32_t> primalArcEdge;  // CSR arc index -> mesh edge
  std::vector<int32_t> dualArcEdge;    // the interior edges (one dual arc each), increasing
  std::vector<uint8_t> spoke;          // per mesh edge: at a cone's apex (a virtual vertex)
};

int32_t findEdge(const Mesh& mesh, const Halfedges& he, int32_t a, int32_t b) {
  int32_t found = -1;
  forEachOutgoing(he, a, [&](int32_t h) {
    if (found < 0 && headVertex(mesh, h) == b) found = he.edge[h];
  });
  if (found < 0) {  // on a boundary the edge may only be an outgoing halfedge of b
    forEachOutgoing(he, b, [&](int32_t h) {
      if (found < 0 && headVertex(mesh, h) == a) found = he.edge[h];
    });
  }
  return found;
}

std::vector<int32_t> cycleEdges(const Mesh& mesh, const Halfedges& he, const Cycle& c) {
  std::vector<int32_t> edges(c.size());
  for (size_t i = 0; i < c.size(); ++i) edges[i] = findEdge(mesh, he, c[i], c[(i + 1) % c.size()]);
  return edges;
}

TreeCotree::TreeCotree(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& virtualVertex)
    : mesh_(mesh), he_(he), graphs_(std::make_unique<Graphs>()) {
  const int32_t ne = he.numEdges();
  // Both arcs of every edge, (tail, head) then (head, tail), ordered by source
  // with a stable counting sort (sorted construction keeps arc order = input
  // order within each source), remembering which edge each came from.
  const size_t nv = mesh.numVertices();
  std::vector<size_t> start(nv + 1, 0);
  for (int32_t e = 0; e < ne; ++e) {
    ++start[static_cast<size_t>(edgeTail(mesh, he, e)) + 1];
    ++start[static_cast<size_t>(edgeHead(mesh, he, e)) + 1];
  }
  for (size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<std::pair<uint32_t, uint32_t>> sorted(2 * static_cast<size_t>(ne));
  graphs_->primalArcEdge.resize(sorted.size());
  for (int32_t e = 0; e < ne; ++e) {
    const uint32_t a = edgeTail(mesh, he, e), b = edgeHead(mesh, he, e);
    const size_t ab = start[a]++;
    sorted[ab] = {a, b};
    graphs_->primalArcEdge[ab] = e;
    const size_t ba = start[b]++;
    sorted[ba] = {b, a};
    graphs_->primalArcEdge[ba] = e;
  }
  graphs_->primal = Csr(boost::edges_are_sorted, sorted.begin(), sorted.end(), static_cast<uint32_t>(nv),
                        static_cast<uint32_t>(sorted.size()));  // the arc count: storage reserved exactly

  graphs_->spoke.resize(ne);
  auto isVirtual = [&](int32_t v) { return static_cast<size_t>(v) < virtualVertex.size() && virtualVertex[v]; };
  for (int32_t e = 0; e < ne; ++e)
    graphs_->spoke[e] = isVirtual(edgeTail(mesh, he, e)) || isVirtual(edgeHead(mesh, he, e));
  graphs_->dualArcEdge.reserve(ne);
  for (int32_t e = 0; e < ne; ++e)
    if (he.twin[he.edgeHalfedge[e]] >= 0) graphs_->dualArcEdge.push_back(e);
}

TreeCotree::~TreeCotree() = default;

std::vector<int32_t> TreeCotree::run(const std::vector<double>& weight, int32_t root,
                                     const std::vector<uint8_t>& forcedGenerator) {
  const int32_t nv = static_cast<int32_t>(mesh_.numVertices());
  const int32_t ne = he_.numEdges();
  Graphs& g = *graphs_;

  // 1. Primal shortest-path tree. Spokes of cone apexes cost far more than any
  //    path, so an apex is a leaf and no tree path crosses a filled hole.
  double maxW = 0;
  for (int32_t e = 0; e < ne; ++e) maxW = std::max(maxW, weight[e]);
  const double spokeW = 1e6 * (maxW > 0 ? maxW : 1.0);
  parentVertex_.assign(nv, -1);
  parentEdge_.assign(nv, -1);
  std::vector<uint8_t> inTree(ne, 0);
  {  // the predecessors are freed before the cotree's arrays are made
    // Arc weights read through the arc's edge as Dijkstra asks (no array per arc).
    auto arcWeight = [&](const boost::graph_traits<Csr>::edge_descriptor& arc) {
      const int32_t e = g.primalArcEdge[arc.idx];
      return g.spoke[e] ? spokeW : std::max(weight[e], 1e-300);
    };
    std::vector<uint32_t> pred(nv);
    dist_.assign(nv, std::numeric_limits<double>::infinity());
    auto vertexIndex = boost::get(boost::vertex_index, g.primal);
    boost::dijkstra_shortest_paths(
        g.primal, static_cast<uint32_t>(root),
        boost::predecessor_map(boost::make_iterator_property_map(pred.begin(), vertexIndex))
            .distance_map(boost::make_iterator_property_map(dist_.begin(), vertexIndex))
            .weight_map(boost::make_function_property_map<boost::graph_traits<Csr>::edge_descriptor>(arcWeight)));
    for (int32_t v = 0; v < nv; ++v) {
      if (v == root || static_cast<int32_t>(pred[v]) == v) continue;  // root or unreachable
      parentVertex_[v] = static_cast<int32_t>(pred[v]);
      parentEdge_[v] = findEdge(mesh_, he_, v, parentVertex_[v]);
      inTree[parentEdge_[v]] = 1;
    }
  }

  // 2. Dual maximum spanning tree of the non-tree edges under sigma (Kruskal on
  //    -sigma). Spokes go first (never generators), forced edges last. Tree
  //    edges are left out: a spanning cotree exists without them, and an edge
  //    in the tree is no generator whether the cotree takes it or not. The
  //    arcs are sorted once by (key, edge id), a total order, so ties are
  //    broken the same way on every platform; union-find over the faces
  //    replaces Boost's edge heap (docs/benchmark.md, "Profile"). The queue,
  //    the run's largest array, holds only the non-tree interior edges, and
  //    sigma is not kept per edge (it is recomputed for the 2g generators).
  auto sigma = [&](int32_t e) { return dist_[edgeTail(mesh_, he_, e)] + weight[e] + dist_[edgeHead(mesh_, he_, e)]; };
  size_t nonTree = 0;
  for (const int32_t e : g.dualArcEdge) nonTree += !inTree[e];
  std::vector<std::pair<double, int32_t>> order;  // (key, edge)
  order.reserve(nonTree);
  for (const int32_t e : g.dualArcEdge) {
    if (inTree[e]) continue;
    double key = -sigma(e);
    if (g.spoke[e]) key = -1e300;
    else if (!forcedGenerator.empty() && forcedGenerator[e]) key = 1e299;
    order.emplace_back(key, e);
  }
  std::sort(order.begin(), order.end());
  const int32_t nf = static_cast<int32_t>(mesh_.numTriangles());
  DisjointSets faces(static_cast<size_t>(nf));
  std::vector<uint8_t> inCotree(ne, 0);
  for (const auto& [key, e] : order) {
    const int32_t h = he_.edgeHalfedge[e];
    inCotree[e] = faces.unite(faceOf(h), faceOf(he_.twin[h]));
  }

  std::vector<int32_t> generators;
  for (int32_t e : g.dualArcEdge)
    if (!inTree[e] && !inCotree[e]) generators.push_back(e);
  std::sort(generators.begin(), generators.end(), [&](int32_t x, int32_t y) {
    const double sx = sigma(x), sy = sigma(y);
    return sx != sy ? sx < sy : x < y;
  });
  return generators;
}

Cycle TreeCotree::generatorCycle(int32_t e) const {
  const int32_t u = edgeTail(mesh_, he_, e), v = edgeHead(mesh_, he_, e);
  if (stamp_.size() != mesh_.numVertices()) stamp_.assign(mesh_.numVertices(), 0);
  ++stampId_;
  for (int32_t x = u; x >= 0; x = parentVertex_[x]) stamp_[x] = stampId_;
  std::vector<int32_t> pathV;
  int32_t lca = v;
  while (lca >= 0 && stamp_[lca] != stampId_) {
    pathV.push_back(lca);
    lca = parentVertex_[lca];
  }
  Cycle c;
  for (int32_t x = u; x != lca; x = parentVertex_[x]) c.push_back(x);
  c.push_back(lca);
  for (auto it = pathV.rbegin(); it != pathV.rend(); ++it) c.push_back(*it);
  return c;
}

}  // namespace toricut

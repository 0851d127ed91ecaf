#include "cycles/tree_cotree.h"

#include <algorithm>
#include <limits>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/kruskal_min_spanning_tree.hpp>

namespace toricut {

namespace {
using EdgeProps = boost::property<boost::edge_weight_t, double, boost::property<boost::edge_index_t, int32_t>>;
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property, EdgeProps>;
}  // namespace



int32_t findEdge(const Mesh& mesh, const Halfedges& he, int32_t a, int32_t b) {
  int32_t found = -1;
  forEachOutgoing(he, a, [&](int32_t h) {
    if (found < 0 && headVertex(mesh, h) == b) found = he.edge[h];
  });
  if (found < 0) {  // boundary vertex: the incoming boundary halfedge is not an outgoing one's twin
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
    : mesh_(mesh), he_(he), virtual_(virtualVertex) {
  if (virtual_.size() < mesh.numVertices()) virtual_.resize(mesh.numVertices(), 0);
}

TreeCotree::~TreeCotree() = default;

std::vector<int32_t> TreeCotree::run(const std::vector<double>& weight, int32_t root,
                                     const std::vector<uint8_t>& forcedGenerator) {
  const int32_t nv = static_cast<int32_t>(mesh_.numVertices());
  const int32_t ne = he_.numEdges();
  const int32_t nf = static_cast<int32_t>(mesh_.numTriangles());

  // 1. Primal shortest-path tree. Spokes of cone apexes cost far more than any
  //    path, so an apex is a leaf and no tree path crosses a filled hole.
  double maxW = 0;
  for (int32_t e = 0; e < ne; ++e) maxW = std::max(maxW, weight[e]);
  const double spokeW = 1e6 * (maxW > 0 ? maxW : 1.0);
  Graph primal(nv);
  for (int32_t e = 0; e < ne; ++e) {
    const int32_t a = edgeTail(mesh_, he_, e), b = edgeHead(mesh_, he_, e);
    const bool spoke = virtual_[a] || virtual_[b];
    boost::add_edge(a, b, EdgeProps(spoke ? spokeW : std::max(weight[e], 1e-300), EdgeProps::next_type(e)), primal);
  }
  std::vector<Graph::vertex_descriptor> pred(nv);
  dist_.assign(nv, std::numeric_limits<double>::infinity());
  boost::dijkstra_shortest_paths(primal, root,
                                 boost::predecessor_map(pred.data()).distance_map(dist_.data()));
  parentVertex_.assign(nv, -1);
  parentEdge_.assign(nv, -1);
  depth_.assign(nv, 0);
  std::vector<uint8_t> inTree(ne, 0);
  std::vector<int32_t> order(nv);
  for (int32_t v = 0; v < nv; ++v) order[v] = v;
  std::sort(order.begin(), order.end(), [&](int32_t x, int32_t y) {
    return dist_[x] != dist_[y] ? dist_[x] < dist_[y] : x < y;
  });
  for (int32_t v : order) {
    if (v == root || static_cast<int32_t>(pred[v]) == v) continue;  // root or unreachable
    const int32_t p = static_cast<int32_t>(pred[v]);
    parentVertex_[v] = p;
    parentEdge_[v] = findEdge(mesh_, he_, v, p);
    depth_[v] = depth_[p] + 1;
    inTree[parentEdge_[v]] = 1;
  }

  // 2. Dual maximum spanning tree of the non-tree edges under sigma (Kruskal on
  //    -sigma). Spokes go first (never generators), forced edges last, tree
  //    edges after everything (a spanning cotree exists without them, so they
  //    are always rejected).
  Graph dual(nf);
  std::vector<int32_t> dualToPrimal;
  std::vector<double> sigma(ne, 0);
  for (int32_t e = 0; e < ne; ++e) {
    const int32_t h = he_.edgeHalfedge[e];
    if (he_.twin[h] < 0) continue;
    const int32_t a = edgeTail(mesh_, he_, e), b = edgeHead(mesh_, he_, e);
    sigma[e] = dist_[a] + weight[e] + dist_[b];
    double key;
    if (inTree[e]) key = 1e300;
    else if (virtual_[a] || virtual_[b]) key = -1e300;
    else if (!forcedGenerator.empty() && forcedGenerator[e]) key = 1e299;
    else key = -sigma[e];
    boost::add_edge(faceOf(h), faceOf(he_.twin[h]), EdgeProps(key, EdgeProps::next_type(static_cast<int32_t>(dualToPrimal.size()))), dual);
    dualToPrimal.push_back(e);
  }
  std::vector<Graph::edge_descriptor> cotree;
  boost::kruskal_minimum_spanning_tree(dual, std::back_inserter(cotree));
  std::vector<uint8_t> inCotree(ne, 0);
  auto index = boost::get(boost::edge_index, dual);
  for (const auto& d : cotree) inCotree[dualToPrimal[index[d]]] = 1;

  std::vector<int32_t> generators;
  for (int32_t e = 0; e < ne; ++e)
    if (!inTree[e] && !inCotree[e] && he_.twin[he_.edgeHalfedge[e]] >= 0) generators.push_back(e);
  std::sort(generators.begin(), generators.end(), [&](int32_t x, int32_t y) {
    return sigma[x] != sigma[y] ? sigma[x] < sigma[y] : x < y;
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

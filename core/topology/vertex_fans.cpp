#include "topology/vertex_fans.h"

#include <boost/pending/disjoint_sets.hpp>

#include "mesh/halfedges.h"

namespace toricut {

VertexFans splitVertexFans(const Mesh& mesh, const std::vector<char>& keep, const EdgeTable& edges) {
  VertexFans out;
  const int32_t nc = static_cast<int32_t>(mesh.triangles.size());
  const int32_t nv = static_cast<int32_t>(mesh.numVertices());

  std::vector<int32_t> rank(nc), parent(nc);
  boost::disjoint_sets<int32_t*, int32_t*> sets(rank.data(), parent.data());
  for (int32_t c = 0; c < nc; ++c) sets.make_set(c);
  // Halfedge h = 3t+i runs from corner h to corner next(h) of face t, so the
  // faces along one edge meet at its two endpoints in those corners.
  for (int32_t e = 0; e < edges.numEdges(); ++e) {
    const int32_t h0 = edges.halfedges[edges.offset[e]];
    for (int32_t k = edges.offset[e] + 1; k < edges.offset[e + 1]; ++k) {
      const int32_t h = edges.halfedges[k];
      const bool same = tailVertex(mesh, h) == tailVertex(mesh, h0);
      sets.union_set(h0, same ? h : nextHalfedge(h));
      sets.union_set(nextHalfedge(h0), same ? nextHalfedge(h) : h);
    }
  }

  // Corners grouped by vertex (counting sort keeps corners ascending per vertex).
  std::vector<int32_t> start(nv + 1, 0);
  for (int32_t c = 0; c < nc; ++c)
    if (keep[c / 3]) ++start[mesh.triangles[c] + 1];
  for (int32_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<int32_t> byVertex(start[nv]);
  {
    std::vector<int32_t> fill(start.begin(), start.end() - 1);
    for (int32_t c = 0; c < nc; ++c)
      if (keep[c / 3]) byVertex[fill[mesh.triangles[c]]++] = c;
  }

  out.cornerVertex.assign(nc, -1);
  std::vector<int32_t> roots, ids;  // fans of the current vertex (few: linear search)
  int32_t referenced = 0;
  for (int32_t v = 0; v < nv; ++v) {
    if (start[v] == start[v + 1]) continue;
    ++referenced;
    roots.clear();
    ids.clear();
    for (int32_t k = start[v]; k < start[v + 1]; ++k) {
      const int32_t c = byVertex[k];
      const int32_t root = sets.find_set(c);
      size_t f = 0;
      while (f < roots.size() && roots[f] != root) ++f;
      if (f == roots.size()) {
        roots.push_back(root);
        ids.push_back(static_cast<int32_t>(out.origin.size()));
        out.origin.push_back(v);
      }
      out.cornerVertex[c] = ids[f];
    }
    if (roots.size() > 1) out.multiFan.push_back(v);
  }
  out.extraCopies = out.numVertices() - referenced;
  return out;
}

}  // namespace toricut

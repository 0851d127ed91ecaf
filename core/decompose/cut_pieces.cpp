#include "decompose/cut_pieces.h"

namespace toricut {

std::vector<CutPiece> cutPieces(const Mesh& mesh, const Halfedges& he, const std::vector<int32_t>& labels) {
  const int32_t nv = static_cast<int32_t>(mesh.numVertices());
  const int32_t ne = he.numEdges();
  std::vector<uint8_t> isCut(ne, 0);
  std::vector<int32_t> degree(nv, 0);
  for (int32_t e = 0; e < ne; ++e) {
    const int32_t h = he.edgeHalfedge[e], t = he.twin[h];
    if (t < 0) continue;
    const int32_t a = labels[faceOf(h)], b = labels[faceOf(t)];
    if (a == b || a < 0 || b < 0) continue;
    isCut[e] = 1;
    ++degree[edgeTail(mesh, he, e)];
    ++degree[edgeHead(mesh, he, e)];
  }
  // CSR adjacency of the cut graph, in edge order (deterministic).
  std::vector<int32_t> start(nv + 1, 0), adj;
  for (int32_t v = 0; v < nv; ++v) start[v + 1] = start[v] + degree[v];
  adj.resize(start[nv]);
  std::vector<int32_t> fill(start.begin(), start.end() - 1);
  for (int32_t e = 0; e < ne; ++e)
    if (isCut[e]) {
      adj[fill[edgeTail(mesh, he, e)]++] = e;
      adj[fill[edgeHead(mesh, he, e)]++] = e;
    }
  std::vector<uint8_t> used(ne, 0);
  std::vector<CutPiece> pieces;
  auto other = [&](int32_t e, int32_t v) {
    const int32_t a = edgeTail(mesh, he, e);
    return a == v ? edgeHead(mesh, he, e) : a;
  };
  auto walk = [&](int32_t v, int32_t e) {
    CutPiece p;
    p.vertices.push_back(v);
    while (true) {
      used[e] = 1;
      v = other(e, v);
      if (degree[v] != 2) break;  // a junction or an end: the arc stops
      int32_t next = -1;
      for (int32_t i = start[v]; i < start[v + 1]; ++i)
        if (!used[adj[i]]) next = adj[i];
      if (next < 0) {  // back at the start of a closed loop
        p.closed = true;
        return p;
      }
      p.vertices.push_back(v);
      e = next;
    }
    p.vertices.push_back(v);
    return p;
  };
  for (int32_t v = 0; v < nv; ++v)
    if (degree[v] != 2)
      for (int32_t i = start[v]; i < start[v + 1]; ++i)
        if (!used[adj[i]]) pieces.push_back(walk(v, adj[i]));
  for (int32_t v = 0; v < nv; ++v)
    for (int32_t i = start[v]; i < start[v + 1]; ++i)
      if (!used[adj[i]]) pieces.push_back(walk(v, adj[i]));
  return pieces;
}

}  // namespace toricut

#include "topology/face_orientation.h"

#include <boost/pending/disjoint_sets.hpp>

#include "mesh/halfedges.h"

namespace toricut {

FaceOrientation orientFaces(const Mesh& mesh, const std::vector<char>& keep, const EdgeTable& edges) {
  FaceOrientation out;
  const int32_t nt = static_cast<int32_t>(mesh.numTriangles());

  // 1. Components through every shared edge (also the non-manifold ones).
  std::vector<int32_t> rank(nt), parent(nt);
  boost::disjoint_sets<int32_t*, int32_t*> sets(rank.data(), parent.data());
  for (int32_t t = 0; t < nt; ++t) sets.make_set(t);
  for (int32_t e = 0; e < edges.numEdges(); ++e)
    for (int32_t k = edges.offset[e] + 1; k < edges.offset[e + 1]; ++k)
      sets.union_set(faceOf(edges.halfedges[edges.offset[e]]), faceOf(edges.halfedges[k]));
  out.component.assign(nt, -1);
  std::vector<int32_t> idOfRoot(nt, -1);
  for (int32_t t = 0; t < nt; ++t) {
    if (!keep[t]) continue;
    int32_t& id = idOfRoot[sets.find_set(t)];
    if (id < 0) id = out.numComponents++;
    out.component[t] = id;
  }
  out.conflictFace.assign(out.numComponents, -1);
  out.conflictEdge.assign(out.numComponents, -1);

  for (int32_t e = 0; e < edges.numEdges(); ++e)
    if (edges.degree(e) == 2) {
      const int32_t h0 = edges.halfedges[edges.offset[e]], h1 = edges.halfedges[edges.offset[e] + 1];
      if (tailVertex(mesh, h0) == tailVertex(mesh, h1)) ++out.inconsistentEdges;
    }

  // 2. Orientation BFS over two-face edges only.
  out.flip.assign(nt, 0);
  std::vector<char> visited(nt, 0);
  std::vector<int32_t> queue;
  queue.reserve(nt);
  for (int32_t root = 0; root < nt; ++root) {
    if (!keep[root] || visited[root]) continue;
    visited[root] = 1;
    queue.clear();
    queue.push_back(root);
    for (size_t q = 0; q < queue.size(); ++q) {
      const int32_t f = queue[q];
      for (int i = 0; i < 3; ++i) {
        const int32_t h = 3 * f + i;
        const int32_t e = edges.edgeOf[h];
        if (edges.degree(e) != 2) continue;
        const int32_t a = edges.halfedges[edges.offset[e]], b = edges.halfedges[edges.offset[e] + 1];
        const int32_t g = a == h ? b : a;
        const int32_t u = faceOf(g);
        // Flipping a face reverses all its halfedges, so after the flips the two
        // faces agree iff (same direction) xor flip[f] xor flip[u] is 0.
        const int same = tailVertex(mesh, h) == tailVertex(mesh, g) ? 1 : 0;
        if (!visited[u]) {
          visited[u] = 1;
          out.flip[u] = static_cast<char>(same ^ out.flip[f]);
          queue.push_back(u);
        } else if ((same ^ out.flip[f] ^ out.flip[u]) != 0) {
          const int32_t c = out.component[f];
          if (out.conflictFace[c] < 0) {
            out.conflictFace[c] = u;
            out.conflictEdge[c] = e;
          }
        }
      }
    }
  }
  return out;
}

}  // namespace toricut

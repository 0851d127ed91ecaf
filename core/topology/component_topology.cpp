#include "topology/component_topology.h"

#include <boost/pending/disjoint_sets.hpp>

#include "mesh/halfedges.h"

namespace toricut {

ComponentTopology countComponents(const Mesh& mesh, const EdgeTable& edges, const VertexFans& fans,
                                  const FaceOrientation& orientation) {
  ComponentTopology out;
  out.components.assign(orientation.numComponents, ComponentCounts{});
  const int32_t nt = static_cast<int32_t>(mesh.numTriangles());
  const int32_t nv = fans.numVertices();

  std::vector<int32_t> componentOfVertex(nv, -1);
  for (int32_t t = 0; t < nt; ++t) {
    const int32_t c = orientation.component[t];
    if (c < 0) continue;
    ++out.components[c].numFaces;
    // A fan lies in one face component, so each split vertex is counted once.
    for (int i = 0; i < 3; ++i) componentOfVertex[fans.cornerVertex[3 * t + i]] = c;
  }
  for (int32_t v = 0; v < nv; ++v)
    if (componentOfVertex[v] >= 0) ++out.components[componentOfVertex[v]].numVertices;

  std::vector<int32_t> rank(nv), parent(nv);
  boost::disjoint_sets<int32_t*, int32_t*> sets(rank.data(), parent.data());
  for (int32_t v = 0; v < nv; ++v) sets.make_set(v);
  std::vector<char> onBoundary(nv, 0);
  for (int32_t e = 0; e < edges.numEdges(); ++e) {
    const int32_t h = edges.halfedges[edges.offset[e]];
    ComponentCounts& counts = out.components[orientation.component[faceOf(h)]];
    ++counts.numEdges;
    if (edges.degree(e) > 2) ++counts.nonManifoldEdges;
    if (edges.degree(e) != 1) continue;
    ++counts.boundaryEdges;
    const int32_t a = fans.cornerVertex[h], b = fans.cornerVertex[nextHalfedge(h)];
    onBoundary[a] = onBoundary[b] = 1;
    sets.union_set(a, b);
  }
  out.loopOf.assign(nv, -1);
  std::vector<int32_t> idOfRoot(nv, -1);
  for (int32_t v = 0; v < nv; ++v) {
    if (!onBoundary[v]) continue;
    int32_t& id = idOfRoot[sets.find_set(v)];
    if (id < 0) {
      id = out.numLoops++;
      ++out.components[componentOfVertex[v]].boundaryLoops;
    }
    out.loopOf[v] = id;
  }
  return out;
}

}  // namespace toricut

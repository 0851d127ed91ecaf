#include "mesh/halfedges.h"

#include <algorithm>
#include <string>

namespace toricut {

Status buildHalfedges(const Mesh& mesh, Halfedges& out) {
  const int32_t nh = static_cast<int32_t>(mesh.triangles.size());
  const int32_t nv = static_cast<int32_t>(mesh.numVertices());
  out.twin.assign(nh, -1);
  out.edge.assign(nh, -1);
  out.edgeHalfedge.clear();
  out.vertexHalfedge.assign(nv, -1);

  // Sort halfedges by their undirected key; equal keys are the same edge.
  struct Key { int32_t lo, hi, h; };
  std::vector<Key> keys(nh);
  for (int32_t h = 0; h < nh; ++h) {
    const int32_t a = tailVertex(mesh, h), b = headVertex(mesh, h);
    keys[h] = {std::min(a, b), std::max(a, b), h};
  }
  std::sort(keys.begin(), keys.end(), [](const Key& x, const Key& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.h < y.h;
  });
  for (int32_t i = 0; i < nh;) {
    int32_t j = i + 1;
    while (j < nh && keys[j].lo == keys[i].lo && keys[j].hi == keys[i].hi) ++j;
    const std::string where = "edge (" + std::to_string(keys[i].lo) + ", " + std::to_string(keys[i].hi) + ")";
    if (j - i > 2)
      return fail(Code::NonManifoldEdge, where + " is shared by " + std::to_string(j - i) + " faces (first faces " +
                                             std::to_string(faceOf(keys[i].h)) + ", " +
                                             std::to_string(faceOf(keys[i + 1].h)) + ", " +
                                             std::to_string(faceOf(keys[i + 2].h)) + ")");
    const int32_t e = static_cast<int32_t>(out.edgeHalfedge.size());
    out.edgeHalfedge.push_back(keys[i].h);
    out.edge[keys[i].h] = e;
    if (j - i == 2) {
      const int32_t h0 = keys[i].h, h1 = keys[i + 1].h;
      if (tailVertex(mesh, h0) == tailVertex(mesh, h1))
        return fail(Code::NonOrientable, where + " is traversed in the same direction by faces " +
                                             std::to_string(faceOf(h0)) + " and " + std::to_string(faceOf(h1)) +
                                             " (inconsistent orientation)");
      out.twin[h0] = h1;
      out.twin[h1] = h0;
      out.edge[h1] = e;
    }
    i = j;
  }
  for (int32_t h = 0; h < nh; ++h) {
    const int32_t v = tailVertex(mesh, h);
    if (out.vertexHalfedge[v] < 0) out.vertexHalfedge[v] = h;
  }
  // On boundary vertices start the rotation at the boundary halfedge whose
  // clockwise walk covers the whole fan: the outgoing halfedge h whose
  // predecessor's twin is missing... walking h -> twin(prev(h)) stops when
  // prev(h) has no twin, so start where the incoming side is open: the outgoing
  // boundary halfedge (twin(h) < 0) is the first in clockwise order.
  for (int32_t h = 0; h < nh; ++h)
    if (out.twin[h] < 0) out.vertexHalfedge[tailVertex(mesh, h)] = h;
  return Status::success();
}

}  // namespace toricut

#include "topology/repairs.h"

#include <algorithm>

namespace toricut {

std::vector<ComponentRepairs> countComponentRepairs(const Mesh& welded, const FaceFilter& filter,
                                                    const VertexFans& fans, const FaceOrientation& orientation,
                                                    int32_t& detached) {
  detached = 0;
  std::vector<ComponentRepairs> out(std::max(0, orientation.numComponents));
  const int32_t nt = static_cast<int32_t>(welded.numTriangles());
  const int32_t nv = static_cast<int32_t>(welded.numVertices());
  // Smallest component among the kept faces at each welded vertex; and, per
  // split vertex, its component (a split vertex lies in exactly one fan).
  std::vector<int32_t> vertexComponent(nv, -1);
  std::vector<int32_t> splitComponent(fans.numVertices(), -1);
  for (int32_t t = 0; t < nt; ++t) {
    if (!filter.keep[t]) continue;
    const int32_t c = orientation.component[t];
    for (int k = 0; k < 3; ++k) {
      int32_t& vc = vertexComponent[welded.corner(t, k)];
      if (vc < 0 || c < vc) vc = c;
      splitComponent[fans.cornerVertex[3 * size_t(t) + k]] = c;
    }
  }
  std::vector<int32_t> copies(nv, 0);
  for (int32_t s = 0; s < fans.numVertices(); ++s) ++copies[fans.origin[s]];
  for (int32_t s = 0; s < fans.numVertices(); ++s)
    if (copies[fans.origin[s]] > 1 && splitComponent[s] >= 0) ++out[splitComponent[s]].splitVertices;
  for (int32_t t = 0; t < nt; ++t) {
    const FaceDrop why = filter.drop[t];
    if (why == FaceDrop::Kept || why == FaceDrop::Invalid) continue;
    int32_t c = -1;
    for (int k = 0; k < 3; ++k) {
      const int32_t vc = vertexComponent[welded.corner(t, k)];
      if (vc >= 0 && (c < 0 || vc < c)) c = vc;
    }
    if (c < 0) {
      ++detached;
      continue;
    }
    if (why == FaceDrop::Degenerate) ++out[c].degenerateFaces;
    else if (why == FaceDrop::Duplicate) ++out[c].duplicateFaces;
    else ++out[c].twoSidedFaces;
  }
  return out;
}

}  // namespace toricut

#include "mesh/halfedges.h"

#include <algorithm>
#include <string>

namespace toricut {

std::vector<HalfedgeKey> sortedHalfedgeKeys(const Mesh& mesh, const std::vector<char>* keep) {
  const int32_t nh = static_cast<int32_t>(mesh.triangles.size());
  auto kept = [&](int32_t h) { return !keep || (*keep)[faceOf(h)]; };
  int32_t maxLo = -1;
  for (int32_t h = 0; h < nh; ++h)
    if (kept(h)) maxLo = std::max(maxLo, std::min(tailVertex(mesh, h), headVertex(mesh, h)));
  std::vector<int32_t> start(static_cast<size_t>(maxLo) + 2, 0);
  for (int32_t h = 0; h < nh; ++h)
    if (kept(h)) ++start[std::min(tailVertex(mesh, h), headVertex(mesh, h)) + 1];
  for (size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
  std::vector<HalfedgeKey> keys(start.back());
  {
    std::vector<int32_t> fill(start.begin(), start.end() - 1);
    for (int32_t h = 0; h < nh; ++h) {
      if (!kept(h)) continue;
      const int32_t a = tailVertex(mesh, h), b = headVertex(mesh, h);
      keys[fill[std::min(a, b)]++] = {std::min(a, b), std::max(a, b), h};
    }
  }
  // Within one lo the keys are in h order: a stable sort by hi finishes.
  for (size_t v = 0; v + 1 < start.size(); ++v) {
    HalfedgeKey* first = keys.data() + start[v];
    HalfedgeKey* last = keys.data() + start[v + 1];
    if (last - first <= 16) {
      for (HalfedgeKey* i = first + 1; i < last; ++i)
        for (HalfedgeKey* j = i; j > first && j[-1].hi > j[0].hi; --j) std::swap(j[-1], j[0]);
    } else {
      std::stable_sort(first, last, [](const HalfedgeKey& x, const HalfedgeKey& y) { return x.hi < y.hi; });
    }
  }
  return keys;
}

Status buildHalfedges(const Mesh& mesh, Halfedges& out) {
  const int32_t nh = static_cast<int32_t>(mesh.triangles.size());
  const int32_t nv = static_cast<int32_t>(mesh.numVertices());
  out.twin.assign(nh, -1);
  out.edge.assign(nh, -1);
  out.edgeHalfedge.clear();
  out.vertexHalfedge.assign(nv, -1);

  // Halfedges by their undirected key; equal keys are the same edge.
  const std::vector<HalfedgeKey> keys = sortedHalfedgeKeys(mesh);
  auto where = [&](int32_t i) {
    return "edge (" + std::to_string(keys[i].lo) + ", " + std::to_string(keys[i].hi) + ")";
  };
  out.edgeHalfedge.reserve(nh / 2 + nh / 8);  // E = 3F/2 on a closed surface, a little more with boundaries
  for (int32_t i = 0; i < nh;) {
    int32_t j = i + 1;
    while (j < nh && keys[j].lo == keys[i].lo && keys[j].hi == keys[i].hi) ++j;
    if (j - i > 2)
      return fail(Code::NonManifoldEdge, where(i) + " is shared by " + std::to_string(j - i) + " faces (first faces " +
                                             std::to_string(faceOf(keys[i].h)) + ", " +
                                             std::to_string(faceOf(keys[i + 1].h)) + ", " +
                                             std::to_string(faceOf(keys[i + 2].h)) + ")");
    const int32_t e = static_cast<int32_t>(out.edgeHalfedge.size());
    out.edgeHalfedge.push_back(keys[i].h);
    out.edge[keys[i].h] = e;
    if (j - i == 2) {
      const int32_t h0 = keys[i].h, h1 = keys[i + 1].h;
      if (tailVertex(mesh, h0) == tailVertex(mesh, h1))
        return fail(Code::NonOrientable, where(i) + " is traversed in the same direction by faces " +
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

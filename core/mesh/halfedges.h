// Triangle halfedge connectivity (manifold's layout): halfedge 3t+i runs from
// corner i to corner (i+1)%3 of triangle t, so next/prev/face are arithmetic and
// only the twin is stored. Requires an edge-manifold, consistently oriented mesh.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/status.h"

namespace toricut {

struct Halfedges {
  std::vector<int32_t> twin;            // per halfedge; -1 on a boundary halfedge
  std::vector<int32_t> edge;            // per halfedge: undirected edge id
  std::vector<int32_t> edgeHalfedge;    // per edge: its halfedge with the smaller index
  std::vector<int32_t> vertexHalfedge;  // per vertex: one outgoing halfedge (a boundary one if any), -1 if unused

  int32_t numHalfedges() const { return static_cast<int32_t>(twin.size()); }
  int32_t numEdges() const { return static_cast<int32_t>(edgeHalfedge.size()); }
};

inline int32_t faceOf(int32_t h) { return h / 3; }
inline int32_t nextHalfedge(int32_t h) { return h % 3 == 2 ? h - 2 : h + 1; }
inline int32_t prevHalfedge(int32_t h) { return h % 3 == 0 ? h + 2 : h - 1; }
inline int32_t tailVertex(const Mesh& m, int32_t h) { return m.triangles[h]; }
inline int32_t headVertex(const Mesh& m, int32_t h) { return m.triangles[nextHalfedge(h)]; }

// A halfedge by its undirected edge: lo = min, hi = max of its two vertices.
struct HalfedgeKey {
  int32_t lo, hi, h;
};

// The halfedges of the faces with keep(face) (every face when `keep` is null),
// in order of (lo, hi), ties by h: equal keys are the same edge. A counting
// sort by lo (the halfedges in h order), then each lo's few keys by (hi, h):
// the order std::sort by (lo, hi, h) gives, in O(halfedges) (docs/benchmark.md,
// "Second round, outside the seeds").
std::vector<HalfedgeKey> sortedHalfedgeKeys(const Mesh& mesh, const std::vector<char>* keep = nullptr);

// Builds twins and edge ids. Fails with NonManifoldEdge when an edge has more
// than two faces, or NonOrientable when two faces traverse an edge the same way
// (the message names the edge's vertices and the faces).
Status buildHalfedges(const Mesh& mesh, Halfedges& out);

// Edge endpoints (a, b) of undirected edge e, a = tail of its stored halfedge.
inline int32_t edgeTail(const Mesh& m, const Halfedges& he, int32_t e) { return tailVertex(m, he.edgeHalfedge[e]); }
inline int32_t edgeHead(const Mesh& m, const Halfedges& he, int32_t e) { return headVertex(m, he.edgeHalfedge[e]); }

// Outgoing halfedges of a vertex in rotation order (clockwise around the
// outward normal: h -> twin(prev(h))). Starts at vertexHalfedge, so on a
// boundary vertex the walk covers the whole fan.
template <class F>
void forEachOutgoing(const Halfedges& he, int32_t v, F&& f) {
  const int32_t start = he.vertexHalfedge[v];
  if (start < 0) return;
  int32_t h = start;
  do {
    f(h);
    const int32_t t = he.twin[prevHalfedge(h)];
    if (t < 0) break;
    h = t;
  } while (h != start);
}

}  // namespace toricut

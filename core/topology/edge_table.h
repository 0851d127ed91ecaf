// Undirected edge table of a triangle mesh that may be non-manifold: every
// undirected edge with all the halfedges (3t+i) that run along it, in either
// direction. The tolerant base of both prepare() and diagnose(): it never
// fails, it only counts.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace toricut {

struct EdgeTable {
  std::vector<int32_t> lo, hi;     // per edge: endpoint vertices, lo < hi; edges sorted by (lo, hi)
  std::vector<int32_t> offset;     // per edge e: its halfedges are halfedges[offset[e] .. offset[e+1])
  std::vector<int32_t> halfedges;  // grouped by edge, ascending within an edge
  std::vector<int32_t> edgeOf;     // per halfedge 3t+i: its edge, -1 for faces left out

  int32_t numEdges() const { return static_cast<int32_t>(lo.size()); }
  int32_t degree(int32_t e) const { return offset[e + 1] - offset[e]; }  // faces on the edge
};

// Builds the table over the faces with keep[t] != 0 (keep.size() == numTriangles).
// Faces must not repeat a vertex (drop them first, see face_filter.h).
EdgeTable buildEdgeTable(const Mesh& mesh, const std::vector<char>& keep);

}  // namespace toricut

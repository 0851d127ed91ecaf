// O-0 of the certificate (docs/algorithm.md §7.1): the oracle's own
// re-derivation of the input's combinatorics from the triangles alone — exact
// weld by position, dropped faces, its own edge table, consistent orientation
// and face components. Shares no code with the decomposition stages on purpose.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace toricut {
namespace oracle {

struct OracleMesh {
  int32_t numVertices = 0;                    // welded
  std::vector<int32_t> weld;                  // input vertex -> welded vertex
  std::vector<int32_t> inputFace;             // kept face -> input triangle index
  std::vector<std::array<int32_t, 3>> faces;  // kept faces, welded ids, consistently oriented
  // Halfedge 3f+i runs faces[f][i] -> faces[f][(i+1)%3].
  std::vector<int32_t> twin;    // per halfedge: the opposite halfedge, -1 on the mesh boundary
  std::vector<int32_t> edgeOf;  // per halfedge: undirected edge id
  int32_t numEdges = 0;
  std::vector<int32_t> edgeHi;        // per edge: larger endpoint (edges sorted by (lo, hi))
  std::vector<int32_t> edgeStart;     // per welded vertex lo: first edge with that lo (size numVertices + 1)
  std::vector<int32_t> edgeHalfedge;  // per edge: one of its halfedges
  std::vector<int32_t> componentOf;   // per kept face
  int32_t numComponents = 0;

  int32_t numFaces() const { return static_cast<int32_t>(faces.size()); }
  int32_t tail(int32_t h) const { return faces[h / 3][h % 3]; }
  int32_t head(int32_t h) const { return faces[h / 3][(h % 3 + 1) % 3]; }
  // Undirected edge between welded vertices a and b, or -1.
  int32_t findEdge(int32_t a, int32_t b) const;
};

// Builds the oracle mesh. Faces labelled -2 are dropped; a face that is
// degenerate after welding must be labelled -2, and a -2 face must be
// degenerate or duplicate a kept face. Appends a failure for every defect
// found; returns false when the topology cannot be derived at all
// (non-manifold edge, non-orientable surface, bad vertex index).
bool buildOracleMesh(const Mesh& mesh, const std::vector<int32_t>& labels, OracleMesh& out,
                     std::vector<std::string>& failures);

}  // namespace oracle
}  // namespace toricut

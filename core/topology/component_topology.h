// docs/algorithm.md §1.6: per component V, E, F (V counted after bow-tie
// splitting), boundary loops, Euler characteristic and genus
// g = (2 − χ − b) / 2. Boundary loops are the connected pieces of the graph of
// boundary edges (edges with one face) on the split vertices; on an
// edge-manifold mesh each piece is one closed loop, and counting them this way
// needs no orientation, so it also works for the diagnosis of non-orientable
// input.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "topology/edge_table.h"
#include "topology/face_orientation.h"
#include "topology/vertex_fans.h"

namespace toricut {

struct ComponentCounts {
  int32_t numVertices = 0, numEdges = 0, numFaces = 0;
  int32_t boundaryEdges = 0, boundaryLoops = 0;
  int32_t nonManifoldEdges = 0;  // edges with more than two faces

  // Signed arithmetic throughout: χ is negative for genus ≥ 2.
  int64_t euler() const { return int64_t(numVertices) - numEdges + numFaces; }
  // 2g; odd or negative only for a non-surface (non-manifold) component.
  int64_t twiceGenus() const { return 2 - euler() - boundaryLoops; }
};

struct ComponentTopology {
  std::vector<ComponentCounts> components;  // indexed like FaceOrientation::component
  std::vector<int32_t> loopOf;              // per split vertex: boundary loop id, -1 if not on the boundary
  int32_t numLoops = 0;                     // loops numbered by their smallest split vertex
};

ComponentTopology countComponents(const Mesh& mesh, const EdgeTable& edges, const VertexFans& fans,
                                  const FaceOrientation& orientation);

}  // namespace toricut

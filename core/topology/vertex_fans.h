// docs/algorithm.md §1.3 (vertex manifoldness): around every vertex, group its
// faces into fans -- faces connected through edges incident to the vertex --
// and give each fan its own vertex copy. After this every vertex link of an
// edge-manifold mesh is one cycle (interior vertex) or one path (boundary
// vertex). An edge shared by more than two faces joins all of its faces' fans
// (the report only counts).
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "topology/edge_table.h"

namespace toricut {

struct VertexFans {
  std::vector<int32_t> cornerVertex;  // per corner 3t+i of a kept face: its split vertex; -1 otherwise
  std::vector<int32_t> origin;        // per split vertex: the welded vertex it copies
  std::vector<int32_t> multiFan;      // welded vertices with more than one fan, ascending
  int32_t extraCopies = 0;            // split vertices minus referenced welded vertices

  int32_t numVertices() const { return static_cast<int32_t>(origin.size()); }
};

// Split vertices are numbered by welded vertex, then by each fan's smallest
// corner index, so the numbering is deterministic and unreferenced vertices vanish.
VertexFans splitVertexFans(const Mesh& mesh, const std::vector<char>& keep, const EdgeTable& edges);

}  // namespace toricut

// The cut graph of a labelling: edges whose two faces carry different part
// labels, split into pieces (closed loops, or arcs between junction vertices
// where cuts touch). docs/algorithm.md §6.7.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/halfedges.h"
#include "mesh/mesh.h"

namespace toricut {

struct CutPiece {
  std::vector<int32_t> vertices;
  bool closed = false;
};

// `labels` per face of `mesh`; faces with label < 0 are not parts (no cut around them).
std::vector<CutPiece> cutPieces(const Mesh& mesh, const Halfedges& he, const std::vector<int32_t>& labels);

}  // namespace toricut

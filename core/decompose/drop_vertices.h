// Refined vertices that nothing needs, taken out inside each input triangle
// (docs/algorithm.md §6.6, last step). After the refinement is taken back
// level by level, an input triangle that a border crosses keeps every vertex
// its refinement made, and so do its neighbours along the shared edges. Only
// the vertices on a border or on a loop the result reports are needed: every
// other one is dropped, and each part's share of the input triangle (a disk)
// is triangulated again from the vertices left on its rim, without new ones.
// The parts' face sets keep their topology; the caller certifies the result.
#pragma once

#include <cstdint>
#include <vector>

#include "decompose/decompose.h"

namespace toricut {

// What was dropped: per vertex of the mesh before, its id after (-1:
// dropped), and per input triangle triangulated again, the vertices left on
// its rim (ids after, in its orientation; empty for the others).
struct DroppedVertices {
  size_t count = 0;
  std::vector<int32_t> id;
  std::vector<std::vector<int32_t>> rim;
};

// `inputTriangles`, `inputVertices`: the mesh r was refined from, whose
// vertices are r.mesh's first ones; `ancestor[f]`: the input triangle r's
// triangle f lies in (r's triangles ordered by it); `pinned`: per vertex of
// r.mesh, whether it must stay (and r's loops' edges between two pinned
// vertices with it). r's mesh, labels, seedOf and inputTriangle are
// replaced (unchanged when nothing is dropped); its loops are left to the
// caller, to renumber or carry (coarsen_result.cpp).
DroppedVertices dropUnneededVertices(const std::vector<int32_t>& inputTriangles, int32_t inputVertices,
                                     const std::vector<int32_t>& ancestor, const std::vector<uint8_t>& pinned,
                                     DecomposeResult& r);

}  // namespace toricut

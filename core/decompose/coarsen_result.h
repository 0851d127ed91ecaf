// Refinement taken back where the borders do not need it (docs/algorithm.md
// §6.6): the seeds needed room, the cuts between them do not. Every input
// triangle whose pieces all went to one part is given back whole, its edges
// split only where a neighbour stays split (the polygon of its corners and
// those points, triangulated without new vertices); input triangles a border
// or a loop passes through keep only the refined vertices on it
// (decompose/drop_vertices.h). The result is certified again
// (decompose/recertify.h) and taken only if the certificate accepts it.
#pragma once

#include <cstdint>
#include <vector>

#include "decompose/decompose.h"

namespace toricut {

// One mesh of the refinement, from the input (level 0) on: its triangles and
// vertex count (its vertices are the first ones of every finer level), per
// triangle its input triangle, and per triangle of the next finer level the
// triangle of this one it lies in.
struct CoarserLevel {
  std::vector<int32_t> triangles;
  int32_t vertices = 0;
  std::vector<int32_t> origin, parent;
};

// `levels`: the meshes decompose() refined, coarsest first; `r`: its certified
// result on the finest. Taken back level by level, finest first. Leaves r as it
// is (with a warning) when the coarser result is not certified; adds the time
// spent to r.timings.decomp and r.timings.verify.
void coarsenDecomposition(const std::vector<CoarserLevel>& levels, DecomposeResult& r);

}  // namespace toricut

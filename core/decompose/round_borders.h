// Borders rounded onto the edges of a coarser level when the refinement is
// taken back (docs/algorithm.md §6.6, move 1): a triangle of the level whose
// pieces went to several parts goes whole to one of them, where the seed
// lemma (§6.0) shows every part stays a torus. The lemma needs one face set of
// genus >= 1 inside each part (a "witness"), not the seeds themselves; the
// witnesses are as thin as a genus count allows, and only the parts'
// connectivity is checked after the change.
#pragma once

#include <cstdint>
#include <vector>

#include "decompose/decompose.h"

namespace toricut {

// One triangle of a coarser level in a refined result: its pieces, the
// refined triangles [first, end), and whether they all went to one part.
struct LevelPieces {
  int32_t first = 0, end = 0;
  bool uniform = true;
};

// r's labels rounded: changes r.labels and pieces[t].uniform where a triangle
// goes whole to one part, and sets r.seedOf to the witnesses for the next
// level. r.seedOf on entry: per triangle of r.mesh, the part whose seed (or
// witness, from the finer level) holds it; nothing happens without it. On the
// `last` level (the input's triangles) a triangle the witnesses keep shared
// still goes whole to one part where a count of the parts' topology allows it.
void roundBorders(DecomposeResult& r, std::vector<LevelPieces>& pieces, bool last);

}  // namespace toricut

// docs/algorithm.md §1.2: which input triangles survive into the topology. A
// triangle with a repeated vertex (after welding) is dropped; the second copy
// of a triangle with the same vertices and the same orientation is dropped; a
// pair with the same vertices and opposite orientation (a two-sided sheet: a
// 2-face pillow, or a wall glued onto a surface, common in CAD exports --
// docs/robustness.md) is dropped as a pair and recorded; prepare() then accepts
// what remains if it is a manifold and refuses it, naming the pair, if not.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "mesh/mesh.h"

namespace toricut {

enum class FaceDrop : uint8_t { Kept, Invalid, Degenerate, Duplicate, TwoSided };

struct FaceFilter {
  std::vector<char> keep;      // per input triangle
  std::vector<FaceDrop> drop;  // per input triangle: why it was dropped (Kept if not)
  int32_t invalid = 0;         // faces with a vertex index outside [0, numVertices) (dropped)
  int32_t firstInvalid = -1;
  int32_t degenerate = 0;  // repeated vertex (dropped)
  int32_t duplicate = 0;   // same vertices, same orientation as an earlier face (dropped)
  std::vector<std::pair<int32_t, int32_t>> oppositePairs;  // (earlier face, later face), ascending; both dropped
};

FaceFilter filterFaces(const Mesh& mesh);

}  // namespace toricut

// Spec §1.2: which input triangles survive into the topology. A triangle with a
// repeated vertex (after welding) is dropped; the second copy of a triangle with
// the same vertices and the same orientation is dropped; a pair with the same
// vertices and opposite orientation is kept but recorded (it is a 2-face pillow
// or a non-manifold edge, which prepare() rejects).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "mesh/mesh.h"

namespace toricut {

struct FaceFilter {
  std::vector<char> keep;       // per input triangle
  int32_t invalid = 0;          // faces with a vertex index outside [0, numVertices) (dropped)
  int32_t firstInvalid = -1;
  int32_t degenerate = 0;       // repeated vertex (dropped)
  int32_t duplicate = 0;        // same vertices, same orientation as an earlier face (dropped)
  std::vector<std::pair<int32_t, int32_t>> oppositePairs;  // (earlier face, later face), ascending
};

FaceFilter filterFaces(const Mesh& mesh);

}  // namespace toricut

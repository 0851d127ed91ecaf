// One component of the prepared mesh as a closed surface of its own: faces
// and vertices compacted, boundary loops coned (docs/algorithm.md §1.6), with
// maps back to the prepared mesh.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/halfedges.h"
#include "mesh/mesh.h"
#include "topology/prepare.h"

namespace toricut {

struct Surface {
  Mesh mesh;
  Halfedges he;
  std::vector<uint8_t> isVirtual;     // per vertex: cone apex
  std::vector<int32_t> vertexOrigin;  // per vertex: prepared vertex, -1 for an apex
  std::vector<int32_t> faceOrigin;    // per face: prepared face, -1 for a cone face
  int32_t realFaces = 0;              // faces [0, realFaces) are real, the rest cone faces
  int32_t boundaryLoops = 0;
};

Status buildSurface(const PreparedMesh& prepared, int32_t component, Surface& out);

}  // namespace toricut

// Filling boundary loops with cones (docs/algorithm.md §1.6): one virtual apex
// per loop at the centroid of its vertices, joined to every boundary edge.
// Topology below then runs on a closed surface with the same genus, and inside
// and outside are defined for the handle/tunnel classification.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/halfedges.h"
#include "mesh/mesh.h"
#include "mesh/status.h"

namespace toricut {

// Appends the apexes (marked 1 in isVirtual, which grows with the mesh) and
// the cone faces, then rebuilds `he`. Fails with NonManifoldVertex when a
// vertex has two boundary fans (a pinch: no single loop through it).
Status coneBoundaries(Mesh& mesh, Halfedges& he, std::vector<uint8_t>& isVirtual, int32_t* loopsFilled = nullptr);

}  // namespace toricut

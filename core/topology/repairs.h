// What preparation repaired, per component (docs/info-schema.md and
// docs/decompose-schema.md, "repaired"): the faces dropped next to it and the
// vertices split off bow-ties in it. One function for prepare() and the
// diagnosis report, so `info` and `decompose` report the same repairs.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "topology/face_filter.h"
#include "topology/face_orientation.h"
#include "topology/vertex_fans.h"

namespace toricut {

struct ComponentRepairs {
  int32_t degenerateFaces = 0;  // dropped faces that repeat a vertex
  int32_t duplicateFaces = 0;   // dropped second copies (same vertices, same orientation)
  int32_t twoSidedFaces = 0;    // dropped faces of two-sided pairs (same vertices, opposite orientation)
  int32_t splitVertices = 0;    // its vertices that are copies of a bow-tie (several-fan) welded vertex
};

// A dropped face belongs to the component with the smallest id among the
// components of the kept faces that share one of its vertices; a dropped face
// that shares no vertex with a kept face is counted in `detached` instead.
// Invalid faces (index out of range) are not counted here.
std::vector<ComponentRepairs> countComponentRepairs(const Mesh& welded, const FaceFilter& filter,
                                                    const VertexFans& fans, const FaceOrientation& orientation,
                                                    int32_t& detached);

}  // namespace toricut

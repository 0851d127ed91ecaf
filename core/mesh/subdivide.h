// Uniform 1->4 midpoint subdivision: the paper's "subdivide the mesh" when a
// min-cut stalls (Algorithm 2, §5.2), and the generators' resolution knob.
#pragma once

#include "mesh/mesh.h"

namespace toricut {

// Every triangle t = (a, b, c) becomes 4t..4t+3 = (a, ab, ca), (ab, b, bc),
// (ca, bc, c), (ab, bc, ca); the input vertices keep their ids and each edge's
// midpoint is appended, edges in (lower id, higher id) order (the zero-length
// edge a-a of a face that repeats vertex a has a as its midpoint, so such a
// face's four children repeat a vertex too). Positions are
// linear (the geometry is unchanged). A midpoint whose position would equal,
// bit for bit, that of another vertex (two edges with the same midpoint on a
// self-touching surface, or rounding) is slid along its own edge until it is
// unique, so the refined mesh survives an exact weld with the same topology.
Mesh subdivide(const Mesh& mesh);

}  // namespace toricut

// Midpoint subdivision: the paper's "subdivide the mesh" when a min-cut stalls
// (Algorithm 2, §5.2), made local (red-green refinement, Bank, Sherman &
// Weiser 1983), and uniform as the generators' resolution knob.
#pragma once

#include <cstdint>
#include <vector>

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

// Local refinement: every triangle with red[t] != 0 is split 1->4 as above;
// the closure keeps the mesh conforming: a triangle with two or three split
// edges is split 1->4 too (repeated until none is left), one with a single
// split edge is bisected from that edge's midpoint to the opposite corner
// (green). Children keep their parent's orientation and follow each other in
// parent order; parent[t'] is the input triangle that child t' lies in. With
// every triangle red this is subdivide(), same vertices and triangles.
struct RefinedMesh {
  Mesh mesh;
  std::vector<int32_t> parent;  // per triangle of mesh
  int32_t red = 0, green = 0;   // triangles split 1->4 (closure included) and bisected
};
RefinedMesh refineLocally(const Mesh& mesh, const std::vector<uint8_t>& red);

}  // namespace toricut

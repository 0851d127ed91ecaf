// The terminal system (docs/algorithm.md §5): up to g pairwise
// disjoint (hop distance >= 3), Z2-independent, tunnel-like cycles. The paper
// (§5.1) takes the faces around each tunnel as terminals, but tree-cotree
// tunnels share vertices, which makes the max-flow infinite; disjointness plus
// independence is what lets each terminal become the core of its own one-holed
// torus seed (docs/algorithm.md §5.1, §6.1). Pure tunnels are preferred (the
// torus is then "the region around one hole"), then cycles whose linking column
// raises the rank (tunnel-like), extracted batch by batch from the complement
// of the chosen ones.
#pragma once

#include <cstdint>
#include <vector>

#include "cycles/fundamental_cycles.h"
#include "mesh/status.h"

namespace toricut {

struct TerminalStats {
  int fromBasis = 0;  // taken from Algorithm 1's basis
  int extracted = 0;  // found in the complement of the chosen ones
  int batches = 0;
  int pureTunnels = 0;
  int separation = 0;  // hops kept between terminal loops (3, or 2 on coarse meshes)
};

// Fails (SplitFailed) when no admissible candidate exists: the mesh is too
// coarse around some handle; the caller refines and retries.
Status selectTerminals(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& virtualVertex,
                       const Curvature& curvature, const HomologyCoords& coords, const FundamentalCycles& basis,
                       const SurfaceIndex& index, int32_t genus, std::vector<Cycle>& terminals, TerminalStats& stats);

}  // namespace toricut

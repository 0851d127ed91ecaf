// Distances to the two nearest seed loops, for the distance term of eq. (1)
// (docs/algorithm.md §6.4; paper §5.4, "Symmetry", Fig. 11: splitting cycles
// "almost equidistant between" the tunnels). The term needs to know where
// "midway" is, which the distance to the nearest loop alone does not say: its
// maximum over the mesh sits wherever the mesh is farthest from every tunnel,
// usually far from any border. With d1 <= d2 the distances to the nearest and
// to the nearest *other* seed loop, r = d1 / d2 is 1 exactly on the bisector
// between two seeds and 0 on a loop, whatever the mesh size or the spacing of
// the tunnels.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/halfedges.h"
#include "mesh/mesh.h"

namespace toricut {

struct LoopDistances {
  std::vector<double> d1, d2;    // per vertex; +inf where unreachable (and for virtual vertices)
  std::vector<int32_t> nearest;  // per vertex: index of the nearest loop, -1 unreachable
};

// Edge-graph Dijkstra (edge lengths) from every loop at once, each vertex
// settled at most twice, by two different loops. Virtual vertices (cone
// apexes, docs/algorithm.md §1.6) are not passed through. Deterministic: ties
// are broken by (distance, vertex, loop).
LoopDistances twoNearestLoopDistances(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& isVirtual,
                                      const std::vector<std::vector<int32_t>>& loops);

}  // namespace toricut

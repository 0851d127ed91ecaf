// docs/algorithm.md §1.4–1.5: connected components by face adjacency, and a
// consistent orientation found by breadth-first search over faces. Across an
// edge with exactly two faces the faces must traverse it in opposite
// directions; an unvisited neighbour is flipped to agree, a visited one that
// disagrees proves the component non-orientable (Möbius strip, Klein bottle).
// Edges with more than two faces join components but carry no orientation
// constraint.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "topology/edge_table.h"

namespace toricut {

struct FaceOrientation {
  std::vector<int32_t> component;  // per face: component id, numbered by smallest face index; -1 if not kept
  int32_t numComponents = 0;
  std::vector<char> flip;             // per face: 1 = reverse it to agree with its BFS root
  int32_t inconsistentEdges = 0;      // two-face edges that both input faces traverse the same way
  std::vector<int32_t> conflictFace;  // per component: face where orientation fails, -1 if orientable
  std::vector<int32_t> conflictEdge;  // per component: the edge (EdgeTable id) of that conflict, -1 if none
};

// Deterministic: BFS roots are taken in face order, neighbours in corner order.
FaceOrientation orientFaces(const Mesh& mesh, const std::vector<char>& keep, const EdgeTable& edges);

}  // namespace toricut

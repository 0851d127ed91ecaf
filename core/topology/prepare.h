// Input preparation (spec §1): from a welded triangle mesh to an oriented,
// manifold surface split into components, with the genus of each.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/status.h"

namespace toricut {

struct ComponentInfo {
  int32_t numVertices = 0, numEdges = 0, numFaces = 0;
  int32_t boundaryLoops = 0;
  int32_t euler = 0;   // V - E + F
  int32_t genus = 0;   // (2 - euler - boundaryLoops) / 2
};

struct PreparedMesh {
  // Welded, combinatorially degenerate and duplicate faces dropped, bow-tie
  // vertices split (one copy per fan), every component oriented consistently
  // and outward (positive signed volume once its boundary loops are coned).
  Mesh mesh;
  std::vector<int32_t> inputTriangle;  // per prepared triangle: its index in the input triangle order
  std::vector<int32_t> vertexOrigin;   // per prepared vertex: the welded vertex it came from
  std::vector<int32_t> componentOf;    // per prepared triangle: component id (ordered by smallest input triangle)
  std::vector<ComponentInfo> components;
  int32_t droppedDegenerate = 0;  // faces with a repeated vertex
  int32_t droppedDuplicate = 0;   // second copy of a face with the same vertices and orientation
  int32_t splitVertices = 0;      // extra vertex copies made at bow-ties
  int32_t flippedFaces = 0;       // faces re-oriented to make orientation consistent and outward
};

// Fails with NonManifoldEdge (more than two faces on an edge, or two faces with the
// same vertices and opposite orientation) or NonOrientable, naming the edge / faces.
Status prepare(const Mesh& welded, PreparedMesh& out);

}  // namespace toricut

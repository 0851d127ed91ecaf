// Input preparation (docs/algorithm.md §1): from a welded triangle mesh to an
// oriented, manifold surface split into components, with the genus of each.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/status.h"
#include "topology/repairs.h"

namespace toricut {

struct ComponentInfo {
  int32_t numVertices = 0, numEdges = 0, numFaces = 0;
  int32_t boundaryLoops = 0;
  int32_t euler = 0;          // V - E + F
  int32_t genus = 0;          // (2 - euler - boundaryLoops) / 2
  ComponentRepairs repaired;  // what was dropped next to it / split in it (topology/repairs.h)
};

struct PreparedMesh {
  // Welded, combinatorially degenerate and duplicate faces and two-sided face
  // pairs (same vertices, opposite orientation) dropped, bow-tie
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
  int32_t droppedTwoSided = 0;    // faces of two-sided pairs (two per pair)
  std::pair<int32_t, int32_t> firstTwoSidedPair{-1, -1};  // input triangle ids of the first pair
  int32_t droppedDetached = 0;        // dropped faces sharing no vertex with a kept face (in no component)
  std::vector<std::string> warnings;  // one line per kind of repair, in words (docs/robustness.md)
};

// Fails with IndexOutOfRange, EmptyInput (no face left after dropping),
// NonManifoldEdge (more than two faces on an edge once the two-sided pairs are
// dropped; the message names the edge's faces and the first dropped pair) or
// NonOrientable, naming the edge / faces.
Status prepare(const Mesh& welded, PreparedMesh& out);

// The one decision "can this be decomposed" (docs/robustness.md), used by
// `info` (topology/report.h) and by decompose() on the input and on every
// refined mesh: prepare(), then GenusZero when no component has genus >= 1.
// Genus-0 components of a mesh with genus >= 1 are kept (decompose labels them -1).
Status prepareForDecomposition(const Mesh& welded, PreparedMesh& out);

// Frees the arrays of `p` (its mesh and per-triangle and per-vertex maps) and
// keeps its report (counts, components, warnings): for callers that only print
// a preparation while decompose() makes its own (its memory is not held twice).
void keepReportOnly(PreparedMesh& p);

}  // namespace toricut

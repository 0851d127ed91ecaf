// Measures of where the borders between parts lie (docs/algorithm.md
// §6.8), computed from a labelled mesh and the terminal loops alone, like the
// certificate: nothing of the decomposition stages is used. They judge the
// placement the paper asks of eq. (1) (paper §5.4, "Symmetry", Fig. 11: splitting
// cycles midway between tunnels, along concave creases); validity is §7's job.
// scripts/decompose-folder.py computes the same figures independently in Python.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace toricut {

struct BorderMeasures {
  int32_t borderEdges = 0;
  double borderLength = 0;  // total length of the edges whose two faces carry different part labels (>= 0)
  double bboxDiagonal = 0;  // of the vertices of the non-dropped faces
  // Length-weighted mean over border edges (parts A, B) of min(dA, dB) / max(dA, dB),
  // with dX the edge-graph (Dijkstra, edge lengths) distance from the edge's
  // midpoint to the terminal loop inside part X: 1 = every border midway, 0 = hugging a tunnel.
  double balance = 0;
  double largestPartAreaRatio = 0;  // largest part area / mean part area
  // Fraction of the border length on concave creases: edges where the surface
  // (oriented consistently and outward per component) turns inward by more than
  // creaseAngleDegrees.
  double creaseFraction = 0;
  // Smoothness (docs/algorithm.md §6.9): the turn at every border vertex where
  // exactly two parts meet and exactly two border edges (junctions where 3+
  // parts meet, and border ends on an input boundary, are left out): the angle
  // in degrees between the incoming and outgoing border segment, both
  // projected to the vertex's tangent plane (area-weighted normal). 0 = straight.
  int32_t turnVertices = 0;
  double turnMeanDegrees = 0, turnP95Degrees = 0, turnMaxDegrees = 0;
  double sharpTurnFraction = 0;  // of those vertices, the fraction turning by more than kSharpTurnDegrees
};

constexpr double kSharpTurnDegrees = 60.0;

constexpr double kCreaseAngleDegrees = 20.0;

// labels: per triangle of `mesh` (>= 0 part, -1 genus-0 component, -2 dropped);
// terminals: closed vertex loops, each inside one part (a terminal whose part
// cannot be told is ignored; a border edge of a part without terminal gets no
// balance term).
BorderMeasures measureBorders(const Mesh& mesh, const std::vector<int32_t>& labels,
                              const std::vector<std::vector<int32_t>>& terminals);

}  // namespace toricut

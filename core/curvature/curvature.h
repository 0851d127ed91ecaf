// Per-vertex principal curvatures and directions (Rusinkiewicz 2004), used by
// Algorithm 1 of the paper (§4.2) for direction-aware tree-cotree weights and
// by eq. (1) (§5.4) for the concavity term.
#pragma once

#include <vector>

#include "mesh/halfedges.h"
#include "mesh/mesh.h"

namespace toricut {

struct Curvature {
  std::vector<Vec3> normal;        // angle-weighted unit vertex normals (outward)
  std::vector<double> kMin, kMax;  // kMin <= kMax; outward normals: sphere > 0, torus inner equator kMin < 0
  std::vector<Vec3> dMin, dMax;    // unit tangent principal directions
  std::vector<double> confidence;  // |kMax - kMin| / (|kMin| + |kMax| + eps) in [0,1]; 0 where directions are undefined
};

// Always finite: degenerate faces get zero weight, isolated or needle vertices
// get kMin = kMax = 0, confidence 0 and an arbitrary tangent frame.
// `smoothRings` averages tensors over that many rings before the eigen-decomposition.
Curvature computeCurvature(const Mesh& mesh, const Halfedges& he, int smoothRings = 1);

}  // namespace toricut

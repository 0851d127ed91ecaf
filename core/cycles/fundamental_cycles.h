// The paper's Algorithm 1 (§4.1-4.2, after Diaz-Gutierrez, Eppstein & Gopi
// 2009): weighted tree-cotree iterations alternating min- and max-curvature
// direction weights, keeping "good" cycles (pure tunnels aligned with d_min,
// pure handles aligned with d_max) with near-zero weights so they reappear.
// Independence, which the paper only argues, is guaranteed by a Z2 rank test
// against fixed reference coordinates, and the set is completed from the last
// basis (docs/algorithm.md §3.6-3.7).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "classify/linking.h"
#include "curvature/curvature.h"
#include "cycles/homology.h"
#include "cycles/tree_cotree.h"

namespace toricut {

struct CycleOptions {
  int maxIterations = 6;  // the paper uses 5g; a handful suffices (docs/algorithm.md §9.3)
  double delta = 0.1;     // direction weight floor: w = (l/lbar)(delta + a*theta)
  double goodAlignment = 0.3;
  bool tighten = true;  // homotopy-preserving shortening of the final loops (docs/algorithm.md §3.8)
};

struct FundamentalCycles {
  std::vector<Cycle> cycles;                  // 2g loops, a basis of H1
  std::vector<CycleKind> kinds;               // by linking numbers against this basis
  std::vector<std::vector<int32_t>> linking;  // L[i][j] = lk(c_i+, c_j-)
  std::vector<PushOffs> pushOffs;             // of `cycles` (what `linking` was computed from)
  std::vector<double> alignment;              // s(c) against d_min (tunnels) or d_max (others)
  int iterations = 0;
  int goodCycles = 0;           // how many came from the good set (rest: completion)
  double maxRoundingError = 0;  // of the linking numbers
};

// Per-edge direction weights (docs/algorithm.md §2.3) for the line field d
// (per vertex).
std::vector<double> directionWeights(const Mesh& mesh, const Halfedges& he, const Curvature& curvature,
                                     const std::vector<Vec3>& direction, double delta);

// Mean normalised angle of the cycle's edges to the line field, weighted by
// length and direction confidence: 0 = along it, 1 = across.
double cycleAlignment(const Mesh& mesh, const Halfedges& he, const Curvature& curvature,
                      const std::vector<Vec3>& direction, const Cycle& c);

// Algorithm 1 (paper §4.2). `tree`, when given, is a TreeCotree of the same
// surface (e.g. the one HomologyCoords ran); it is freed once the rounds are done.
FundamentalCycles computeFundamentalCycles(const Mesh& mesh, const Halfedges& he,
                                           const std::vector<uint8_t>& virtualVertex, const Curvature& curvature,
                                           const HomologyCoords& coords, const SurfaceIndex& index,
                                           const CycleOptions& options, std::unique_ptr<TreeCotree> tree = nullptr);

double cycleLength(const Mesh& mesh, const Cycle& c);

}  // namespace toricut

// Tori decomposition, the whole pipeline of the paper (Chen & Gopi, §4-§5):
// prepare -> curvature -> fundamental cycles (Algorithm 1) -> handle/tunnel
// classification -> disjoint terminal tunnels -> heat geodesics -> eq. (1)
// capacities -> min-cut splitting (Algorithm 2, all g-1 cuts) -> certificate.
// Each component of genus g >= 1 becomes g parts of genus 1; genus-0
// components stay whole (label -1). If a component is too coarse to split,
// the whole mesh is refined 1->4 (up to maxRefinements times) and the result
// says so. When the min-cut route fails on a refined mesh, the seed system
// (decompose/seed_system.h) takes the component over, and its seeds are kept
// across further refinements.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/status.h"
#include "verify/verify.h"

namespace toricut {

struct DecomposeOptions {
  double alpha = 1.0;    // eq. (1): weight of the distance-to-tunnels term (cuts pushed away from tunnels)
  double beta = 0.5;     // eq. (1): weight of the min-curvature term (cuts along concave creases)
  bool disjoint = false; // cuts may not touch earlier cuts (best effort, Chambers et al.)
  int maxIterations = 6; // Algorithm 1 iterations (the paper: 5g)
  int maxRefinements = 4;  // the min-cut route rarely needs more than 2; the seed system may need 4
  bool trace = false;    // fill DecomposeResult::trace with the min-cut stage's diagnostics
};

struct DecomposeTimings {
  double pre = 0, cycles = 0, decomp = 0, verify = 0, total = 0;  // milliseconds (paper Table 1 columns)
};

struct DecomposedPart {
  int32_t label = 0, component = 0, faces = 0, genus = 0, boundaryLoops = 0;
  double area = 0;
};

struct DecomposedComponent {
  int32_t genus = 0, faces = 0, boundaryLoops = 0;
  int32_t firstLabel = -1;  // its parts are labels firstLabel .. firstLabel+genus-1 (none for genus 0)
  int32_t pureTunnels = 0, pureHandles = 0, neither = 0;  // of Algorithm 1's final basis
  int32_t iterations = 0, goodCycles = 0;
  int32_t terminalsFromBasis = 0, terminalsExtracted = 0;
  int32_t maxFlows = 0, growthRounds = 0, retries = 0;
  int32_t seedCuts = 0;  // tori cut off as their seed (the split's last resort, from refinement level 2 on)
  int32_t seedFills = 0;  // tori that are Voronoi cells of their seeds (the split's fallback after seed cuts)
  int32_t seedSystem = 0;  // tori from the seed system (decompose/seed_system.h) when the min-cut route failed
  int32_t jointHandles = 0;  // handles routed jointly (core/cut/strip_routing.h), 0 when one at a time did
};

struct DecomposeResult {
  // The mesh the labels and loops refer to: the welded input, or the refined
  // mesh when refinementLevels > 0 (triangle t of the input became 4^levels
  // consecutive triangles starting at t * 4^levels).
  Mesh mesh;
  int refinementLevels = 0;
  std::vector<int32_t> labels;  // per triangle: part >= 0; -1 genus-0 component; -2 dropped degenerate face
  int32_t genus = 0;            // total
  int32_t numParts = 0;
  std::vector<DecomposedPart> parts;
  std::vector<DecomposedComponent> components;
  // Closed vertex loops (ids into `mesh`): the 2g cycles of Algorithm 1 by kind,
  // the g terminal tunnels the cuts were made around, and the cut pieces.
  std::vector<std::vector<int32_t>> tunnels, handles, otherCycles, terminals;
  std::vector<std::vector<int32_t>> cuts;  // closed loops, or arcs between cut junctions (touching mode)
  std::vector<uint8_t> cutClosed;
  Certificate certificate;
  DecomposeTimings timings;
  DecomposeOptions options;
  std::vector<std::string> warnings;
  std::vector<std::string> trace;  // when options.trace: one line per min-cut attempt and round
};

using StageProgress = std::function<void(const std::string& stage, double fraction)>;

// `welded`: an exactly welded mesh in the input triangle order (io/read.h).
// Never modifies it. Fails with the prepare() errors (non-manifold,
// non-orientable), GenusZero when no component has genus >= 1, SplitFailed,
// or VerifyFailed (the result is then still filled in, with the certificate).
Status decompose(const Mesh& welded, const DecomposeOptions& options, DecomposeResult& result,
                 const StageProgress& progress = {});

}  // namespace toricut

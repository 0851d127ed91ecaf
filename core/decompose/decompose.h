// Tori decomposition, the whole pipeline of the paper (Chen & Gopi, §4-§5),
// as built here (docs/algorithm.md §0):
// prepare -> curvature -> fundamental cycles (Algorithm 1) -> handle/tunnel
// classification -> disjoint terminal tunnels -> seeds (g disjoint one-holed
// tori, core/seeds) -> distances to the two nearest seed loops
// (core/decompose/loop_distance) -> eq. (1) capacities -> min-cuts between
// the seeds (Algorithm 2, core/partition) -> certificate.
// Each component of genus g >= 1 becomes g parts of genus 1; genus-0
// components stay whole (label -1). Where g seeds do not fit, the mesh is
// refined 1->4 (up to maxRefinements times), the seeds placed so far carried
// over, and the result says so.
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
  double alpha =
      4.0;  // eq. (1): weight of the balance term, cuts midway between seed loops (docs/algorithm.md §6.4, §6.8)
  double beta = 0.5;       // eq. (1): weight of the min-curvature term (cuts along concave creases)
  bool disjoint = false;   // cuts may not touch earlier cuts (best effort, Chambers et al.)
  int maxIterations = 6;   // Algorithm 1 iterations (the paper: 5g)
  int maxRefinements = 4;  // 1->4 refinements when g seeds do not fit
  bool trace = false;      // fill DecomposeResult::trace with the seed and min-cut stages' diagnostics
  bool smoothBorders =
      false;  // straighten the borders inside the faces next to them (core/smooth, docs/algorithm.md §6.9)
  bool keepRefinement =
      false;  // the mesh as refined for the seeds; else taken back where no border needs it (docs/algorithm.md §6.6)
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
  int32_t seedsFromTerminals = 0;  // seeds built round a terminal tunnel (core/seeds/seeds.h)
  int32_t seedsFromLoops = 0;      // seeds built round a shortest non-trivial loop, where no terminal fitted
  int32_t seedsAfterRipUp = 0;     // of all seeds: squeezed ones placed after the seeds they touched were taken out
  int32_t maxFlows = 0;            // min-cuts between seeds (core/partition/partition.h)
};

struct DecomposeResult {
  // The mesh the labels and loops refer to: the welded input, or a refined mesh
  // when refinementLevels > 0 (local red-green refinement, mesh/subdivide.h)
  // or smoothedBorders > 0 (faces split along the borders, core/smooth). The
  // input vertices keep their ids; the children of an input triangle follow
  // each other in input order, but their number varies: inputTriangle maps them.
  Mesh mesh;
  int refinementLevels = 0;
  int32_t smoothedBorders = 0;  // options.smoothBorders: borders straightened inside faces (0: none, or the option off)
  std::vector<int32_t> inputTriangle;  // per triangle of `mesh`: the input triangle it lies in
  std::vector<int32_t> labels;         // per triangle: part >= 0; -1 genus-0 component; -2 dropped degenerate face
  std::vector<int32_t> seedOf;         // per triangle: the part whose seed holds it, -1 none (docs/algorithm.md §6.0)
  int32_t genus = 0;                   // total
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
  std::vector<std::string> trace;  // when options.trace: the terminals, the seeds and the cuts
};

using StageProgress = std::function<void(const std::string& stage, double fraction)>;

// `welded`: an exactly welded mesh in the input triangle order (io/read.h).
// Never modifies it. Fails with the prepare() errors (non-manifold,
// non-orientable), GenusZero when no component has genus >= 1, SplitFailed
// (no room for g seeds after all refinements),
// or VerifyFailed (the result is then still filled in, with the certificate).
Status decompose(const Mesh& welded, const DecomposeOptions& options, DecomposeResult& result,
                 const StageProgress& progress = {});

}  // namespace toricut

// Splitting cycles by min-cut on the dual graph: the paper's Algorithm 2
// (§5.1-5.2) and the recursion over all g-1 cuts (§5.3), as corrected in
// shared/design/algorithm.md §6 (strip seed, growth of T, Voronoi windows,
// exact acceptance test). Max-flow: Boost.Graph's boykov_kolmogorov_max_flow.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mesh/halfedges.h"
#include "mesh/mesh.h"
#include "mesh/status.h"

namespace toricut {

struct SplitInput {
  // A closed, oriented, connected manifold surface (input boundary loops already
  // coned with virtual apex vertices), with its halfedges.
  const Mesh* mesh = nullptr;
  const Halfedges* halfedges = nullptr;
  // Per undirected edge: the min-cut capacity, > 0 and finite. Edges that must
  // never be cut (spokes of cones) carry `uncuttable` = 1.
  std::vector<double> capacity;
  std::vector<uint8_t> uncuttable;
  // g terminal cycles (closed vertex lists): simple, pairwise far apart
  // (no face touches two of them), Z2-independent. g = genus of the surface.
  std::vector<std::vector<int32_t>> terminals;
  // Disjoint mode (Chambers): edges touching an earlier cut boundary cost
  // `disjointPenalty` times more, so later cuts avoid earlier ones (best effort).
  bool disjoint = false;
  double disjointPenalty = 1e3;
  int windowMargin = 8;  // face rings around a terminal's Voronoi cell (doubled on retry)
  int maxRounds = 50;    // Algorithm 2 growth rounds per attempt
  int maxSourcesPerMargin = 6;  // source terminals tried per window margin before giving up
  int maxFlowsPerRegion = 150;  // max-flow budget for splitting one region (all attempts)
  // Reserve a handle strip per terminal before any cut (pairwise apart), so no
  // torus can take a handle a later terminal needs; see split.cpp.
  bool reserveHandles = true;
  // Split several terminals of a region at once when their windows are apart
  // (one analysis of the rest for all of them); falls back to one at a time.
  bool batch = true;
  // Last resort when every min-cut attempt on a region fails: cut off the
  // source's seed itself (its band plus one handle strip, the thinnest torus
  // there is). Always valid when the strip keeps apart from the other seeds, so
  // the split completes; such tori are counted in SplitStats::seedCuts.
  bool seedCutFallback = false;
  // After that: split the region into the geodesic-Voronoi cells of its seeds
  // (each seed a one-holed torus, pairwise face-disjoint). Valid by topology
  // whenever such seeds exist; not min-cuts. Counted in SplitStats::seedFills.
  bool seedFillFallback = true;
  bool trace = false;    // fill SplitResult::trace with one line per attempt and round
};

struct SplitStats {
  int maxFlows = 0;        // number of max-flow solves
  int growthRounds = 0;    // Algorithm 2 rounds that grew S or T
  int retries = 0;         // attempts with a larger window or another source
  long long flowNodes = 0; // total nodes over all max-flow graphs
  int seedCuts = 0;        // tori cut off as their seed (SplitInput::seedCutFallback)
  int seedFills = 0;       // tori that are Voronoi cells of their seeds (SplitInput::seedFillFallback)
  int jointHandles = 0;    // handles reserved by joint routing (0: one at a time sufficed or did better)
};

struct SplitResult {
  std::vector<int32_t> faceLabel;  // per face: index of the terminal whose torus contains it
  std::vector<std::vector<int32_t>> cuts;  // cut edge chains as vertex lists (closed loops, or arcs in touching mode)
  SplitStats stats;
  std::vector<std::string> trace;  // diagnostics when SplitInput::trace is set
};

// Fails with SplitFailed (naming the terminal and the reason) when no valid
// split is found after all retries; the caller may refine the mesh and retry.
Status splitIntoTori(const SplitInput& input, SplitResult& out);

// Topology of a face set taken as its own surface, cut open along its border
// (vertex copies per fan: "wedges"). Used by the acceptance test.
struct PartTopology {
  int32_t vertices = 0, edges = 0, faces = 0, boundaryLoops = 0, components = 0;
  int32_t euler() const { return vertices - edges + faces; }
  int32_t genus() const { return (2 * components - euler() - boundaryLoops) / 2; }  // summed over components
};
// inPart[f] != 0 marks the faces of the part.
PartTopology partTopology(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& inPart);

}  // namespace toricut

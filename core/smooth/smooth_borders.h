// Smooth borders (docs/algorithm.md §6.9): the borders the
// min-cuts return run along mesh edges (paper §5, Algorithm 2: a cut is a set of
// dual edges), so on a coarse or noisy mesh they are staircases. This stage
// straightens each border between two parts A and B inside the faces next to
// it: on a band of k vertex rings round the A|B border it solves a discrete
// Laplace equation with positive (clamped cotangent) weights, phi = 0 on the
// band's pure-A vertices and 1 on its pure-B vertices, and cuts the faces along
// the piecewise-linear level set phi = 1/2. Positive weights give a discrete
// maximum principle: every component of {phi < 1/2} touches the A side, so
// the level set makes no islands. Junctions (3+ parts), input boundaries,
// genus-0 components, terminal loops and non-manifold spots are kept out of
// the band; where a smoothed stretch meets the untouched border the level set
// passes through an "anchor" vertex (phi = 1/2). Validity is not argued from
// this: the caller certifies the result again (core/verify) and keeps the
// unsmoothed one when the certificate fails (core/decompose/smooth_result.h).
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/status.h"

namespace toricut {

struct SmoothBordersOptions {
  int rings = 3;               // band half-width in vertex rings round the border
  double snapFraction = 0.15;  // a crossing this close (fraction of the edge) to a vertex moves onto the vertex
  double minWeight = 0.05;     // clamp of the cotangent weights (> 0: the maximum principle)
  double creaseDegrees =
      20;  // border edges on concave creases sharper than this stay (as border_measures.h counts them; >= 180: none)
};

struct SmoothBordersInput {
  const Mesh* mesh = nullptr;
  const std::vector<int32_t>* labels = nullptr;  // per triangle: part >= 0, -1 genus-0 component, -2 dropped
  // Vertices that must stay where they are with their fans' labels (the terminal loops).
  const std::vector<int32_t>* protectedVertices = nullptr;
  // Parts whose borders stay as they are (the caller's retry after a rejected certificate).
  const std::vector<int32_t>* frozenLabels = nullptr;
  SmoothBordersOptions options;
};

struct SmoothBordersOutput {
  Mesh mesh;                    // input vertices keep their ids; new vertices on split edges follow
  std::vector<int32_t> labels;  // per triangle of mesh
  std::vector<int32_t> parent;  // per triangle of mesh: the input triangle it lies in (children follow in parent order)
  // Split edges: (min(a,b), max(a,b)) -> new vertex, sorted, for remapping edge loops.
  std::vector<std::pair<uint64_t, int32_t>> splitEdges;
  int32_t borders = 0;          // pairs of adjacent parts
  int32_t bordersSmoothed = 0;  // of those, the ones whose level set changed any face
  int32_t bordersRejected = 0;  // level set rejected locally (an anchor's fan would not stay two-sided; solver failure)
  int32_t facesSplit = 0, newVertices = 0, snapped = 0;
};

// Never throws across this edge; fails with InvalidArgument on malformed input.
Status smoothBorders(const SmoothBordersInput& input, SmoothBordersOutput& output);

// An edge loop of the input mesh (closed: the last vertex joins the first) as a
// loop of the output mesh: the new vertex of every split edge inserted.
std::vector<int32_t> remapEdgeLoop(const SmoothBordersOutput& output, const std::vector<int32_t>& loop, bool closed);

}  // namespace toricut

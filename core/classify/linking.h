// Handle / tunnel classification by linking numbers (paper §4, after Dey, Fan,
// Wang 2013): a cycle c is a tunnel iff lk(c+, z-) = 0 for every basis cycle z,
// a handle iff lk(z+, c-) = 0 for every z, where c+ / c- are c pushed off the
// surface outward / inward along the vertex normals.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "mesh/halfedges.h"
#include "mesh/mesh.h"

namespace toricut {

using Polyline = std::vector<Vec3>;  // closed: the last point connects to the first

// Gauss linking number of two closed polylines, exact for straight segments
// (Klenin & Langowski 2000), not rounded. Disjoint bounding boxes give 0.
double linkingNumber(const Polyline& a, const Polyline& b);

// One term of that sum: the Gauss double integral over segment p1->p2 and
// segment p3->p4 (signed solid angle / 4 pi). Convention: lk = (1/4 pi) * the
// double integral of (r1 - r2) . (dr1 x dr2) / |r1 - r2|^3, which gives -1 for
// the Hopf pair (unit circle ccw about +z; circle (1 + cos t, 0, sin t)).
double segmentPairLinking(const Vec3& p1, const Vec3& p2, const Vec3& p3, const Vec3& p4);

// The same linking number as an exact integer, from the signed crossings of a
// projection along a pseudo-random direction (fixed by `seed`): only segment
// pairs whose projections overlap are examined (a sweep), so long cycles are
// cheap. Returns false when every direction tried was degenerate.
bool crossingLinkingNumber(const Polyline& a, const Polyline& b, uint32_t seed, int64_t& result);

// round(linkingNumber(a, b)), mostly without the O(|a||b|) sum: the crossing
// counts in two fixed projections (exact integers; only overlapping segment
// pairs are visited) when both are clean and agree, else, and for tiny pairs
// (<= 256 segment pairs), the rounded Gauss sum. For disjoint closed polylines
// the Gauss sum is the same integer up to round-off.
int64_t roundedLinkingNumber(const Polyline& a, const Polyline& b);

// Triangle index (a Boost.Geometry R-tree of face boxes), built once per mesh
// to validate push-offs.
class SurfaceIndex {
 public:
  explicit SurfaceIndex(const Mesh& mesh);
  ~SurfaceIndex();
  SurfaceIndex(SurfaceIndex&&) noexcept;
  SurfaceIndex& operator=(SurfaceIndex&&) noexcept;
  // Whether segment a-b meets (or touches) a triangle; triangles having vertex
  // `ignoreVertex` as a corner are skipped.
  bool segmentHits(const Vec3& a, const Vec3& b, int32_t ignoreVertex = -1) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Push-offs of a closed vertex cycle along the given unit vertex normals, by
// 0.2 x the shortest incident edge (docs/algorithm.md §4.2). Folded vertices
// (n.n_f <= 0 on an incident face) use the best incident face's normal from a
// point inside it. Validated with `index`: no rung p -> p +- eps n and no
// segment of c+ or c- may meet the surface (apart from the rung's own base
// faces); offending vertices get eps halved, at most 6 times. With outward
// orientation a clean rung leaving through the positive side of its faces puts
// c+ outside and c- inside, so no ray-parity test is needed.
struct PushOffs {
  Polyline outward, inward;
  int unresolved = 0;  // vertices still failing validation after the halvings
};
PushOffs pushOff(const Mesh& mesh, const Halfedges& he, const std::vector<Vec3>& normals,
                 const std::vector<int32_t>& cycle, const SurfaceIndex& index);
// Without an index: the local pre-check and folded-vertex repair only (no
// validation against the rest of the surface; `unresolved` stays 0). Cheap;
// build one SurfaceIndex and use the overload above to validate.
PushOffs pushOff(const Mesh& mesh, const Halfedges& he, const std::vector<Vec3>& normals,
                 const std::vector<int32_t>& cycle);

// L[i][j] = round(lk(c_i+, c_j-)) for the cycles given (vertex lists). Bounding
// boxes prune far pairs. Pairs use the crossing count in two fixed projections
// (must agree); tiny pairs (<= 256 segment pairs) and disagreements use the
// Gauss sum. `maxRoundingError` receives the largest |lk - round(lk)| over the
// Gauss sums (crossing counts are exact integers and contribute 0), and 0.5
// for a pair of curves that meet (no linking number; its entry is the mean of
// the two ways of pulling them apart, rounded away from zero).
// `unresolvedPushOffs` (optional) receives, per cycle, the number of vertices
// whose push-off could not be validated (their row and column are suspect).
std::vector<std::vector<int32_t>> linkingMatrix(const Mesh& mesh, const Halfedges& he, const std::vector<Vec3>& normals,
                                                const std::vector<std::vector<int32_t>>& cycles,
                                                double* maxRoundingError = nullptr,
                                                std::vector<int32_t>* unresolvedPushOffs = nullptr);
// The same with a prebuilt index (build it once per surface and reuse it).
std::vector<std::vector<int32_t>> linkingMatrix(const Mesh& mesh, const Halfedges& he, const std::vector<Vec3>& normals,
                                                const std::vector<std::vector<int32_t>>& cycles,
                                                const SurfaceIndex& index, double* maxRoundingError = nullptr,
                                                std::vector<int32_t>* unresolvedPushOffs = nullptr);

// The same from push-offs already made (pushOff with an index), e.g. kept for
// cycles that recur from one call to the next. With `needed` (one flag per
// cycle, optional) only the rows and columns of the needed cycles are computed
// (what classifyCycles reads for them); the other entries are left 0.
std::vector<std::vector<int32_t>> linkingMatrix(const std::vector<PushOffs>& offs, double* maxRoundingError = nullptr,
                                                const std::vector<uint8_t>* needed = nullptr);
// The same over push-offs held elsewhere (no copies).
std::vector<std::vector<int32_t>> linkingMatrix(const std::vector<const PushOffs*>& offs,
                                                double* maxRoundingError = nullptr,
                                                const std::vector<uint8_t>* needed = nullptr);

enum class CycleKind { Tunnel, Handle, Neither };
// Tunnel: zero row; handle: zero column; else neither (cycles must form a basis).
std::vector<CycleKind> classifyCycles(const std::vector<std::vector<int32_t>>& linking);

// Integer rank of a small integer matrix (fraction-free elimination).
int integerRank(const std::vector<std::vector<int64_t>>& m);

}  // namespace toricut

// Linking numbers of closed polylines, push-offs of surface cycles, the
// linking matrix and the handle / tunnel classification.
//
// This work is based on:
//   K. Klenin, J. Langowski, "Computation of writhe in modeling of supercoiled
//   DNA", Biopolymers 2000 (exact Gauss integral of two straight segments as a
//   signed solid angle / 4 pi); docs/algorithm.md §4.3 (a).
//   Projection crossing count (the diagram definition of the linking number),
//   docs/algorithm.md §4.3 (b), used for long cycles because only segment pairs
//   whose projections overlap contribute, so a sweep prunes almost all pairs.
//   T. K. Dey, F. Fan, Y. Wang 2013 / Dey, Li, Sun 2007: tunnel = zero row,
//   handle = zero column of L_ij = lk(c_i+, c_j-); docs/algorithm.md §4.2,
//   §4.4, §4.5.
//   E. H. Bareiss, "Sylvester's identity and multistep integer-preserving
//   Gaussian elimination", 1968 (fraction-free rank).
#include "classify/linking.h"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/multiprecision/cpp_int.hpp>
#include <boost/range/adaptor/transformed.hpp>
#include <boost/range/irange.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <random>

namespace toricut {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Box {
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()};
};

Box boxOf(const Polyline& p) {
  Box b;
  for (const Vec3& x : p)
    for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], x[k]), b.hi[k] = std::max(b.hi[k], x[k]);
  return b;
}

bool disjoint(const Box& a, const Box& b) {
  for (int k = 0; k < 3; ++k)
    if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return true;
  return false;
}

// asin of a dot product of unit vectors, clamped against round-off just past +-1.
double clampedAsin(double x) { return std::asin(std::clamp(x, -1.0, 1.0)); }

// Unit normal of a x b, or zero when a and b are (nearly) parallel: that case is
// a segment collinear with a point of the other one and contributes nothing.
Vec3 unitCross(const Vec3& a, const Vec3& b) {
  const Vec3 c = cross(a, b);
  const double n = norm(c);
  return n > 1e-300 ? (1.0 / n) * c : Vec3{0, 0, 0};
}

double gaussSum(const Polyline& a, const Polyline& b) {
  double sum = 0;
  const size_t na = a.size(), nb = b.size();
  for (size_t i = 0; i < na; ++i)
    for (size_t j = 0; j < nb; ++j) sum += segmentPairLinking(a[i], a[(i + 1) % na], b[j], b[(j + 1) % nb]);
  return sum;
}

// --- Projection crossing count (docs/algorithm.md §4.3 b) -------------------

// A projection direction d with the right-handed frame (u, v, d); points are
// taken relative to `center` so that the degeneracy tolerances see extents,
// not absolute coordinates.
struct Frame {
  Vec3 u, v, d, center;
};

Frame makeFrame(const Vec3& d, const Vec3& center) {
  const Vec3 axis = std::fabs(d[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = normalized(cross(d, axis));
  return {u, cross(d, u), d, center};
}

struct Projected {
  double u, v, depth;
};

struct Seg {
  double lo, hi;  // u-interval
  int32_t index;
};

// A polyline projected once per frame, its segments sorted by u-interval start,
// reused for every pair it takes part in.
struct ProjectedPolyline {
  std::vector<Projected> p;
  std::vector<Seg> segs;
  double ulo = 0, uhi = 0, vlo = 0, vhi = 0;
  double extent = 0;
};

ProjectedPolyline projectPolyline(const Polyline& poly, const Frame& f) {
  ProjectedPolyline out;
  out.p.resize(poly.size());
  out.ulo = out.vlo = std::numeric_limits<double>::infinity();
  out.uhi = out.vhi = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec3 x = poly[i] - f.center;
    out.p[i] = {dot(x, f.u), dot(x, f.v), dot(x, f.d)};
    out.ulo = std::min(out.ulo, out.p[i].u), out.uhi = std::max(out.uhi, out.p[i].u);
    out.vlo = std::min(out.vlo, out.p[i].v), out.vhi = std::max(out.vhi, out.p[i].v);
    out.extent = std::max({out.extent, std::fabs(out.p[i].u), std::fabs(out.p[i].v), std::fabs(out.p[i].depth)});
  }
  out.segs.resize(poly.size());
  for (size_t i = 0; i < poly.size(); ++i) {
    const Projected &a = out.p[i], &b = out.p[(i + 1) % poly.size()];
    out.segs[i] = {std::min(a.u, b.u), std::max(a.u, b.u), static_cast<int32_t>(i)};
  }
  std::sort(out.segs.begin(), out.segs.end(),
            [](const Seg& x, const Seg& y) { return x.lo != y.lo ? x.lo < y.lo : x.index < y.index; });
  return out;
}

double orient2d(const Projected& a, const Projected& b, const Projected& c) {
  return (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
}

// The signed crossings of two projected polylines (docs/algorithm.md §4.3 b, c).
// A crossing whose two depths agree (a tie) is where the curves meet in space,
// whatever the direction: they have no linking number then. Pulled apart one
// way or the other, a tie changes the count by one, so the mean of the two ways
// (the Gauss integral in exact arithmetic) is half the signed sum of every
// other crossing, A's in front of B and B's in front of A alike.
struct CrossingCount {
  bool clean = true;      // no vertex on a segment: otherwise another direction must be used
  long long linking = 0;  // -(signs of the crossings where A passes in front of B): lk(A, B) without ties
  long long twice = 0;    // -(signs of every crossing but the ties): 2 lk, or twice the Gauss integral with ties
  int ties = 0;
};

CrossingCount countCrossings(const ProjectedPolyline& A, const ProjectedPolyline& B) {
  CrossingCount out;
  if (A.p.size() < 2 || B.p.size() < 2) return out;
  if (A.uhi < B.ulo || B.uhi < A.ulo || A.vhi < B.vlo || B.vhi < A.vlo) return out;  // no crossing at all
  const double scale = std::max(A.extent, B.extent);
  // Orientation values below this are treated as zero (degenerate): ~30x the
  // round-off bound of orient2d on centred coordinates. Plain double (not long
  // double) so native and WASM builds take the same decisions.
  const double tiny = 1e-14 * scale * scale;
  const double depthTiny = 1e-12 * scale;
  long long front = 0, all = 0;
  bool degenerate = false;
  auto test = [&](int32_t ia, int32_t ib) {
    const Projected &a0 = A.p[ia], &a1 = A.p[(ia + 1) % A.p.size()];
    const Projected &b0 = B.p[ib], &b1 = B.p[(ib + 1) % B.p.size()];
    if (std::max(a0.v, a1.v) < std::min(b0.v, b1.v) || std::max(b0.v, b1.v) < std::min(a0.v, a1.v)) return;
    const double o1 = orient2d(a0, a1, b0), o2 = orient2d(a0, a1, b1);
    const double o3 = orient2d(b0, b1, a0), o4 = orient2d(b0, b1, a1);
    if ((o1 > tiny && o2 > tiny) || (o1 < -tiny && o2 < -tiny)) return;
    if ((o3 > tiny && o4 > tiny) || (o3 < -tiny && o4 < -tiny)) return;
    if (std::fabs(o1) <= tiny || std::fabs(o2) <= tiny || std::fabs(o3) <= tiny || std::fabs(o4) <= tiny) {
      degenerate = true;
      return;
    }
    const double s = o3 / (o3 - o4), t = o1 / (o1 - o2);
    const double depthA = a0.depth + s * (a1.depth - a0.depth);
    const double depthB = b0.depth + t * (b1.depth - b0.depth);
    if (std::fabs(depthA - depthB) <= depthTiny) {
      ++out.ties;
      return;
    }
    const double cr = (a1.u - a0.u) * (b1.v - b0.v) - (a1.v - a0.v) * (b1.u - b0.u);
    const int sign = cr > 0 ? 1 : -1;  // as seen with A in front; B in front flips it
    if (depthA < depthB) front += sign;
    all += depthA < depthB ? sign : -sign;
  };
  // Only segments meeting the other curve's (u, v) box can take part in a test
  // that is not rejected by the v-interval check: the others are left out.
  auto near = [](const ProjectedPolyline& P, const ProjectedPolyline& Q) {
    std::vector<Seg> out;
    for (const Seg& s : P.segs) {
      if (s.hi < Q.ulo || s.lo > Q.uhi) continue;
      const Projected &p0 = P.p[s.index], &p1 = P.p[(s.index + 1) % P.p.size()];
      if (std::max(p0.v, p1.v) < Q.vlo || Q.vhi < std::min(p0.v, p1.v)) continue;
      out.push_back(s);
    }
    return out;
  };
  const std::vector<Seg> segsA = near(A, B), segsB = near(B, A);
  // Sweep along u over the merged, presorted segment lists: each new segment is
  // tested against the other curve's segments whose u-interval is still open.
  std::vector<Seg> activeA, activeB;
  size_t ia = 0, ib = 0;
  while ((ia < segsA.size() || ib < segsB.size()) && !degenerate) {
    const bool takeA = ib == segsB.size() || (ia < segsA.size() && segsA[ia].lo <= segsB[ib].lo);
    const Seg& s = takeA ? segsA[ia++] : segsB[ib++];
    auto expire = [&](std::vector<Seg>& act) {
      act.erase(std::remove_if(act.begin(), act.end(), [&](const Seg& x) { return x.hi < s.lo; }), act.end());
    };
    if (takeA) {
      expire(activeB);
      for (const Seg& o : activeB) test(s.index, o.index);
      activeA.push_back(s);
    } else {
      expire(activeA);
      for (const Seg& o : activeA) test(o.index, s.index);
      activeB.push_back(s);
    }
  }
  out.clean = !degenerate;
  out.linking = -front;
  out.twice = -all;
  return out;
}

// The value two projections agree on: lk, or where the curves meet (ties in
// both; they have no linking number) the mean of the two ways of pulling them
// apart, rounded as std::round would, with an error of 0.5: a linking matrix
// with such a pair is not to be trusted (docs/algorithm.md §4.4). False when
// either projection is not clean or they disagree.
bool agreedValue(const CrossingCount& c0, const CrossingCount& c1, long long& value, double& error) {
  if (!c0.clean || !c1.clean) return false;
  if (c0.ties == 0 && c1.ties == 0) {
    if (c0.linking != c1.linking) return false;
    value = c0.linking;
    error = 0;
    return true;
  }
  if (c0.ties == 0 || c1.ties == 0 || c0.twice != c1.twice) return false;
  const long long t = c0.twice;
  value = t >= 0 ? (t + 1) / 2 : -((1 - t) / 2);  // halves away from zero
  error = 0.5;
  return true;
}

Vec3 randomDirection(std::mt19937& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (;;) {
    const Vec3 d{gauss(rng), gauss(rng), gauss(rng)};
    if (norm(d) > 1e-3) return normalized(d);
  }
}

Vec3 boxCenter(const Box& b) { return 0.5 * (b.lo + b.hi); }

template <class Int>
int bareissRank(std::vector<std::vector<Int>> a, bool* overflow) {
  const size_t rows = a.size(), cols = rows ? a[0].size() : 0;
  Int prev = 1;
  size_t rank = 0;
  for (size_t c = 0; c < cols && rank < rows; ++c) {
    size_t p = rank;
    while (p < rows && a[p][c] == 0) ++p;
    if (p == rows) continue;
    std::swap(a[p], a[rank]);
    for (size_t i = rank + 1; i < rows; ++i) {
      for (size_t j = c + 1; j < cols; ++j) {
        // (pivot * a_ij - a_ic * a_rj) / prev is exact (Sylvester's identity).
        if constexpr (std::is_same<Int, int64_t>::value) {
          int64_t x, y, z;
          if (__builtin_mul_overflow(a[rank][c], a[i][j], &x) || __builtin_mul_overflow(a[i][c], a[rank][j], &y) ||
              __builtin_sub_overflow(x, y, &z)) {
            *overflow = true;
            return 0;
          }
          a[i][j] = z / prev;
        } else {
          a[i][j] = (a[rank][c] * a[i][j] - a[i][c] * a[rank][j]) / prev;
        }
      }
      a[i][c] = 0;
    }
    prev = a[rank][c];
    ++rank;
  }
  return static_cast<int>(rank);
}

}  // namespace

double segmentPairLinking(const Vec3& p1, const Vec3& p2, const Vec3& p3, const Vec3& p4) {
  const Vec3 r13 = p3 - p1, r14 = p4 - p1, r23 = p3 - p2, r24 = p4 - p2;
  const Vec3 n1 = unitCross(r13, r14), n2 = unitCross(r14, r24), n3 = unitCross(r24, r23), n4 = unitCross(r23, r13);
  const double omega =
      clampedAsin(dot(n1, n2)) + clampedAsin(dot(n2, n3)) + clampedAsin(dot(n3, n4)) + clampedAsin(dot(n4, n1));
  const double s = dot(cross(p4 - p3, p2 - p1), r13);
  if (s == 0) return 0;
  return (s > 0 ? omega : -omega) / (4 * kPi);
}

double linkingNumber(const Polyline& a, const Polyline& b) {
  if (a.size() < 2 || b.size() < 2) return 0;
  if (disjoint(boxOf(a), boxOf(b))) return 0;  // a separating plane exists
  return gaussSum(a, b);
}

bool crossingLinkingNumber(const Polyline& a, const Polyline& b, uint32_t seed, int64_t& result) {
  result = 0;
  if (a.size() < 2 || b.size() < 2) return true;
  const Box ba = boxOf(a), bb = boxOf(b);
  if (disjoint(ba, bb)) return true;
  std::mt19937 rng(seed);
  const Vec3 center = boxCenter(ba);
  for (int attempt = 0; attempt < 16; ++attempt) {
    const Frame f = makeFrame(randomDirection(rng), center);
    const CrossingCount c = countCrossings(projectPolyline(a, f), projectPolyline(b, f));
    if (c.clean && c.ties == 0) {
      result = c.linking;
      return true;
    }
  }
  return false;
}

int64_t roundedLinkingNumber(const Polyline& a, const Polyline& b) {
  if (a.size() < 2 || b.size() < 2) return 0;
  const Box ba = boxOf(a), bb = boxOf(b);
  if (disjoint(ba, bb)) return 0;  // a separating plane exists
  constexpr size_t kDirectPairs = 256;
  if (a.size() * b.size() > kDirectPairs) {
    Box both = ba;
    for (int c = 0; c < 3; ++c)
      both.lo[c] = std::min(both.lo[c], bb.lo[c]), both.hi[c] = std::max(both.hi[c], bb.hi[c]);
    std::mt19937 rng(20130721u);
    CrossingCount c[2];
    for (int f = 0; f < 2 && (f == 0 || c[0].clean); ++f) {
      const Frame frame = makeFrame(randomDirection(rng), boxCenter(both));
      c[f] = countCrossings(projectPolyline(a, frame), projectPolyline(b, frame));
    }
    long long value = 0;
    double error = 0;
    if (agreedValue(c[0], c[1], value, error)) return value;
  }
  return static_cast<int64_t>(std::round(gaussSum(a, b)));
}

// The R-tree keeps float boxes (half the memory of double ones), each rounded
// outward, and queries with a box rounded outward: every triangle whose double
// box meets the query is still a candidate, and the exact test below decides.
namespace {
// x rounded to a float not above (below) it: one step of |f| * FLT_EPSILON (and
// FLT_MIN at zero) from the nearest float f is at least one ulp, and a double
// beyond the float range gets the largest float.
float floatBelow(double x) {
  const float f = static_cast<float>(x);
  if (!(static_cast<double>(f) > x)) return f;
  return std::isinf(f) ? FLT_MAX : f - std::fabs(f) * FLT_EPSILON - FLT_MIN;
}
float floatAbove(double x) {
  const float f = static_cast<float>(x);
  if (!(static_cast<double>(f) < x)) return f;
  return std::isinf(f) ? -FLT_MAX : f + std::fabs(f) * FLT_EPSILON + FLT_MIN;
}
}  // namespace

struct SurfaceIndex::Impl {
  using Point = boost::geometry::model::point<float, 3, boost::geometry::cs::cartesian>;
  using Box3 = boost::geometry::model::box<Point>;
  using Value = std::pair<Box3, int32_t>;
  const Mesh* mesh = nullptr;
  boost::geometry::index::rtree<Value, boost::geometry::index::quadratic<16>> tree;

  static Box3 outwardBox(const Vec3& lo, const Vec3& hi) {
    return {Point(floatBelow(lo[0]), floatBelow(lo[1]), floatBelow(lo[2])),
            Point(floatAbove(hi[0]), floatAbove(hi[1]), floatAbove(hi[2]))};
  }
};

SurfaceIndex::SurfaceIndex(const Mesh& mesh) : impl_(std::make_unique<Impl>()) {
  impl_->mesh = &mesh;
  // Each triangle's box, made as the packing reads it (no array of all of them beside the tree).
  auto boxOf = [&mesh](int32_t f) {
    Box b;
    for (int i = 0; i < 3; ++i) {
      const Vec3 p = mesh.position(mesh.corner(f, i));
      for (int c = 0; c < 3; ++c) b.lo[c] = std::min(b.lo[c], p[c]), b.hi[c] = std::max(b.hi[c], p[c]);
    }
    return Impl::Value(Impl::outwardBox(b.lo, b.hi), f);
  };
  const auto faces = boost::irange<int32_t>(0, static_cast<int32_t>(mesh.numTriangles()));
  impl_->tree = decltype(impl_->tree)(faces | boost::adaptors::transformed(boxOf));  // bulk-loaded (packing)
}
SurfaceIndex::~SurfaceIndex() = default;
SurfaceIndex::SurfaceIndex(SurfaceIndex&&) noexcept = default;
SurfaceIndex& SurfaceIndex::operator=(SurfaceIndex&&) noexcept = default;

bool SurfaceIndex::segmentHits(const Vec3& a, const Vec3& b, int32_t ignoreVertex) const {
  const Mesh& mesh = *impl_->mesh;
  const Impl::Box3 query = Impl::outwardBox(Vec3{std::min(a[0], b[0]), std::min(a[1], b[1]), std::min(a[2], b[2])},
                                            Vec3{std::max(a[0], b[0]), std::max(a[1], b[1]), std::max(a[2], b[2])});
  const Vec3 dir = b - a;
  // The answer does not depend on the order the candidates come in: the first hit ends the query.
  for (auto it = impl_->tree.qbegin(boost::geometry::index::intersects(query)); it != impl_->tree.qend(); ++it) {
    const int32_t f = it->second;
    const int32_t i0 = mesh.corner(f, 0), i1 = mesh.corner(f, 1), i2 = mesh.corner(f, 2);
    if (i0 == ignoreVertex || i1 == ignoreVertex || i2 == ignoreVertex) continue;
    // Moller-Trumbore, conservative: touching within a relative 1e-9 counts as a hit.
    const Vec3 p0 = mesh.position(i0), e1 = mesh.position(i1) - p0, e2 = mesh.position(i2) - p0;
    const Vec3 pv = cross(dir, e2);
    const double det = dot(e1, pv);
    const double scale = norm(e1) * norm(e2) * norm(dir);
    if (!(std::fabs(det) > 1e-12 * scale)) {
      // Segment parallel to the face plane: a hit only if it lies in the plane and
      // overlaps the triangle; treat "in the plane" as a hit to stay conservative.
      const Vec3 n = normalized(cross(e1, e2));
      if (norm(n) > 0 && std::fabs(dot(a - p0, n)) < 1e-9 * (norm(e1) + norm(e2))) return true;
      continue;
    }
    const double inv = 1.0 / det;
    const Vec3 tv = a - p0;
    const double u = dot(tv, pv) * inv;
    const double tol = 1e-9;
    if (u < -tol || u > 1 + tol) continue;
    const Vec3 qv = cross(tv, e1);
    const double v = dot(dir, qv) * inv;
    if (v < -tol || u + v > 1 + tol) continue;
    const double t = dot(e2, qv) * inv;
    if (t >= -tol && t <= 1 + tol) return true;
  }
  return false;
}

namespace {

PushOffs pushOffImpl(const Mesh& mesh, const Halfedges& he, const std::vector<Vec3>& normals,
                     const std::vector<int32_t>& cycle, const SurfaceIndex* index) {
  const size_t n = cycle.size();
  std::vector<Vec3> base(n), dir(n);
  std::vector<double> eps(n);
  for (size_t k = 0; k < n; ++k) {
    const int32_t v = cycle[k];
    const Vec3 p = mesh.position(v);
    Vec3 nv = v < static_cast<int32_t>(normals.size()) ? normals[v] : Vec3{0, 0, 0};
    double minEdge = std::numeric_limits<double>::infinity();
    bool folded = false;
    double bestDot = -std::numeric_limits<double>::infinity();
    int32_t bestFace = -1;
    Vec3 bestNormal{0, 0, 0};
    if (v < static_cast<int32_t>(he.vertexHalfedge.size()))
      forEachOutgoing(he, v, [&](int32_t h) {
        const int32_t f = faceOf(h);
        const Vec3 a = mesh.position(mesh.corner(f, 0)), b = mesh.position(mesh.corner(f, 1)),
                   c = mesh.position(mesh.corner(f, 2));
        // Both edges of this face at v (the incoming one covers a boundary fan's last edge).
        for (double l :
             {norm(mesh.position(headVertex(mesh, h)) - p), norm(mesh.position(tailVertex(mesh, prevHalfedge(h))) - p)})
          if (l > 0) minEdge = std::min(minEdge, l);
        const Vec3 nf = normalized(cross(b - a, c - a));
        if (norm(nf) == 0) return;  // a zero-area face has no plane to be on the side of
        const double dd = dot(nf, nv);
        if (!(dd > 0)) folded = true;
        if (dd > bestDot) bestDot = dd, bestFace = f, bestNormal = nf;
      });
    if (!std::isfinite(minEdge)) minEdge = 0;
    eps[k] = 0.2 * minEdge;
    base[k] = p;
    // Folded vertex (docs/algorithm.md §4.2, step 1): the offset ray would
    // enter some incident face; use the best-aligned incident face's normal,
    // from a point inside that face (its centroid moved 10% towards v), so the
    // ray leaves cleanly.
    if (folded && bestFace >= 0) {
      nv = bestNormal;
      const Vec3 centroid =
          (1.0 / 3.0) * (mesh.position(mesh.corner(bestFace, 0)) + mesh.position(mesh.corner(bestFace, 1)) +
                         mesh.position(mesh.corner(bestFace, 2)));
      base[k] = centroid + 0.1 * (p - centroid);
    }
    dir[k] = nv;
  }
  PushOffs out;
  out.outward.resize(n);
  out.inward.resize(n);
  auto place = [&](size_t k) {
    out.outward[k] = base[k] + eps[k] * dir[k];
    out.inward[k] = base[k] - eps[k] * dir[k];
  };
  for (size_t k = 0; k < n; ++k) place(k);
  if (!index) return out;
  // Validation and repair (docs/algorithm.md §4.2, steps 2-3): halve eps where
  // a rung or an adjacent segment of c+ / c- meets the surface. A round tests
  // again only what moved: the rungs of the vertices halved, the segments at them.
  std::vector<uint8_t> rungHits(n, 0), sideHits(n, 0), moved(n, 1);
  for (int round = 0; round <= 6; ++round) {
    for (size_t k = 0; k < n; ++k) {
      const size_t next = (k + 1) % n;
      if (moved[k])
        rungHits[k] = index->segmentHits(base[k], out.outward[k], cycle[k]) ||
                      index->segmentHits(base[k], out.inward[k], cycle[k]);
      if (n >= 2 && (moved[k] || moved[next]))
        sideHits[k] = index->segmentHits(out.outward[k], out.outward[next]) ||
                      index->segmentHits(out.inward[k], out.inward[next]);
    }
    int count = 0;
    for (size_t k = 0; k < n; ++k) {
      moved[k] = rungHits[k] || (n >= 2 && (sideHits[k] || sideHits[(k + n - 1) % n]));
      count += moved[k];
    }
    out.unresolved = count;
    if (count == 0 || round == 6) break;
    for (size_t k = 0; k < n; ++k)
      if (moved[k]) eps[k] *= 0.5, place(k);
  }
  return out;
}

}  // namespace

PushOffs pushOff(const Mesh& mesh, const Halfedges& he, const std::vector<Vec3>& normals,
                 const std::vector<int32_t>& cycle, const SurfaceIndex& index) {
  return pushOffImpl(mesh, he, normals, cycle, &index);
}

PushOffs pushOff(const Mesh& mesh, const Halfedges& he, const std::vector<Vec3>& normals,
                 const std::vector<int32_t>& cycle) {
  return pushOffImpl(mesh, he, normals, cycle, nullptr);
}

std::vector<std::vector<int32_t>> linkingMatrix(const Mesh& mesh, const Halfedges& he, const std::vector<Vec3>& normals,
                                                const std::vector<std::vector<int32_t>>& cycles,
                                                double* maxRoundingError, std::vector<int32_t>* unresolvedPushOffs) {
  return linkingMatrix(mesh, he, normals, cycles, SurfaceIndex(mesh), maxRoundingError, unresolvedPushOffs);
}

std::vector<std::vector<int32_t>> linkingMatrix(const Mesh& mesh, const Halfedges& he, const std::vector<Vec3>& normals,
                                                const std::vector<std::vector<int32_t>>& cycles,
                                                const SurfaceIndex& index, double* maxRoundingError,
                                                std::vector<int32_t>* unresolvedPushOffs) {
  const size_t k = cycles.size();
  if (unresolvedPushOffs) unresolvedPushOffs->assign(k, 0);
  std::vector<PushOffs> offs(k);
  for (size_t i = 0; i < k; ++i) {
    offs[i] = pushOff(mesh, he, normals, cycles[i], index);
    if (unresolvedPushOffs) (*unresolvedPushOffs)[i] = offs[i].unresolved;
  }
  return linkingMatrix(offs, maxRoundingError);
}

std::vector<std::vector<int32_t>> linkingMatrix(const std::vector<PushOffs>& offs, double* maxRoundingError,
                                                const std::vector<uint8_t>* needed) {
  std::vector<const PushOffs*> ptrs(offs.size());
  for (size_t i = 0; i < offs.size(); ++i) ptrs[i] = &offs[i];
  return linkingMatrix(ptrs, maxRoundingError, needed);
}

std::vector<std::vector<int32_t>> linkingMatrix(const std::vector<const PushOffs*>& offs, double* maxRoundingError,
                                                const std::vector<uint8_t>* needed) {
  const size_t k = offs.size();
  std::vector<std::vector<int32_t>> L(k, std::vector<int32_t>(k, 0));
  if (maxRoundingError) *maxRoundingError = 0;
  std::vector<Box> outBox(k), inBox(k);
  for (size_t i = 0; i < k; ++i) {
    outBox[i] = boxOf(offs[i]->outward);
    inBox[i] = boxOf(offs[i]->inward);
  }
  // Each pair: the crossing count in two fixed projections (each polyline is
  // projected and sorted once per projection), accepted when both agree (where
  // the curves meet, on the mean of the two ways of pulling them apart, which
  // counts as a rounding error of 0.5); else, and for tiny pairs, the
  // exact Gauss sum, whose distance to an integer is the rounding diagnostic
  // (with a fresh-direction crossing count when it is far). One projection's
  // polylines are held at a time: the first one's counts wait for the second's.
  constexpr size_t kDirectPairs = 256;
  enum : uint8_t { kSkip, kCrossings, kGauss };
  std::vector<uint8_t> route(k * k, kSkip);
  for (size_t i = 0; i < k; ++i)
    for (size_t j = 0; j < k; ++j) {
      if (needed && !(*needed)[i] && !(*needed)[j]) continue;
      const Polyline &a = offs[i]->outward, &b = offs[j]->inward;
      if (a.size() < 2 || b.size() < 2 || disjoint(outBox[i], inBox[j])) continue;
      route[i * k + j] = a.size() * b.size() > kDirectPairs ? kCrossings : kGauss;
    }
  Box all;
  for (size_t i = 0; i < k; ++i)
    for (const Box& bx : {outBox[i], inBox[i]})
      for (int c = 0; c < 3; ++c) all.lo[c] = std::min(all.lo[c], bx.lo[c]), all.hi[c] = std::max(all.hi[c], bx.hi[c]);
  std::mt19937 rng(20130721u);
  const Frame frames[2] = {makeFrame(randomDirection(rng), boxCenter(all)),
                           makeFrame(randomDirection(rng), boxCenter(all))};
  std::vector<CrossingCount> first(k * k);
  for (int f = 0; f < 2; ++f) {
    std::vector<ProjectedPolyline> projOut(k), projIn(k);
    for (size_t i = 0; i < k; ++i) {
      projOut[i] = projectPolyline(offs[i]->outward, frames[f]);
      projIn[i] = projectPolyline(offs[i]->inward, frames[f]);
    }
    for (size_t i = 0; i < k; ++i)
      for (size_t j = 0; j < k; ++j) {
        if (route[i * k + j] != kCrossings) continue;
        const CrossingCount c = countCrossings(projOut[i], projIn[j]);
        long long value = 0;
        double error = 0;
        if (f == 0 && c.clean) {
          first[i * k + j] = c;
        } else if (f == 0 || !agreedValue(first[i * k + j], c, value, error)) {
          route[i * k + j] = kGauss;
        } else {
          L[i][j] = static_cast<int32_t>(value);
          if (maxRoundingError) *maxRoundingError = std::max(*maxRoundingError, error);
        }
      }
  }
  for (size_t i = 0; i < k; ++i)
    for (size_t j = 0; j < k; ++j) {
      if (route[i * k + j] != kGauss) continue;
      const Polyline &a = offs[i]->outward, &b = offs[j]->inward;
      const double lk = gaussSum(a, b);
      const double rounded = std::round(lk);
      double err = std::fabs(lk - rounded);
      int64_t value = static_cast<int64_t>(rounded);
      if (err > 0.05) {
        int64_t x = 0;
        if (crossingLinkingNumber(a, b, static_cast<uint32_t>(1 + i * k + j), x)) value = x;
      }
      if (!std::isfinite(err)) err = 1.0;
      if (maxRoundingError) *maxRoundingError = std::max(*maxRoundingError, err);
      L[i][j] = static_cast<int32_t>(value);
    }
  return L;
}

std::vector<CycleKind> classifyCycles(const std::vector<std::vector<int32_t>>& linking) {
  const size_t k = linking.size();
  std::vector<CycleKind> kinds(k, CycleKind::Neither);
  for (size_t i = 0; i < k; ++i) {
    bool zeroRow = true, zeroColumn = true;
    for (size_t j = 0; j < k; ++j) {
      if (j < linking[i].size() && linking[i][j] != 0) zeroRow = false;
      if (i < linking[j].size() && linking[j][i] != 0) zeroColumn = false;
    }
    // Zero row and zero column at once means null-homologous: not a basis cycle.
    if (zeroRow && !zeroColumn) kinds[i] = CycleKind::Tunnel;
    if (zeroColumn && !zeroRow) kinds[i] = CycleKind::Handle;
  }
  return kinds;
}

int integerRank(const std::vector<std::vector<int64_t>>& m) {
  if (m.empty()) return 0;
  bool overflow = false;
  const int r = bareissRank<int64_t>(m, &overflow);
  if (!overflow) return r;
  // Minors of a 128 x 128 matrix outgrow 64 bits: redo with arbitrary precision.
  using Big = boost::multiprecision::cpp_int;
  std::vector<std::vector<Big>> big(m.size());
  for (size_t i = 0; i < m.size(); ++i) big[i].assign(m[i].begin(), m[i].end());
  return bareissRank<Big>(big, &overflow);
}

}  // namespace toricut

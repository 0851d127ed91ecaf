// Refined vertices nothing needs, dropped inside each input triangle
// (docs/algorithm.md §6.6, last step; the cut itself is the paper's Algorithm 2,
// §5.3, this only keeps its result on the user's triangles).
#include "decompose/drop_vertices.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_set>

#include "decompose/recertify.h"
#include "mesh/mesh.h"

namespace toricut {

namespace {

using Uv = std::array<double, 2>;

constexpr double kOnEdge = 1e-9;  // a barycentric coordinate this small: on the triangle's edge

// An input triangle's pieces: per part (label), its faces and their rim loop.
struct Share {
  int32_t label = -1, seed = -1;
  std::vector<int32_t> faces, rim, triangles;
};

// The rim of faces `fs` of m (the edges no other face of fs has, walked in the
// faces' orientation from its least vertex): false unless it is one simple loop.
bool walkShareRim(const Mesh& m, const std::vector<int32_t>& fs, std::vector<int32_t>& rim) {
  std::vector<std::array<int32_t, 3>> edges;  // (min, max, from) per face edge
  for (int32_t f : fs)
    for (int k = 0; k < 3; ++k) {
      const int32_t a = m.corner(f, k), b = m.corner(f, (k + 1) % 3);
      edges.push_back({std::min(a, b), std::max(a, b), a});
    }
  std::sort(edges.begin(), edges.end());
  std::vector<std::pair<int32_t, int32_t>> next;  // boundary edges a -> b
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j][0] == edges[i][0] && edges[j][1] == edges[i][1]) ++j;
    if (j - i == 1) {
      const int32_t a = edges[i][2], b = a == edges[i][0] ? edges[i][1] : edges[i][0];
      next.emplace_back(a, b);
    } else if (j - i > 2) {
      return false;
    }
    i = j;
  }
  if (next.size() < 3) return false;
  std::sort(next.begin(), next.end());
  for (size_t i = 1; i < next.size(); ++i)
    if (next[i].first == next[i - 1].first) return false;  // the rim touches itself
  rim.clear();
  int32_t v = next.front().first;
  do {
    rim.push_back(v);
    const auto it = std::lower_bound(next.begin(), next.end(), std::make_pair(v, INT32_MIN));
    if (it == next.end() || it->first != v) return false;
    v = it->second;
  } while (v != rim.front() && rim.size() <= next.size());
  return v == rim.front() && rim.size() == next.size();
}

// Below this, a turn in plane coordinates (the input triangle has area 1 in
// them) counts as none: the points are collinear.
constexpr double kFlat = 1e-12;

double turn(const Uv& a, const Uv& b, const Uv& c) {
  return (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
}

// A simple polygon in the plane of its input triangle (coordinates uv, in the
// triangle's orientation) cut into triangles of its own vertices: the fattest
// ear first (largest sine of its least angle in space), never a flat one,
// never one with another vertex on it. False when no such ear is left.
bool triangulatePolygon(std::vector<int32_t> poly, const std::vector<Uv>& uv, const Mesh& m,
                        std::vector<int32_t>& out) {
  double area = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Uv& p = uv[i];
    const Uv& q = uv[(i + 1) % poly.size()];
    area += p[0] * q[1] - p[1] * q[0];
  }
  if (area <= kFlat) return false;
  std::vector<Uv> at = uv;
  while (poly.size() > 3) {
    const size_t n = poly.size();
    size_t best = n;
    double bestAngle = -1;
    for (size_t i = 0; i < n; ++i) {
      const size_t a = (i + n - 1) % n, c = (i + 1) % n;
      if (turn(at[a], at[i], at[c]) <= kFlat) continue;
      bool empty = true;
      for (size_t j = 0; j < n && empty; ++j)
        if (j != a && j != i && j != c)
          empty = turn(at[a], at[i], at[j]) < -kFlat || turn(at[i], at[c], at[j]) < -kFlat ||
                  turn(at[c], at[a], at[j]) < -kFlat;
      if (!empty) continue;
      const double angle = leastAngleSine(m.position(poly[a]), m.position(poly[i]), m.position(poly[c]));
      if (angle > bestAngle) bestAngle = angle, best = i;
    }
    if (best == n) return false;
    out.insert(out.end(), {poly[(best + n - 1) % n], poly[best], poly[(best + 1) % n]});
    poly.erase(poly.begin() + static_cast<std::ptrdiff_t>(best));
    at.erase(at.begin() + static_cast<std::ptrdiff_t>(best));
  }
  if (turn(at[0], at[1], at[2]) <= kFlat) return false;
  out.insert(out.end(), poly.begin(), poly.end());
  return true;
}

// Whether p lies inside polygon poly or on its rim (up to kFlat).
bool inOrOn(const std::vector<Uv>& poly, const Uv& p) {
  int winding = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Uv& a = poly[i];
    const Uv& b = poly[(i + 1) % poly.size()];
    const double t = turn(a, b, p);
    const double along = (p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1]);
    const double l2 = (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]);
    if (std::abs(t) <= kFlat && along >= 0 && along <= l2) return true;
    if (a[1] <= p[1]) winding += b[1] > p[1] && t > 0;
    else winding -= b[1] <= p[1] && t < 0;
  }
  return winding != 0;
}

// Coordinates of point p in the plane of triangle (a, b, c): p = a + u (b - a) + v (c - a).
Uv planeCoordinates(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p) {
  const Vec3 e1 = b - a, e2 = c - a, d = p - a;
  const double g11 = dot(e1, e1), g12 = dot(e1, e2), g22 = dot(e2, e2), det = g11 * g22 - g12 * g12;
  const double b1 = dot(d, e1), b2 = dot(d, e2);
  return {(g22 * b1 - g12 * b2) / det, (g11 * b2 - g12 * b1) / det};
}

// The input triangles' faces, contiguous in r (first[t] .. first[t + 1]), and
// per vertex the input triangles it lies in. False if r is not ordered so.
struct Grouping {
  std::vector<int32_t> first;
  std::vector<std::vector<int32_t>> holders;
};

bool groupByInputTriangle(const Mesh& m, const std::vector<int32_t>& ancestor, size_t nt, Grouping& g) {
  const size_t nf = m.numTriangles();
  g.first.assign(nt + 1, 0);
  for (size_t f = 0; f < nf; ++f) {
    if (ancestor[f] < 0 || static_cast<size_t>(ancestor[f]) >= nt || (f > 0 && ancestor[f] < ancestor[f - 1]))
      return false;
    g.first[ancestor[f] + 1] = static_cast<int32_t>(f + 1);
  }
  for (size_t t = 1; t <= nt; ++t) g.first[t] = std::max(g.first[t], g.first[t - 1]);
  g.holders.assign(m.numVertices(), {});
  for (size_t t = 0; t < nt; ++t)
    for (int32_t f = g.first[t]; f < g.first[t + 1]; ++f)
      for (int k = 0; k < 3; ++k) {
        std::vector<int32_t>& h = g.holders[m.corner(f, k)];
        if (h.empty() || h.back() != static_cast<int32_t>(t)) h.push_back(static_cast<int32_t>(t));
      }
  return true;
}

// The vertices that must stay: the pinned ones, and on a border (an edge between two
// parts) but where the border runs on inside an input triangle (a refined
// vertex strictly inside one, on two border edges): there the chord between
// the vertices left on either side replaces it. Also the loops' edges
// between pinned vertices.
std::vector<uint8_t> neededVertices(const DecomposeResult& r, const std::vector<int32_t>& inputTriangles,
                                    int32_t inputVertices, const Grouping& g, const std::vector<uint8_t>& pinned,
                                    std::unordered_set<uint64_t>& loopEdges) {
  const Mesh& m = r.mesh;
  const size_t nf = m.numTriangles(), nv = m.numVertices();
  std::vector<uint8_t> needed(nv, 0), borderEdges(nv, 0);
  for (size_t v = 0; v < nv && v < pinned.size(); ++v) needed[v] = pinned[v];
  for (const auto* loops : {&r.terminals, &r.tunnels, &r.handles, &r.otherCycles})
    for (const std::vector<int32_t>& loop : *loops)
      for (size_t k = 0; k < loop.size(); ++k) {
        const int32_t u = loop[k], v = loop[(k + 1) % loop.size()];
        if (needed[u] && needed[v]) loopEdges.insert(edgeKey(u, v));
      }
  std::vector<std::pair<uint64_t, int32_t>> edgeLabels;
  edgeLabels.reserve(3 * nf);
  for (size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) edgeLabels.emplace_back(edgeKey(m.corner(f, k), m.corner(f, (k + 1) % 3)), r.labels[f]);
  std::sort(edgeLabels.begin(), edgeLabels.end());
  for (size_t i = 0, j; i < edgeLabels.size(); i = j) {
    bool border = false;
    for (j = i + 1; j < edgeLabels.size() && edgeLabels[j].first == edgeLabels[i].first; ++j)
      border = border || edgeLabels[j].second != edgeLabels[i].second;
    if (border)
      for (const uint64_t v : {edgeLabels[i].first >> 32, edgeLabels[i].first & 0xffffffffu})
        borderEdges[v] = static_cast<uint8_t>(std::min(borderEdges[v] + 1, 3));
  }
  for (size_t v = 0; v < nv; ++v) {
    if (!borderEdges[v] || needed[v]) continue;
    bool straight = v >= static_cast<size_t>(inputVertices) && borderEdges[v] == 2 && g.holders[v].size() == 1;
    if (straight) {
      const int32_t* c = &inputTriangles[3 * static_cast<size_t>(g.holders[v][0])];
      const Uv uv = planeCoordinates(m.position(c[0]), m.position(c[1]), m.position(c[2]), m.position(v));
      straight = uv[0] > kOnEdge && uv[1] > kOnEdge && 1 - uv[0] - uv[1] > kOnEdge;
    }
    needed[v] = !straight;
  }
  return needed;
}

// Input triangle t's shares, one per part, by label; false unless t is split
// into at most a few hundred faces and every share is a disk with every needed
// vertex and every loop edge it holds on its rim.
bool sharesOf(const DecomposeResult& r, const std::vector<int32_t>& inputTriangles, const Grouping& g, size_t t,
              const std::vector<uint8_t>& needed, const std::unordered_set<uint64_t>& loopEdges,
              std::vector<Share>& shares) {
  constexpr int32_t kMostFaces = 256;
  const Mesh& m = r.mesh;
  const int32_t f0 = g.first[t], f1 = g.first[t + 1];
  const int32_t a = inputTriangles[3 * t], b = inputTriangles[3 * t + 1], c = inputTriangles[3 * t + 2];
  if (f1 - f0 < 2 || f1 - f0 > kMostFaces || a == b || b == c || c == a) return false;
  for (int32_t f = f0; f < f1; ++f) {
    auto it = std::find_if(shares.begin(), shares.end(), [&](const Share& s) { return s.label == r.labels[f]; });
    if (it == shares.end()) it = shares.insert(shares.end(), Share{r.labels[f], -1, {}, {}, {}});
    it->faces.push_back(f);
    if (r.seedOf.size() == m.numTriangles()) it->seed = std::max(it->seed, r.seedOf[f]);
  }
  std::sort(shares.begin(), shares.end(), [](const Share& x, const Share& y) { return x.label < y.label; });
  for (Share& s : shares) {
    if (!walkShareRim(m, s.faces, s.rim)) return false;
    const std::unordered_set<int32_t> rimVertices(s.rim.begin(), s.rim.end());
    std::unordered_set<uint64_t> rimEdges;
    for (size_t k = 0; k < s.rim.size(); ++k) rimEdges.insert(edgeKey(s.rim[k], s.rim[(k + 1) % s.rim.size()]));
    for (int32_t f : s.faces)
      for (int k = 0; k < 3; ++k) {
        const int32_t u = m.corner(f, k), v = m.corner(f, (k + 1) % 3);
        const uint64_t e = edgeKey(u, v);
        if ((needed[u] && !rimVertices.count(u)) || (!rimEdges.count(e) && loopEdges.count(e))) return false;
      }
  }
  return true;
}

// Whether no two edges of the closed polygon meet but at their shared end.
bool simplePolygon(const std::vector<Uv>& uv) {
  const size_t n = uv.size();
  auto side = [&](const Uv& a, const Uv& b, const Uv& c) {
    const double t = turn(a, b, c);
    return t > kFlat ? 1 : t < -kFlat ? -1 : 0;
  };
  auto onSegment = [&](const Uv& a, const Uv& b, const Uv& p) {
    return std::min(a[0], b[0]) - kFlat <= p[0] && p[0] <= std::max(a[0], b[0]) + kFlat &&
           std::min(a[1], b[1]) - kFlat <= p[1] && p[1] <= std::max(a[1], b[1]) + kFlat;
  };
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share an end
      const Uv &a = uv[i], &b = uv[(i + 1) % n], &c = uv[j], &d = uv[(j + 1) % n];
      const int s1 = side(a, b, c), s2 = side(a, b, d), s3 = side(c, d, a), s4 = side(c, d, b);
      if (s1 * s2 < 0 && s3 * s4 < 0) return false;
      if ((s1 == 0 && onSegment(a, b, c)) || (s2 == 0 && onSegment(a, b, d)) || (s3 == 0 && onSegment(c, d, a)) ||
          (s4 == 0 && onSegment(c, d, b)))
        return false;
    }
  return true;
}

// t's shares triangulated from their rims without the dropped vertices; false
// unless the polygons tile t (area 1 in t's plane coordinates) with no vertex
// of one on or in another.
bool retriangulate(const Mesh& m, const int32_t* corners, const std::vector<uint8_t>& dropped,
                   std::vector<Share>& shares) {
  const Vec3 a = m.position(corners[0]), b = m.position(corners[1]), c = m.position(corners[2]);
  std::vector<std::vector<int32_t>> polys;
  std::vector<std::vector<Uv>> uvs;
  double area = 0;
  for (Share& s : shares) {
    std::vector<int32_t> poly;
    std::vector<Uv> uv;
    for (int32_t v : s.rim)
      if (!dropped[v]) poly.push_back(v), uv.push_back(planeCoordinates(a, b, c, m.position(v)));
    s.triangles.clear();
    if (poly.size() < 3 || !simplePolygon(uv) || !triangulatePolygon(poly, uv, m, s.triangles)) return false;
    for (size_t i = 0; i < uv.size(); ++i) area += turn({0, 0}, uv[i], uv[(i + 1) % uv.size()]);
    polys.push_back(std::move(poly));
    uvs.push_back(std::move(uv));
  }
  if (std::abs(area - 1) > 1e-9) return false;
  for (size_t i = 0; i < polys.size(); ++i)
    for (size_t j = 0; j < polys.size(); ++j)
      for (size_t k = 0; k < polys[j].size() && i != j; ++k)
        if (std::find(polys[i].begin(), polys[i].end(), polys[j][k]) == polys[i].end() && inOrOn(uvs[i], uvs[j][k]))
          return false;
  return true;
}

}  // namespace

DroppedVertices dropUnneededVertices(const std::vector<int32_t>& inputTriangles, int32_t inputVertices,
                                     const std::vector<int32_t>& ancestor, const std::vector<uint8_t>& pinned,
                                     DecomposeResult& r) {
  DroppedVertices out;
  const Mesh& m = r.mesh;
  const size_t nf = m.numTriangles(), nv = m.numVertices(), nt = inputTriangles.size() / 3;
  Grouping g;
  if (ancestor.size() != nf || r.labels.size() != nf || nv <= static_cast<size_t>(inputVertices) ||
      !groupByInputTriangle(m, ancestor, nt, g))
    return out;
  std::unordered_set<uint64_t> loopEdges;
  const std::vector<uint8_t> needed = neededVertices(r, inputTriangles, inputVertices, g, pinned, loopEdges);
  std::vector<std::vector<Share>> shares(nt);
  std::vector<uint8_t> eligible(nt, 0);
  for (size_t t = 0; t < nt; ++t) eligible[t] = sharesOf(r, inputTriangles, g, t, needed, loopEdges, shares[t]);

  // Dropped: the unneeded refined vertices all of whose input triangles are
  // triangulated again; one that cannot be keeps its faces, and the drops are redone.
  std::vector<uint8_t> dropped(nv, 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t v = static_cast<size_t>(inputVertices); v < nv; ++v)
      dropped[v] = !needed[v] && !g.holders[v].empty() &&
                   std::all_of(g.holders[v].begin(), g.holders[v].end(), [&](int32_t t) { return eligible[t] != 0; });
    for (size_t t = 0; t < nt; ++t)
      if (eligible[t] && !retriangulate(m, &inputTriangles[3 * t], dropped, shares[t])) eligible[t] = 0, changed = true;
  }
  out.count = static_cast<size_t>(std::count(dropped.begin(), dropped.end(), uint8_t{1}));
  if (out.count == 0) return out;

  DecomposeResult s;
  std::vector<int32_t>& id = out.id;
  id.assign(nv, -1);
  for (size_t v = 0; v < nv; ++v)
    if (!dropped[v]) {
      id[v] = static_cast<int32_t>(s.mesh.positions.size() / 3);
      for (int k = 0; k < 3; ++k) s.mesh.positions.push_back(m.positions[3 * v + k]);
    }
  const bool seeds = r.seedOf.size() == nf, origins = r.inputTriangle.size() == nf;
  auto emit = [&](int32_t u, int32_t v, int32_t w, int32_t label, int32_t seed, int32_t origin) {
    s.mesh.triangles.insert(s.mesh.triangles.end(), {id[u], id[v], id[w]});
    s.labels.push_back(label);
    if (seeds) s.seedOf.push_back(seed);
    if (origins) s.inputTriangle.push_back(origin);
  };
  for (size_t t = 0; t < nt; ++t) {
    const int32_t f0 = g.first[t], f1 = g.first[t + 1];
    if (!eligible[t]) {
      for (int32_t f = f0; f < f1; ++f)
        emit(m.corner(f, 0), m.corner(f, 1), m.corner(f, 2), r.labels[f], seeds ? r.seedOf[f] : -1,
             origins ? r.inputTriangle[f] : -1);
      continue;
    }
    for (const Share& sh : shares[t])
      for (size_t k = 0; k < sh.triangles.size(); k += 3)
        emit(sh.triangles[k], sh.triangles[k + 1], sh.triangles[k + 2], sh.label, sh.seed,
             origins ? r.inputTriangle[f0] : -1);
  }
  out.rim.assign(nt, {});  // the new rims of the triangles triangulated again
  for (size_t t = 0; t < nt; ++t) {
    std::vector<int32_t> faces(static_cast<size_t>(g.first[t + 1] - g.first[t]));
    for (size_t k = 0; k < faces.size(); ++k) faces[k] = g.first[t] + static_cast<int32_t>(k);
    std::vector<int32_t> rim;
    if (eligible[t] && walkShareRim(m, faces, rim))
      for (int32_t v : rim)
        if (id[v] >= 0) out.rim[t].push_back(id[v]);
  }
  takeMesh(r, std::move(s));
  return out;
}

}  // namespace toricut

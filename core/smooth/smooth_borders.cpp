// Smooth borders: harmonic level sets in a band round each border (see
// smooth_borders.h and docs/algorithm.md §6.9).
#include "smooth/smooth_borders.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <new>
#include <utility>

#include "mesh/disjoint_sets.h"
#include "mesh/position_set.h"

namespace toricut {

namespace {

// The combinatorics the stage needs, built from the triangles alone (the
// welded mesh may carry dropped faces and non-manifold spots: those are simply
// not "clean" and stay out of every band).
struct Topology {
  int32_t nv = 0, nf = 0;
  std::vector<int32_t> vfStart, vf;               // vertex -> incident faces (CSR)
  std::vector<int32_t> adjStart, adj;             // vertex -> neighbours (CSR, via edges of non-degenerate faces)
  std::vector<uint64_t> edgeKeys;                 // sorted
  std::vector<std::array<int32_t, 2>> edgeFaces;  // first two faces
  std::vector<int32_t> edgeCount;                 // faces on the edge

  int32_t findEdge(int32_t a, int32_t b) const {
    const uint64_t k = edgeKey(a, b);
    auto it = std::lower_bound(edgeKeys.begin(), edgeKeys.end(), k);
    return it != edgeKeys.end() && *it == k ? static_cast<int32_t>(it - edgeKeys.begin()) : -1;
  }
};

// Disjoint sets of the border points one border passes (sparse ids: vertices,
// and crossings numbered from nv), each point an element from its first use.
struct BorderPoints {
  std::map<int32_t, int32_t> element;
  DisjointSets sets;

  int32_t find(int32_t point) {
    const auto ins = element.emplace(point, static_cast<int32_t>(sets.size()));
    if (ins.second) sets.add();
    return sets.find(ins.first->second);
  }
  void unite(int32_t a, int32_t b) { sets.unite(find(a), find(b)); }
  // The border's connected pieces (points used: joined, or asked for with find).
  size_t pieces() const {
    size_t n = 0;
    for (size_t x = 0; x < sets.size(); ++x) n += sets.parent[x] == int32_t(x);
    return n;
  }
};

void buildTopology(const Mesh& m, Topology& t) {
  t.nv = static_cast<int32_t>(m.numVertices());
  t.nf = static_cast<int32_t>(m.numTriangles());
  t.vfStart.assign(t.nv + 1, 0);
  for (int32_t f = 0; f < t.nf; ++f)
    for (int j = 0; j < 3; ++j) ++t.vfStart[m.corner(f, j) + 1];
  for (int32_t v = 0; v < t.nv; ++v) t.vfStart[v + 1] += t.vfStart[v];
  t.vf.resize(t.vfStart[t.nv]);
  {
    std::vector<int32_t> fill(t.vfStart.begin(), t.vfStart.end() - 1);
    for (int32_t f = 0; f < t.nf; ++f)
      for (int j = 0; j < 3; ++j) t.vf[fill[m.corner(f, j)]++] = f;
  }
  std::vector<std::pair<uint64_t, int32_t>> half;
  half.reserve(3 * static_cast<size_t>(t.nf));
  for (int32_t f = 0; f < t.nf; ++f)
    for (int j = 0; j < 3; ++j) {
      const int32_t a = m.corner(f, j), b = m.corner(f, (j + 1) % 3);
      if (a != b) half.emplace_back(edgeKey(a, b), f);
    }
  std::sort(half.begin(), half.end());
  for (size_t i = 0; i < half.size();) {
    const uint64_t k = half[i].first;
    std::array<int32_t, 2> fs = {-1, -1};
    int32_t c = 0;
    for (; i < half.size() && half[i].first == k; ++i) {
      if (c < 2) fs[c] = half[i].second;
      ++c;
    }
    t.edgeKeys.push_back(k);
    t.edgeFaces.push_back(fs);
    t.edgeCount.push_back(c);
  }
  t.adjStart.assign(t.nv + 1, 0);
  for (uint64_t k : t.edgeKeys) ++t.adjStart[(k >> 32) + 1], ++t.adjStart[(k & 0xffffffffu) + 1];
  for (int32_t v = 0; v < t.nv; ++v) t.adjStart[v + 1] += t.adjStart[v];
  t.adj.resize(t.adjStart[t.nv]);
  std::vector<int32_t> fill(t.adjStart.begin(), t.adjStart.end() - 1);
  for (uint64_t k : t.edgeKeys) {
    const int32_t a = static_cast<int32_t>(k >> 32), b = static_cast<int32_t>(k & 0xffffffffu);
    t.adj[fill[a]++] = b;
    t.adj[fill[b]++] = a;
  }
}

// The link of v as a cycle of neighbours, or empty when v is not an interior
// manifold vertex of part faces (some face labelled < 0, an edge without
// exactly two faces, or a fan that is not one disk).
std::vector<int32_t> linkCycle(const Mesh& m, const Topology& t, const std::vector<int32_t>& labels, int32_t v) {
  const int32_t deg = t.vfStart[v + 1] - t.vfStart[v];
  if (deg < 3 || t.adjStart[v + 1] - t.adjStart[v] != deg) return {};
  std::vector<std::pair<int32_t, int32_t>> links;  // per face: the two other corners
  for (int32_t i = t.vfStart[v]; i < t.vfStart[v + 1]; ++i) {
    const int32_t f = t.vf[i];
    if (labels[f] < 0) return {};
    int32_t o[2], n = 0;
    for (int j = 0; j < 3; ++j)
      if (m.corner(f, j) != v) {
        if (n == 2) return {};
        o[n++] = m.corner(f, j);
      }
    if (n != 2 || o[0] == o[1]) return {};
    links.emplace_back(o[0], o[1]);
  }
  for (int32_t i = t.adjStart[v]; i < t.adjStart[v + 1]; ++i) {
    const int32_t e = t.findEdge(v, t.adj[i]);
    if (e < 0 || t.edgeCount[e] != 2) return {};
  }
  // Walk: every neighbour appears in exactly two link edges.
  std::vector<int32_t> cycle{links[0].first, links[0].second};
  std::vector<uint8_t> used(links.size(), 0);
  used[0] = 1;
  while (cycle.size() < links.size()) {
    const int32_t last = cycle.back(), prev = cycle[cycle.size() - 2];
    int32_t next = -1;
    for (size_t i = 0; i < links.size(); ++i) {
      if (used[i]) continue;
      if (links[i].first == last && links[i].second != prev) next = links[i].second;
      else if (links[i].second == last && links[i].first != prev) next = links[i].first;
      else continue;
      used[i] = 1;
      break;
    }
    if (next < 0 || std::find(cycle.begin(), cycle.end(), next) != cycle.end()) return {};
    cycle.push_back(next);
  }
  // The closing link edge must exist and be unused.
  for (size_t i = 0; i < links.size(); ++i)
    if (!used[i]) {
      const bool closes = (links[i].first == cycle.back() && links[i].second == cycle.front()) ||
                          (links[i].second == cycle.back() && links[i].first == cycle.front());
      return closes ? cycle : std::vector<int32_t>{};
    }
  return {};
}

// The face that holds v, a and b (a, b consecutive in v's link).
int32_t faceOf3(const Mesh& m, const Topology& t, int32_t v, int32_t a, int32_t b) {
  for (int32_t i = t.vfStart[v]; i < t.vfStart[v + 1]; ++i) {
    const int32_t f = t.vf[i];
    bool ha = false, hb = false;
    for (int j = 0; j < 3; ++j) ha |= m.corner(f, j) == a, hb |= m.corner(f, j) == b;
    if (ha && hb) return f;
  }
  return -1;
}

double cotangent(const Vec3& apex, const Vec3& p, const Vec3& q) {
  const Vec3 a = p - apex, b = q - apex;
  const double s = norm(cross(a, b));
  return s > 0 ? dot(a, b) / s : 0.0;
}

constexpr int32_t kNone = -1;

struct Pair {
  int32_t a = 0, b = 0;  // labels, a < b: phi = 0 on the a side, 1 on the b side
};

// What every step reads: the mesh, its combinatorics, the labels, the pairs of
// adjacent parts and the band's half-width k.
struct Context {
  const Mesh& m;
  const Topology& t;
  const std::vector<int32_t>& labels;
  std::vector<Pair> pairs;
  std::vector<std::vector<int32_t>> sources;  // per pair: its border vertices (with repeats)
  int32_t k = 1;
};

// Pairs of adjacent parts, and their border vertices.
void borderPairs(Context& c) {
  const Topology& t = c.t;
  std::map<std::pair<int32_t, int32_t>, int32_t> pairIndex;
  for (size_t e = 0; e < t.edgeKeys.size(); ++e) {
    if (t.edgeCount[e] != 2) continue;
    const int32_t la = c.labels[t.edgeFaces[e][0]], lb = c.labels[t.edgeFaces[e][1]];
    if (la < 0 || lb < 0 || la == lb) continue;
    const auto key = std::make_pair(std::min(la, lb), std::max(la, lb));
    auto ins = pairIndex.emplace(key, static_cast<int32_t>(c.pairs.size()));
    if (ins.second) {
      c.pairs.push_back({key.first, key.second});
      c.sources.emplace_back();
    }
    c.sources[ins.first->second].push_back(static_cast<int32_t>(t.edgeKeys[e] >> 32));
    c.sources[ins.first->second].push_back(static_cast<int32_t>(t.edgeKeys[e] & 0xffffffffu));
  }
}

// Pure label of v (all faces one label >= 0), else -1 (mixed) / -3 (a face < 0 or none).
int32_t pureLabel(const Context& c, int32_t v) {
  int32_t l = -3;
  for (int32_t i = c.t.vfStart[v]; i < c.t.vfStart[v + 1]; ++i) {
    const int32_t x = c.labels[c.t.vf[i]];
    if (x < 0) return -3;
    if (l == -3) l = x;
    else if (l != x) return -1;
  }
  return l;
}

// The band round every border (docs/algorithm.md §6.9, step 1), and the level
// set on it (steps 2-3).
struct Band {
  std::vector<int32_t> p1, d1, d2;         // per vertex: nearest pair and ring distances to the nearest two pairs
  std::vector<std::vector<int32_t>> link;  // per vertex near a border: its link cycle (empty: not clean)
  std::vector<int32_t> pure;               // per vertex near a border: pureLabel
  std::vector<int32_t> cand;               // per vertex: the pair it is a candidate of
  std::vector<int8_t> mixed, pinched;      // per candidate: on the border; passed by it more than once
  std::vector<int32_t> freeOf, anchorOf;   // per vertex: the pair it is free / an anchor in
  std::vector<std::vector<int32_t>> freeList;
  std::vector<int32_t> facePair;  // per face: the pair of its free vertex
  std::vector<std::vector<int32_t>> facesOfPair;
  std::vector<double> phi;
  std::vector<uint8_t> snapped;

  int32_t pureOf(const Context& c, int32_t v) const { return p1[v] != kNone ? pure[v] : pureLabel(c, v); }
};

// The nearest two pairs of every vertex within k+1 rings (BFS per pair).
void nearestPairs(const Context& c, Band& b) {
  const Topology& t = c.t;
  const int32_t nv = t.nv, far = std::numeric_limits<int32_t>::max();
  b.p1.assign(nv, kNone);
  b.d1.assign(nv, far);
  b.d2.assign(nv, far);
  std::vector<int32_t> dist(nv, -1), touched;
  for (int32_t p = 0; p < static_cast<int32_t>(c.pairs.size()); ++p) {
    std::vector<int32_t> queue;
    for (int32_t v : c.sources[p])
      if (dist[v] < 0) dist[v] = 0, queue.push_back(v), touched.push_back(v);
    for (size_t q = 0; q < queue.size(); ++q) {
      const int32_t v = queue[q];
      if (dist[v] >= c.k + 1) continue;
      for (int32_t i = t.adjStart[v]; i < t.adjStart[v + 1]; ++i) {
        const int32_t n = t.adj[i];
        if (dist[n] >= 0) continue;
        dist[n] = dist[v] + 1;
        queue.push_back(n);
        touched.push_back(n);
      }
    }
    for (int32_t v : touched) {
      const int32_t d = dist[v];
      if (d < b.d1[v]) {
        b.d2[v] = b.d1[v];
        b.d1[v] = d;
        b.p1[v] = p;
      } else if (d < b.d2[v]) {
        b.d2[v] = d;
      }
      dist[v] = -1;
    }
    touched.clear();
  }
}

// Vertices kept out of every band: the caller's (the terminal loops), and those
// of border edges on concave creases: eq. (1)'s beta term put the border there
// (paper §5.4), so it stays. Orientation from the faces' own winding; an edge
// both faces run the same way is skipped.
std::vector<uint8_t> protectedVertices(const Context& c, const SmoothBordersInput& in) {
  const Mesh& m = c.m;
  const Topology& t = c.t;
  std::vector<uint8_t> isProtected(t.nv, 0);
  if (in.protectedVertices)
    for (int32_t v : *in.protectedVertices)
      if (v >= 0 && v < t.nv) isProtected[v] = 1;
  if (in.options.creaseDegrees >= 180) return isProtected;
  const double cosCrease = std::cos(in.options.creaseDegrees * 3.14159265358979323846 / 180.0);
  for (size_t e = 0; e < t.edgeKeys.size(); ++e) {
    if (t.edgeCount[e] != 2) continue;
    const int32_t f0 = t.edgeFaces[e][0], f1 = t.edgeFaces[e][1];
    if (c.labels[f0] < 0 || c.labels[f1] < 0 || c.labels[f0] == c.labels[f1]) continue;
    const int32_t a = static_cast<int32_t>(t.edgeKeys[e] >> 32), b = static_cast<int32_t>(t.edgeKeys[e] & 0xffffffffu);
    auto runs = [&](int32_t f) {  // +1: f runs a -> b
      for (int j = 0; j < 3; ++j)
        if (m.corner(f, j) == a && m.corner(f, (j + 1) % 3) == b) return 1;
      return -1;
    };
    if (runs(f0) == runs(f1)) continue;
    auto normalOf = [&](int32_t f) {
      const Vec3 p0 = m.position(m.corner(f, 0));
      return normalized(cross(m.position(m.corner(f, 1)) - p0, m.position(m.corner(f, 2)) - p0));
    };
    int32_t w1 = -1;
    for (int j = 0; j < 3; ++j)
      if (m.corner(f1, j) != a && m.corner(f1, j) != b) w1 = m.corner(f1, j);
    const Vec3 n0 = normalOf(f0), n1 = normalOf(f1);
    if (w1 >= 0 && dot(n0, m.position(w1) - m.position(a)) > 0 && dot(n0, n1) < cosCrease)
      isProtected[a] = isProtected[b] = 1;
  }
  return isProtected;
}

// Candidates: within k rings of one pair's border and at least two rings
// nearer to it than to any other pair's (so candidates of two pairs are never
// neighbours, and no face has free vertices of two pairs), clean with clean
// neighbours, not protected, only that pair's two labels, and when on the
// border, a simple border vertex (two label changes round it).
void markCandidates(const Context& c, const std::vector<uint8_t>& isProtected, const std::vector<int32_t>* frozenLabels,
                    Band& b) {
  const Topology& t = c.t;
  const int32_t nv = t.nv, np = static_cast<int32_t>(c.pairs.size());
  b.link.assign(nv, {});
  b.pure.assign(nv, -3);
  std::vector<uint8_t> clean(nv, 0);
  for (int32_t v = 0; v < nv; ++v)
    if (b.p1[v] != kNone) {
      b.link[v] = linkCycle(c.m, t, c.labels, v);
      clean[v] = !b.link[v].empty();
    }
  std::vector<uint8_t> pairFrozen(np, 0);
  if (frozenLabels)
    for (int32_t p = 0; p < np; ++p)
      for (int32_t l : *frozenLabels) pairFrozen[p] |= l == c.pairs[p].a || l == c.pairs[p].b;
  b.cand.assign(nv, kNone);
  b.mixed.assign(nv, 0);
  b.pinched.assign(nv, 0);
  for (int32_t v = 0; v < nv; ++v) {
    if (b.p1[v] == kNone || pairFrozen[b.p1[v]] || b.d1[v] > c.k || b.d2[v] <= b.d1[v] + 1 || !clean[v] ||
        isProtected[v])
      continue;
    bool ok = true;
    for (int32_t i = t.adjStart[v]; i < t.adjStart[v + 1] && ok; ++i) ok = clean[t.adj[i]] != 0;
    if (!ok) continue;
    const Pair& pr = c.pairs[b.p1[v]];
    const std::vector<int32_t>& lk = b.link[v];
    const size_t n = lk.size();
    std::vector<int32_t> fanLabels(n);
    for (size_t i = 0; i < n; ++i) {
      const int32_t f = faceOf3(c.m, t, v, lk[i], lk[(i + 1) % n]);
      fanLabels[i] = f < 0 ? -3 : c.labels[f];
      if (fanLabels[i] != pr.a && fanLabels[i] != pr.b) ok = false;
    }
    if (!ok) continue;
    int changes = 0;
    for (size_t i = 0; i < n; ++i) changes += fanLabels[i] != fanLabels[(i + 1) % n];
    b.cand[v] = b.p1[v];
    b.mixed[v] = changes != 0;
    b.pinched[v] = changes > 2;  // the border passes v more than once: free, or nothing
  }
  for (int32_t v = 0; v < nv; ++v)
    if (b.p1[v] != kNone) b.pure[v] = pureLabel(c, v);
}

// Per pair: free vertices (all neighbours pure a/b, or mixed candidates of
// the pair) and anchors (mixed candidates that are not free); the faces of
// each pair: those with a free vertex of it (at most one pair: free vertices
// of different pairs are never neighbours).
void markFreeAndAnchors(const Context& c, Band& b) {
  const Topology& t = c.t;
  const int32_t nv = t.nv, np = static_cast<int32_t>(c.pairs.size());
  b.freeOf.assign(nv, kNone);
  b.anchorOf.assign(nv, kNone);
  // A pinched candidate (the border passes it twice) may only be free: it
  // leaves S when it is not (fixpoint, shrinking).
  std::vector<uint8_t> inCand(nv, 0);
  for (int32_t v = 0; v < nv; ++v) inCand[v] = b.cand[v] != kNone;
  auto inS = [&](int32_t n, int32_t p) {
    if (n < 0 || n >= nv) return false;
    const int32_t l = b.pureOf(c, n);
    if (l == c.pairs[p].a || l == c.pairs[p].b) return true;
    return b.cand[n] == p && b.mixed[n] && inCand[n];
  };
  auto allNeighboursInS = [&](int32_t v, int32_t p) {
    for (int32_t i = t.adjStart[v]; i < t.adjStart[v + 1]; ++i)
      if (!inS(t.adj[i], p)) return false;
    return true;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (int32_t v = 0; v < nv; ++v)
      if (inCand[v] && b.pinched[v] && !allNeighboursInS(v, b.cand[v])) inCand[v] = 0, changed = true;
  }
  b.freeList.assign(np, {});
  for (int32_t v = 0; v < nv; ++v) {
    if (!inCand[v]) continue;
    const int32_t p = b.cand[v];
    if (allNeighboursInS(v, p)) {
      b.freeOf[v] = p;
      b.freeList[p].push_back(v);
    } else if (b.mixed[v]) {
      b.anchorOf[v] = p;
    }
  }
  b.facePair.assign(t.nf, kNone);
  for (int32_t f = 0; f < t.nf; ++f)
    for (int j = 0; j < 3; ++j)
      if (b.freeOf[c.m.corner(f, j)] != kNone) b.facePair[f] = b.freeOf[c.m.corner(f, j)];
  b.facesOfPair.assign(np, {});
  for (int32_t f = 0; f < t.nf; ++f)
    if (b.facePair[f] != kNone) b.facesOfPair[b.facePair[f]].push_back(f);
  b.phi.assign(nv, 0.0);
  b.snapped.assign(nv, 0);
}

// phi at v for pair p: solved on free vertices, 1/2 on anchors, and
// 1/2 -/+ (ring distance to the pair's border) / (2(k+1)) on pure a / b
// vertices (0 and 1 at k+1 rings). Proportional to the distance, not 0/1 at
// whatever depth the band reaches, so a band cut short on one side (another
// border near) does not pull the level set towards that side.
double value(const Context& c, const Band& b, int32_t v, int32_t p) {
  if (b.freeOf[v] == p) return b.phi[v];
  if (b.anchorOf[v] == p) return 0.5;
  const int32_t l = b.pureOf(c, v);
  const int32_t d = b.p1[v] == p ? b.d1[v] : std::min(b.d2[v], c.k + 1);
  const double off = 0.5 * std::min(1.0, std::max(1, d) / static_cast<double>(c.k + 1));
  return l == c.pairs[p].a ? 0.5 - off : 0.5 + off;
}

// The side of the level set v is on: -1 (a), +1 (b), 0 (on it).
int sideOf(const Context& c, const Band& b, int32_t v, int32_t p) {
  if (b.anchorOf[v] == p || (b.freeOf[v] == p && b.snapped[v])) return 0;
  return value(c, b, v, p) < 0.5 ? -1 : 1;
}

int32_t labelOfSide(const Context& c, int s, int32_t p) { return s < 0 ? c.pairs[p].a : c.pairs[p].b; }

// Step 2: the Dirichlet problem on the pair's free vertices, clamped
// cotangent weights (SimplicialLDLT). False when the solver fails.
bool solveLevelSet(const Context& c, const SmoothBordersOptions& opt, int32_t p, Band& b) {
  const Topology& t = c.t;
  const Mesh& m = c.m;
  const std::vector<int32_t>& U = b.freeList[p];
  std::map<int32_t, int32_t> idx;
  for (size_t i = 0; i < U.size(); ++i) idx[U[i]] = static_cast<int32_t>(i);
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(U.size()));
  for (size_t i = 0; i < U.size(); ++i) {
    const int32_t u = U[i];
    double diag = 0;
    for (int32_t a = t.adjStart[u]; a < t.adjStart[u + 1]; ++a) {
      const int32_t n = t.adj[a];
      const int32_t e = t.findEdge(u, n);
      double cot = 0;
      for (int s = 0; s < 2; ++s) {
        const int32_t f = t.edgeFaces[e][s];
        int32_t apex = -1;
        for (int j = 0; j < 3; ++j)
          if (m.corner(f, j) != u && m.corner(f, j) != n) apex = m.corner(f, j);
        if (apex >= 0) cot += cotangent(m.position(apex), m.position(u), m.position(n));
      }
      const double w = std::min(1e3, std::max(opt.minWeight, 0.5 * cot));
      diag += w;
      auto it = idx.find(n);
      if (it != idx.end()) trip.emplace_back(static_cast<int>(i), it->second, -w);
      else rhs[static_cast<Eigen::Index>(i)] += w * value(c, b, n, p);
    }
    trip.emplace_back(static_cast<int>(i), static_cast<int>(i), diag);
  }
  Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(U.size()), static_cast<Eigen::Index>(U.size()));
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  if (solver.info() != Eigen::Success) return false;
  const Eigen::VectorXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !x.allFinite()) return false;
  for (size_t i = 0; i < U.size(); ++i) b.phi[U[i]] = std::min(1.0, std::max(0.0, x[static_cast<Eigen::Index>(i)]));
  return true;
}

// Step 4's snapping: crossings that lie close to a free vertex move onto it,
// where its link then changes side exactly twice (no pinch) and no neighbour
// is on the curve. Returns how many did.
int32_t snapCrossings(const Context& c, const SmoothBordersOptions& opt, int32_t p, Band& b) {
  const Topology& t = c.t;
  int32_t count = 0;
  for (int32_t u : b.freeList[p]) {
    const int su = sideOf(c, b, u, p);
    bool close = false;
    for (int32_t a = t.adjStart[u]; a < t.adjStart[u + 1] && !close; ++a) {
      const int32_t n = t.adj[a];
      const int sn = sideOf(c, b, n, p);
      if (sn == 0 || sn == su) continue;
      const double vu = value(c, b, u, p), vn = value(c, b, n, p);
      const double tu = (0.5 - vu) / (vn - vu);  // from u
      close = tu < opt.snapFraction;
    }
    if (!close) continue;
    const std::vector<int32_t>& lk = b.link[u];
    bool ok = true;
    int changes = 0;
    for (size_t i = 0; i < lk.size() && ok; ++i) {
      const int s0 = sideOf(c, b, lk[i], p), s1 = sideOf(c, b, lk[(i + 1) % lk.size()], p);
      ok = s0 != 0 && s1 != 0;
      changes += s0 != s1;
    }
    if (!ok || changes != 2) continue;
    b.snapped[u] = 1;
    b.phi[u] = 0.5;
    ++count;
  }
  return count;
}

// Step 3: the level set must have as many pieces as the old border inside the
// pair's faces, and join the anchors as the old border did. The maximum
// principle rules out islands, not a level set that passes a hole on the
// other side: where the band reaches round the corner of a hole (a pair of
// pants, not an annulus; coarse meshes, thin bars) one border loop could
// become two. And where the band meets the untouched border at four or more
// anchors, another pairing would change the parts' topology. Union-find over
// border points (vertices; crossings as nv + index), once along the old
// border edges and once along the new border, inside the pair's faces. The
// new border must not be longer either (a straightened border is shorter).
bool sameBorderPieces(const Context& c, const Band& b, int32_t p) {
  const Mesh& m = c.m;
  const Topology& t = c.t;
  const int32_t nv = t.nv;
  std::map<uint64_t, int32_t> crossingNode;
  std::map<int32_t, uint64_t> keyOfNode;
  auto node = [&](uint64_t key) {
    auto ins = crossingNode.emplace(key, nv + static_cast<int32_t>(crossingNode.size()));
    keyOfNode[ins.first->second] = key;
    return ins.first->second;
  };
  BorderPoints oldBorder, newBorder;
  double oldLength = 0, newLength = 0;
  auto pointOf = [&](int32_t nodeId) -> Vec3 {
    if (nodeId < nv) return m.position(nodeId);
    const uint64_t key = keyOfNode[nodeId];
    const int32_t lo = static_cast<int32_t>(key >> 32), hi = static_cast<int32_t>(key & 0xffffffffu);
    const double vl = value(c, b, lo, p), vh = value(c, b, hi, p);
    const double sp = std::min(0.999, std::max(0.001, (0.5 - vl) / (vh - vl)));
    return m.position(lo) + sp * (m.position(hi) - m.position(lo));
  };
  auto newLabel = [&](int32_t f) -> int32_t {  // uniform new label of a face, or -9 when split
    if (b.facePair[f] != p) return c.labels[f];
    int neg = 0, pos = 0;
    for (int j = 0; j < 3; ++j) {
      const int sj = sideOf(c, b, m.corner(f, j), p);
      neg += (sj < 0), pos += (sj > 0);
    }
    if (neg && pos) return -9;
    return neg ? c.pairs[p].a : pos ? c.pairs[p].b : c.labels[f];
  };
  for (int32_t f : b.facesOfPair[p]) {
    const int32_t cr[3] = {m.corner(f, 0), m.corner(f, 1), m.corner(f, 2)};
    int sd[3];
    for (int j = 0; j < 3; ++j) sd[j] = sideOf(c, b, cr[j], p);
    const bool neg = sd[0] < 0 || sd[1] < 0 || sd[2] < 0;
    const bool pos = sd[0] > 0 || sd[1] > 0 || sd[2] > 0;
    if (neg && pos) {
      std::vector<int32_t> ends;
      for (int j = 0; j < 3; ++j) {
        if (sd[j] == 0) ends.push_back(cr[j]);
        const int x = sd[j], y = sd[(j + 1) % 3];
        if (x * y < 0) ends.push_back(node(edgeKey(cr[j], cr[(j + 1) % 3])));
      }
      if (ends.size() == 2) {
        newBorder.unite(ends[0], ends[1]);
        newLength += norm(pointOf(ends[0]) - pointOf(ends[1]));
      }
    }
    for (int j = 0; j < 3; ++j) {
      const int32_t x = cr[j], y = cr[(j + 1) % 3];
      const int32_t e = t.findEdge(x, y);
      if (e < 0 || t.edgeCount[e] != 2) continue;
      const int32_t g = t.edgeFaces[e][0] == f ? t.edgeFaces[e][1] : t.edgeFaces[e][0];
      // Edges inside the pair's faces count once (from the face with the smaller id, or the only one).
      const bool once = b.facePair[g] != p || f < g;
      if (c.labels[f] != c.labels[g]) {
        oldBorder.unite(x, y);
        if (once) oldLength += norm(m.position(x) - m.position(y));
      }
      const int32_t lf = newLabel(f), lg = newLabel(g);
      if (sd[j] == 0 && sd[(j + 1) % 3] == 0 && lf != -9 && lg != -9 && lf != lg) {
        newBorder.unite(x, y);
        if (once) newLength += norm(m.position(x) - m.position(y));
      }
    }
  }
  for (int32_t v = 0; v < nv; ++v)  // the anchors count as pieces even where no border passes them
    if (b.anchorOf[v] == p) oldBorder.find(v), newBorder.find(v);
  std::map<int32_t, int32_t> oldToNew, newToOld;
  bool same = oldBorder.pieces() == newBorder.pieces() && newLength <= oldLength;
  for (int32_t v = 0; v < nv && same; ++v) {
    if (b.anchorOf[v] != p) continue;
    const int32_t ro = oldBorder.find(v), rn = newBorder.find(v);
    const auto x = oldToNew.emplace(ro, rn), y = newToOld.emplace(rn, ro);
    same = x.first->second == rn && y.first->second == ro;
  }
  return same;
}

// Step 3, last: every anchor's fan must keep one stretch of each label (two changes).
bool anchorsStayTwoSided(const Context& c, const Band& b, int32_t p) {
  for (int32_t v = 0; v < c.t.nv; ++v) {
    if (b.anchorOf[v] != p) continue;
    const std::vector<int32_t>& lk = b.link[v];
    std::vector<int32_t> seq;
    for (size_t i = 0; i < lk.size(); ++i) {
      const int32_t x = lk[i], y = lk[(i + 1) % lk.size()];
      const int32_t f = faceOf3(c.m, c.t, v, x, y);
      if (f < 0) return false;
      if (b.facePair[f] != p) {
        seq.push_back(c.labels[f]);
        continue;
      }
      const int sx = sideOf(c, b, x, p), sy = sideOf(c, b, y, p);
      if (sx * sy < 0) {
        seq.push_back(labelOfSide(c, sx, p));
        seq.push_back(labelOfSide(c, sy, p));
      } else if (sx != 0) {
        seq.push_back(labelOfSide(c, sx, p));
      } else if (sy != 0) {
        seq.push_back(labelOfSide(c, sy, p));
      } else {
        seq.push_back(c.labels[f]);
      }
    }
    int changes = 0;
    for (size_t i = 0; i < seq.size(); ++i) changes += seq[i] != seq[(i + 1) % seq.size()];
    if (changes != 2) return false;
  }
  return true;
}

// Step 4: the faces the level set crosses are cut. New vertices on crossed
// edges, shared by the edge's two faces, with positions distinct from every
// other vertex (the certificate welds by exact position). b.facePair holds
// only the pairs whose level set was accepted.
void cutFaces(const Context& c, const Band& b, SmoothBordersOutput& out) {
  const Mesh& m = c.m;
  const int32_t nv = c.t.nv, nf = c.t.nf;
  out.mesh.positions = m.positions;
  out.mesh.triangles.clear();
  out.labels.clear();
  out.parent.clear();
  out.splitEdges.clear();
  PositionSet taken;
  taken.reserve(static_cast<size_t>(nv) * 2);
  for (int32_t v = 0; v < nv; ++v) taken.insert(m.position(v));
  std::map<uint64_t, int32_t> split;
  auto crossing = [&](int32_t x, int32_t y, int32_t p) -> int32_t {
    const uint64_t key = edgeKey(x, y);
    auto it = split.find(key);
    if (it != split.end()) return it->second;
    const int32_t lo = std::min(x, y), hi = std::max(x, y);
    const double vl = value(c, b, lo, p), vh = value(c, b, hi, p);
    double s = (0.5 - vl) / (vh - vl);
    s = std::min(0.999, std::max(0.001, s));
    const Vec3 pl = m.position(lo), ph = m.position(hi);
    Vec3 pos = pl + s * (ph - pl);
    for (int tries = 0; taken.contains(pos) && tries < 64; ++tries) {
      s = std::min(0.999, s + 1e-9 * (tries + 1));
      pos = pl + s * (ph - pl);
    }
    taken.insert(pos);
    const int32_t id = static_cast<int32_t>(out.mesh.positions.size() / 3);
    out.mesh.positions.insert(out.mesh.positions.end(), pos.begin(), pos.end());
    split.emplace(key, id);
    ++out.newVertices;
    return id;
  };
  auto emit = [&](int32_t x, int32_t y, int32_t z, int32_t label, int32_t parent) {
    out.mesh.triangles.insert(out.mesh.triangles.end(), {x, y, z});
    out.labels.push_back(label);
    out.parent.push_back(parent);
  };
  std::vector<uint8_t> pairChanged(c.pairs.size(), 0);
  for (int32_t f = 0; f < nf; ++f) {
    const int32_t p = b.facePair[f];
    const int32_t cr[3] = {m.corner(f, 0), m.corner(f, 1), m.corner(f, 2)};
    if (p == kNone) {
      emit(cr[0], cr[1], cr[2], c.labels[f], f);
      continue;
    }
    int s[3];
    for (int j = 0; j < 3; ++j) s[j] = sideOf(c, b, cr[j], p);
    const bool neg = s[0] < 0 || s[1] < 0 || s[2] < 0;
    const bool pos = s[0] > 0 || s[1] > 0 || s[2] > 0;
    if (!(neg && pos)) {
      const int32_t l = neg ? c.pairs[p].a : pos ? c.pairs[p].b : c.labels[f];
      if (l != c.labels[f]) pairChanged[p] = 1;
      emit(cr[0], cr[1], cr[2], l, f);
      continue;
    }
    pairChanged[p] = 1;
    ++out.facesSplit;
    int zero = -1;
    for (int j = 0; j < 3; ++j)
      if (s[j] == 0) zero = j;
    if (zero >= 0) {  // through a vertex on the curve: two triangles
      const int32_t a = cr[zero], bb = cr[(zero + 1) % 3], cc = cr[(zero + 2) % 3];
      const int sb = s[(zero + 1) % 3], sc = s[(zero + 2) % 3];
      const int32_t x = crossing(bb, cc, p);
      emit(a, bb, x, labelOfSide(c, sb, p), f);
      emit(a, x, cc, labelOfSide(c, sc, p), f);
      continue;
    }
    int alone = 0;  // the corner on its own side
    for (int j = 0; j < 3; ++j)
      if (s[j] != s[(j + 1) % 3] && s[j] != s[(j + 2) % 3]) alone = j;
    const int32_t a = cr[alone], bb = cr[(alone + 1) % 3], cc = cr[(alone + 2) % 3];
    const int32_t x = crossing(a, bb, p), y = crossing(a, cc, p);  // x on ab, y on ac
    const int32_t la = labelOfSide(c, s[alone], p), lb = labelOfSide(c, -s[alone], p);
    emit(a, x, y, la, f);
    // The quad x, b, c, y: the shorter diagonal.
    const Vec3 px = out.mesh.position(x), pb = m.position(bb), pc = m.position(cc), py = out.mesh.position(y);
    if (norm(pc - px) <= norm(py - pb)) {
      emit(x, bb, cc, lb, f);
      emit(x, cc, y, lb, f);
    } else {
      emit(x, bb, y, lb, f);
      emit(bb, cc, y, lb, f);
    }
  }
  for (uint8_t changed : pairChanged) out.bordersSmoothed += changed;
  out.splitEdges.assign(split.begin(), split.end());
}

// The stage as docs/algorithm.md §6.9 numbers it: the band, the level set of
// each pair and its checks (a pair that fails keeps its border), the cut.
Status smoothImpl(const SmoothBordersInput& in, SmoothBordersOutput& out) {
  Topology t;
  buildTopology(*in.mesh, t);
  Context c{*in.mesh, t, *in.labels, {}, {}, std::max(1, in.options.rings)};
  borderPairs(c);
  const int32_t np = static_cast<int32_t>(c.pairs.size());
  out.borders = np;
  Band b;
  nearestPairs(c, b);
  markCandidates(c, protectedVertices(c, in), in.frozenLabels, b);
  markFreeAndAnchors(c, b);
  std::vector<uint8_t> pairOk(np, 0);
  for (int32_t p = 0; p < np; ++p) {
    if (b.freeList[p].empty()) continue;
    if (!solveLevelSet(c, in.options, p, b)) {
      ++out.bordersRejected;
      continue;
    }
    out.snapped += snapCrossings(c, in.options, p, b);
    if (!sameBorderPieces(c, b, p) || !anchorsStayTwoSided(c, b, p)) {
      ++out.bordersRejected;
      for (int32_t u : b.freeList[p]) b.snapped[u] = 0;
      continue;
    }
    pairOk[p] = 1;
  }
  for (int32_t& p : b.facePair)
    if (p != kNone && !pairOk[p]) p = kNone;
  cutFaces(c, b, out);
  return Status::success();
}

}  // namespace

Status smoothBorders(const SmoothBordersInput& in, SmoothBordersOutput& out) {
  out = SmoothBordersOutput{};
  if (!in.mesh || !in.labels || in.labels->size() != in.mesh->numTriangles())
    return fail(Code::InvalidArgument, "smooth borders: a mesh and one label per triangle are needed");
  for (int32_t v : in.mesh->triangles)
    if (v < 0 || static_cast<size_t>(v) >= in.mesh->numVertices())
      return fail(Code::InvalidArgument, "smooth borders: a triangle refers to a vertex out of range");
  try {
    return smoothImpl(in, out);
  } catch (const std::bad_alloc&) {
    out = SmoothBordersOutput{};
    return fail(Code::OutOfMemory, "out of memory while smoothing the borders");
  }
}

std::vector<int32_t> remapEdgeLoop(const SmoothBordersOutput& output, const std::vector<int32_t>& loop, bool closed) {
  std::vector<int32_t> res;
  res.reserve(loop.size());
  const auto& s = output.splitEdges;
  for (size_t i = 0; i < loop.size(); ++i) {
    res.push_back(loop[i]);
    if (i + 1 == loop.size() && !closed) break;
    const int32_t a = loop[i], b = loop[(i + 1) % loop.size()];
    if (a == b) continue;
    const uint64_t key = edgeKey(a, b);
    auto it = std::lower_bound(s.begin(), s.end(), std::make_pair(key, std::numeric_limits<int32_t>::min()));
    if (it != s.end() && it->first == key) res.push_back(it->second);
  }
  return res;
}

}  // namespace toricut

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

Status smoothImpl(const SmoothBordersInput& in, SmoothBordersOutput& out) {
  const Mesh& m = *in.mesh;
  const std::vector<int32_t>& labels = *in.labels;
  const SmoothBordersOptions& opt = in.options;
  const int32_t k = std::max(1, opt.rings);
  Topology t;
  buildTopology(m, t);
  const int32_t nv = t.nv, nf = t.nf;

  // Pairs of adjacent parts, and their border vertices.
  std::map<std::pair<int32_t, int32_t>, int32_t> pairIndex;
  std::vector<Pair> pairs;
  std::vector<std::vector<int32_t>> sources;
  for (size_t e = 0; e < t.edgeKeys.size(); ++e) {
    if (t.edgeCount[e] != 2) continue;
    const int32_t la = labels[t.edgeFaces[e][0]], lb = labels[t.edgeFaces[e][1]];
    if (la < 0 || lb < 0 || la == lb) continue;
    const auto key = std::make_pair(std::min(la, lb), std::max(la, lb));
    auto ins = pairIndex.emplace(key, static_cast<int32_t>(pairs.size()));
    if (ins.second) {
      pairs.push_back({key.first, key.second});
      sources.emplace_back();
    }
    sources[ins.first->second].push_back(static_cast<int32_t>(t.edgeKeys[e] >> 32));
    sources[ins.first->second].push_back(static_cast<int32_t>(t.edgeKeys[e] & 0xffffffffu));
  }
  const int32_t np = static_cast<int32_t>(pairs.size());
  out.borders = np;

  // The nearest two pairs of every vertex within k+1 rings (BFS per pair).
  const int32_t far = std::numeric_limits<int32_t>::max();
  std::vector<int32_t> p1(nv, kNone), d1(nv, far), d2(nv, far);
  {
    std::vector<int32_t> dist(nv, -1), touched;
    for (int32_t p = 0; p < np; ++p) {
      std::vector<int32_t> queue;
      for (int32_t v : sources[p])
        if (dist[v] < 0) dist[v] = 0, queue.push_back(v), touched.push_back(v);
      for (size_t q = 0; q < queue.size(); ++q) {
        const int32_t v = queue[q];
        if (dist[v] >= k + 1) continue;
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
        if (d < d1[v]) {
          d2[v] = d1[v];
          d1[v] = d;
          p1[v] = p;
        } else if (d < d2[v]) {
          d2[v] = d;
        }
        dist[v] = -1;
      }
      touched.clear();
    }
  }

  // Per vertex: its link (empty: not clean) and its labels.
  std::vector<uint8_t> isProtected(nv, 0);
  if (in.protectedVertices)
    for (int32_t v : *in.protectedVertices)
      if (v >= 0 && v < nv) isProtected[v] = 1;
  // Borders on concave creases stay there (eq. (1)'s beta term put them
  // there, paper §5.4): the vertices of a border edge whose faces turn inward
  // by more than opt.creaseDegrees are kept out of every band. Orientation from
  // the faces' own winding; an edge both faces run the same way is skipped.
  if (opt.creaseDegrees < 180) {
    const double cosCrease = std::cos(opt.creaseDegrees * 3.14159265358979323846 / 180.0);
    for (size_t e = 0; e < t.edgeKeys.size(); ++e) {
      if (t.edgeCount[e] != 2) continue;
      const int32_t f0 = t.edgeFaces[e][0], f1 = t.edgeFaces[e][1];
      if (labels[f0] < 0 || labels[f1] < 0 || labels[f0] == labels[f1]) continue;
      const int32_t a = static_cast<int32_t>(t.edgeKeys[e] >> 32),
                    b = static_cast<int32_t>(t.edgeKeys[e] & 0xffffffffu);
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
  }
  std::vector<std::vector<int32_t>> link(nv);
  std::vector<uint8_t> clean(nv, 0);
  for (int32_t v = 0; v < nv; ++v)
    if (p1[v] != kNone) {
      link[v] = linkCycle(m, t, labels, v);
      clean[v] = !link[v].empty();
    }
  // Pure label of v (all faces one label >= 0), else -1 (mixed) / -3 (a face < 0 or none).
  auto pureLabel = [&](int32_t v) -> int32_t {
    int32_t l = -3;
    for (int32_t i = t.vfStart[v]; i < t.vfStart[v + 1]; ++i) {
      const int32_t x = labels[t.vf[i]];
      if (x < 0) return -3;
      if (l == -3) l = x;
      else if (l != x) return -1;
    }
    return l;
  };

  // Candidates: within k rings of one pair's border and at least two rings
  // nearer to it than to any other pair's (so candidates of two pairs are never
  // neighbours, and no face has free vertices of two pairs), clean with clean neighbours, not protected, only that
  // pair's two labels, and when on the border, a simple border vertex (two label changes round it).
  std::vector<uint8_t> pairFrozen(np, 0);
  if (in.frozenLabels)
    for (int32_t p = 0; p < np; ++p)
      for (int32_t l : *in.frozenLabels) pairFrozen[p] |= l == pairs[p].a || l == pairs[p].b;
  std::vector<int32_t> cand(nv, kNone);
  std::vector<int8_t> mixed(nv, 0), pinched(nv, 0);
  for (int32_t v = 0; v < nv; ++v) {
    if (p1[v] == kNone || pairFrozen[p1[v]] || d1[v] > k || d2[v] <= d1[v] + 1 || !clean[v] || isProtected[v]) continue;
    bool ok = true;
    for (int32_t i = t.adjStart[v]; i < t.adjStart[v + 1] && ok; ++i) ok = clean[t.adj[i]] != 0;
    if (!ok) continue;
    const Pair& pr = pairs[p1[v]];
    const std::vector<int32_t>& lk = link[v];
    const size_t n = lk.size();
    std::vector<int32_t> fanLabels(n);
    for (size_t i = 0; i < n; ++i) {
      const int32_t f = faceOf3(m, t, v, lk[i], lk[(i + 1) % n]);
      fanLabels[i] = f < 0 ? -3 : labels[f];
      if (fanLabels[i] != pr.a && fanLabels[i] != pr.b) ok = false;
    }
    if (!ok) continue;
    int changes = 0;
    for (size_t i = 0; i < n; ++i) changes += fanLabels[i] != fanLabels[(i + 1) % n];
    cand[v] = p1[v];
    mixed[v] = changes != 0;
    pinched[v] = changes > 2;  // the border passes v more than once: free, or nothing
  }

  // Per pair: free vertices (all neighbours pure a/b, or mixed candidates of
  // the pair) and anchors (mixed candidates that are not free).
  std::vector<int32_t> freeOf(nv, kNone), anchorOf(nv, kNone);
  std::vector<int32_t> pure(nv, -3);
  for (int32_t v = 0; v < nv; ++v)
    if (p1[v] != kNone) pure[v] = pureLabel(v);
  // A pinched candidate (the border passes it twice) may only be free: it
  // leaves S when it is not (fixpoint, shrinking).
  std::vector<uint8_t> inCand(nv, 0);
  for (int32_t v = 0; v < nv; ++v) inCand[v] = cand[v] != kNone;
  auto inS = [&](int32_t n, int32_t p) {
    if (n < 0 || n >= nv) return false;
    const int32_t l = p1[n] != kNone ? pure[n] : pureLabel(n);
    if (l == pairs[p].a || l == pairs[p].b) return true;
    return cand[n] == p && mixed[n] && inCand[n];
  };
  auto allNeighboursInS = [&](int32_t v, int32_t p) {
    for (int32_t i = t.adjStart[v]; i < t.adjStart[v + 1]; ++i)
      if (!inS(t.adj[i], p)) return false;
    return true;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (int32_t v = 0; v < nv; ++v)
      if (inCand[v] && pinched[v] && !allNeighboursInS(v, cand[v])) inCand[v] = 0, changed = true;
  }
  std::vector<std::vector<int32_t>> freeList(np);
  for (int32_t v = 0; v < nv; ++v) {
    if (!inCand[v]) continue;
    const int32_t p = cand[v];
    if (allNeighboursInS(v, p)) {
      freeOf[v] = p;
      freeList[p].push_back(v);
    } else if (mixed[v]) {
      anchorOf[v] = p;
    }
  }

  std::vector<double> phi(nv, 0.0);
  std::vector<uint8_t> snapped(nv, 0);
  // Fixed values: 1/2 -/+ (ring distance to the pair's border) / (2(k+1)) on
  // pure a / b vertices (0 and 1 at k+1 rings). Proportional to the distance,
  // not 0/1 at whatever depth the band reaches, so a band cut short on one side
  // (another border near) does not pull the level set towards that side.
  auto value = [&](int32_t v, int32_t p) -> double {
    if (freeOf[v] == p) return phi[v];
    if (anchorOf[v] == p) return 0.5;
    const int32_t l = p1[v] != kNone ? pure[v] : pureLabel(v);
    const int32_t d = p1[v] == p ? d1[v] : std::min(d2[v], k + 1);
    const double off = 0.5 * std::min(1.0, std::max(1, d) / static_cast<double>(k + 1));
    return l == pairs[p].a ? 0.5 - off : 0.5 + off;
  };
  auto sideOf = [&](int32_t v, int32_t p) -> int {
    if (anchorOf[v] == p || (freeOf[v] == p && snapped[v])) return 0;
    return value(v, p) < 0.5 ? -1 : 1;
  };
  auto labelOfSide = [&](int s, int32_t p) { return s < 0 ? pairs[p].a : pairs[p].b; };

  // Faces of each pair: those with a free vertex of it (at most one pair: free
  // vertices of different pairs are never neighbours).
  std::vector<int32_t> facePair(nf, kNone);
  for (int32_t f = 0; f < nf; ++f)
    for (int j = 0; j < 3; ++j)
      if (freeOf[m.corner(f, j)] != kNone) facePair[f] = freeOf[m.corner(f, j)];

  std::vector<std::vector<int32_t>> facesOfPair(np);
  for (int32_t f = 0; f < nf; ++f)
    if (facePair[f] != kNone) facesOfPair[facePair[f]].push_back(f);
  std::vector<uint8_t> pairOk(np, 0);
  for (int32_t p = 0; p < np; ++p) {
    const std::vector<int32_t>& U = freeList[p];
    if (U.empty()) continue;
    // The Dirichlet problem on U, clamped cotangent weights.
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
        double c = 0;
        for (int s = 0; s < 2; ++s) {
          const int32_t f = t.edgeFaces[e][s];
          int32_t apex = -1;
          for (int j = 0; j < 3; ++j)
            if (m.corner(f, j) != u && m.corner(f, j) != n) apex = m.corner(f, j);
          if (apex >= 0) c += cotangent(m.position(apex), m.position(u), m.position(n));
        }
        const double w = std::min(1e3, std::max(opt.minWeight, 0.5 * c));
        diag += w;
        auto it = idx.find(n);
        if (it != idx.end()) trip.emplace_back(static_cast<int>(i), it->second, -w);
        else rhs[static_cast<Eigen::Index>(i)] += w * value(n, p);
      }
      trip.emplace_back(static_cast<int>(i), static_cast<int>(i), diag);
    }
    Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(U.size()), static_cast<Eigen::Index>(U.size()));
    A.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    if (solver.info() != Eigen::Success) {
      ++out.bordersRejected;
      continue;
    }
    const Eigen::VectorXd x = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !x.allFinite()) {
      ++out.bordersRejected;
      continue;
    }
    for (size_t i = 0; i < U.size(); ++i) phi[U[i]] = std::min(1.0, std::max(0.0, x[static_cast<Eigen::Index>(i)]));

    // Snap crossings that lie close to a free vertex onto it, where its link
    // then changes side exactly twice (no pinch) and no neighbour is on the curve.
    for (int32_t u : U) {
      const int su = sideOf(u, p);
      bool close = false;
      for (int32_t a = t.adjStart[u]; a < t.adjStart[u + 1] && !close; ++a) {
        const int32_t n = t.adj[a];
        const int sn = sideOf(n, p);
        if (sn == 0 || sn == su) continue;
        const double vu = value(u, p), vn = value(n, p);
        const double tu = (0.5 - vu) / (vn - vu);  // from u
        close = tu < opt.snapFraction;
      }
      if (!close) continue;
      const std::vector<int32_t>& lk = link[u];
      bool ok = true;
      int changes = 0;
      for (size_t i = 0; i < lk.size() && ok; ++i) {
        const int s0 = sideOf(lk[i], p), s1 = sideOf(lk[(i + 1) % lk.size()], p);
        ok = s0 != 0 && s1 != 0;
        changes += s0 != s1;
      }
      if (!ok || changes != 2) continue;
      snapped[u] = 1;
      phi[u] = 0.5;
      ++out.snapped;
    }

    // The level set must have as many pieces as the old border inside the
    // pair's faces, and join the anchors as the old border did. The maximum
    // principle rules out islands, not a level set that passes a hole on the
    // other side: where the band reaches round the corner of a hole (a pair of
    // pants, not an annulus; coarse meshes, thin bars) one border loop could
    // become two. And where the band meets the untouched border at four or
    // more anchors, another pairing would change the parts' topology. Union-find over border points
    // (vertices; crossings as nv + index), once along the old border edges and
    // once along the new border, inside the pair's faces.
    {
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
        const double vl = value(lo, p), vh = value(hi, p);
        const double sp = std::min(0.999, std::max(0.001, (0.5 - vl) / (vh - vl)));
        return m.position(lo) + sp * (m.position(hi) - m.position(lo));
      };
      auto newLabel = [&](int32_t f) -> int32_t {  // uniform new label of a face, or -9 when split
        if (facePair[f] != p) return labels[f];
        int neg = 0, pos = 0;
        for (int j = 0; j < 3; ++j) {
          const int sj = sideOf(m.corner(f, j), p);
          neg += (sj < 0), pos += (sj > 0);
        }
        if (neg && pos) return -9;
        return neg ? pairs[p].a : pos ? pairs[p].b : labels[f];
      };
      for (int32_t f : facesOfPair[p]) {
        const int32_t c[3] = {m.corner(f, 0), m.corner(f, 1), m.corner(f, 2)};
        int sd[3];
        for (int j = 0; j < 3; ++j) sd[j] = sideOf(c[j], p);
        const bool neg = sd[0] < 0 || sd[1] < 0 || sd[2] < 0;
        const bool pos = sd[0] > 0 || sd[1] > 0 || sd[2] > 0;
        if (neg && pos) {
          std::vector<int32_t> ends;
          for (int j = 0; j < 3; ++j) {
            if (sd[j] == 0) ends.push_back(c[j]);
            const int a = sd[j], b = sd[(j + 1) % 3];
            if (a * b < 0) ends.push_back(node(edgeKey(c[j], c[(j + 1) % 3])));
          }
          if (ends.size() == 2) {
            newBorder.unite(ends[0], ends[1]);
            newLength += norm(pointOf(ends[0]) - pointOf(ends[1]));
          }
        }
        for (int j = 0; j < 3; ++j) {
          const int32_t a = c[j], b = c[(j + 1) % 3];
          const int32_t e = t.findEdge(a, b);
          if (e < 0 || t.edgeCount[e] != 2) continue;
          const int32_t g = t.edgeFaces[e][0] == f ? t.edgeFaces[e][1] : t.edgeFaces[e][0];
          // Edges inside the pair's faces count once (from the face with the smaller id, or the only one).
          const bool once = facePair[g] != p || f < g;
          if (labels[f] != labels[g]) {
            oldBorder.unite(a, b);
            if (once) oldLength += norm(m.position(a) - m.position(b));
          }
          const int32_t lf = newLabel(f), lg = newLabel(g);
          if (sd[j] == 0 && sd[(j + 1) % 3] == 0 && lf != -9 && lg != -9 && lf != lg) {
            newBorder.unite(a, b);
            if (once) newLength += norm(m.position(a) - m.position(b));
          }
        }
      }
      for (int32_t v = 0; v < nv; ++v)  // the anchors count as pieces even where no border passes them
        if (anchorOf[v] == p) oldBorder.find(v), newBorder.find(v);
      std::map<int32_t, int32_t> oldToNew, newToOld;
      // And it must not be longer than the border it replaces (a straightened border is shorter).
      bool same = oldBorder.pieces() == newBorder.pieces() && newLength <= oldLength;
      for (int32_t v = 0; v < nv && same; ++v) {
        if (anchorOf[v] != p) continue;
        const int32_t ro = oldBorder.find(v), rn = newBorder.find(v);
        const auto a = oldToNew.emplace(ro, rn), b = newToOld.emplace(rn, ro);
        same = a.first->second == rn && b.first->second == ro;
      }
      if (!same) {
        ++out.bordersRejected;
        for (int32_t u : U) snapped[u] = 0;
        continue;
      }
    }

    // Every anchor's fan must keep one stretch of each label (two changes).
    bool ok = true;
    for (int32_t v = 0; v < nv && ok; ++v) {
      if (anchorOf[v] != p) continue;
      const std::vector<int32_t>& lk = link[v];
      std::vector<int32_t> seq;
      for (size_t i = 0; i < lk.size(); ++i) {
        const int32_t x = lk[i], y = lk[(i + 1) % lk.size()];
        const int32_t f = faceOf3(m, t, v, x, y);
        if (f < 0) {
          ok = false;
          break;
        }
        if (facePair[f] != p) {
          seq.push_back(labels[f]);
          continue;
        }
        const int sx = sideOf(x, p), sy = sideOf(y, p);
        if (sx * sy < 0) {
          seq.push_back(labelOfSide(sx, p));
          seq.push_back(labelOfSide(sy, p));
        } else if (sx != 0) {
          seq.push_back(labelOfSide(sx, p));
        } else if (sy != 0) {
          seq.push_back(labelOfSide(sy, p));
        } else {
          seq.push_back(labels[f]);
        }
      }
      int changes = 0;
      for (size_t i = 0; i < seq.size(); ++i) changes += seq[i] != seq[(i + 1) % seq.size()];
      if (changes != 2) ok = false;
    }
    if (!ok) {
      ++out.bordersRejected;
      for (int32_t u : U) snapped[u] = 0;
      continue;
    }
    pairOk[p] = 1;
  }
  for (int32_t f = 0; f < nf; ++f)
    if (facePair[f] != kNone && !pairOk[facePair[f]]) facePair[f] = kNone;

  // Cut the faces. New vertices on crossed edges, shared by the edge's two
  // faces, with positions distinct from every other vertex (the certificate
  // welds by exact position).
  out.mesh.positions = m.positions;
  out.mesh.triangles.clear();
  out.labels.clear();
  out.parent.clear();
  out.splitEdges.clear();
  PositionSet taken;
  taken.reserve(static_cast<size_t>(nv) * 2);
  for (int32_t v = 0; v < nv; ++v) taken.insert(m.position(v));
  std::map<uint64_t, int32_t> split;
  auto crossing = [&](int32_t a, int32_t b, int32_t p) -> int32_t {
    const uint64_t key = edgeKey(a, b);
    auto it = split.find(key);
    if (it != split.end()) return it->second;
    const int32_t lo = std::min(a, b), hi = std::max(a, b);
    const double vl = value(lo, p), vh = value(hi, p);
    double s = (0.5 - vl) / (vh - vl);
    s = std::min(0.999, std::max(0.001, s));
    const Vec3 pl = m.position(lo), ph = m.position(hi);
    Vec3 x = pl + s * (ph - pl);
    for (int tries = 0; taken.contains(x) && tries < 64; ++tries) {
      s = std::min(0.999, s + 1e-9 * (tries + 1));
      x = pl + s * (ph - pl);
    }
    taken.insert(x);
    const int32_t id = static_cast<int32_t>(out.mesh.positions.size() / 3);
    out.mesh.positions.insert(out.mesh.positions.end(), x.begin(), x.end());
    split.emplace(key, id);
    ++out.newVertices;
    return id;
  };
  auto emit = [&](int32_t a, int32_t b, int32_t c, int32_t label, int32_t parent) {
    out.mesh.triangles.insert(out.mesh.triangles.end(), {a, b, c});
    out.labels.push_back(label);
    out.parent.push_back(parent);
  };
  std::vector<uint8_t> pairChanged(np, 0);
  for (int32_t f = 0; f < nf; ++f) {
    const int32_t p = facePair[f];
    const int32_t c[3] = {m.corner(f, 0), m.corner(f, 1), m.corner(f, 2)};
    if (p == kNone) {
      emit(c[0], c[1], c[2], labels[f], f);
      continue;
    }
    int s[3];
    for (int j = 0; j < 3; ++j) s[j] = sideOf(c[j], p);
    const bool neg = s[0] < 0 || s[1] < 0 || s[2] < 0;
    const bool pos = s[0] > 0 || s[1] > 0 || s[2] > 0;
    if (!(neg && pos)) {
      const int32_t l = neg ? pairs[p].a : pos ? pairs[p].b : labels[f];
      if (l != labels[f]) pairChanged[p] = 1;
      emit(c[0], c[1], c[2], l, f);
      continue;
    }
    pairChanged[p] = 1;
    ++out.facesSplit;
    int zero = -1;
    for (int j = 0; j < 3; ++j)
      if (s[j] == 0) zero = j;
    if (zero >= 0) {  // through a vertex on the curve: two triangles
      const int32_t a = c[zero], b = c[(zero + 1) % 3], cc = c[(zero + 2) % 3];
      const int sb = s[(zero + 1) % 3], sc = s[(zero + 2) % 3];
      const int32_t x = crossing(b, cc, p);
      emit(a, b, x, labelOfSide(sb, p), f);
      emit(a, x, cc, labelOfSide(sc, p), f);
      continue;
    }
    int alone = 0;  // the corner on its own side
    for (int j = 0; j < 3; ++j)
      if (s[j] != s[(j + 1) % 3] && s[j] != s[(j + 2) % 3]) alone = j;
    const int32_t a = c[alone], b = c[(alone + 1) % 3], cc = c[(alone + 2) % 3];
    const int32_t x = crossing(a, b, p), y = crossing(a, cc, p);  // x on ab, y on ac
    const int32_t la = labelOfSide(s[alone], p), lb = labelOfSide(-s[alone], p);
    emit(a, x, y, la, f);
    // The quad x, b, c, y: the shorter diagonal.
    const Vec3 px = out.mesh.position(x), pb = m.position(b), pc = m.position(cc), py = out.mesh.position(y);
    if (norm(pc - px) <= norm(py - pb)) {
      emit(x, b, cc, lb, f);
      emit(x, cc, y, lb, f);
    } else {
      emit(x, b, y, lb, f);
      emit(b, cc, y, lb, f);
    }
  }
  for (int32_t p = 0; p < np; ++p) out.bordersSmoothed += pairChanged[p];
  out.splitEdges.assign(split.begin(), split.end());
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

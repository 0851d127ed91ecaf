#include "decompose/coarsen_result.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <unordered_set>
#include <utility>

#include "decompose/recertify.h"

namespace toricut {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

uint64_t edgeKey(int32_t a, int32_t b) {
  const uint32_t lo = static_cast<uint32_t>(std::min(a, b)), hi = static_cast<uint32_t>(std::max(a, b));
  return (uint64_t{lo} << 32) | hi;
}

// The pieces [first, end) of one input triangle in the refined mesh, whether
// they all went to one part, and the boundary of their union from corner 0 in
// the triangle's orientation: its corners and the refined vertices on its
// edges ("rim"; empty when the union is not a disk bounded that way).
struct Pieces {
  int32_t first = 0, end = 0;
  bool uniform = true;
  std::vector<int32_t> rim;
};

std::vector<int32_t> walkRim(const Mesh& refined, const Pieces& p, const int32_t corner[3]) {
  std::vector<uint64_t> halfedges;  // (tail, head), directed
  for (int32_t t = p.first; t < p.end; ++t)
    for (int c = 0; c < 3; ++c) {
      const uint32_t a = static_cast<uint32_t>(refined.corner(t, c)), b = static_cast<uint32_t>(refined.corner(t, (c + 1) % 3));
      halfedges.push_back((uint64_t{a} << 32) | b);
    }
  std::sort(halfedges.begin(), halfedges.end());
  std::vector<std::pair<int32_t, int32_t>> next;  // rim halfedges: tail -> head
  for (uint64_t h : halfedges) {
    const uint64_t reverse = (h << 32) | (h >> 32);
    if (!std::binary_search(halfedges.begin(), halfedges.end(), reverse))
      next.emplace_back(static_cast<int32_t>(h >> 32), static_cast<int32_t>(h & 0xffffffffu));
  }
  std::sort(next.begin(), next.end());
  std::vector<int32_t> rim;
  int32_t v = corner[0];
  int seen = 0;
  for (size_t steps = 0; steps <= next.size(); ++steps) {
    auto it = std::lower_bound(next.begin(), next.end(), std::make_pair(v, int32_t{-1}));
    if (it == next.end() || it->first != v || (it + 1 != next.end() && (it + 1)->first == v)) return {};
    if (seen < 3 && v == corner[seen]) ++seen;
    else if (v == corner[0] || v == corner[1] || v == corner[2]) return {};  // corners out of order
    rim.push_back(v);
    v = it->second;
    if (v == corner[0]) return seen == 3 && rim.size() == next.size() ? rim : std::vector<int32_t>{};
  }
  return {};
}

// Triangles of a convex polygon whose vertices lie on a triangle's edges (in
// order), with no new vertex: ears cut off, the fattest first (largest least
// angle), never a flat one. False if only flat ears are left.
bool triangulateRim(const Mesh& mesh, std::vector<int32_t> poly, std::vector<int32_t>& out) {
  auto leastAngleSine = [&](int32_t a, int32_t b, int32_t c) {
    const Vec3 pa = mesh.position(a), pb = mesh.position(b), pc = mesh.position(c);
    const double twiceArea = norm(cross(pb - pa, pc - pa));
    const double ab = norm(pb - pa), bc = norm(pc - pb), ca = norm(pa - pc);
    const double longest = std::max({ab, bc, ca});
    // sin of the smallest angle = 2 area / (product of the two longest sides)
    return longest > 0 ? twiceArea / (longest * std::max(std::min(ab, bc), std::max(std::min(ab, ca), std::min(bc, ca)))) : 0.0;
  };
  while (poly.size() > 3) {
    const size_t n = poly.size();
    size_t best = n;
    double bestSine = 1e-9;
    // Whether the polygon left after cutting ear i still has a corner that is not flat.
    auto leavesArea = [&](size_t i) {
      std::vector<int32_t> rest = poly;
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
      for (size_t j = 0; j < rest.size(); ++j)
        if (leastAngleSine(rest[(j + rest.size() - 1) % rest.size()], rest[j], rest[(j + 1) % rest.size()]) > 1e-9)
          return true;
      return false;
    };
    for (size_t i = 0; i < n; ++i) {
      const double s = leastAngleSine(poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
      if (s > bestSine && leavesArea(i)) {
        bestSine = s;
        best = i;
      }
    }
    if (best == n) return false;
    out.insert(out.end(), {poly[(best + n - 1) % n], poly[best], poly[(best + 1) % n]});
    poly.erase(poly.begin() + static_cast<std::ptrdiff_t>(best));
  }
  if (leastAngleSine(poly[0], poly[1], poly[2]) <= 1e-9) return false;
  out.insert(out.end(), poly.begin(), poly.end());
  return true;
}

// One coarser mesh for the input triangles marked `keep` (the others whole, or
// as their rim polygon), with r's loops on it. False (and the input triangles
// a loop needs split marked in `keep`) when a loop has no path on it.
bool buildCoarser(const Mesh& welded, const std::vector<int32_t>& origin, const DecomposeResult& r,
                  const std::vector<Pieces>& pieces, const std::vector<std::vector<int32_t>>& holders,
                  std::vector<uint8_t>& keep, DecomposeResult& s, std::vector<int32_t>& ancestor, std::string& why) {
  const Mesh& m = r.mesh;
  const int32_t nt = static_cast<int32_t>(welded.numTriangles());
  const int32_t nvIn = static_cast<int32_t>(welded.numVertices());
  std::vector<int32_t> id(m.numVertices(), -1);
  for (int32_t v = 0; v < nvIn; ++v) id[v] = v;
  for (int32_t t = 0; t < nt; ++t)
    if (keep[t])
      for (int32_t f = pieces[t].first; f < pieces[t].end; ++f)
        for (int c = 0; c < 3; ++c)
          if (m.corner(f, c) >= nvIn) id[m.corner(f, c)] = -2;  // kept
  s = DecomposeResult{};
  ancestor.clear();
  s.mesh.positions.assign(welded.positions.begin(), welded.positions.end());
  for (size_t v = nvIn; v < id.size(); ++v)
    if (id[v] == -2) {
      id[v] = static_cast<int32_t>(s.mesh.positions.size() / 3);
      for (int k = 0; k < 3; ++k) s.mesh.positions.push_back(m.positions[3 * v + k]);
    }
  bool ok = true;
  auto emit = [&](int32_t a, int32_t b, int32_t c, int32_t t, int32_t label) {
    s.mesh.triangles.insert(s.mesh.triangles.end(), {a, b, c});
    s.inputTriangle.push_back(origin[t]);
    ancestor.push_back(t);
    s.labels.push_back(label);
  };
  for (int32_t t = 0; t < nt; ++t) {
    const Pieces& p = pieces[t];
    if (keep[t]) {
      for (int32_t f = p.first; f < p.end; ++f) emit(id[m.corner(f, 0)], id[m.corner(f, 1)], id[m.corner(f, 2)], t, r.labels[f]);
      continue;
    }
    std::vector<int32_t> poly;
    for (int32_t v : p.rim)
      if (id[v] >= 0) poly.push_back(id[v]);
    if (poly.size() == 3) {
      emit(welded.corner(t, 0), welded.corner(t, 1), welded.corner(t, 2), t, r.labels[p.first]);
      continue;
    }
    std::vector<int32_t> tris;
    if (!triangulateRim(s.mesh, poly, tris)) {
      keep[t] = 1;
      why = "a rim polygon has only flat ears";
      ok = false;
      continue;
    }
    for (size_t k = 0; k < tris.size(); k += 3) emit(tris[k], tris[k + 1], tris[k + 2], t, r.labels[p.first]);
  }
  // The loops: vertices given up are dropped; each step must be an edge.
  if (!ok) return false;
  std::unordered_set<uint64_t> edges;
  for (size_t f = 0; f < s.mesh.numTriangles(); ++f)
    for (int c = 0; c < 3; ++c) edges.insert(edgeKey(s.mesh.corner(f, c), s.mesh.corner(f, (c + 1) % 3)));
  auto remap = [&](const std::vector<std::vector<int32_t>>& loops) {
    std::vector<std::vector<int32_t>> res;
    for (const auto& loop : loops) {
      std::vector<int32_t> c;
      for (int32_t v : loop)
        if (id[v] >= 0) c.push_back(id[v]);
      bool fits = loop.empty() || c.size() >= 3;
      for (size_t k = 0; k < c.size() && fits; ++k) fits = edges.count(edgeKey(c[k], c[(k + 1) % c.size()])) != 0;
      if (!fits) {  // the triangles round its refined vertices stay split (all of its vertices, if none is)
        ok = false;
        const bool refinedVertex = std::any_of(loop.begin(), loop.end(), [&](int32_t v) { return v >= nvIn; });
        for (int32_t v : loop)
          if (v >= nvIn || !refinedVertex)
            for (int32_t t : holders[v]) keep[t] = 1;
      }
      res.push_back(std::move(c));
    }
    return res;
  };
  s.tunnels = remap(r.tunnels);
  s.handles = remap(r.handles);
  s.otherCycles = remap(r.otherCycles);
  s.terminals = remap(r.terminals);
  if (!ok) why = "a loop runs through triangles given back whole";
  return ok;
}

void keepRefined(DecomposeResult& r, const std::string& why) {
  r.warnings.push_back("refinement kept as it is: " + why);
}

// r's triangles, each inside triangle ancestor[f] of `level` (a coarser mesh of
// the same surface whose vertices are r's first ones), given back whole where
// their pieces allow; ancestor becomes the level's triangle of each new one.
bool coarsenToLevel(const CoarserLevel& level, DecomposeResult& r, std::vector<int32_t>& ancestor, std::string& why) {
  const Mesh& m = r.mesh;
  Mesh welded;  // the level's mesh
  welded.positions.assign(m.positions.begin(), m.positions.begin() + 3 * static_cast<size_t>(level.vertices));
  welded.triangles = level.triangles;
  const int32_t nt = static_cast<int32_t>(welded.numTriangles());
  std::vector<Pieces> pieces(nt);
  int32_t t = -1;
  for (int32_t f = 0; f < static_cast<int32_t>(m.numTriangles()); ++f) {
    const int32_t u = ancestor[f];
    if (u != t) {
      if (u != t + 1) {
        why = "the refined triangles do not follow their parents";
        return false;
      }
      pieces[u].first = f;
      t = u;
    }
    pieces[u].end = f + 1;
    pieces[u].uniform = pieces[u].uniform && r.labels[f] == r.labels[pieces[u].first];
  }
  if (t != nt - 1) {
    why = "a triangle has no refined triangle";
    return false;
  }
  std::vector<uint8_t> keep(nt, 0);
  std::vector<std::vector<int32_t>> holders(m.numVertices());  // per vertex: the level's triangles it lies in
  for (t = 0; t < nt; ++t) {
    Pieces& p = pieces[t];
    const int32_t corner[3] = {welded.corner(t, 0), welded.corner(t, 1), welded.corner(t, 2)};
    const bool distinct = corner[0] != corner[1] && corner[1] != corner[2] && corner[2] != corner[0];
    if (p.end - p.first > 1 && p.uniform && distinct) p.rim = walkRim(m, p, corner);
    keep[t] = p.end - p.first > 1 && p.rim.empty();
    for (int32_t f = p.first; f < p.end; ++f)
      for (int c = 0; c < 3; ++c) {
        std::vector<int32_t>& h = holders[m.corner(f, c)];
        if (h.empty() || h.back() != t) h.push_back(t);
      }
    if (p.rim.empty() && p.end - p.first == 1) p.rim.assign(corner, corner + 3);
  }
  // Terminals keep every vertex: each must stay inside its part (docs/algorithm.md §7.7 e).
  for (const auto& loop : r.terminals)
    for (int32_t v : loop)
      if (v >= level.vertices)
        for (int32_t u : holders[v]) keep[u] = 1;
  DecomposeResult s;
  std::vector<int32_t> next;
  bool built = false;
  for (int round = 0; round < 16 && !built; ++round)
    built = buildCoarser(welded, level.origin, r, pieces, holders, keep, s, next, why);
  if (!built) return false;
  takeMesh(r, std::move(s));
  ancestor = std::move(next);
  return true;
}

}  // namespace

void coarsenDecomposition(const std::vector<CoarserLevel>& levels, DecomposeResult& r) {
  if (levels.empty()) return;
  const auto tStart = Clock::now();
  DecomposeResult s, copy = r;
  takeMesh(s, std::move(copy));
  std::vector<int32_t> ancestor = levels.back().parent;
  std::string why;
  bool built = ancestor.size() == s.mesh.numTriangles();
  if (!built) why = "the levels do not match the refined mesh";
  for (size_t k = levels.size(); k-- > 0 && built;) {
    built = coarsenToLevel(levels[k], s, ancestor, why);
    if (built && k > 0)
      for (int32_t& a : ancestor) a = levels[k - 1].parent[a];
  }
  if (built) built = readCuts(s, why);
  r.timings.decomp += msSince(tStart);
  if (!built) return keepRefined(r, why);
  const auto tVerify = Clock::now();
  const Certificate cert = certifyResult(s);
  r.timings.verify += msSince(tVerify);
  if (!cert.ok)
    return keepRefined(r, "the certificate rejected the coarser result (" +
                              (cert.failures.empty() ? std::string("?") : cert.failures[0]) + ")");
  const size_t before = r.mesh.numTriangles();
  adoptResult(r, std::move(s), cert);
  const size_t input = levels.front().triangles.size() / 3;
  if (r.mesh.numTriangles() == input && r.mesh.numVertices() == static_cast<size_t>(levels.front().vertices))
    r.refinementLevels = 0;
  r.warnings.push_back("refinement taken back where no border or loop needs it: " + std::to_string(r.mesh.numTriangles()) +
                       " triangles for " + std::to_string(input) + " input triangles (were " + std::to_string(before) + ")");
}

}  // namespace toricut

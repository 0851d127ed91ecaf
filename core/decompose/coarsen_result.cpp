#include "decompose/coarsen_result.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <unordered_map>
#include <utility>

#include "decompose/drop_vertices.h"
#include "decompose/recertify.h"
#include "decompose/round_borders.h"

namespace toricut {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// The boundary of the union of pieces p from corner 0 in the triangle's
// orientation: its corners and the refined vertices on its edges (the "rim";
// empty when the union is not a disk bounded that way).
std::vector<int32_t> walkRim(const Mesh& refined, const LevelPieces& p, const int32_t corner[3]) {
  std::vector<uint64_t> halfedges;  // (tail, head), directed
  for (int32_t t = p.first; t < p.end; ++t)
    for (int c = 0; c < 3; ++c) {
      const uint32_t a = static_cast<uint32_t>(refined.corner(t, c)),
                     b = static_cast<uint32_t>(refined.corner(t, (c + 1) % 3));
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
    return toricut::leastAngleSine(mesh.position(a), mesh.position(b), mesh.position(c));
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

// The coarser mesh being built from one level: per refined vertex its id in
// it (-1: given up), per level triangle given back its rim polygon there
// (empty when kept split), and its edges with the labels beside them.
struct Coarser {
  std::vector<int32_t> id;
  std::vector<std::vector<int32_t>> rimOf;
  std::unordered_map<uint64_t, std::pair<int32_t, int32_t>> edgeLabels;  // labels of its two faces (one: both the same)
};

// Per edge of r's mesh, the labels of its two faces (one face: both the
// same); the faces dropped before the decomposition (label -2) left out.
std::unordered_map<uint64_t, std::pair<int32_t, int32_t>> edgeLabelsOf(const DecomposeResult& r) {
  std::unordered_map<uint64_t, std::pair<int32_t, int32_t>> labels;
  for (size_t f = 0; f < r.mesh.numTriangles(); ++f)
    for (int k = 0; k < 3 && r.labels[f] != -2; ++k) {
      const auto ins = labels.emplace(edgeKey(r.mesh.corner(f, k), r.mesh.corner(f, (k + 1) % 3)),
                                      std::make_pair(r.labels[f], r.labels[f]));
      if (!ins.second) ins.first->second.second = r.labels[f];
    }
  return labels;
}

// Where a loop's vertex given up may go: the corners of the level shared by
// every level triangle the vertex lies in (it lies inside that triangle, or on
// the edge those triangles share), nearest first.
std::vector<int32_t> cornersFor(const Mesh& m, const Mesh& welded, const std::vector<int32_t>& holders, int32_t v) {
  std::vector<std::pair<double, int32_t>> found;
  for (int k = 0; k < 3 && !holders.empty(); ++k) {
    const int32_t w = welded.corner(holders[0], k);
    bool everywhere = true;
    for (int32_t u : holders)
      everywhere = everywhere && (welded.corner(u, 0) == w || welded.corner(u, 1) == w || welded.corner(u, 2) == w);
    if (everywhere) found.emplace_back(norm(m.position(w) - m.position(v)), w);
  }
  std::sort(found.begin(), found.end());
  std::vector<int32_t> out;
  for (const auto& e : found) out.push_back(e.second);
  return out;
}

// A loop of the refined mesh carried to the coarser one by a homotopy
// (docs/algorithm.md §6.6): each vertex given up moves along its edge to a
// corner, and each step u -> v, which lies in one level triangle T, becomes a
// way between their images round T's rim (a disk, so the loop's class is
// kept); for a terminal, only ways inside its part. The corners are chosen
// for the shortest loop (dynamic programming round the loop, a few corners per
// vertex). Backtracks are then taken out. Empty if no choice works, with the
// loop's vertices whose triangles must stay split for it in `trouble`;
// `step` gets, per vertex of the result, the step of the loop it comes from.
std::vector<int32_t> carryLoop(const Mesh& m, const Mesh& welded, const std::vector<LevelPieces>& pieces,
                               const std::vector<std::vector<int32_t>>& holders, const Coarser& c, const Mesh& coarse,
                               const std::vector<int32_t>& loop, bool insideOnePart, std::vector<int32_t>& step,
                               std::vector<int32_t>& trouble) {
  const size_t n = loop.size();
  std::vector<std::vector<int32_t>> images(n);  // per vertex: where it may go
  for (size_t k = 0; k < n; ++k) {
    images[k] =
        c.id[loop[k]] >= 0 ? std::vector<int32_t>{c.id[loop[k]]} : cornersFor(m, welded, holders[loop[k]], loop[k]);
    if (images[k].empty()) {
      trouble = {loop[k]};
      return {};
    }
  }
  // The level triangle of the refined face holding edge (u, v), given back.
  auto triangleOf = [&](int32_t u, int32_t v) {
    for (int32_t t : holders[u])
      for (int32_t f = pieces[t].first; f < pieces[t].end; ++f) {
        bool hu = false, hv = false;
        for (int k = 0; k < 3; ++k) {
          hu = hu || m.corner(f, k) == u;
          hv = hv || m.corner(f, k) == v;
        }
        if (hu && hv) return c.rimOf[t].empty() ? -1 : t;
      }
    return -1;
  };
  auto inside = [&](int32_t a, int32_t b) {
    const auto it = c.edgeLabels.find(edgeKey(a, b));
    return it != c.edgeLabels.end() && it->second.first == it->second.second;
  };
  auto length = [&](int32_t a, int32_t b) { return norm(coarse.position(a) - coarse.position(b)); };
  constexpr double kNoWay = 1e30;
  // Step k from a to b: its length, and the rim vertices between in `way`.
  std::vector<int32_t> triangle(n, -2);
  auto stepWay = [&](size_t k, int32_t a, int32_t b, std::vector<int32_t>* way) {
    if (a == b) return 0.0;
    if (c.edgeLabels.count(edgeKey(a, b)) != 0 && (!insideOnePart || inside(a, b)))
      return length(a, b);  // along an edge of the coarser mesh
    if (triangle[k] == -2) triangle[k] = triangleOf(loop[k], loop[(k + 1) % n]);
    if (triangle[k] < 0) return kNoWay;
    const std::vector<int32_t>& rim = c.rimOf[triangle[k]];
    const auto ia = std::find(rim.begin(), rim.end(), a), ib = std::find(rim.begin(), rim.end(), b);
    if (ia == rim.end() || ib == rim.end()) return kNoWay;
    const size_t r = rim.size(), i = static_cast<size_t>(ia - rim.begin()), j = static_cast<size_t>(ib - rim.begin());
    double cost[2] = {0, 0};
    for (int dir = 0; dir < 2; ++dir)
      for (size_t x = i; x != j && cost[dir] < kNoWay;) {
        const size_t y = dir == 0 ? (x + 1) % r : (x + r - 1) % r;
        cost[dir] += insideOnePart && !inside(rim[x], rim[y]) ? kNoWay : length(rim[x], rim[y]);
        x = y;
      }
    const int best = cost[0] <= cost[1] ? 0 : 1;
    if (way && cost[best] < kNoWay)
      for (size_t x = i; x != j;) {
        x = best == 0 ? (x + 1) % r : (x + r - 1) % r;
        if (x != j) way->push_back(rim[x]);
      }
    return std::min(cost[best], kNoWay);
  };
  // The corners: for each choice at vertex 0, the cheapest choices round the loop.
  std::vector<size_t> choice(n, 0);
  double bestTotal = kNoWay;
  for (size_t s0 = 0; s0 < images[0].size(); ++s0) {
    std::vector<std::vector<double>> cost(n);
    std::vector<std::vector<size_t>> from(n);
    cost[0].assign(images[0].size(), kNoWay);
    cost[0][s0] = 0;
    for (size_t k = 1; k <= n; ++k) {
      const size_t at = k % n;
      std::vector<double> next(images[at].size(), kNoWay);
      std::vector<size_t> via(images[at].size(), 0);
      for (size_t i = 0; i < images[k - 1].size(); ++i) {
        if (cost[k - 1][i] >= kNoWay) continue;
        for (size_t j = 0; j < images[at].size(); ++j) {
          if (at == 0 && j != s0) continue;
          const double w = cost[k - 1][i] + stepWay(k - 1, images[k - 1][i], images[at][j], nullptr);
          if (w < next[j]) next[j] = w, via[j] = i;
        }
      }
      if (k == n) {
        if (next[s0] < bestTotal) {
          bestTotal = next[s0];
          choice[0] = s0;
          for (size_t q = n - 1, j = via[s0]; q > 0; j = from[q][j], --q) choice[q] = j;
        }
      } else {
        cost[k] = std::move(next);
        from[k] = std::move(via);
      }
    }
  }
  if (bestTotal >= kNoWay) {  // the first step with no way, for the nearest corners
    for (size_t k = 0; k < n; ++k)
      if (stepWay(k, images[k][0], images[(k + 1) % n][0], nullptr) >= kNoWay) {
        trouble = {loop[k], loop[(k + 1) % n]};
        return {};
      }
    trouble = loop;
    return {};
  }
  std::vector<std::pair<int32_t, int32_t>> walk;  // (vertex, step)
  for (size_t k = 0; k < n; ++k) {
    const int32_t a = images[k][choice[k]], b = images[(k + 1) % n][choice[(k + 1) % n]];
    walk.emplace_back(a, static_cast<int32_t>(k));
    std::vector<int32_t> way;
    stepWay(k, a, b, &way);
    for (int32_t w : way) walk.emplace_back(w, static_cast<int32_t>(k));
  }
  std::vector<std::pair<int32_t, int32_t>> kept;  // consecutive repeats and backtracks (x, y, x) taken out
  for (const auto& w : walk) {
    if (!kept.empty() && kept.back().first == w.first) continue;
    if (kept.size() >= 2 && kept[kept.size() - 2].first == w.first) {
      kept.pop_back();
      continue;
    }
    kept.push_back(w);
  }
  size_t lo = 0;  // ... also across the loop's closing step
  while (kept.size() - lo >= 3 && (kept[lo].first == kept.back().first || kept[lo + 1].first == kept.back().first)) {
    if (kept[lo].first != kept.back().first) ++lo;
    kept.pop_back();
  }
  std::vector<int32_t> out;
  step.clear();
  for (size_t k = lo; k < kept.size(); ++k) {
    out.push_back(kept[k].first);
    step.push_back(kept[k].second);
  }
  trouble = loop;
  if (out.size() < 3) return {};
  if (insideOnePart) {  // every edge between two faces of one part, the same for all
    int32_t label = -1;
    for (size_t k = 0; k < out.size(); ++k) {
      const size_t k1 = (k + 1) % out.size();
      const auto it = c.edgeLabels.find(edgeKey(out[k], out[k1]));
      if (it == c.edgeLabels.end() || it->second.first != it->second.second ||
          (label >= 0 && it->second.first != label)) {
        trouble.clear();  // the steps on either side of that edge
        for (size_t i : {k, k1}) trouble.insert(trouble.end(), {loop[step[i]], loop[(step[i] + 1) % n]});
        return {};
      }
      label = it->second.first;
    }
  }
  trouble.clear();
  return out;
}

// A loop that does not fit on the coarser mesh, and its vertices of the finer
// one where it failed.
struct LoopTrouble {
  const std::vector<int32_t>* loop;
  std::vector<int32_t> vertices;
  bool earlier = false;  // the step of an earlier terminal that a later one met
};

// r's loops carried by carryLoop onto s.mesh (c: its map from r.mesh) into
// s's fields. Returns the loops that do not fit: no way at a step (its
// vertices), or two terminals meeting (§7.7 e: the two steps that led there).
std::vector<LoopTrouble> carryLoops(const Mesh& welded, const std::vector<LevelPieces>& pieces,
                                    const std::vector<std::vector<int32_t>>& holders, const Coarser& c,
                                    const DecomposeResult& r, DecomposeResult& s) {
  std::vector<LoopTrouble> troubles;
  std::vector<int32_t> terminalAt(s.mesh.numVertices(), -1);
  std::vector<std::pair<int32_t, int32_t>> terminalFrom(s.mesh.numVertices());  // the step of the terminal there
  auto carry = [&](const std::vector<std::vector<int32_t>>& loops, bool terminals) {
    std::vector<std::vector<int32_t>> out;
    for (size_t k = 0; k < loops.size(); ++k) {
      const std::vector<int32_t>& loop = loops[k];
      std::vector<int32_t> step, trouble, carried;
      if (!loop.empty())
        carried = carryLoop(r.mesh, welded, pieces, holders, c, s.mesh, loop, terminals, step, trouble);
      if (!loop.empty() && carried.empty()) troubles.push_back({&loop, trouble});
      for (size_t i = 0; i < carried.size() && terminals; ++i) {
        const int32_t v = carried[i], owner = terminalAt[v];
        const std::pair<int32_t, int32_t> from = {loop[step[i]], loop[(step[i] + 1) % loop.size()]};
        if (owner >= 0 && owner != static_cast<int32_t>(k)) {
          troubles.push_back({&loop, {from.first, from.second}});
          troubles.push_back({&loops[owner], {terminalFrom[v].first, terminalFrom[v].second}, true});
        }
        terminalAt[v] = static_cast<int32_t>(k);
        terminalFrom[v] = from;
      }
      out.push_back(std::move(carried));
    }
    return out;
  };
  s.terminals = carry(r.terminals, true);
  s.tunnels = carry(r.tunnels, false);
  s.handles = carry(r.handles, false);
  s.otherCycles = carry(r.otherCycles, false);
  return troubles;
}

// One coarser mesh for the input triangles marked `keep` (the others whole, or
// as their rim polygon), with r's loops carried onto it. False (and the input
// triangles a loop needs split marked in `keep`) when a loop cannot be carried.
bool buildCoarser(const Mesh& welded, const std::vector<int32_t>& origin, const DecomposeResult& r,
                  const std::vector<LevelPieces>& pieces, const std::vector<std::vector<int32_t>>& rims,
                  const std::vector<std::vector<int32_t>>& holders, std::vector<uint8_t>& keep, DecomposeResult& s,
                  std::vector<int32_t>& ancestor, bool& stuck, std::string& why) {
  const Mesh& m = r.mesh;
  const int32_t nt = static_cast<int32_t>(welded.numTriangles());
  const int32_t nvIn = static_cast<int32_t>(welded.numVertices());
  stuck = false;
  Coarser c;
  std::vector<int32_t>& id = c.id;
  id.assign(m.numVertices(), -1);
  c.rimOf.assign(nt, {});
  for (int32_t v = 0; v < nvIn; ++v) id[v] = v;
  for (int32_t t = 0; t < nt; ++t)
    if (keep[t])
      for (int32_t f = pieces[t].first; f < pieces[t].end; ++f)
        for (int k = 0; k < 3; ++k)
          if (m.corner(f, k) >= nvIn) id[m.corner(f, k)] = -2;  // kept
  s = DecomposeResult{};
  ancestor.clear();
  s.mesh.positions.assign(welded.positions.begin(), welded.positions.end());
  for (size_t v = nvIn; v < id.size(); ++v)
    if (id[v] == -2) {
      id[v] = static_cast<int32_t>(s.mesh.positions.size() / 3);
      for (int k = 0; k < 3; ++k) s.mesh.positions.push_back(m.positions[3 * v + k]);
    }
  bool ok = true;
  const bool seeds = r.seedOf.size() == m.numTriangles();
  auto emit = [&](int32_t a, int32_t b, int32_t cc, int32_t t, int32_t label, int32_t seed) {
    s.mesh.triangles.insert(s.mesh.triangles.end(), {a, b, cc});
    s.inputTriangle.push_back(origin[t]);
    ancestor.push_back(t);
    s.labels.push_back(label);
    s.seedOf.push_back(seed);
  };
  for (int32_t t = 0; t < nt; ++t) {
    const LevelPieces& p = pieces[t];
    if (keep[t]) {
      for (int32_t f = p.first; f < p.end; ++f)
        emit(id[m.corner(f, 0)], id[m.corner(f, 1)], id[m.corner(f, 2)], t, r.labels[f], seeds ? r.seedOf[f] : -1);
      continue;
    }
    int32_t seed = -1;  // a triangle given back holds the seed of any of its pieces (§6.6)
    for (int32_t f = p.first; f < p.end && seeds; ++f) seed = std::max(seed, r.seedOf[f]);
    std::vector<int32_t> poly;
    for (int32_t v : rims[t])
      if (id[v] >= 0) poly.push_back(id[v]);
    if (poly.size() == 3) {
      emit(welded.corner(t, 0), welded.corner(t, 1), welded.corner(t, 2), t, r.labels[p.first], seed);
      c.rimOf[t] = std::move(poly);
      continue;
    }
    std::vector<int32_t> tris;
    if (!triangulateRim(s.mesh, poly, tris)) {
      keep[t] = 1;
      why = "a rim polygon has only flat ears";
      ok = false;
      continue;
    }
    for (size_t k = 0; k < tris.size(); k += 3) emit(tris[k], tris[k + 1], tris[k + 2], t, r.labels[p.first], seed);
    c.rimOf[t] = std::move(poly);
  }
  if (!seeds) s.seedOf.clear();
  if (!ok) return false;
  c.edgeLabels = edgeLabelsOf(s);
  // The loops; where one cannot be carried, the triangles round its vertices
  // given up stay split (round all of its vertices, if it gave up none).
  size_t marked = 0;  // triangles newly kept split
  const std::vector<LoopTrouble> troubles = carryLoops(welded, pieces, holders, c, r, s);
  for (const LoopTrouble& lt : troubles) {
    if (lt.earlier) continue;  // the later step alone (keeping both kept more split: 6x6 grid 1.54 -> 1.58)
    const bool givenUp = std::any_of(lt.vertices.begin(), lt.vertices.end(), [&](int32_t v) { return id[v] < 0; });
    for (int32_t v : lt.vertices)
      if (id[v] < 0 || !givenUp)
        for (int32_t t : holders[v]) marked += !keep[t], keep[t] = 1;
  }
  ok = troubles.empty();
  if (!ok) why = "a loop runs through triangles given back whole";
  if (!ok && marked == 0)  // nothing more kept at the failed steps: every triangle the failed loops pass
    for (const LoopTrouble& lt : troubles)
      for (int32_t v : *lt.loop)
        for (int32_t t : holders[v]) marked += !keep[t], keep[t] = 1;
  stuck = !ok && marked == 0;
  return ok;
}

void keepRefined(DecomposeResult& r, const std::string& why) {
  r.warnings.push_back("refinement kept as it is: " + why);
}

// r's triangles, each inside triangle ancestor[f] of `level` (a coarser mesh of
// the same surface whose vertices are r's first ones), given back whole where
// their pieces allow; ancestor becomes the level's triangle of each new one.
bool coarsenToLevel(const CoarserLevel& level, bool round, bool last, DecomposeResult& r,
                    std::vector<int32_t>& ancestor, std::string& why) {
  const Mesh& m = r.mesh;
  Mesh welded;  // the level's mesh
  welded.positions.assign(m.positions.begin(), m.positions.begin() + 3 * static_cast<size_t>(level.vertices));
  welded.triangles = level.triangles;
  const int32_t nt = static_cast<int32_t>(welded.numTriangles());
  std::vector<LevelPieces> pieces(nt);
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
  if (round) roundBorders(r, pieces, last);
  std::vector<uint8_t> keep(nt, 0);
  std::vector<std::vector<int32_t>> holders(m.numVertices());  // per vertex: the level's triangles it lies in
  std::vector<std::vector<int32_t>> rims(nt);                  // per triangle given back: its rim (walkRim)
  for (t = 0; t < nt; ++t) {
    const LevelPieces& p = pieces[t];
    const int32_t corner[3] = {welded.corner(t, 0), welded.corner(t, 1), welded.corner(t, 2)};
    const bool distinct = corner[0] != corner[1] && corner[1] != corner[2] && corner[2] != corner[0];
    if (p.end - p.first > 1 && p.uniform && distinct) rims[t] = walkRim(m, p, corner);
    if (p.end - p.first > 1 && p.uniform && !distinct) rims[t].assign(corner, corner + 3);  // a face that repeats a
    // vertex (dropped before the decomposition, docs/algorithm.md §1.2): given back as it was
    keep[t] = p.end - p.first > 1 && rims[t].empty();
    for (int32_t f = p.first; f < p.end && distinct; ++f)  // a loop never runs through such a face
      for (int c = 0; c < 3; ++c) {
        std::vector<int32_t>& h = holders[m.corner(f, c)];
        if (h.empty() || h.back() != t) h.push_back(t);
      }
    if (rims[t].empty() && p.end - p.first == 1) rims[t].assign(corner, corner + 3);
  }
  DecomposeResult s;
  std::vector<int32_t> next;
  bool built = false, stuck = false;  // each round keeps more triangles split, or is stuck
  for (int round = 0; round < 256 && !built && !stuck; ++round)
    built = buildCoarser(welded, level.origin, r, pieces, rims, holders, keep, s, next, stuck, why);
  if (!built) return false;
  takeMesh(r, std::move(s));
  ancestor = std::move(next);
  return true;
}

// s (taken back to the input's triangles; ancestor[f]: the input triangle of
// its triangle f) without the refined vertices nothing needs
// (decompose/drop_vertices.h), in lean. The loops are carried onto the lean
// mesh as in move 3; where a loop cannot be carried, the vertices of the
// steps that failed are pinned (they and the loop's edges between them stay)
// and the vertices are dropped again; after 48 rounds a failing loop is pinned
// whole, in the last round every loop. False when nothing is dropped.
bool leanResult(const CoarserLevel& input, const std::vector<int32_t>& ancestor, const DecomposeResult& s,
                DecomposeResult& lean) {
  const Mesh& m = s.mesh;
  const int32_t nt = static_cast<int32_t>(input.triangles.size() / 3);
  Mesh welded;
  welded.positions.assign(m.positions.begin(), m.positions.begin() + 3 * static_cast<size_t>(input.vertices));
  welded.triangles = input.triangles;
  std::vector<LevelPieces> pieces(nt);
  std::vector<std::vector<int32_t>> holders(m.numVertices());
  for (int32_t f = 0; f < static_cast<int32_t>(m.numTriangles()); ++f) {
    const int32_t t = ancestor[f];
    if (pieces[t].end == 0) pieces[t].first = f;
    pieces[t].end = f + 1;
    const int32_t* c = &input.triangles[3 * static_cast<size_t>(t)];
    for (int k = 0; k < 3 && c[0] != c[1] && c[1] != c[2] && c[2] != c[0]; ++k) {  // as in coarsenToLevel
      std::vector<int32_t>& h = holders[m.corner(f, k)];
      if (h.empty() || h.back() != t) h.push_back(t);
    }
  }
  std::vector<uint8_t> pinned(m.numVertices(), 0);  // vertices a loop keeps where it could not be carried
  constexpr int kRounds = 64;
  for (int round = 0; round < kRounds; ++round) {
    if (round == kRounds - 1)  // the last round: every loop as it is
      for (const auto* loops : {&s.terminals, &s.tunnels, &s.handles, &s.otherCycles})
        for (const std::vector<int32_t>& loop : *loops)
          for (int32_t v : loop) pinned[v] = 1;
    lean = s;
    const DroppedVertices d = dropUnneededVertices(input.triangles, input.vertices, ancestor, pinned, lean);
    if (d.count == 0) return false;
    Coarser c;
    c.id = d.id;
    c.rimOf = d.rim;
    for (int32_t t = 0; t < nt; ++t)
      if (pieces[t].end - pieces[t].first == 1)
        c.rimOf[t] = {c.id[m.corner(pieces[t].first, 0)], c.id[m.corner(pieces[t].first, 1)],
                      c.id[m.corner(pieces[t].first, 2)]};
    c.edgeLabels = edgeLabelsOf(lean);
    size_t newlyPinned = 0;
    auto pin = [&](int32_t v) { newlyPinned += !pinned[v], pinned[v] = 1; };
    const std::vector<LoopTrouble> troubles = carryLoops(welded, pieces, holders, c, s, lean);
    for (const LoopTrouble& lt : troubles)  // the vertices where it failed; late, all of the loop's
      for (int32_t v : round < kRounds * 3 / 4 ? lt.vertices : *lt.loop) pin(v);
    if (troubles.empty()) return true;
    if (newlyPinned == 0)  // no progress at the failed steps: the failed loops keep all of their vertices
      for (const LoopTrouble& lt : troubles)
        for (int32_t v : *lt.loop) pin(v);
  }
  return false;
}

// r taken back level by level into s, its borders rounded onto the coarser
// edges or not, and certified. False (with `why`) when that fails.
bool coarsened(const std::vector<CoarserLevel>& levels, const DecomposeResult& r, bool round, DecomposeResult& s,
               Certificate& cert, std::string& why) {
  DecomposeResult copy = r;
  s = DecomposeResult{};
  takeMesh(s, std::move(copy));
  std::vector<int32_t> ancestor = levels.back().parent;
  if (ancestor.size() != s.mesh.numTriangles()) {
    why = "the levels do not match the refined mesh";
    return false;
  }
  for (size_t k = levels.size(); k-- > 0;) {
    if (!coarsenToLevel(levels[k], round, k == 0, s, ancestor, why)) return false;
    if (k > 0)
      for (int32_t& a : ancestor) a = levels[k - 1].parent[a];
  }
  DecomposeResult lean;  // the vertices nothing needs dropped, if the certificate agrees
  std::string leanWhy;
  if (leanResult(levels.front(), ancestor, s, lean) && readCuts(lean, leanWhy)) {
    cert = certifyResult(lean);
    if (cert.ok) {
      s = std::move(lean);
      return true;
    }
  }
  if (!readCuts(s, why)) return false;
  cert = certifyResult(s);
  if (!cert.ok)
    why = "the certificate rejected the coarser result (" +
          (cert.failures.empty() ? std::string("?") : cert.failures[0]) + ")";
  return cert.ok;
}

}  // namespace

void coarsenDecomposition(const std::vector<CoarserLevel>& levels, DecomposeResult& r) {
  if (levels.empty()) return;
  const auto tStart = Clock::now();
  DecomposeResult s;
  Certificate cert;
  std::string why;
  bool built = coarsened(levels, r, true, s, cert, why);
  if (!built) {
    r.warnings.push_back("borders not rounded onto the input's edges: " + why);
    built = coarsened(levels, r, false, s, cert, why);
  }
  r.timings.decomp += msSince(tStart);
  if (!built) return keepRefined(r, why);
  const size_t before = r.mesh.numTriangles();
  adoptResult(r, std::move(s), cert);
  const size_t input = levels.front().triangles.size() / 3;
  if (r.mesh.numTriangles() == input && r.mesh.numVertices() == static_cast<size_t>(levels.front().vertices))
    r.refinementLevels = 0;
  r.warnings.push_back(
      "refinement taken back where no border or loop needs it: " + std::to_string(r.mesh.numTriangles()) +
      " triangles for " + std::to_string(input) + " input triangles (were " + std::to_string(before) + ")");
}

}  // namespace toricut

#include "cycles/terminals.h"

#include "cycles/shortest_loop.h"
#include "cycles/tighten.h"
#include "mesh/cone.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace toricut {

namespace {

// Span of real vectors (linking columns, small integers) by Gaussian elimination.
class RealSpan {
 public:
  bool add(std::vector<double> v) {
    for (size_t i = 0; i < rows_.size(); ++i) {
      const double f = v[piv_[i]] / rows_[i][piv_[i]];
      if (f != 0)
        for (size_t k = 0; k < v.size(); ++k) v[k] -= f * rows_[i][k];
    }
    size_t best = 0;
    for (size_t k = 1; k < v.size(); ++k)
      if (std::fabs(v[k]) > std::fabs(v[best])) best = k;
    if (v.empty() || std::fabs(v[best]) < 1e-6) return false;
    rows_.push_back(std::move(v));
    piv_.push_back(best);
    return true;
  }
  bool wouldRaise(const std::vector<double>& v) const {
    RealSpan copy = *this;
    return copy.add(v);
  }

 private:
  std::vector<std::vector<double>> rows_;
  std::vector<size_t> piv_;
};

// Vertices within `radius` hops (through real vertices) of the marked ones:
// their hop counts lowered, and those whose count changed returned.
std::vector<int32_t> growHops(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& virtualVertex,
                              const Cycle& seeds, int radius, std::vector<int32_t>& hop) {
  std::vector<int32_t> frontier, changed;
  for (int32_t v : seeds) {
    if (hop[v] != 0) changed.push_back(v);
    hop[v] = 0;
    frontier.push_back(v);
  }
  for (int r = 1; r <= radius; ++r) {
    std::vector<int32_t> next;
    for (int32_t v : frontier)
      forEachOutgoing(he, v, [&](int32_t h) {
        const int32_t w = headVertex(mesh, h);
        if (virtualVertex[w] || hop[w] <= r) return;
        hop[w] = r;
        next.push_back(w);
        changed.push_back(w);
      });
    frontier.swap(next);
  }
  return changed;
}

struct Candidate {
  Cycle cycle;
  bool tunnel = false;
  double length = 0;
  std::vector<double> column;  // lk(b_i+, c-) over the basis
};

Candidate describe(const Mesh& mesh, const Halfedges& he, const std::vector<Vec3>& normals, const SurfaceIndex& index,
                   const std::vector<PushOffs>& basisPush, Cycle c) {
  Candidate out;
  const PushOffs p = pushOff(mesh, he, normals, c, index);
  bool zeroRow = true;
  for (const PushOffs& b : basisPush) {
    out.column.push_back(static_cast<double>(roundedLinkingNumber(b.outward, p.inward)));
    if (roundedLinkingNumber(p.outward, b.inward) != 0) zeroRow = false;
  }
  out.tunnel = zeroRow;
  out.length = cycleLength(mesh, c);
  out.cycle = std::move(c);
  return out;
}

// The surface minus the faces touching `blocked` vertices, with each boundary
// loop coned, as its own mesh (ids mapped back through `origin`).
struct Complement {
  Mesh mesh;
  Halfedges he;
  std::vector<uint8_t> isVirtual;
  std::vector<int32_t> origin;  // complement vertex -> surface vertex (-1: new apex)
  int32_t genus = -1;
  bool connected = false;
};

bool buildComplementOnce(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& virtualVertex,
                         const std::vector<uint8_t>& blocked, Complement& out, std::vector<int32_t>& pinches) {
  const int32_t nv = static_cast<int32_t>(mesh.numVertices());
  const int32_t nf = static_cast<int32_t>(mesh.numTriangles());
  std::vector<int32_t> map(nv, -1);
  out = Complement{};
  pinches.clear();
  for (int32_t f = 0; f < nf; ++f) {
    const int32_t* t = &mesh.triangles[3 * f];
    if (blocked[t[0]] || blocked[t[1]] || blocked[t[2]]) continue;
    for (int k = 0; k < 3; ++k) {
      if (map[t[k]] < 0) {
        map[t[k]] = static_cast<int32_t>(out.origin.size());
        out.origin.push_back(t[k]);
        const Vec3 p = mesh.position(t[k]);
        out.mesh.positions.insert(out.mesh.positions.end(), p.begin(), p.end());
        out.isVirtual.push_back(virtualVertex[t[k]]);
      }
      out.mesh.triangles.push_back(map[t[k]]);
    }
  }
  if (out.mesh.triangles.empty()) return false;
  if (!buildHalfedges(out.mesh, out.he).ok()) return false;
  // A vertex with two boundary fans (removed bands touching at it) cannot be
  // coned: report it, so the caller removes its faces too and tries again.
  {
    std::vector<uint8_t> outgoing(out.origin.size(), 0);
    for (int32_t h = 0; h < out.he.numHalfedges(); ++h)
      if (out.he.twin[h] < 0 && outgoing[tailVertex(out.mesh, h)]++ == 1)
        pinches.push_back(out.origin[tailVertex(out.mesh, h)]);
    if (!pinches.empty()) return false;
  }
  // The removed bands leave 2 boundary loops per chosen cycle: cone them.
  if (!coneBoundaries(out.mesh, out.he, out.isVirtual).ok()) return false;
  out.origin.resize(out.mesh.numVertices(), -1);
  // Closed now: genus from Euler characteristic; connectivity by face BFS.
  const int32_t F = static_cast<int32_t>(out.mesh.numTriangles());
  const int32_t E = out.he.numEdges();
  const int32_t V = static_cast<int32_t>(out.mesh.numVertices());
  std::vector<uint8_t> reached(F, 0);
  std::vector<int32_t> stack{0};
  reached[0] = 1;
  int32_t count = 0;
  while (!stack.empty()) {
    const int32_t f = stack.back();
    stack.pop_back();
    ++count;
    for (int k = 0; k < 3; ++k) {
      const int32_t t = out.he.twin[3 * f + k];
      if (t >= 0 && !reached[faceOf(t)]) reached[faceOf(t)] = 1, stack.push_back(faceOf(t));
    }
  }
  out.connected = count == F;
  const int32_t chi = V - E + F;
  if ((2 - chi) % 2) return false;
  out.genus = (2 - chi) / 2;
  return true;
}

// The complement, with pinch vertices removed as well (at most a few rounds).
bool buildComplement(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& virtualVertex,
                     const std::vector<uint8_t>& blocked, Complement& out) {
  std::vector<uint8_t> removed = blocked;
  std::vector<int32_t> pinches;
  for (int round = 0; round < 8; ++round) {
    if (buildComplementOnce(mesh, he, virtualVertex, removed, out, pinches)) return true;
    if (pinches.empty()) return false;
    for (int32_t v : pinches) removed[v] = 1;
  }
  return false;
}

Status selectAtSeparation(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& virtualVertex,
                          const Curvature& curvature, const HomologyCoords& coords, const FundamentalCycles& basis,
                          const SurfaceIndex& index, int32_t genus, int kSeparation, std::vector<Cycle>& terminals,
                          TerminalStats& stats) {
  terminals.clear();
  stats = TerminalStats{};
  stats.separation = kSeparation;
  const int32_t nv = static_cast<int32_t>(mesh.numVertices());

  // Linking numbers are meaningful only if the classification's identities hold.
  std::vector<std::vector<int64_t>> Lint;
  for (const auto& row : basis.linking) Lint.emplace_back(row.begin(), row.end());
  const bool embedded = basis.maxRoundingError < 0.1 && integerRank(Lint) == genus;

  // The basis' push-offs: Algorithm 1's own when it kept them.
  std::vector<PushOffs> ownPush;
  if (basis.pushOffs.size() != basis.cycles.size())
    for (const Cycle& b : basis.cycles) ownPush.push_back(pushOff(mesh, he, curvature.normal, b, index));
  const std::vector<PushOffs>& basisPush = ownPush.empty() ? basis.pushOffs : ownPush;

  Gf2Span z2;
  RealSpan columns;
  std::vector<int32_t> hop(nv, 1 << 30);
  // Per vertex: real, and kSeparation hops or more from every chosen loop.
  std::vector<uint8_t> far(nv);
  for (int32_t v = 0; v < nv; ++v) far[v] = !virtualVertex[v];
  auto admissible = [&](const Candidate& c, bool needColumn) {
    for (int32_t v : c.cycle)
      if (hop[v] < kSeparation) return false;
    if (!z2.independent(coords.coords(c.cycle))) return false;
    return !needColumn || !embedded || columns.wouldRaise(c.column);
  };
  auto accept = [&](const Candidate& c) {
    z2.add(coords.coords(c.cycle));
    columns.add(c.column);
    for (int32_t v : growHops(mesh, he, virtualVertex, c.cycle, kSeparation - 1, hop)) far[v] = 0;
    terminals.push_back(c.cycle);
    if (c.tunnel) ++stats.pureTunnels;
  };

  // 1. Greedy from the basis: pure tunnels first, then shorter.
  std::vector<Candidate> cands;
  for (size_t i = 0; i < basis.cycles.size(); ++i) {
    Candidate c;
    c.cycle = basis.cycles[i];
    c.tunnel = basis.kinds[i] == CycleKind::Tunnel;
    c.length = cycleLength(mesh, c.cycle);
    for (size_t r = 0; r < basis.cycles.size(); ++r) c.column.push_back(basis.linking[r][i]);
    cands.push_back(std::move(c));
  }
  auto byPreference = [](const Candidate& a, const Candidate& b) {
    return a.tunnel != b.tunnel ? a.tunnel : a.length < b.length;
  };
  std::stable_sort(cands.begin(), cands.end(), byPreference);
  // Each is straightened first (as the complement's loops below): Algorithm 1's
  // loops follow principal directions and may wander off their hole's rim.
  ShortestLoopFinder shortener(mesh, he, coords);

  for (const Candidate& c : cands) {
    if (static_cast<int32_t>(terminals.size()) >= genus) break;
    Cycle straight = shortener.shorten(c.cycle, far, z2);
    if (straight != c.cycle && cycleLength(mesh, straight) < c.length) {
      Candidate d = describe(mesh, he, curvature.normal, index, basisPush, std::move(straight));
      if (d.tunnel == c.tunnel && admissible(d, true)) {
        accept(d);
        ++stats.fromBasis;
        continue;
      }
    }
    if (admissible(c, true)) {
      accept(c);
      ++stats.fromBasis;
    }
  }

  // 2. Batches from the coned complement of the chosen ones
  //    (docs/algorithm.md §5.3).
  const std::vector<double> wMin = directionWeights(mesh, he, curvature, curvature.dMin, 0.1);
  while (static_cast<int32_t>(terminals.size()) < genus) {
    ++stats.batches;
    if (stats.batches > genus + 2) break;
    const int32_t remaining = genus - static_cast<int32_t>(terminals.size());
    Complement comp;
    bool ok = false;
    std::string why;
    {
      // M minus the stars of the chosen loops: genus g - |chosen| when their
      // stars are disjoint (docs/algorithm.md §5.3). Nearness is priced below,
      // not removed, so thin bars between chosen holes stay.
      std::vector<uint8_t> blocked(nv, 0);
      for (int32_t v = 0; v < nv; ++v) blocked[v] = hop[v] == 0;
      const bool built = buildComplement(mesh, he, virtualVertex, blocked, comp);
      ok = built && comp.connected && comp.genus == remaining;
      why = !built            ? "its boundary is pinched"
            : !comp.connected ? "it falls apart"
                              : "its genus is " + std::to_string(comp.genus) + ", not " + std::to_string(remaining);
    }
    if (!ok)
      return fail(Code::SplitFailed, "no room for terminal " + std::to_string(terminals.size() + 1) + " of " +
                                         std::to_string(genus) + " (separation " + std::to_string(kSeparation) +
                                         "): the complement of the chosen tunnels is too thin (" + why + ")");
    // Root: generator loops pass through the root, so put it on the hole that
    // still lacks a terminal: the vertex farthest from the chosen loops on the
    // best basis cycle still independent of them (a tunnel that was rejected
    // only for touching a chosen one). The shortest loops through it are then
    // local loops around that hole. Without one: the farthest vertex overall.
    std::vector<int32_t> local(nv, -1);
    for (int32_t v = 0; v < static_cast<int32_t>(comp.origin.size()); ++v)
      if (comp.origin[v] >= 0) local[comp.origin[v]] = v;
    int32_t root = -1, best = -1;
    for (const Candidate& c : cands) {
      if (!z2.independent(coords.coords(c.cycle))) continue;
      for (int32_t v : c.cycle)
        if (local[v] >= 0 && !virtualVertex[v] && std::min(hop[v], 1 << 20) > best)
          best = std::min(hop[v], 1 << 20), root = local[v];
      if (root >= 0) break;
    }
    for (int32_t v = 0; root < 0 && v < static_cast<int32_t>(comp.origin.size()); ++v) {
      const int32_t o = comp.origin[v];
      if (o < 0 || comp.isVirtual[v]) continue;
      const int32_t d = std::min(hop[o], 1 << 20);
      if (d > best) best = d, root = v;
    }
    std::vector<double> w(comp.he.numEdges(), 1.0);
    for (int32_t e = 0; e < comp.he.numEdges(); ++e) {
      const int32_t a = comp.origin[edgeTail(comp.mesh, comp.he, e)], b = comp.origin[edgeHead(comp.mesh, comp.he, e)];
      if (a < 0 || b < 0) continue;
      const int32_t oe = findEdge(mesh, he, a, b);
      if (oe >= 0) w[e] = wMin[oe];
      if (hop[a] < kSeparation || hop[b] < kSeparation) w[e] *= 1e3;  // keep away from the chosen loops
    }
    std::vector<uint8_t> nearChosen = comp.isVirtual;  // tightening may not move a loop closer either
    for (size_t v = 0; v < nearChosen.size(); ++v)
      if (comp.origin[v] >= 0 && hop[comp.origin[v]] < kSeparation) nearChosen[v] = 1;
    TreeCotree tc(comp.mesh, comp.he, comp.isVirtual);
    CycleTightener tightener(comp.mesh, comp.he, nearChosen);
    std::vector<Cycle> batch;
    for (int32_t e : tc.run(w, root)) {
      Cycle c = tightener.tighten(tc.generatorCycle(e));
      bool real = true;
      for (int32_t& v : c) {
        v = comp.origin[v];
        if (v < 0) real = false;
      }
      if (real) batch.push_back(std::move(c));
    }
    // Straighten each into the shortest loop homologous to it up to the chosen
    // ones that keeps away from them: generator loops all pass the root, so
    // most are detours (teardrops) around their hole.
    for (Cycle& c : batch) c = shortener.shorten(c, far, z2);
    std::vector<double> length(batch.size());
    for (size_t i = 0; i < batch.size(); ++i) length[i] = cycleLength(mesh, batch[i]);
    std::vector<size_t> order(batch.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return length[x] < length[y]; });
    // Shortest first; linking numbers (the costly part) only for cycles that
    // pass the cheap tests. Pure tunnels are taken at once; the first
    // tunnel-like and the first merely independent ones are kept as fallbacks.
    int accepted = 0;
    std::vector<Candidate> tunnelLike, independent;  // fallbacks: the first of each kind
    for (size_t i : order) {
      if (static_cast<int32_t>(terminals.size()) >= genus) break;
      auto usable = [&](const Cycle& c) {
        return std::all_of(c.begin(), c.end(), [&](int32_t v) { return hop[v] >= kSeparation; }) &&
               z2.independent(coords.coords(c));
      };
      if (!usable(batch[i])) {
        // A loop accepted earlier in this batch took its place: straighten it again.
        batch[i] = shortener.shorten(batch[i], far, z2);
        if (!usable(batch[i])) continue;
      }
      Candidate c = describe(mesh, he, curvature.normal, index, basisPush, batch[i]);
      const bool raises = !embedded || columns.wouldRaise(c.column);
      if (c.tunnel && raises) {
        accept(c);
        ++accepted;
        ++stats.extracted;
      } else if (raises && tunnelLike.empty()) {
        tunnelLike.push_back(std::move(c));
      } else if (independent.empty()) {
        independent.push_back(std::move(c));
      }
    }
    for (auto* pool : {&tunnelLike, &independent})
      if (!accepted && !pool->empty() && admissible(pool->front(), false)) {
        accept(pool->front());
        ++accepted;
        ++stats.extracted;
      }
    if (!accepted)
      return fail(Code::SplitFailed,
                  "no admissible terminal cycle found in the complement (batch " + std::to_string(stats.batches) + ")");
  }
  if (static_cast<int32_t>(terminals.size()) != genus)
    return fail(Code::SplitFailed,
                "found " + std::to_string(terminals.size()) + " disjoint terminals for genus " + std::to_string(genus));
  return Status::success();
}

}  // namespace

Status selectTerminals(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& virtualVertex,
                       const Curvature& curvature, const HomologyCoords& coords, const FundamentalCycles& basis,
                       const SurfaceIndex& index, int32_t genus, std::vector<Cycle>& terminals, TerminalStats& stats) {
  // Three hops leave a free ring between terminal bands; on coarse meshes two
  // (bands that touch at no face) is the least the min-cut needs.
  Status st;
  for (int separation : {3, 2}) {
    st = selectAtSeparation(mesh, he, virtualVertex, curvature, coords, basis, index, genus, separation, terminals,
                            stats);
    if (st.ok()) return st;
  }
  return st;
}

}  // namespace toricut

#include "seeds/seeds.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <new>
#include <string>

#include "seeds/seed_builder.h"

namespace toricut {

namespace seeds_detail {

// Cost factor of a strip face that shares a vertex with another seed: high
// enough that a strip rarely pinches the rest, low enough that it does not go
// the long way round (docs/history.md, "The strips' price": 30, 100, 300 and
// 1000 measured on the corpus, 100 best on every sum).
constexpr double kOnSeed = 100.0;

// The band of loop a (every face at one of its vertices), its two sides, and a
// shortest dual path from the left side to the right through free faces.
bool SeedBuilder::buildSeed(const Cycle& a, std::vector<int32_t>& seed, const std::vector<uint8_t>* within) {
  seed.clear();
  const size_t n = a.size();
  if (n < 3) return false;
  std::vector<int32_t> band;
  bool ok = true;
  for (size_t j = 0; j < n && ok; ++j) {
    const int32_t v = a[j], next = a[(j + 1) % n], prev = a[(j + n - 1) % n];
    int32_t out = -1, back = -1;
    forEachOutgoing(he_, v, [&](int32_t h) {
      if (headVertex(mesh_, h) == next) out = h;
      if (headVertex(mesh_, h) == prev) back = h;
    });
    if (out < 0 || back < 0) return false;
    // Around v from v->next to v->prev: the faces left of the loop (the face of a
    // halfedge lies on its left); from v->prev back to v->next: the right.
    uint8_t s = 1;
    int32_t h = out;
    do {
      const int32_t f = faceOf(h);
      if (owner_[f] < 0 && !isVirtual(f)) {  // a loop vertex on a seed's border: its faces in the rest
        if (side_[f] == 0) band.push_back(f);
        side_[f] |= s;
      }
      h = he_.twin[prevHalfedge(h)];
      if (h < 0) {
        ok = false;
        break;
      }
      if (h == back) s = 2;
    } while (h != out);
  }
  for (int32_t f : band) ok = ok && side_[f] != 3;
  std::vector<int32_t> left, strip;
  for (int32_t f : band)
    if (side_[f] == 1) left.push_back(f);
  int32_t end = -1;
  if (ok && !left.empty()) {
    auto nextToRight = [&](int32_t f) {
      if (side_[f] != 0) return false;
      for (int c = 0; c < 3; ++c) {
        const int32_t t = he_.twin[3 * f + c];
        if (t >= 0 && side_[faceOf(t)] == 2) return true;
      }
      return false;
    };
    // The strip may run next to other seeds (sharing vertices, never faces), at
    // a price, where the rest's only passage is that narrow.
    end = dijkstra_.run(
        left, {},
        [&](int32_t f) {
          return side_[f] == 0 && owner_[f] < 0 && !isVirtual(f) && !reservedElsewhere(f) && (!within || (*within)[f]);
        },
        [&](int32_t h) {
          const int32_t f = faceOf(he_.twin[h]);
          return crossing_[h] * (crowded_[f] || nearReservedElsewhere(f) ? kOnSeed : 1.0);
        },
        nextToRight);
    for (int32_t f = end; f >= 0 && side_[f] == 0; f = dijkstra_.pred(f)) strip.push_back(f);
  }
  for (int32_t f : band) side_[f] = 0;
  if (!ok || end < 0) return false;
  seed = std::move(band);
  seed.insert(seed.end(), strip.begin(), strip.end());
  std::sort(seed.begin(), seed.end());
  closeGaps(seed);
  return true;
}

// Where the seed and the seeds before it leave the rest pinched at a vertex (two
// or more arcs of its fan between them), the seed takes all but the largest arc:
// a pinch would cost the rest a handle.
void SeedBuilder::closeGaps(std::vector<int32_t>& seed) {
  for (int32_t f : seed) inSet_[f] = 1;
  std::vector<int32_t> work;
  for (int32_t f : seed)
    for (int c = 0; c < 3; ++c) work.push_back(mesh_.corner(f, c));
  std::vector<int32_t> fan, arcStart;
  for (size_t w = 0; w < work.size() && w < 4 * seed.size() + 64; ++w) {
    const int32_t v = work[w];
    fan.clear();
    forEachOutgoing(he_, v, [&](int32_t h) { fan.push_back(faceOf(h)); });
    auto rest = [&](int32_t f) { return owner_[f] < 0 && !inSet_[f] && !isVirtual(f); };
    // Rotate so the fan starts at a face not in the rest, then cut it into arcs.
    const size_t n = fan.size();
    size_t first = n;
    for (size_t i = 0; i < n && first == n; ++i)
      if (!rest(fan[i])) first = i;
    if (first == n) continue;
    std::rotate(fan.begin(), fan.begin() + first, fan.end());
    std::vector<std::pair<size_t, size_t>> arcs;  // [begin, end) in fan
    for (size_t i = 0; i < n;) {
      if (!rest(fan[i])) {
        ++i;
        continue;
      }
      size_t j = i;
      while (j < n && rest(fan[j])) ++j;
      arcs.emplace_back(i, j);
      i = j;
    }
    if (arcs.size() < 2) continue;
    size_t keep = 0;
    for (size_t a = 1; a < arcs.size(); ++a)
      if (arcs[a].second - arcs[a].first > arcs[keep].second - arcs[keep].first) keep = a;
    for (size_t a = 0; a < arcs.size(); ++a) {
      if (a == keep) continue;
      for (size_t i = arcs[a].first; i < arcs[a].second; ++i) {
        const int32_t f = fan[i];
        if (isVirtual(f)) continue;
        inSet_[f] = 1;
        seed.push_back(f);
        for (int c = 0; c < 3; ++c) work.push_back(mesh_.corner(f, c));
      }
    }
  }
  for (int32_t f : seed) inSet_[f] = 0;
  std::sort(seed.begin(), seed.end());
}

// A one-holed torus embedded without pinches: one component of genus 1 with one
// boundary loop, and as many wedges as distinct vertices.
bool SeedBuilder::cleanSeed(const std::vector<int32_t>& seed) {
  return isEmbeddedOneHoledTorus(*analyzer_, mesh_, seed, inSet_);
}

// Genus of the rest's real faces (summed over its components): the partition
// runs on the real faces (docs/algorithm.md §6.0). Counted over the whole rest
// once per change of it; a candidate seed's effect is counted near the seed.
int32_t SeedBuilder::restGenus() {
  if (restGenus_ >= 0) return restGenus_;
  std::vector<int32_t> rest;
  for (int32_t f = 0; f < numFaces_; ++f)
    if (owner_[f] < 0 && !isVirtual(f)) rest.push_back(f);
  const FaceSetComponents comps = analyzer_->analyze(rest, [&](int32_t f) { return owner_[f] < 0 && !isVirtual(f); });
  restGenus_ = 0;
  for (const PartTopology& p : comps.components) restGenus_ += p.genus();
  return restGenus_;
}

// Whether the rest has genus `target` once the (clean) seed is taken too.
bool SeedBuilder::restGenusAfterIs(const std::vector<int32_t>& seed, int32_t target) {
  const RestFaces rest{&mesh_, &he_, &owner_, in_.realFaces, restVersion_};
  return toricut::restGenusAfterIs(rest, seed, restGenus(), target, restScratch_);
}

void SeedBuilder::place(int32_t k, const std::vector<int32_t>& seed) {
  for (int32_t f : seed) owner_[f] = k;
  restChanged();
  block(seed);
}

void SeedBuilder::refreshRestMasks() {
  if (restMasksAt_ == std::make_pair(restVersion_, loopsVersion_)) return;
  restMasksAt_ = {restVersion_, loopsVersion_};
  const int32_t nv = static_cast<int32_t>(mesh_.numVertices());
  restVertex_.assign(nv, 0);
  for (int32_t v = 0; v < nv; ++v) {
    if (forbiddenNear_[v]) continue;
    forEachOutgoing(he_, v, [&](int32_t h) {
      if (owner_[faceOf(h)] < 0) restVertex_[v] = 1;
    });
  }
  const int32_t ne = static_cast<int32_t>(he_.edgeHalfedge.size());
  restEdge_.assign(ne, 0);
  for (int32_t e = 0; e < ne; ++e) {
    const int32_t h = he_.edgeHalfedge[e];
    restEdge_[e] = owner_[faceOf(h)] < 0 && he_.twin[h] >= 0 && owner_[faceOf(he_.twin[h])] < 0;
  }
}

// A seed's loop passes these vertices: no later loop passes them (a rip-up
// frees faces round them) nor another copy of the same input vertex.
void SeedBuilder::takeLoop(const Cycle& loop) {
  ++loopsVersion_;
  for (int32_t v : loop) {
    forbidden_[v] = forbiddenNear_[v] = 1;
    allowed_[v] = apart_[v] = 0;
    if (in_.copyOf.empty() || in_.copyOf[v] < 0) continue;
    auto it = std::lower_bound(copies_.begin(), copies_.end(), std::make_pair(in_.copyOf[v], int32_t{-1}));
    for (; it != copies_.end() && it->first == in_.copyOf[v]; ++it)
      if (it->second != v) {
        forbidden_[it->second] = forbiddenNear_[it->second] = 1;
        allowed_[it->second] = apart_[it->second] = 0;
      }
  }
}

// The vertices of the seed's faces are on a seed now, and their rings no longer apart.
void SeedBuilder::block(const std::vector<int32_t>& seed) {
  ++placed_;
  for (int32_t f : seed)
    for (int c = 0; c < 3; ++c) {
      const int32_t v = mesh_.corner(f, c);
      takenAt_[v] = placed_;
      if (!blocked_[v]) forEachOutgoing(he_, v, [&](int32_t h) { crowded_[faceOf(h)] = 1; });
      blocked_[v] = 1;
      allowed_[v] = apart_[v] = 0;
      forEachOutgoing(he_, v, [&](int32_t h) { apart_[headVertex(mesh_, h)] = 0; });
    }
}

// Terminals first (docs/algorithm.md §6.1; the paper's tori around each tunnel,
// paper §5.1): every band is reserved before any strip is routed, so no strip
// crosses a later band. A terminal whose seed does not fit (or that passes
// an input boundary's vertex) is left to the loops.
void SeedBuilder::placeTerminalSeeds() {
  const int32_t g = in_.genus;
  const int32_t nt = std::min<int32_t>(g, static_cast<int32_t>(in_.terminals.size()));
  if (nt == 0) return;
  reservedBy_.assign(numFaces_, -1);
  reservedV_.assign(mesh_.numVertices(), -1);
  std::vector<uint8_t> usable(nt, 1);
  for (int32_t k = 0; k < nt; ++k) {
    for (int32_t v : in_.terminals[k])
      usable[k] = usable[k] && v >= 0 && v < static_cast<int32_t>(allowed_.size()) && allowed_[v];
    if (!usable[k]) continue;
    for (int32_t v : in_.terminals[k])
      forEachOutgoing(he_, v, [&](int32_t h) {
        const int32_t f = faceOf(h);
        if (reservedBy_[f] >= 0 && reservedBy_[f] != k) usable[k] = 0;
        reservedBy_[f] = k;
        for (int c = 0; c < 3; ++c) {
          int32_t& o = reservedV_[mesh_.corner(f, c)];
          o = (o == -1 || o == k) ? k : -2;
        }
      });
  }
  std::vector<int32_t> seed;
  for (int32_t k = 0; k < nt; ++k) {
    if (!usable[k]) continue;
    current_ = k;
    if (cleanSeedOf(in_.terminals[k], seed) && (apartFromSeeds(seed) || restGenusAfterIs(seed, g - out_.count() - 1))) {
      place(out_.count(), seed);
      takeLoop(in_.terminals[k]);
      out_.loops.push_back(in_.terminals[k]);
      out_.source.push_back(SeedSource::Terminal);
    } else {
      ++out_.rejected;
    }
  }
  current_ = -1;
  reservedBy_.clear();
  reservedV_.clear();
}

// The seeds in the order of docs/algorithm.md §6.1-6.2: given ones (carried
// across a refinement) or the terminals', then shortest loops.
Status SeedBuilder::run() {
  Status st = setUp();
  if (st.ok() && in_.initialOwner.empty()) placeTerminalSeeds();
  else if (st.ok()) st = placeGivenSeeds();
  if (st.ok()) st = placeLoopSeeds();
  if (st.ok()) st = findGivenSeedLoops();
  out_.owner = owner_;
  return st;
}

// Scratch and per-vertex flags: cone apexes and other copies of taken input
// vertices forbidden, boundary vertices marked.
Status SeedBuilder::setUp() {
  const int32_t nv = static_cast<int32_t>(mesh_.numVertices());
  const int32_t g = in_.genus;
  if (g < 1) return fail(Code::InvalidArgument, "placeSeeds: genus missing");
  buildFaceTopologyContext(mesh_, he_, topoCtx_);
  analyzer_ = std::make_unique<FaceSetAnalyzer>(topoCtx_);
  owner_.assign(numFaces_, -1);
  side_.assign(numFaces_, 0);
  inSet_.assign(numFaces_, 0);
  std::vector<Vec3> centroid(numFaces_);
  for (int32_t f = 0; f < numFaces_; ++f)
    centroid[f] = (1.0 / 3) * (mesh_.position(mesh_.corner(f, 0)) + mesh_.position(mesh_.corner(f, 1)) +
                               mesh_.position(mesh_.corner(f, 2)));
  crossing_.assign(3 * static_cast<size_t>(numFaces_), 0.0);
  for (int32_t h = 0; h < 3 * numFaces_; ++h)
    if (he_.twin[h] >= 0) crossing_[h] = norm(centroid[faceOf(he_.twin[h])] - centroid[faceOf(h)]);
  blocked_.assign(nv, 0);
  takenAt_.assign(nv, 0);
  forbidden_.assign(nv, 0);
  // Forbidden: the cone apexes (every face at them virtual). Loops may pass a
  // boundary's vertices; the band then holds only their real faces.
  if (in_.realFaces >= 0)
    for (int32_t v = 0; v < nv; ++v) {
      bool apex = he_.vertexHalfedge[v] >= 0;
      forEachOutgoing(he_, v, [&](int32_t h) { apex = apex && isVirtual(faceOf(h)); });
      forbidden_[v] = apex;
    }
  onBoundary_.assign(nv, 0);
  for (int32_t f = std::max<int32_t>(0, in_.realFaces); in_.realFaces >= 0 && f < numFaces_; ++f)
    for (int c = 0; c < 3; ++c) onBoundary_[mesh_.corner(f, c)] = !forbidden_[mesh_.corner(f, c)];
  baseCrowded_.assign(numFaces_, 0);
  for (int32_t f = 0; f < numFaces_; ++f) baseCrowded_[f] = touches(onBoundary_, f);
  crowded_ = baseCrowded_;
  if ((!in_.copyOf.empty() && static_cast<int32_t>(in_.copyOf.size()) != nv) ||
      (!in_.copyTaken.empty() && static_cast<int32_t>(in_.copyTaken.size()) != nv))
    return fail(Code::InvalidArgument, "placeSeeds: copyOf or copyTaken has the wrong size");
  for (int32_t v = 0; v < nv && !in_.copyTaken.empty(); ++v)
    if (in_.copyTaken[v]) forbidden_[v] = 1;
  for (int32_t v = 0; v < nv && !in_.copyOf.empty(); ++v)
    if (in_.copyOf[v] >= 0) copies_.emplace_back(in_.copyOf[v], v);
  std::sort(copies_.begin(), copies_.end());
  allowed_.assign(nv, 0);
  apart_.assign(nv, 0);
  forbiddenNear_.assign(nv, 0);
  for (int32_t v = 0; v < nv; ++v) {
    const bool ok = !forbidden_[v] && he_.vertexHalfedge[v] >= 0;
    allowed_[v] = apart_[v] = ok;
    bool near = forbidden_[v] != 0;
    forEachOutgoing(he_, v, [&](int32_t h) { near = near || forbidden_[headVertex(mesh_, h)]; });
    forbiddenNear_[v] = near;
  }
  baseForbidden_ = forbidden_;
  baseForbiddenNear_ = forbiddenNear_;
  for (int32_t b = 0; b < in_.coords->rank(); ++b) {
    Bits unit(in_.coords->words(), 0);
    unit[b / 64] |= uint64_t{1} << (b % 64);
    everything_.add(unit);
  }
  zero_.assign(in_.coords->words(), 0);
  return Status::success();
}

// Seeds given at the start (per face: initialOwner): each built again inside
// itself, from its shortest loop; on a refined seed it is then about half as
// wide, and the rest gains the room.
Status SeedBuilder::placeGivenSeeds() {
  const int32_t g = in_.genus;
  if (static_cast<int32_t>(in_.initialOwner.size()) != numFaces_)
    return fail(Code::InvalidArgument, "placeSeeds: initialOwner has the wrong size");
  std::vector<std::vector<int32_t>> given;
  for (int32_t f = 0; f < numFaces_; ++f) {
    const int32_t k = in_.initialOwner[f];
    if (k < 0) continue;
    if (k >= g) return fail(Code::InvalidArgument, "placeSeeds: initialOwner names seed " + std::to_string(k));
    if (static_cast<int32_t>(given.size()) <= k) given.resize(k + 1);
    given[k].push_back(f);
  }
  std::vector<uint8_t> within(numFaces_, 0);
  std::vector<int32_t> shrunk;
  for (size_t k = 0; k < given.size(); ++k) {
    if (given[k].empty() || !cleanSeed(given[k]))
      return fail(Code::InvalidArgument, "placeSeeds: given seed " + std::to_string(k) + " is not a one-holed torus");
    for (int32_t f : given[k]) within[f] = 1;
    const std::function<bool(int32_t)> inside = [&](int32_t v) {
      bool ok = he_.vertexHalfedge[v] >= 0 && !blocked_[v] && !forbidden_[v];
      forEachOutgoing(he_, v, [&](int32_t h) { ok = ok && within[faceOf(h)]; });
      return ok;
    };
    std::vector<Cycle> tried;
    for (size_t i = 0; i < given[k].size() && tried.size() < 24; i += 1 + given[k].size() / 24) {
      Cycle c = loops_.through(mesh_.corner(given[k][i], 0), inside, everything_, zero_,
                               std::numeric_limits<double>::infinity());
      if (!c.empty()) tried.push_back(std::move(c));
    }
    std::stable_sort(tried.begin(), tried.end(),
                     [&](const Cycle& x, const Cycle& y) { return cycleLength(mesh_, x) < cycleLength(mesh_, y); });
    Cycle used;
    for (const Cycle& c : tried)
      if (buildSeed(c, shrunk, &within) && shrunk.size() < given[k].size() &&
          std::all_of(shrunk.begin(), shrunk.end(), [&](int32_t f) { return within[f] != 0; }) && cleanSeed(shrunk)) {
        used = c;
        break;
      }
    for (int32_t f : given[k]) within[f] = 0;
    if (used.empty()) shrunk = given[k];
    place(static_cast<int32_t>(k), shrunk);
    takeLoop(used);
    out_.loops.push_back(used);  // empty: found inside the seed at the end
    out_.source.push_back(k < in_.initialSource.size() ? in_.initialSource[k] : SeedSource::Loop);
  }
  return Status::success();
}

// Seeds given at the start whose rebuilding found no loop: a loop of each,
// through a vertex inside it.
Status SeedBuilder::findGivenSeedLoops() {
  for (int32_t k = 0; k < out_.count(); ++k) {
    if (!out_.loops[k].empty()) continue;
    const std::function<bool(int32_t)> inside = [&](int32_t v) {
      bool ok = he_.vertexHalfedge[v] >= 0 && !forbidden_[v];
      forEachOutgoing(he_, v, [&](int32_t h) { ok = ok && owner_[faceOf(h)] == k; });
      return ok;
    };
    for (int32_t f = 0, tries = 0; f < numFaces_ && out_.loops[k].empty() && tries < 64; ++f) {
      if (owner_[f] != k || !inside(mesh_.corner(f, 0))) continue;
      ++tries;
      out_.loops[k] =
          loops_.through(mesh_.corner(f, 0), inside, everything_, zero_, std::numeric_limits<double>::infinity());
    }
    if (out_.loops[k].empty())
      return fail(Code::SplitFailed, "seeds: no loop found inside given seed " + std::to_string(k));
    takeLoop(out_.loops[k]);
  }
  return Status::success();
}

}  // namespace seeds_detail

using seeds_detail::SeedBuilder;

Status placeSeeds(const SeedInput& in, SeedSet& out) {
  out = SeedSet{};
  if (!in.mesh || !in.halfedges || !in.coords)
    return fail(Code::InvalidArgument, "placeSeeds: mesh, halfedges or coordinates missing");
  try {
    SeedBuilder builder(in, out);
    return builder.run();
  } catch (const std::bad_alloc&) {
    return fail(Code::OutOfMemory, "placeSeeds: out of memory");
  }
}

}  // namespace toricut

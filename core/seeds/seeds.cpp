#include "seeds/seeds.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <new>
#include <queue>
#include <unordered_map>
#include <utility>

#include "cut/dual_dijkstra.h"
#include "topology/face_topology.h"
#include "cycles/fundamental_cycles.h"
#include "cycles/shortest_loop.h"
#include "seeds/rest_genus.h"

namespace toricut {

namespace {

// Cost factor of a strip face that shares a vertex with another seed.
constexpr double kOnSeed = 1000.0;

struct LoopHash {
  size_t operator()(const std::vector<int32_t>& loop) const {
    uint64_t h = 1469598103934665603ull;  // FNV-1a over the vertex ids
    for (int32_t v : loop) h = (h ^ static_cast<uint32_t>(v)) * 1099511628211ull;
    return static_cast<size_t>(h);
  }
};

class SeedBuilder {
 public:
  SeedBuilder(const SeedInput& in, SeedSet& out)
      : in_(in),
        mesh_(*in.mesh),
        he_(*in.halfedges),
        numFaces_(static_cast<int32_t>(in.mesh->numTriangles())),
        out_(out),
        loops_(*in.mesh, *in.halfedges, *in.coords),
        dijkstra_(*in.halfedges) {}

  Status run();

 private:
  Status setUp();
  Status placeGivenSeeds();
  Status placeLoopSeeds();
  Status findGivenSeedLoops();
  bool isVirtual(int32_t f) const { return in_.realFaces >= 0 && f >= in_.realFaces; }
  bool touches(const std::vector<uint8_t>& flag, int32_t f) const {
    return flag[mesh_.corner(f, 0)] || flag[mesh_.corner(f, 1)] || flag[mesh_.corner(f, 2)];
  }
  bool buildSeed(const Cycle& a, std::vector<int32_t>& seed, const std::vector<uint8_t>* within = nullptr);
  // The seed of loop a, if it is a clean one-holed torus.
  bool cleanSeedOf(const Cycle& a, std::vector<int32_t>& seed) { return buildSeed(a, seed) && cleanSeed(seed); }
  bool cleanSeed(const std::vector<int32_t>& seed);
  void closeGaps(std::vector<int32_t>& seed);
  int32_t restGenus();
  bool restGenusAfterIs(const std::vector<int32_t>& seed, int32_t target);
  void place(int32_t k, const std::vector<int32_t>& seed);
  void takeLoop(const Cycle& loop);
  void block(const std::vector<int32_t>& seed);
  std::vector<int32_t> seedsTouching(const std::vector<int32_t>& seed) const;
  bool ripUpFor(const std::vector<int32_t>& squeezed, const Cycle& loop);
  void placeTerminalSeeds();
  // No vertex of the seed is on another seed or on an input boundary: the rest
  // then stays a surface without pinches, the seed meets it along its one
  // boundary loop, and the rest loses exactly one handle (docs/algorithm.md §6.3).
  bool apartFromSeeds(const std::vector<int32_t>& seed) const {
    for (int32_t f : seed)
      if (crowded_[f]) return false;
    return true;
  }
  // A face a strip of terminal current_ may not enter: another terminal's band.
  bool reservedElsewhere(int32_t f) const {
    return !reservedBy_.empty() && reservedBy_[f] >= 0 && reservedBy_[f] != current_;
  }
  bool nearReservedElsewhere(int32_t f) const {
    if (reservedV_.empty()) return false;
    for (int c = 0; c < 3; ++c) {
      const int32_t o = reservedV_[mesh_.corner(f, c)];
      if (o == -2 || (o >= 0 && o != current_)) return true;
    }
    return false;
  }

  const SeedInput& in_;
  const Mesh& mesh_;
  const Halfedges& he_;
  const int32_t numFaces_;
  SeedSet& out_;
  ShortestLoopFinder loops_;
  DualDijkstra dijkstra_;
  FaceTopologyContext topoCtx_;
  std::unique_ptr<FaceSetAnalyzer> analyzer_;
  Gf2Span everything_;  // every class counts: any non-trivial loop is a candidate
  Bits zero_;
  RestGenusScratch restScratch_;
  int32_t restGenus_ = -1;  // the rest's genus, -1 until counted since the rest last changed
  uint64_t restVersion_ = 0;
  void restChanged() {
    restGenus_ = -1;
    ++restVersion_;
  }

  std::vector<int32_t> owner_;   // per face: seed index, -1 in the rest
  std::vector<uint8_t> forbidden_;  // per vertex: a cone's apex, or a copy of an input vertex on a loop (no loop passes it)
  std::vector<uint8_t> baseForbidden_, baseForbiddenNear_;  // the same before any loop was taken
  std::vector<std::pair<int32_t, int32_t>> copies_;  // (input vertex, vertex) of the vertices with copies, sorted
  std::vector<uint8_t> blocked_;  // per vertex: on a seed
  std::vector<int32_t> takenAt_;  // per vertex: the number of seeds placed when a face at it was last taken (0: never)
  int32_t placed_ = 0;              // seeds placed so far
  std::vector<uint8_t> onBoundary_;  // per vertex: on an input boundary (a vertex of a cone)
  std::vector<uint8_t> crowded_, baseCrowded_;  // per face: at a vertex on a seed or on an input boundary; the latter only
  std::vector<double> crossing_;  // per halfedge: distance between the centroids of its two faces
  std::vector<uint8_t> allowed_;  // per vertex: not forbidden, and no face of its star is in a seed
  std::vector<uint8_t> apart_;    // per vertex: it and its ring unblocked (its star keeps off every seed)
  std::vector<uint8_t> forbiddenNear_;  // per vertex: forbidden or next to a forbidden vertex
  std::vector<uint8_t> side_;     // per face, scratch: 1 left of the loop, 2 right, 3 both
  std::vector<uint8_t> inSet_;    // per face, scratch
  // While the terminal seeds are placed: per face / vertex, the terminal whose
  // band holds it (-1 none, -2 several vertices' owners), and the terminal routed now.
  std::vector<int32_t> reservedBy_, reservedV_;
  int32_t current_ = -1;
};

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
          return side_[f] == 0 && owner_[f] < 0 && !isVirtual(f) && !reservedElsewhere(f) &&
                 (!within || (*within)[f]);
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

// A seed's loop passes these vertices: no later loop passes them (a rip-up
// frees faces round them) nor another copy of the same input vertex.
void SeedBuilder::takeLoop(const Cycle& loop) {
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

// The seeds holding a face at one of the seed's vertices, in increasing order.
std::vector<int32_t> SeedBuilder::seedsTouching(const std::vector<int32_t>& seed) const {
  std::vector<int32_t> k;
  for (int32_t f : seed)
    for (int c = 0; c < 3; ++c) {
      const int32_t v = mesh_.corner(f, c);
      if (!blocked_[v]) continue;
      forEachOutgoing(he_, v, [&](int32_t h) {
        if (owner_[faceOf(h)] >= 0) k.push_back(owner_[faceOf(h)]);
      });
    }
  std::sort(k.begin(), k.end());
  k.erase(std::unique(k.begin(), k.end()), k.end());
  return k;
}

// Rip-up and re-place (as in VLSI routing): a clean seed that costs the rest
// more than one handle is squeezed between the seeds it touches. They are
// taken out, the seed goes in (apart from every seed now, it costs one
// handle; else it is built again round its loop, with the faces set free),
// and the caller places the seeds taken out again, after it. No later loop
// passes its loop's vertices (takeLoop), whose faces may now be free. False,
// and nothing changed, when the seed touches no seed or still costs more.
bool SeedBuilder::ripUpFor(const std::vector<int32_t>& squeezed, const Cycle& loop) {
  const std::vector<int32_t> out = seedsTouching(squeezed);
  if (out.empty()) return false;
  const std::vector<int32_t> ownerBefore = owner_;
  std::vector<int32_t> index(out_.count(), 0);  // old seed -> new index, -1 taken out
  for (int32_t k : out) index[k] = -1;
  int32_t kept = 0;
  for (int32_t k = 0; k < out_.count(); ++k)
    if (index[k] == 0) index[k] = kept++;
  for (int32_t f = 0; f < numFaces_; ++f)
    if (owner_[f] >= 0) owner_[f] = index[owner_[f]];
  restChanged();
  // Every vertex flag again, from the seeds' faces and the loops kept.
  auto reblock = [&](bool all) {
    forbidden_ = baseForbidden_;
    forbiddenNear_ = baseForbiddenNear_;
    for (int32_t k = 0; k < out_.count(); ++k)
      if (all || index[k] >= 0) takeLoop(out_.loops[k]);
    const int32_t nv = static_cast<int32_t>(mesh_.numVertices());
    for (int32_t v = 0; v < nv; ++v) {
      blocked_[v] = 0;
      allowed_[v] = apart_[v] = !forbidden_[v] && he_.vertexHalfedge[v] >= 0;
    }
    crowded_ = baseCrowded_;
    std::vector<int32_t> held;
    for (int32_t f = 0; f < numFaces_; ++f)
      if (owner_[f] >= 0) held.push_back(f);
    block(held);
  };
  reblock(false);
  // The seed as it was built (clean; its loop's edges inside it), else built
  // again round its loop with the faces set free.
  auto costsOne = [&](const std::vector<int32_t>& s) {
    return apartFromSeeds(s) || restGenusAfterIs(s, in_.genus - kept - 1);
  };
  std::vector<int32_t> seed;
  if (!(cleanSeedOf(loop, seed) && costsOne(seed)) && !costsOne(seed = squeezed)) {
    owner_ = ownerBefore;
    restChanged();
    reblock(true);
    return false;
  }
  std::vector<std::vector<int32_t>> loops;
  std::vector<SeedSource> source;
  for (int32_t k = 0; k < out_.count(); ++k)
    if (index[k] >= 0) {
      loops.push_back(std::move(out_.loops[k]));
      source.push_back(out_.source[k]);
    }
  out_.loops = std::move(loops);
  out_.source = std::move(source);
  place(kept, seed);
  takeLoop(loop);
  out_.loops.push_back(loop);
  out_.source.push_back(SeedSource::Loop);
  ++out_.rippedUp;
  return true;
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
    for (int32_t v : in_.terminals[k]) usable[k] = usable[k] && v >= 0 && v < static_cast<int32_t>(allowed_.size()) && allowed_[v];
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
    if (cleanSeedOf(in_.terminals[k], seed) &&
        (apartFromSeeds(seed) || restGenusAfterIs(seed, g - out_.count() - 1))) {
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
  if (st.ok() && in_.initialOwner.empty())
    placeTerminalSeeds();
  else if (st.ok())
    st = placeGivenSeeds();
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
          std::all_of(shrunk.begin(), shrunk.end(), [&](int32_t f) { return within[f] != 0; }) &&
          cleanSeed(shrunk)) {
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

// Seeds round shortest loops, greedily, with rip-ups (docs/algorithm.md §6.2).
Status SeedBuilder::placeLoopSeeds() {
  const int32_t nv = static_cast<int32_t>(mesh_.numVertices());
  const int32_t g = in_.genus;
  // Sample roots, spread evenly over the vertex order; each keeps its shortest
  // non-trivial loop. Loops only grow as seeds are placed (the allowed region
  // shrinks), so a cached loop that is still free is still the shortest through
  // its root: the queue is lazy, as in greedy set cover.
  // When every root is spent (covered by seeds, or its loops are), the free
  // vertices are sampled again, until a round places no seed.
  const size_t want = std::max<size_t>(64, static_cast<size_t>(in_.samplesPerGenus) * (g - out_.count()));
  std::vector<int32_t> roots;
  // Loops keep their band a vertex apart from every seed while they can (a seed
  // touching another pinches the rest there, which often costs it a handle);
  // once no such loop is left, bands may touch seeds (checked all the same).
  // Last, loops may run through the seeds' border vertices along edges of the
  // rest, their band the rest's faces there (a thin handle of the rest between
  // two seeds has no other vertex).
  int mode = 0;  // 0 apart, 1 touching, 2 along borders
  const std::function<bool(int32_t)> allowed = [&](int32_t v) {
    if (mode == 0) return apart_[v] != 0;
    if (mode == 1) return allowed_[v] != 0;
    bool ok = !forbiddenNear_[v], some = false;
    forEachOutgoing(he_, v, [&](int32_t h) { some = some || owner_[faceOf(h)] < 0; });
    return ok && some;
  };
  const std::function<bool(int32_t)> restEdge = [&](int32_t e) {
    const int32_t h = he_.edgeHalfedge[e];
    return owner_[faceOf(h)] < 0 && he_.twin[h] >= 0 && owner_[faceOf(he_.twin[h])] < 0;
  };
  auto loopValid = [&](const Cycle& c) {
    if (!std::all_of(c.begin(), c.end(), allowed)) return false;
    if (mode < 2) return true;
    for (size_t j = 0; j < c.size(); ++j) {
      int32_t e = -1;
      forEachOutgoing(he_, c[j], [&](int32_t h) {
        if (headVertex(mesh_, h) == c[(j + 1) % c.size()]) e = he_.edge[h];
      });
      if (e < 0 || !restEdge(e)) return false;
    }
    return true;
  };
  std::vector<Cycle> loop;
  // Per root: the seed last built round its loop, and how many seeds were
  // placed then (-1: none). Seeds only take faces and block vertices, so the
  // band, its gaps and the strip's price stay as they were, and the strip
  // stays a shortest one, while no face at a vertex of the built seed has been
  // taken since (a vertex already on a seed may be passed by the next one):
  // the seed is then reused, not built again. Clean seeds are also kept by
  // their loop (from its least vertex on) across samplings, where most loops
  // are found again, until a rip-up frees faces.
  std::vector<std::vector<int32_t>> built;
  std::vector<int32_t> builtAt;
  std::unordered_map<std::vector<int32_t>, std::pair<int32_t, std::vector<int32_t>>, LoopHash> builtByLoop;
  auto unchangedSince = [&](const std::vector<int32_t>& seed, int32_t at) {
    return std::all_of(seed.begin(), seed.end(), [&](int32_t f) {
      for (int c = 0; c < 3; ++c)
        if (takenAt_[mesh_.corner(f, c)] > at) return false;
      return true;
    });
  };
  auto seedOf = [&](int32_t s, std::vector<int32_t>& seed) {
    if (builtAt[s] < 0 || !unchangedSince(built[s], builtAt[s])) {
      std::vector<int32_t> key = loop[s];
      std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());
      auto it = builtByLoop.find(key);
      if (it != builtByLoop.end() && unchangedSince(it->second.second, it->second.first)) {
        builtAt[s] = it->second.first;
        built[s] = it->second.second;
      } else {
        builtAt[s] = placed_;
        if (!cleanSeedOf(loop[s], built[s])) built[s].clear();
        if (!built[s].empty()) builtByLoop[std::move(key)] = {placed_, built[s]};
      }
    }
    seed = built[s];
    return !seed.empty();
  };
  using Item = std::pair<double, int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  auto refresh = [&](int32_t s) {
    builtAt[s] = -1;
    loop[s] = loops_.through(roots[s], allowed, everything_, zero_, std::numeric_limits<double>::infinity(),
                             mode == 2 ? &restEdge : nullptr);
    if (!loop[s].empty()) queue.emplace(cycleLength(mesh_, loop[s]), s);
  };
  // Roots spread evenly over the free vertices, and at least one in every
  // component of them (a small island round an unused hole counts too).
  std::vector<uint8_t> reached(nv, 0);
  std::vector<int32_t> stack;
  auto sample = [&] {
    std::vector<int32_t> free;
    for (int32_t v = 0; v < nv; ++v)
      if (allowed(v)) free.push_back(v);
    const size_t stride = std::max<size_t>(1, free.size() / want);
    roots.clear();
    std::fill(reached.begin(), reached.end(), 0);
    for (size_t i = 0; i < free.size(); ++i) {
      const int32_t r = free[i];
      if (reached[r] && i % stride != 0) continue;
      roots.push_back(r);
      if (reached[r]) continue;
      reached[r] = 1;
      stack.assign(1, r);
      while (!stack.empty()) {
        const int32_t v = stack.back();
        stack.pop_back();
        forEachOutgoing(he_, v, [&](int32_t h) {
          const int32_t u = headVertex(mesh_, h);
          if (!reached[u] && allowed(u)) {
            reached[u] = 1;
            stack.push_back(u);
          }
        });
      }
    }
    loop.assign(roots.size(), Cycle{});
    built.assign(roots.size(), {});
    builtAt.assign(roots.size(), -1);
    for (size_t s = 0; s < roots.size(); ++s) refresh(static_cast<int32_t>(s));
  };
  std::vector<int32_t> seed;
  int32_t seedsAtSampling = -1;
  // The most promising clean seeds rejected since the last placement for
  // costing the rest more than one handle (fewest seeds touched, then
  // smallest; a few, tried in turn), for a rip-up when placement stalls; and
  // the best state reached,
  // which a failure returns (the first of the best, so rip-ups that gain
  // nothing change nothing). Rip-ups end after g of them or when four stalls
  // in a row reach no more seeds than the best.
  struct Squeezed {
    std::vector<int32_t> seed;
    Cycle loop;
    size_t touching = 0;
    bool operator<(const Squeezed& o) const {
      return touching != o.touching ? touching < o.touching : seed.size() < o.seed.size();
    }
  };
  constexpr size_t kSqueezedKept = 8;
  std::vector<Squeezed> squeezed;  // sorted, best first
  struct State {
    std::vector<int32_t> owner;
    std::vector<std::vector<int32_t>> loops;
    std::vector<SeedSource> source;
    int32_t rippedUp = 0;
  } bestState;
  int32_t ripUps = 0, idleStalls = 0;
  auto fits = [&]() {
    return static_cast<int32_t>(bestState.loops.size()) < out_.count() || bestState.owner.empty();
  };
  while (out_.count() < g) {
    if (queue.empty() && seedsAtSampling < out_.count()) {
      seedsAtSampling = out_.count();
      sample();
    }
    if (queue.empty() && in_.strict) {
      out_.owner = owner_;
      out_.stalled = true;
      return fail(Code::SplitFailed, "seeds: " + std::to_string(out_.count()) + " of " + std::to_string(g) +
                                         " one-holed tori placed apart; no room for another (" +
                                         std::to_string(out_.rejected) + " candidates rejected)");
    }
    while (queue.empty() && mode < 2) {
      ++mode;
      sample();
    }
    if (queue.empty() && !squeezed.empty() && ripUps < g && idleStalls < 4) {
      if (fits()) {
        bestState = {owner_, out_.loops, out_.source, out_.rippedUp};
        idleStalls = 0;
      } else {
        ++idleStalls;
      }
      ++ripUps;
      bool ripped = false;
      for (size_t i = 0; i < squeezed.size() && !ripped; ++i) ripped = ripUpFor(squeezed[i].seed, squeezed[i].loop);
      squeezed.clear();
      builtByLoop.clear();
      if (ripped) {
        mode = 0;
        seedsAtSampling = -1;
        continue;
      }
    }
    if (queue.empty()) {
      if (!bestState.owner.empty() && static_cast<int32_t>(bestState.loops.size()) >= out_.count()) {
        owner_ = std::move(bestState.owner);
        restChanged();
        out_.loops = std::move(bestState.loops);
        out_.source = std::move(bestState.source);
        out_.rippedUp = bestState.rippedUp;
      }
      out_.owner = owner_;
      return fail(Code::SplitFailed, "seeds: " + std::to_string(out_.count()) + " of " + std::to_string(g) +
                                         " disjoint one-holed tori placed; the rest has no free non-trivial loop (" +
                                         std::to_string(out_.rejected) + " candidates rejected)");
    }
    // The next few free candidates, shortest loops first; of those whose seed is
    // clean, the smallest seed is tried (a long strip crowds the rest).
    std::vector<int32_t> picks;
    while (!queue.empty() && static_cast<int32_t>(picks.size()) < in_.candidatesPerSeed) {
      const int32_t s = queue.top().second;
      queue.pop();
      if (loopValid(loop[s]))
        picks.push_back(s);
      else
        refresh(s);
    }
    int32_t best = -1;
    std::vector<int32_t> bestSeed;
    for (int32_t s : picks) {
      if (!seedOf(s, seed)) {
        ++out_.rejected;  // no clean seed round this root's loop: the root is dropped
        continue;
      }
      if (best < 0 || seed.size() < bestSeed.size()) {
        if (best >= 0) queue.emplace(cycleLength(mesh_, loop[best]), best);
        best = s;
        bestSeed = seed;
      } else {
        queue.emplace(cycleLength(mesh_, loop[s]), s);
      }
    }
    if (best < 0) continue;
    if (apartFromSeeds(bestSeed) || restGenusAfterIs(bestSeed, g - out_.count() - 1)) {
      place(out_.count(), bestSeed);
      takeLoop(loop[best]);
      out_.loops.push_back(loop[best]);
      out_.source.push_back(SeedSource::Loop);
      squeezed.clear();
    } else {
      ++out_.rejected;  // the seed would pinch the rest (costing it a handle): dropped
      ++out_.tookMore;
      const size_t touching = seedsTouching(bestSeed).size();
      Squeezed candidate{bestSeed, loop[best], touching};
      const bool known = std::any_of(squeezed.begin(), squeezed.end(), [&](const Squeezed& q) { return q.seed == bestSeed; });
      if (!known && (squeezed.size() < kSqueezedKept || candidate < squeezed.back())) {
        squeezed.insert(std::upper_bound(squeezed.begin(), squeezed.end(), candidate), std::move(candidate));
        if (squeezed.size() > kSqueezedKept) squeezed.pop_back();
      }
    }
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

}  // namespace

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

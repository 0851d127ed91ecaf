// Seeds round the shortest non-trivial loops of the rest (docs/algorithm.md
// §6.2; Erickson & Whittlesey 2005), where the terminals leave seeds to place.
#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

#include "seeds/seed_builder.h"

namespace toricut {
namespace seeds_detail {

namespace {

struct LoopHash {
  size_t operator()(const std::vector<int32_t>& loop) const {
    uint64_t h = 1469598103934665603ull;  // FNV-1a over the vertex ids
    for (int32_t v : loop) h = (h ^ static_cast<uint32_t>(v)) * 1099511628211ull;
    return static_cast<size_t>(h);
  }
};

// A clean seed rejected for costing the rest more than one handle: a
// candidate for a rip-up when placement stalls (fewest seeds touched, then
// smallest, first).
struct Squeezed {
  std::vector<int32_t> seed;
  Cycle loop;
  size_t touching = 0;
  bool operator<(const Squeezed& o) const {
    return touching != o.touching ? touching < o.touching : seed.size() < o.seed.size();
  }
};
constexpr size_t kSqueezedKept = 8;

}  // namespace

// The state of one placement of loop seeds (docs/algorithm.md §6.2).
struct LoopSearch {
  // Loops keep their band a vertex apart from every seed while they can (a seed
  // touching another pinches the rest there, which often costs it a handle);
  // once no such loop is left, bands may touch seeds (checked all the same).
  // Last, loops may run through the seeds' border vertices along edges of the
  // rest, their band the rest's faces there (a thin handle of the rest between
  // two seeds has no other vertex).
  int mode = 0;                                    // 0 apart, 1 touching, 2 along borders
  std::function<bool(int32_t)> allowed, restEdge;  // the vertices and (mode 2) edges a loop may use
  size_t want = 0;                                 // roots per sampling
  // Sampled roots, spread evenly over the vertex order; each keeps its shortest
  // non-trivial loop. Loops only grow as seeds are placed (the allowed region
  // shrinks), so a cached loop that is still free is still the shortest through
  // its root: the queue is lazy, as in greedy set cover. When every root is
  // spent (covered by seeds, or its loops are), the free vertices are sampled
  // again, until a round places no seed.
  std::vector<int32_t> roots;
  std::vector<Cycle> loop;
  using Item = std::pair<double, int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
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
  // Per vertex: the last loop found through it, and when (the mode, and the
  // rip-ups before). Within one mode and between rip-ups the allowed region
  // only shrinks, so a loop still valid is still a shortest one through its
  // root, and a root without a loop still has none: a new sampling reuses them.
  std::vector<Cycle> loopAt;
  std::vector<int32_t> loopAtEpoch;
  int32_t ripEpoch = 0;
  std::vector<uint8_t> reached;  // scratch of a sampling
  std::vector<int32_t> stack;
  int32_t seedsAtSampling = -1;
  // The most promising clean seeds rejected since the last placement (a few,
  // tried in turn at a rip-up), and seeds found to cost the rest more than one
  // handle with the rest's version then: the same seed (often built round the
  // same loop from another root) is rejected again without counting, until
  // the rest changes.
  std::vector<Squeezed> squeezed;  // sorted, best first
  std::unordered_map<std::vector<int32_t>, uint64_t, LoopHash> rejectedAt;
  // The best state reached, which a failure returns (the first of the best, so
  // rip-ups that gain nothing change nothing). Rip-ups end after g of them or
  // when four stalls in a row reach no more seeds than the best.
  struct State {
    std::vector<int32_t> owner;
    std::vector<std::vector<int32_t>> loops;
    std::vector<SeedSource> source;
    int32_t rippedUp = 0;
  } bestState;
  int32_t ripUps = 0, idleStalls = 0;
};

// The vertices a loop may pass in modes 0 and 1, as a mask (none in mode 2).
const std::vector<uint8_t>* SeedBuilder::modeMask(const LoopSearch& ls) const {
  return ls.mode == 0 ? &apart_ : ls.mode == 1 ? &allowed_ : nullptr;
}

bool SeedBuilder::loopValid(const LoopSearch& ls, const Cycle& c) const {
  if (!std::all_of(c.begin(), c.end(), ls.allowed)) return false;
  if (ls.mode < 2) return true;
  for (size_t j = 0; j < c.size(); ++j) {
    int32_t e = -1;
    forEachOutgoing(he_, c[j], [&](int32_t h) {
      if (headVertex(mesh_, h) == c[(j + 1) % c.size()]) e = he_.edge[h];
    });
    if (e < 0 || !ls.restEdge(e)) return false;
  }
  return true;
}

// Root s's shortest loop again (or the one found through its vertex before,
// while still valid), queued by its length.
void SeedBuilder::refreshRoot(LoopSearch& ls, int32_t s) {
  ls.builtAt[s] = -1;
  const int32_t r = ls.roots[s], epoch = 3 * ls.ripEpoch + ls.mode;
  if (ls.loopAtEpoch[r] == epoch && (ls.loopAt[r].empty() || loopValid(ls, ls.loopAt[r]))) {
    ls.loop[s] = ls.loopAt[r];
  } else {
    const double any = std::numeric_limits<double>::infinity();
    const std::vector<uint8_t>* mask = modeMask(ls);
    if (!mask) refreshRestMasks();
    ls.loop[s] = mask ? loops_.through(r, *mask, everything_, zero_, any)
                      : loops_.through(r, restVertex_, restEdge_, everything_, zero_, any);
    ls.loopAt[r] = ls.loop[s];
    ls.loopAtEpoch[r] = epoch;
  }
  if (!ls.loop[s].empty()) ls.queue.emplace(cycleLength(mesh_, ls.loop[s]), s);
}

// Roots spread evenly over the free vertices, and at least one in every
// component of them (a small island round an unused hole counts too).
void SeedBuilder::sampleRoots(LoopSearch& ls) {
  const int32_t nv = static_cast<int32_t>(mesh_.numVertices());
  std::vector<int32_t> free;
  for (int32_t v = 0; v < nv; ++v)
    if (ls.allowed(v)) free.push_back(v);
  const size_t stride = std::max<size_t>(1, free.size() / ls.want);
  ls.roots.clear();
  std::fill(ls.reached.begin(), ls.reached.end(), 0);
  for (size_t i = 0; i < free.size(); ++i) {
    const int32_t r = free[i];
    if (ls.reached[r] && i % stride != 0) continue;
    ls.roots.push_back(r);
    if (ls.reached[r]) continue;
    ls.reached[r] = 1;
    ls.stack.assign(1, r);
    while (!ls.stack.empty()) {
      const int32_t v = ls.stack.back();
      ls.stack.pop_back();
      forEachOutgoing(he_, v, [&](int32_t h) {
        const int32_t u = headVertex(mesh_, h);
        if (!ls.reached[u] && ls.allowed(u)) {
          ls.reached[u] = 1;
          ls.stack.push_back(u);
        }
      });
    }
  }
  ls.loop.assign(ls.roots.size(), Cycle{});
  ls.built.assign(ls.roots.size(), {});
  ls.builtAt.assign(ls.roots.size(), -1);
  for (size_t s = 0; s < ls.roots.size(); ++s) refreshRoot(ls, static_cast<int32_t>(s));
}

// The clean seed round root s's loop (reused while nothing near it changed).
bool SeedBuilder::seedOfRoot(LoopSearch& ls, int32_t s, std::vector<int32_t>& seed) {
  auto unchangedSince = [&](const std::vector<int32_t>& faces, int32_t at) {
    return std::all_of(faces.begin(), faces.end(), [&](int32_t f) {
      for (int c = 0; c < 3; ++c)
        if (takenAt_[mesh_.corner(f, c)] > at) return false;
      return true;
    });
  };
  if (ls.builtAt[s] < 0 || !unchangedSince(ls.built[s], ls.builtAt[s])) {
    std::vector<int32_t> key = ls.loop[s];
    std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());
    auto it = ls.builtByLoop.find(key);
    if (it != ls.builtByLoop.end() && unchangedSince(it->second.second, it->second.first)) {
      ls.builtAt[s] = it->second.first;
      ls.built[s] = it->second.second;
    } else {
      ls.builtAt[s] = placed_;
      if (!cleanSeedOf(ls.loop[s], ls.built[s])) ls.built[s].clear();
      if (!ls.built[s].empty()) ls.builtByLoop[std::move(key)] = {placed_, ls.built[s]};
    }
  }
  seed = ls.built[s];
  return !seed.empty();
}

// At a stall: the best state so far kept, and the squeezed seeds tried in turn
// for a rip-up. True when one was made (the search starts again in mode 0).
bool SeedBuilder::ripUpAtStall(LoopSearch& ls) {
  const bool fits = static_cast<int32_t>(ls.bestState.loops.size()) < out_.count() || ls.bestState.owner.empty();
  if (fits) {
    ls.bestState = {owner_, out_.loops, out_.source, out_.rippedUp};
    ls.idleStalls = 0;
  } else {
    ++ls.idleStalls;
  }
  ++ls.ripUps;
  bool ripped = false;
  for (size_t i = 0; i < ls.squeezed.size() && !ripped; ++i)
    ripped = ripUpFor(ls.squeezed[i].seed, ls.squeezed[i].loop);
  ls.squeezed.clear();
  ls.builtByLoop.clear();
  if (ripped) {
    ++ls.ripEpoch;
    ls.mode = 0;
    ls.seedsAtSampling = -1;
  }
  return ripped;
}

// No loop left: the best state reached, if it placed at least as many seeds.
Status SeedBuilder::loopSeedsExhausted(LoopSearch& ls) {
  LoopSearch::State& best = ls.bestState;
  if (!best.owner.empty() && static_cast<int32_t>(best.loops.size()) >= out_.count()) {
    owner_ = std::move(best.owner);
    restChanged();
    out_.loops = std::move(best.loops);
    out_.source = std::move(best.source);
    out_.rippedUp = best.rippedUp;
  }
  out_.owner = owner_;
  return fail(Code::SplitFailed, "seeds: " + std::to_string(out_.count()) + " of " + std::to_string(in_.genus) +
                                     " disjoint one-holed tori placed; the rest has no free non-trivial loop (" +
                                     std::to_string(out_.rejected) + " candidates rejected)");
}

// The next few free candidates, shortest loops first; of those whose seed is
// clean, the smallest (a long strip crowds the rest). The others go back in
// the queue. -1: none.
int32_t SeedBuilder::smallestCandidate(LoopSearch& ls, std::vector<int32_t>& bestSeed) {
  std::vector<int32_t> picks, seed;
  while (!ls.queue.empty() && static_cast<int32_t>(picks.size()) < in_.candidatesPerSeed) {
    const int32_t s = ls.queue.top().second;
    ls.queue.pop();
    if (loopValid(ls, ls.loop[s])) picks.push_back(s);
    else refreshRoot(ls, s);
  }
  int32_t best = -1;
  for (int32_t s : picks) {
    if (!seedOfRoot(ls, s, seed)) {
      ++out_.rejected;  // no clean seed round this root's loop: the root is dropped
      continue;
    }
    if (best < 0 || seed.size() < bestSeed.size()) {
      if (best >= 0) ls.queue.emplace(cycleLength(mesh_, ls.loop[best]), best);
      best = s;
      bestSeed = seed;
    } else {
      ls.queue.emplace(cycleLength(mesh_, ls.loop[s]), s);
    }
  }
  return best;
}

// The seed round root s's loop placed if it costs the rest exactly one handle;
// else dropped, and kept among the squeezed for a rip-up.
void SeedBuilder::placeOrSqueeze(LoopSearch& ls, int32_t s, const std::vector<int32_t>& seed) {
  const int32_t g = in_.genus;
  const auto known = ls.rejectedAt.find(seed);
  const bool rejectedBefore = known != ls.rejectedAt.end() && known->second == restVersion_;
  if (apartFromSeeds(seed) || (!rejectedBefore && restGenusAfterIs(seed, g - out_.count() - 1))) {
    place(out_.count(), seed);
    takeLoop(ls.loop[s]);
    out_.loops.push_back(ls.loop[s]);
    out_.source.push_back(SeedSource::Loop);
    ls.squeezed.clear();
    return;
  }
  ++out_.rejected;  // the seed would pinch the rest (costing it a handle): dropped
  ++out_.tookMore;
  ls.rejectedAt[seed] = restVersion_;
  Squeezed candidate{seed, ls.loop[s], seedsTouching(seed).size()};
  const bool listed =
      std::any_of(ls.squeezed.begin(), ls.squeezed.end(), [&](const Squeezed& q) { return q.seed == seed; });
  if (!listed && (ls.squeezed.size() < kSqueezedKept || candidate < ls.squeezed.back())) {
    ls.squeezed.insert(std::upper_bound(ls.squeezed.begin(), ls.squeezed.end(), candidate), std::move(candidate));
    if (ls.squeezed.size() > kSqueezedKept) ls.squeezed.pop_back();
  }
}

// Seeds round shortest loops, greedily, with rip-ups (docs/algorithm.md §6.2).
Status SeedBuilder::placeLoopSeeds() {
  const int32_t nv = static_cast<int32_t>(mesh_.numVertices());
  const int32_t g = in_.genus;
  LoopSearch ls;
  ls.want = std::max<size_t>(64, static_cast<size_t>(in_.samplesPerGenus) * (g - out_.count()));
  ls.allowed = [&](int32_t v) {
    if (const std::vector<uint8_t>* mask = modeMask(ls)) return (*mask)[v] != 0;
    refreshRestMasks();
    return restVertex_[v] != 0;
  };
  ls.restEdge = [&](int32_t e) {
    refreshRestMasks();
    return restEdge_[e] != 0;
  };
  ls.loopAt.assign(nv, {});
  ls.loopAtEpoch.assign(nv, -1);
  ls.reached.assign(nv, 0);
  std::vector<int32_t> seed;
  while (out_.count() < g) {
    if (ls.queue.empty() && ls.seedsAtSampling < out_.count()) {
      ls.seedsAtSampling = out_.count();
      sampleRoots(ls);
    }
    if (ls.queue.empty() && in_.strict) {
      out_.owner = owner_;
      out_.stalled = true;
      return fail(Code::SplitFailed, "seeds: " + std::to_string(out_.count()) + " of " + std::to_string(g) +
                                         " one-holed tori placed apart; no room for another (" +
                                         std::to_string(out_.rejected) + " candidates rejected)");
    }
    while (ls.queue.empty() && ls.mode < 2) {
      ++ls.mode;
      sampleRoots(ls);
    }
    if (ls.queue.empty() && !ls.squeezed.empty() && ls.ripUps < g && ls.idleStalls < 4 && ripUpAtStall(ls)) continue;
    if (ls.queue.empty()) return loopSeedsExhausted(ls);
    const int32_t best = smallestCandidate(ls, seed);
    if (best >= 0) placeOrSqueeze(ls, best, seed);
  }
  return Status::success();
}

}  // namespace seeds_detail
}  // namespace toricut

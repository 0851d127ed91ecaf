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

}  // namespace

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
  // The vertices a loop may pass in modes 0 and 1, as a mask (none in mode 2).
  auto modeMask = [&]() -> const std::vector<uint8_t>* {
    return mode == 0 ? &apart_ : mode == 1 ? &allowed_ : nullptr;
  };
  const std::function<bool(int32_t)> allowed = [&](int32_t v) {
    if (const std::vector<uint8_t>* mask = modeMask()) return (*mask)[v] != 0;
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
  // Per vertex: the last loop found through it, and when (the mode, and the
  // rip-ups before). Within one mode and between rip-ups the allowed region
  // only shrinks, so a loop still valid is still a shortest one through its
  // root, and a root without a loop still has none: a new sampling reuses them.
  std::vector<Cycle> loopAt(nv);
  std::vector<int32_t> loopAtEpoch(nv, -1);
  int32_t ripEpoch = 0;
  auto refresh = [&](int32_t s) {
    builtAt[s] = -1;
    const int32_t r = roots[s], epoch = 3 * ripEpoch + mode;
    if (loopAtEpoch[r] == epoch && (loopAt[r].empty() || loopValid(loopAt[r]))) {
      loop[s] = loopAt[r];
    } else {
      const double any = std::numeric_limits<double>::infinity();
      const std::vector<uint8_t>* mask = modeMask();
      loop[s] = mask ? loops_.through(r, *mask, everything_, zero_, any)
                     : loops_.through(r, allowed, everything_, zero_, any, &restEdge);
      loopAt[r] = loop[s];
      loopAtEpoch[r] = epoch;
    }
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
  // Seeds found to cost the rest more than one handle, with the rest's version
  // then: the same seed (often built round the same loop from another root) is
  // rejected again without counting, until the rest changes.
  std::unordered_map<std::vector<int32_t>, uint64_t, LoopHash> rejectedAt;
  std::vector<Squeezed> squeezed;  // sorted, best first
  struct State {
    std::vector<int32_t> owner;
    std::vector<std::vector<int32_t>> loops;
    std::vector<SeedSource> source;
    int32_t rippedUp = 0;
  } bestState;
  int32_t ripUps = 0, idleStalls = 0;
  auto fits = [&]() { return static_cast<int32_t>(bestState.loops.size()) < out_.count() || bestState.owner.empty(); };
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
        ++ripEpoch;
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
      if (loopValid(loop[s])) picks.push_back(s);
      else refresh(s);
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
    const auto known = rejectedAt.find(bestSeed);
    const bool rejectedBefore = known != rejectedAt.end() && known->second == restVersion_;
    if (apartFromSeeds(bestSeed) || (!rejectedBefore && restGenusAfterIs(bestSeed, g - out_.count() - 1))) {
      place(out_.count(), bestSeed);
      takeLoop(loop[best]);
      out_.loops.push_back(loop[best]);
      out_.source.push_back(SeedSource::Loop);
      squeezed.clear();
    } else {
      ++out_.rejected;  // the seed would pinch the rest (costing it a handle): dropped
      ++out_.tookMore;
      rejectedAt[bestSeed] = restVersion_;
      const size_t touching = seedsTouching(bestSeed).size();
      Squeezed candidate{bestSeed, loop[best], touching};
      const bool listed =
          std::any_of(squeezed.begin(), squeezed.end(), [&](const Squeezed& q) { return q.seed == bestSeed; });
      if (!listed && (squeezed.size() < kSqueezedKept || candidate < squeezed.back())) {
        squeezed.insert(std::upper_bound(squeezed.begin(), squeezed.end(), candidate), std::move(candidate));
        if (squeezed.size() > kSqueezedKept) squeezed.pop_back();
      }
    }
  }
  return Status::success();
}

}  // namespace seeds_detail
}  // namespace toricut

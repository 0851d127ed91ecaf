#include "cycles/shortest_loop.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "cycles/fundamental_cycles.h"

namespace toricut {

ShortestLoopFinder::ShortestLoopFinder(const Mesh& mesh, const Halfedges& he, const HomologyCoords& coords)
    : mesh_(mesh),
      he_(he),
      coords_(coords),
      words_(coords.words()),
      edgeLength_(he.numEdges()),
      state_(mesh.numVertices()),
      potential_(mesh.numVertices() * static_cast<size_t>(words_), 0) {
  for (int32_t e = 0; e < he.numEdges(); ++e)
    edgeLength_[e] = norm(mesh.position(edgeHead(mesh, he, e)) - mesh.position(edgeTail(mesh, he, e)));
}

// The closing edges are examined in the order of the loops they close (ties by
// halfedge), as if all were collected after the search and sorted, but lazily:
// each enters a min-heap when its second endpoint is settled, and is examined
// once no unseen one can close a shorter loop. An unseen closing edge has an
// endpoint not yet settled, at distance >= d (the distance being settled), so
// its loop is >= 2d; candidates below 2d (less a few ulps of slack) are final.
// The first one in target + span ends the search early.
Cycle ShortestLoopFinder::through(int32_t r, const std::function<bool(int32_t)>& allowed, const Gf2Span& span,
                                  const Bits& target, double maxLength,
                                  const std::function<bool(int32_t)>* edgeAllowed) {
  if (!edgeAllowed) return search(r, allowed, anyEdge, span, target, maxLength);
  return search(r, allowed, *edgeAllowed, span, target, maxLength);
}

Cycle ShortestLoopFinder::through(int32_t r, const std::vector<uint8_t>& allowed, const Gf2Span& span,
                                  const Bits& target, double maxLength) {
  return search(
      r, [&](int32_t v) { return allowed[v] != 0; }, anyEdge, span, target, maxLength);
}

Cycle ShortestLoopFinder::through(int32_t r, const std::vector<uint8_t>& allowed,
                                  const std::vector<uint8_t>& edgeAllowed, const Gf2Span& span, const Bits& target,
                                  double maxLength) {
  return search(
      r, [&](int32_t v) { return allowed[v] != 0; }, [&](int32_t e) { return edgeAllowed[e] != 0; }, span, target,
      maxLength);
}

template <class Allowed, class EdgeAllowed>
Cycle ShortestLoopFinder::search(int32_t r, const Allowed& allowed, const EdgeAllowed& edgeAllowed, const Gf2Span& span,
                                 const Bits& target, double maxLength) {
  if (r < 0 || r >= static_cast<int32_t>(mesh_.numVertices()) || !allowed(r)) return {};
  const uint32_t s = ++stamp_;
  using Item = std::pair<double, int32_t>;
  const std::greater<Item> later;
  queue_.clear();
  closing_.clear();
  cls_.resize(words_);
  // Dijkstra from r within the allowed region, radius maxLength / 2 (every vertex of
  // a loop through r of length L is within L / 2 of r).
  auto relax = [&](int32_t v, double d, int32_t h) {
    if (state_[v].mark != s || d < state_[v].dist) {
      state_[v].mark = s;
      state_[v].dist = d;
      state_[v].parentHalfedge = h;
      queue_.emplace_back(d, v);
      std::push_heap(queue_.begin(), queue_.end(), later);
    }
  };
  // Closing edge h (tail < head, both settled, not a tree edge), by the length of its loop.
  auto addClosing = [&](int32_t h) {
    const int32_t a = tailVertex(mesh_, h), b = headVertex(mesh_, h);
    const int32_t e = he_.edge[h];
    if ((state_[a].parentHalfedge >= 0 && he_.edge[state_[a].parentHalfedge] == e) ||
        (state_[b].parentHalfedge >= 0 && he_.edge[state_[b].parentHalfedge] == e))
      return;
    const double loop = state_[a].dist + edgeLength_[e] + state_[b].dist;
    if (!(loop <= maxLength)) return;
    // A trivial loop (class zero, most closing edges) is never taken: not queued.
    const uint64_t* pa = &potential_[static_cast<size_t>(a) * words_];
    const uint64_t* pb = &potential_[static_cast<size_t>(b) * words_];
    bool zero = true;
    if (coords_.edgeIsZero(e)) {
      for (int32_t w = 0; w < words_ && zero; ++w) zero = pa[w] == pb[w];
    } else {
      const uint64_t* eb = coords_.edgeBits(e);
      for (int32_t w = 0; w < words_ && zero; ++w) zero = (pa[w] ^ pb[w] ^ eb[w]) == 0;
    }
    if (!zero) {
      closing_.emplace_back(loop, h);
      std::push_heap(closing_.begin(), closing_.end(), later);
    }
  };
  // Whether the loop closed by h lies in target + span; if so, `out` receives it.
  auto closes = [&](int32_t h, Cycle& out) {
    const int32_t a = tailVertex(mesh_, h), b = headVertex(mesh_, h);
    const uint64_t* e = coords_.edgeBits(he_.edge[h]);
    for (int32_t w = 0; w < words_; ++w)
      cls_[w] = potential_[static_cast<size_t>(a) * words_ + w] ^ potential_[static_cast<size_t>(b) * words_ + w] ^
                e[w] ^ target[w];
    if (span.independent(cls_)) return false;  // not in target + span (trivial ones were never queued)
    // The loop a -> ... -> lca -> ... -> b, closed by the edge (b, a).
    const uint32_t m = ++stamp_;
    for (int32_t x = a;; x = tailVertex(mesh_, state_[x].parentHalfedge)) {
      state_[x].mark = m;
      if (state_[x].parentHalfedge < 0) break;
    }
    fromB_.clear();
    int32_t lca = b;
    while (state_[lca].mark != m) {
      fromB_.push_back(lca);
      lca = tailVertex(mesh_, state_[lca].parentHalfedge);
    }
    out.clear();
    for (int32_t x = a; x != lca; x = tailVertex(mesh_, state_[x].parentHalfedge)) out.push_back(x);
    out.push_back(lca);
    for (auto it = fromB_.rbegin(); it != fromB_.rend(); ++it) out.push_back(*it);
    return true;
  };
  // Examines the candidates closing loops shorter than `bound`, shortest first.
  auto drain = [&](double bound, Cycle& out) {
    while (!closing_.empty() && closing_.front().first < bound) {
      const int32_t h = closing_.front().second;
      std::pop_heap(closing_.begin(), closing_.end(), later);
      closing_.pop_back();
      if (closes(h, out)) return true;
    }
    return false;
  };
  Cycle c;
  relax(r, 0.0, -1);
  while (!queue_.empty()) {
    const double d = queue_.front().first;
    const int32_t v = queue_.front().second;
    std::pop_heap(queue_.begin(), queue_.end(), later);
    queue_.pop_back();
    if (state_[v].settled == s || d > state_[v].dist) continue;
    if (d > 0.5 * maxLength) break;
    if (drain(2 * d * (1 - 1e-12), c)) return c;
    state_[v].settled = s;
    uint64_t* pv = &potential_[static_cast<size_t>(v) * words_];
    const int32_t ph = state_[v].parentHalfedge;
    if (ph < 0) {
      std::fill(pv, pv + words_, 0);
    } else {
      const uint64_t* pu = &potential_[static_cast<size_t>(tailVertex(mesh_, ph)) * words_];
      const int32_t pe = he_.edge[ph];
      if (coords_.edgeIsZero(pe)) {
        std::copy(pu, pu + words_, pv);
      } else {
        const uint64_t* e = coords_.edgeBits(pe);
        for (int32_t w = 0; w < words_; ++w) pv[w] = pu[w] ^ e[w];
      }
    }
    forEachOutgoing(he_, v, [&](int32_t h) {
      const int32_t u = headVertex(mesh_, h);
      if (!edgeAllowed(he_.edge[h])) {
      } else if (state_[u].settled != s) {
        if (allowed(u)) relax(u, d + edgeLength_[he_.edge[h]], h);
      } else if (v <= u) {
        addClosing(h);  // v -> u, v the smaller end
      }
      // The incoming halfedge of the same face, from a settled smaller end.
      const int32_t g = prevHalfedge(h);
      const int32_t w = tailVertex(mesh_, g);
      if (w < v && state_[w].settled == s && edgeAllowed(he_.edge[g])) addClosing(g);
    });
  }
  if (drain(std::numeric_limits<double>::infinity(), c)) return c;
  return {};
}

Cycle ShortestLoopFinder::shorten(const Cycle& c, const std::vector<uint8_t>& allowedMask, const Gf2Span& span,
                                  int rounds) {
  auto allowed = [&](int32_t v) { return allowedMask[v] != 0; };
  Cycle best = c;
  double bestLength = cycleLength(mesh_, c);
  const Bits target = coords_.coords(c);
  bool found = false;
  size_t at = 0;  // index in `best` where its last search's tree attached (the root side)
  // First roots: up to four allowed vertices spread along c (c may be a detour
  // whose allowed part is anywhere); the shortest loop through any of them wins.
  std::vector<int32_t> allowedOnC;
  for (int32_t v : c)
    if (allowed(v)) allowedOnC.push_back(v);
  const size_t tries = std::min<size_t>(4, allowedOnC.size());
  for (size_t t = 0; t < tries; ++t) {
    const int32_t root = allowedOnC[t * allowedOnC.size() / tries];
    Cycle next = search(root, allowed, anyEdge, span, target, bestLength * (1 + 1e-9));
    if (next.empty()) continue;
    const double nextLength = cycleLength(mesh_, next);
    if (found && !(nextLength < bestLength)) continue;
    // No shorter loop through this vertex of c: c is already locally shortest
    // (a clean rim, the common case); the other first roots are skipped.
    const bool unchanged = !found && !(nextLength < bestLength * (1 - 1e-9));
    best = std::move(next);
    bestLength = nextLength;
    found = true;
    // The tree root, or where the trimmed tail attached: the loop's vertex nearest the root.
    at = 0;
    for (size_t k = 1; k < best.size(); ++k)
      if (state_[best[k]].dist < state_[best[at]].dist) at = k;
    if (unchanged) break;
  }
  if (!found) return c;
  // Re-root on the far side of the loop while it shrinks.
  for (int round = 0; round < rounds; ++round) {
    double walked = 0;
    size_t k = at;
    do {
      const size_t n = (k + 1) % best.size();
      walked += norm(mesh_.position(best[n]) - mesh_.position(best[k]));
      k = n;
    } while (walked < 0.5 * bestLength && k != at);
    Cycle next = search(best[k], allowed, anyEdge, span, target, bestLength * (1 + 1e-9));
    if (next.empty()) break;
    const double nextLength = cycleLength(mesh_, next);
    if (!(nextLength < bestLength * (1 - 1e-9))) break;
    best = std::move(next);
    bestLength = nextLength;
    at = 0;
    for (size_t j = 1; j < best.size(); ++j)
      if (state_[best[j]].dist < state_[best[at]].dist) at = j;
  }
  return best;
}

}  // namespace toricut

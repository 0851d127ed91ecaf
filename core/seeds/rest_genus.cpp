#include "seeds/rest_genus.h"

#include <algorithm>

#include "mesh/disjoint_sets.h"

namespace toricut {

namespace {

struct Sets {
  const Mesh& mesh;
  const Halfedges& he;
  const std::vector<int32_t>& owner;
  int32_t realFaces;
  const std::vector<uint8_t>& inSeed;
  bool before(int32_t f) const { return owner[f] < 0 && (realFaces < 0 || f < realFaces); }
  bool after(int32_t f) const { return before(f) && !inSeed[f]; }
};

bool isBoundary(const Halfedges& he, int32_t h, bool (Sets::*member)(int32_t) const, const Sets& s) {
  if (!(s.*member)(faceOf(h))) return false;
  const int32_t t = he.twin[h];
  return t < 0 || !(s.*member)(faceOf(t));
}

// Every boundary loop of R, numbered, with each halfedge's place along it.
void labelLoops(const Sets& s, RestGenusScratch& sc) {
  std::fill(sc.loopOf.begin(), sc.loopOf.end(), -1);
  int32_t loops = 0;
  const int32_t nf = static_cast<int32_t>(s.mesh.numTriangles());
  for (int32_t h0 = 0; h0 < 3 * nf; ++h0) {
    if (sc.loopOf[h0] >= 0 || !isBoundary(s.he, h0, &Sets::before, s)) continue;
    int32_t h = h0, pos = 0;
    do {
      sc.loopOf[h] = loops;
      sc.posOf[h] = pos++;
      int32_t n = nextHalfedge(h);
      while (!isBoundary(s.he, n, &Sets::before, s)) n = nextHalfedge(s.he.twin[n]);
      h = n;
    } while (h != h0);
    ++loops;
  }
}

struct LoopCounts {
  int32_t before = 0, after = 0, alongSeed = 0;
};

// Boundary loops through the seed's vertices V_S, before and after, from R's
// numbered loops: only halfedges with their head in V_S change successor, so
// a loop of R \ S is walked at V_S and, between, jumps along R's loop it
// follows to the next halfedge with its head in V_S ("exit").
LoopCounts loopsThroughSeed(const Sets& s, const std::vector<int32_t>& vertices, RestGenusScratch& sc, uint32_t mark) {
  struct Exit {
    int32_t loop, pos, h;
    bool operator<(const Exit& o) const { return loop != o.loop ? loop < o.loop : pos < o.pos; }
  };
  std::vector<Exit> exits;
  for (int32_t v : vertices)
    forEachOutgoing(s.he, v, [&](int32_t h) {
      const int32_t x = prevHalfedge(h);  // its head is v
      if (sc.loopOf[x] >= 0) exits.push_back({sc.loopOf[x], sc.posOf[x], x});
    });
  std::sort(exits.begin(), exits.end());
  LoopCounts n;
  for (size_t i = 0; i < exits.size(); ++i) n.before += i == 0 || exits[i].loop != exits[i - 1].loop;
  auto nextExit = [&](int32_t h) {
    const Exit at{sc.loopOf[h], sc.posOf[h], h};
    auto it = std::upper_bound(exits.begin(), exits.end(), at);
    if (it == exits.end() || it->loop != at.loop)
      it = std::lower_bound(exits.begin(), exits.end(), Exit{at.loop, -1, -1});
    return it->h;
  };
  for (int32_t v : vertices)
    forEachOutgoing(s.he, v, [&](int32_t h0) {
      if (sc.loopStamp[h0] == mark || !isBoundary(s.he, h0, &Sets::after, s)) return;
      ++n.after;
      bool onSeed = false;
      int32_t h = h0;
      do {
        sc.loopStamp[h] = mark;
        const int32_t t = s.he.twin[h];
        onSeed = onSeed || (t >= 0 && s.inSeed[faceOf(t)]);
        if (sc.vertexSeen[headVertex(s.mesh, h)]) {
          int32_t next = nextHalfedge(h);
          while (!isBoundary(s.he, next, &Sets::after, s)) next = nextHalfedge(s.he.twin[next]);
          h = next;
        } else {
          h = nextExit(h);  // h is on R's loop unchanged up to there
        }
      } while (h != h0);
      n.alongSeed += onSeed;
    });
  return n;
}

// The components of R \ S next to S, counted by one breadth-first search per
// face next to S, grown in turn; searches that meet are merged (union-find).
// A search that runs dry has its whole component (any other search reaching
// it would have met it), so counting stops once at most one search is still
// growing. It stops early, with fewer than `wanted` (or, for `wanted` 0, with
// the searches started), once the count cannot be `wanted`: the result is
// `wanted` exactly when the count is.
int32_t componentsNextToSeed(const Sets& s, const std::vector<int32_t>& seed, int32_t wanted, RestGenusScratch& sc,
                             uint32_t mark) {
  DisjointSets searches;
  std::vector<std::vector<int32_t>> queue;
  std::vector<size_t> head;
  auto reach = [&](int32_t f, int32_t r) {
    sc.faceStamp[f] = mark;
    sc.region[f] = r;
    queue[r].push_back(f);
  };
  for (int32_t f : seed)
    for (int k = 0; k < 3; ++k) {
      const int32_t t = s.he.twin[3 * f + k];
      if (t < 0 || !s.after(faceOf(t)) || sc.faceStamp[faceOf(t)] == mark) continue;
      const int32_t r = searches.add();
      queue.emplace_back();
      head.push_back(0);
      reach(faceOf(t), r);
    }
  int32_t roots = static_cast<int32_t>(searches.size());
  std::vector<int32_t> growing(searches.parent), next;
  while (growing.size() > 1 && roots >= wanted && wanted > 0) {
    next.clear();
    for (int32_t r : growing) {
      if (searches.find(r) != r || head[r] == queue[r].size()) continue;
      const int32_t f = queue[r][head[r]++];
      for (int k = 0; k < 3; ++k) {
        const int32_t t = s.he.twin[3 * f + k];
        if (t < 0 || !s.after(faceOf(t))) continue;
        const int32_t g = faceOf(t), at = searches.find(r);
        if (sc.faceStamp[g] != mark) {
          reach(g, at);
          continue;
        }
        const int32_t o = searches.find(sc.region[g]);
        if (o == at) continue;
        // Merge the smaller search's unvisited faces into the larger one.
        const int32_t big = queue[at].size() - head[at] >= queue[o].size() - head[o] ? at : o;
        const int32_t small = big == at ? o : at;
        queue[big].insert(queue[big].end(), queue[small].begin() + head[small], queue[small].end());
        queue[small].clear();
        head[small] = 0;
        searches.link(small, big);
        --roots;
      }
      const int32_t root = searches.find(r);
      if (head[root] < queue[root].size()) next.push_back(root);
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    growing.swap(next);
  }
  return roots;
}

}  // namespace

bool restGenusAfterIs(const RestFaces& rest, const std::vector<int32_t>& seed, int32_t genusBefore, int32_t target,
                      RestGenusScratch& sc) {
  const Mesh& mesh = *rest.mesh;
  const Halfedges& he = *rest.halfedges;
  const size_t nf = mesh.numTriangles(), nv = mesh.numVertices();
  if (sc.inSeed.size() != nf) {
    sc.inSeed.assign(nf, 0);
    sc.faceStamp.assign(nf, 0);
    sc.region.assign(nf, 0);
    sc.loopStamp.assign(3 * nf, 0);
    sc.loopOf.assign(3 * nf, -1);
    sc.posOf.assign(3 * nf, 0);
    sc.labelled = ~uint64_t{0};
    sc.vertexSeen.assign(nv, 0);
    sc.stamp = 0;
  }
  if (sc.stamp > 0xfffffff0u) {
    std::fill(sc.faceStamp.begin(), sc.faceStamp.end(), 0u);
    std::fill(sc.loopStamp.begin(), sc.loopStamp.end(), 0u);
    sc.stamp = 0;
  }
  const Sets s{mesh, he, *rest.owner, rest.realFaces, sc.inSeed};
  for (int32_t f : seed) sc.inSeed[f] = 1;
  // Euler characteristic: faces, interior edges and whole fans lost.
  int32_t edgesLost = 0, fullLost = 0;
  std::vector<int32_t> vertices;
  for (int32_t f : seed)
    for (int k = 0; k < 3; ++k) {
      const int32_t h = 3 * f + k, t = he.twin[h];
      if (t >= 0 && s.before(faceOf(t)) && (!sc.inSeed[faceOf(t)] || h < t)) ++edgesLost;
      const int32_t v = mesh.triangles[h];
      if (sc.vertexSeen[v]) continue;
      sc.vertexSeen[v] = 1;
      vertices.push_back(v);
      bool full = true;
      forEachOutgoing(he, v, [&](int32_t g) { full = full && s.before(faceOf(g)) && he.twin[prevHalfedge(g)] >= 0; });
      fullLost += full;
    }
  const int32_t chiChange = -static_cast<int32_t>(seed.size()) + edgesLost - fullLost;
  // Boundary loops through the seed's vertices, before and after.
  if (sc.labelled != rest.version) {
    labelLoops(s, sc);
    sc.labelled = rest.version;
  }
  const uint32_t markAfter = ++sc.stamp, markFaces = ++sc.stamp;
  const LoopCounts loops = loopsThroughSeed(s, vertices, sc, markAfter);
  // genus after = genusBefore + (k - 1) + (-chiChange - loopChange) / 2, and
  // every component of R \ S next to S has a boundary loop along S.
  const int32_t twice = -chiChange - (loops.after - loops.before);
  bool is = false;
  if (twice % 2 == 0) {
    const int32_t wanted = target + 1 - genusBefore - twice / 2;  // the k that gives `target`
    if (wanted >= 0 && wanted <= loops.alongSeed) is = componentsNextToSeed(s, seed, wanted, sc, markFaces) == wanted;
  }
  for (int32_t v : vertices) sc.vertexSeen[v] = 0;
  for (int32_t f : seed) sc.inSeed[f] = 0;
  return is;
}

}  // namespace toricut

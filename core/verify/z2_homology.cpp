#include "verify/z2_homology.h"

#include <algorithm>
#include <numeric>

namespace toricut {
namespace oracle {

Z2Coordinates z2Coordinates(const OracleMesh& m, const GroupTopology& comp,
                            const std::vector<std::vector<int32_t>>& loops) {
  Z2Coordinates out;
  const int32_t nf = m.numFaces(), nh = 3 * nf, ne = m.numEdges, nw = comp.numWedges;
  auto headCorner = [](int32_t h) { return 3 * (h / 3) + (h % 3 + 1) % 3; };

  // Coned copy. Boundary halfedge h gets cone face nf + coneOf[h]; the boundary
  // wedge w gets spoke edge ne + spokeOf[w] to the apex of its loop.
  std::vector<int32_t> coneOf(nh, -1), outHalfedge(nw, -1), inHalfedge(nw, -1), spokeOf(nw, -1);
  std::vector<int32_t> coneHalfedge;
  for (int32_t h = 0; h < nh; ++h)
    if (m.twin[h] < 0) {
      coneOf[h] = static_cast<int32_t>(coneHalfedge.size());
      coneHalfedge.push_back(h);
      outHalfedge[comp.cornerWedge[h]] = h;
      inHalfedge[comp.cornerWedge[headCorner(h)]] = h;
    }
  const int32_t numCone = static_cast<int32_t>(coneHalfedge.size());
  std::vector<int32_t> spokeWedge;
  for (int32_t w = 0; w < nw; ++w)
    if (outHalfedge[w] >= 0) {
      spokeOf[w] = static_cast<int32_t>(spokeWedge.size());
      spokeWedge.push_back(w);
    }
  const int32_t numSpokes = static_cast<int32_t>(spokeWedge.size());
  const int32_t numAllEdges = ne + numSpokes, numAllFaces = nf + numCone;
  auto faceEdges = [&](int32_t f) -> std::array<int32_t, 3> {
    if (f < nf) return {m.edgeOf[3 * f], m.edgeOf[3 * f + 1], m.edgeOf[3 * f + 2]};
    const int32_t h = coneHalfedge[f - nf];
    return {m.edgeOf[h], ne + spokeOf[comp.cornerWedge[h]], ne + spokeOf[comp.cornerWedge[headCorner(h)]]};
  };
  // The two faces of every edge of the closed coned surface.
  auto edgeFaces = [&](int32_t e) -> std::array<int32_t, 2> {
    if (e < ne) {
      const int32_t h = m.edgeHalfedge[e], t = m.twin[h];
      return {h / 3, t >= 0 ? t / 3 : nf + coneOf[h]};
    }
    const int32_t w = spokeWedge[e - ne];
    return {nf + coneOf[outHalfedge[w]], nf + coneOf[inHalfedge[w]]};
  };

  // 1. Primal tree: BFS over wedges through real edges, per component.
  std::vector<int32_t> start(nw + 1, 0), adj(2 * ne);
  auto ends = [&](int32_t e) {
    const int32_t h = m.edgeHalfedge[e];
    return std::array<int32_t, 2>{comp.cornerWedge[h], comp.cornerWedge[headCorner(h)]};
  };
  for (int32_t e = 0; e < ne; ++e)
    for (int32_t w : ends(e)) ++start[w + 1];
  for (int32_t w = 0; w < nw; ++w) start[w + 1] += start[w];
  std::vector<int32_t> fill(start.begin(), start.end() - 1);
  for (int32_t e = 0; e < ne; ++e)
    for (int32_t w : ends(e)) adj[fill[w]++] = e;
  std::vector<char> inTree(numAllEdges, 0), reached(nw, 0);
  std::vector<int32_t> queue;
  for (int32_t s = 0; s < nw; ++s) {
    if (reached[s]) continue;
    reached[s] = 1;
    queue.assign(1, s);
    for (size_t qi = 0; qi < queue.size(); ++qi) {
      const int32_t w = queue[qi];
      for (int32_t k = start[w]; k < start[w + 1]; ++k) {
        const int32_t e = adj[k];
        const auto we = ends(e);
        const int32_t x = we[0] == w ? we[1] : we[0];
        if (reached[x]) continue;
        reached[x] = 1;
        inTree[e] = 1;
        queue.push_back(x);
      }
    }
  }
  // Each apex hangs on the spoke of its loop's first wedge (so it is a leaf).
  std::vector<char> loopSeen(nw, 0);
  for (int32_t s : spokeWedge) {
    if (loopSeen[s]) continue;
    inTree[ne + spokeOf[s]] = 1;
    for (int32_t w = s; !loopSeen[w]; w = comp.cornerWedge[headCorner(outHalfedge[w])]) loopSeen[w] = 1;
  }

  // 2. Dual cotree: Kruskal over faces, spokes first, then real edges in id order.
  std::vector<int32_t> parent(numAllFaces);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<char> inCotree(numAllEdges, 0);
  auto tryCotree = [&](int32_t e) {
    if (inTree[e]) return;
    const auto fs = edgeFaces(e);
    const int32_t a = find(fs[0]), b = find(fs[1]);
    if (a == b) return;
    parent[std::max(a, b)] = std::min(a, b);
    inCotree[e] = 1;
  };
  for (int32_t e = ne; e < numAllEdges; ++e) tryCotree(e);
  for (int32_t e = 0; e < ne; ++e) tryCotree(e);

  // 3. Generators, numbered in edge order.
  out.generatorsPerComponent.assign(m.numComponents, 0);
  std::vector<int32_t> generators;
  for (int32_t e = 0; e < ne; ++e)
    if (!inTree[e] && !inCotree[e]) {
      generators.push_back(e);
      ++out.generatorsPerComponent[m.componentOf[m.edgeHalfedge[e] / 3]];
    }
  for (int32_t e = ne; e < numAllEdges; ++e)
    if (!inTree[e] && !inCotree[e]) out.selfTestFailures.push_back("O-7b self-test: a cone spoke became a generator");
  out.numGenerators = static_cast<int32_t>(generators.size());

  // 4. Root the cotree: BFS from the first face of each component.
  std::vector<int32_t> dualStart(numAllFaces + 1, 0), dualAdj;
  for (int32_t e = 0; e < numAllEdges; ++e)
    if (inCotree[e])
      for (int32_t f : edgeFaces(e)) ++dualStart[f + 1];
  for (int32_t f = 0; f < numAllFaces; ++f) dualStart[f + 1] += dualStart[f];
  dualAdj.resize(dualStart[numAllFaces]);
  std::vector<int32_t> dualFill(dualStart.begin(), dualStart.end() - 1);
  for (int32_t e = 0; e < numAllEdges; ++e)
    if (inCotree[e])
      for (int32_t f : edgeFaces(e)) dualAdj[dualFill[f]++] = e;
  std::vector<int32_t> order, parentEdge(numAllFaces, -1), roots;
  std::vector<char> visited(numAllFaces, 0);
  order.reserve(numAllFaces);
  for (int32_t s = 0; s < numAllFaces; ++s) {
    if (visited[s]) continue;
    visited[s] = 1;
    roots.push_back(s);
    const size_t first = order.size();
    order.push_back(s);
    for (size_t qi = first; qi < order.size(); ++qi) {
      const int32_t f = order[qi];
      for (int32_t k = dualStart[f]; k < dualStart[f + 1]; ++k) {
        const int32_t e = dualAdj[k];
        const auto fs = edgeFaces(e);
        const int32_t g = fs[0] == f ? fs[1] : fs[0];
        if (visited[g]) continue;
        visited[g] = 1;
        parentEdge[g] = e;
        order.push_back(g);
      }
    }
  }
  if (static_cast<int32_t>(roots.size()) != m.numComponents)
    out.selfTestFailures.push_back("O-7b self-test: cotree has " + std::to_string(roots.size()) + " roots for " +
                                   std::to_string(m.numComponents) + " components");

  // 5. Coordinates, 64 generators at a time.
  const int32_t words = (out.numGenerators + 63) / 64;
  out.coords.assign(loops.size(), std::vector<uint64_t>(words, 0));
  std::vector<uint64_t> h(numAllEdges);
  for (int32_t block = 0; block < words; ++block) {
    std::fill(h.begin(), h.end(), 0);
    for (int32_t k = 64 * block; k < std::min(out.numGenerators, 64 * block + 64); ++k)
      h[generators[k]] = uint64_t{1} << (k - 64 * block);
    for (size_t i = order.size(); i-- > 0;) {
      const int32_t f = order[i], p = parentEdge[f];
      if (p < 0) continue;
      uint64_t x = 0;
      for (int32_t e : faceEdges(f))
        if (e != p) x ^= h[e];
      h[p] = x;
    }
    for (int32_t r : roots) {
      uint64_t x = 0;
      for (int32_t e : faceEdges(r)) x ^= h[e];
      if (x != 0) out.selfTestFailures.push_back("O-7b self-test: the root face's coordinates do not cancel");
    }
    for (size_t l = 0; l < loops.size(); ++l) {
      uint64_t x = 0;
      for (int32_t e : loops[l]) x ^= h[e];
      out.coords[l][block] = x;
    }
  }
  return out;
}

int32_t rankGF2(std::vector<std::vector<uint64_t>> rows) {
  int32_t rank = 0;
  const size_t words = rows.empty() ? 0 : rows[0].size();
  for (size_t bit = 0; bit < 64 * words && rank < static_cast<int32_t>(rows.size()); ++bit) {
    const size_t w = bit / 64;
    const uint64_t mask = uint64_t{1} << (bit % 64);
    size_t pivot = rank;
    while (pivot < rows.size() && !(rows[pivot][w] & mask)) ++pivot;
    if (pivot == rows.size()) continue;
    std::swap(rows[pivot], rows[rank]);
    for (size_t r = 0; r < rows.size(); ++r)
      if (r != static_cast<size_t>(rank) && (rows[r][w] & mask))
        for (size_t k = w; k < words; ++k) rows[r][k] ^= rows[rank][k];
    ++rank;
  }
  return rank;
}

}  // namespace oracle
}  // namespace toricut

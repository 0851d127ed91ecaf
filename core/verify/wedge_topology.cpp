#include "verify/wedge_topology.h"

#include <algorithm>
#include <numeric>

namespace toricut {
namespace oracle {
namespace {

struct UnionFind {
  std::vector<int32_t> parent;
  explicit UnionFind(int32_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int32_t find(int32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int32_t a, int32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // smallest index is the root: deterministic
  }
};

}  // namespace

GroupTopology groupTopology(const OracleMesh& m, const std::vector<int32_t>& group, int32_t numGroups) {
  GroupTopology t;
  t.wedges.assign(numGroups, 0);
  t.edges.assign(numGroups, 0);
  t.faces.assign(numGroups, 0);
  t.boundaryLoops.assign(numGroups, 0);
  t.pieces.assign(numGroups, 0);
  const int32_t nf = m.numFaces(), nh = 3 * nf;
  auto joined = [&](int32_t h) {
    const int32_t tw = m.twin[h];
    return tw >= 0 && group[h / 3] >= 0 && group[tw / 3] == group[h / 3];
  };
  // Corners of one fan are united across joined edges: halfedge h = (f,i)
  // runs v -> w, its twin (f',j) runs w -> v, so corner (f,i) at v pairs with
  // corner (f',j+1) at v, and corner (f,i+1) at w with corner (f',j) at w.
  UnionFind corners(nh), faces(nf);
  for (int32_t h = 0; h < nh; ++h) {
    if (!joined(h) || m.twin[h] < h) continue;
    const int32_t tw = m.twin[h];
    const int32_t f = h / 3, i = h % 3, g = tw / 3, j = tw % 3;
    corners.unite(3 * f + i, 3 * g + (j + 1) % 3);
    corners.unite(3 * f + (i + 1) % 3, 3 * g + j);
    faces.unite(f, g);
  }
  t.cornerWedge.assign(nh, -1);
  std::vector<int32_t> wedgeOfRoot(nh, -1);
  for (int32_t c = 0; c < nh; ++c) {
    const int32_t g = group[c / 3];
    if (g < 0) continue;
    const int32_t r = corners.find(c);
    if (wedgeOfRoot[r] < 0) {
      wedgeOfRoot[r] = t.numWedges++;
      ++t.wedges[g];
    }
    t.cornerWedge[c] = wedgeOfRoot[r];
  }
  for (int32_t f = 0; f < nf; ++f) {
    const int32_t g = group[f];
    if (g < 0) continue;
    ++t.faces[g];
    if (faces.find(f) == f) ++t.pieces[g];
    for (int i = 0; i < 3; ++i) {
      const int32_t h = 3 * f + i;
      if (!joined(h) || h < m.twin[h]) ++t.edges[g];  // shared edges once, boundary edges per side
    }
  }
  // Boundary loops: each boundary halfedge maps its tail wedge to its head wedge.
  std::vector<int32_t> next(t.numWedges, -1);
  for (int32_t h = 0; h < nh; ++h) {
    if (group[h / 3] < 0 || joined(h)) continue;
    const int32_t f = h / 3, i = h % 3;
    const int32_t from = t.cornerWedge[h], to = t.cornerWedge[3 * f + (i + 1) % 3];
    if (next[from] >= 0 && t.surface) {
      t.surface = false;
      t.defect = "wedge of vertex " + std::to_string(m.faces[f][i]) + " has two outgoing boundary halfedges";
    }
    next[from] = to;
  }
  std::vector<int32_t> wedgeGroup(t.numWedges, -1);
  for (int32_t c = 0; c < nh; ++c)
    if (t.cornerWedge[c] >= 0) wedgeGroup[t.cornerWedge[c]] = group[c / 3];
  std::vector<char> seen(t.numWedges, 0);
  for (int32_t w = 0; w < t.numWedges; ++w) {
    if (next[w] < 0 || seen[w]) continue;
    int32_t x = w;
    while (x >= 0 && !seen[x]) {
      seen[x] = 1;
      x = next[x];
    }
    if (x != w) {  // ran into an open end or into another loop's tail: not a permutation
      if (t.surface) t.defect = "boundary halfedges at wedge " + std::to_string(w) + " do not close into a loop";
      t.surface = false;
      continue;
    }
    ++t.boundaryLoops[wedgeGroup[w]];
  }
  return t;
}

}  // namespace oracle
}  // namespace toricut

// Disjoint sets of the indices 0..n-1 (union-find with path halving), the one
// helper behind every union-find of the pipeline: welding, heat components,
// the dual spanning tree of tree-cotree, the seeds' rest-genus searches and the
// border smoother's topology check. core/verify keeps its own, so that the
// certificate shares no code with what it certifies.
//
// unite() makes the smaller of the two roots the root of the merged set, so a
// root (and whatever is read from it: a welded vertex's representative, a
// component's number) is the same on every platform and every run. link()
// leaves the choice to the caller (the rest-genus search keeps the root of the
// larger queue).
#pragma once

#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace toricut {

struct DisjointSets {
  std::vector<int32_t> parent;  // parent[x] == x at a root

  explicit DisjointSets(size_t n = 0) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }

  size_t size() const { return parent.size(); }

  // A new singleton set; returns its index.
  int32_t add() {
    parent.push_back(static_cast<int32_t>(parent.size()));
    return parent.back();
  }

  int32_t find(int32_t x) {
    while (parent[size_t(x)] != x) x = parent[size_t(x)] = parent[size_t(parent[size_t(x)])];
    return x;
  }

  // Joins the sets of a and b under the smaller root; false when they were one set already.
  bool unite(int32_t a, int32_t b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    if (a < b) parent[size_t(b)] = a;
    else parent[size_t(a)] = b;
    return true;
  }

  // Hangs the root `child` under the root `root` (both must be roots, and differ).
  void link(int32_t child, int32_t root) { parent[size_t(child)] = root; }
};

}  // namespace toricut

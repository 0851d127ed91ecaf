// mesh/disjoint_sets: the sets are the connected components of the pairs
// joined, and a set's root is its smallest element whatever the order of the
// unions (the welder and the heat components number groups by it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "mesh/disjoint_sets.h"

namespace toricut {
namespace {

// Components of the graph on 0..n-1 with the given edges, by breadth-first search.
std::vector<int32_t> componentMinimum(int32_t n, const std::vector<std::pair<int32_t, int32_t>>& edges) {
  std::vector<std::vector<int32_t>> adj(n);
  for (auto [a, b] : edges) adj[a].push_back(b), adj[b].push_back(a);
  std::vector<int32_t> minimum(n, -1);
  for (int32_t s = 0; s < n; ++s) {  // s is the smallest vertex of a component not yet seen
    if (minimum[s] >= 0) continue;
    std::vector<int32_t> queue = {s};
    minimum[s] = s;
    for (size_t i = 0; i < queue.size(); ++i)
      for (int32_t w : adj[queue[i]])
        if (minimum[w] < 0) minimum[w] = s, queue.push_back(w);
  }
  return minimum;
}

TEST(DisjointSets, TheSetsAreTheComponentsOfTheJoinedPairsAndEachRootIsItsSmallestElement) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int32_t n = 200;
    std::uniform_int_distribution<int32_t> pick(0, n - 1);
    std::vector<std::pair<int32_t, int32_t>> edges;
    for (int i = 0; i < 150; ++i) edges.emplace_back(pick(rng), pick(rng));
    DisjointSets sets(n);
    for (auto [a, b] : edges) sets.unite(a, b);
    const std::vector<int32_t> minimum = componentMinimum(n, edges);
    for (int32_t v = 0; v < n; ++v) EXPECT_EQ(sets.find(v), minimum[v]) << "trial " << trial << ", element " << v;
  }
}

TEST(DisjointSets, UniteSaysWhetherTwoSetsWereJoined) {
  DisjointSets sets(4);
  EXPECT_TRUE(sets.unite(3, 2));
  EXPECT_TRUE(sets.unite(1, 0));
  EXPECT_FALSE(sets.unite(2, 3));
  EXPECT_TRUE(sets.unite(2, 1));
  EXPECT_FALSE(sets.unite(0, 3));
}

TEST(DisjointSets, AddMakesASingletonAndLinkKeepsTheCallersRoot) {
  DisjointSets sets;
  const int32_t a = sets.add(), b = sets.add(), c = sets.add();
  EXPECT_EQ(sets.size(), 3u);
  EXPECT_NE(sets.find(a), sets.find(b));
  sets.link(a, c);  // the larger index as root, as the caller chose
  EXPECT_EQ(sets.find(a), c);
  sets.unite(b, a);  // roots b and c: the smaller, b, becomes the root
  EXPECT_EQ(sets.find(a), b);
  EXPECT_EQ(sets.find(c), b);
}

}  // namespace
}  // namespace toricut

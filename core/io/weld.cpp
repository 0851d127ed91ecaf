// Vertex welding (docs/algorithm.md §1.1). Exact mode merges vertices whose
// positions are bit-identical after mapping -0.0 to +0.0 (seam duplicates from
// glTF / OBJ / STL exporters are bit-identical, and an exact weld can never fuse
// two distinct sheets). Tolerance mode merges vertices closer than `tolerance`
// through a uniform grid of that cell size (27 neighbouring cells) and
// union-find, so chains of close vertices merge transitively.
// Both are deterministic: sorting, not hash-table iteration, decides the result,
// and welded ids follow the first appearance of each group in the input.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>
#include <vector>

#include "io/read.h"
#include "mesh/disjoint_sets.h"

namespace toricut {
namespace {

using Key = std::array<uint64_t, 3>;

uint64_t bitsOf(double x) {
  // -0.0 + 0.0 == +0.0 in round-to-nearest: both zeros get one bit pattern.
  const double canonical = x + 0.0;
  uint64_t bits;
  std::memcpy(&bits, &canonical, sizeof bits);
  return bits;
}

// representative[v] = smallest input index of v's group.
std::vector<int32_t> exactGroups(const Mesh& soup) {
  const size_t n = soup.numVertices();
  std::vector<Key> keys(n);
  for (size_t v = 0; v < n; ++v)
    keys[v] = {bitsOf(soup.positions[3 * v]), bitsOf(soup.positions[3 * v + 1]), bitsOf(soup.positions[3 * v + 2])};
  std::vector<int32_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int32_t a, int32_t b) {
    return keys[size_t(a)] != keys[size_t(b)] ? keys[size_t(a)] < keys[size_t(b)] : a < b;
  });
  std::vector<int32_t> representative(n);
  for (size_t i = 0; i < n;) {
    size_t j = i;
    while (j < n && keys[size_t(order[j])] == keys[size_t(order[i])]) {
      representative[size_t(order[j])] = order[i];  // order[i] is the smallest index of the run
      ++j;
    }
    i = j;
  }
  return representative;
}

std::vector<int32_t> toleranceGroups(const Mesh& soup, double tolerance) {
  const size_t n = soup.numVertices();
  // Cell coordinates are clamped so that absurd coordinate / tolerance ratios
  // cannot overflow; clamped vertices share cells and are still compared exactly.
  const double kLimit = 4.0e18;
  std::vector<std::array<int64_t, 3>> cell(n);
  for (size_t v = 0; v < n; ++v)
    for (int k = 0; k < 3; ++k) {
      const double c = std::floor(soup.positions[3 * v + size_t(k)] / tolerance);
      cell[v][size_t(k)] = int64_t(std::max(-kLimit, std::min(kLimit, c)));
    }
  std::vector<int32_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int32_t a, int32_t b) {
    return cell[size_t(a)] != cell[size_t(b)] ? cell[size_t(a)] < cell[size_t(b)] : a < b;
  });
  std::vector<std::array<int64_t, 3>> sortedCells(n);
  for (size_t i = 0; i < n; ++i) sortedCells[i] = cell[size_t(order[i])];

  DisjointSets sets(n);  // a group's root is its smallest index
  const double tolerance2 = tolerance * tolerance;
  for (size_t v = 0; v < n; ++v) {
    const Vec3 p = soup.position(v);
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dz = -1; dz <= 1; ++dz) {
          const std::array<int64_t, 3> target = {cell[v][0] + dx, cell[v][1] + dy, cell[v][2] + dz};
          auto range = std::equal_range(sortedCells.begin(), sortedCells.end(), target);
          for (auto it = range.first; it != range.second; ++it) {
            const int32_t w = order[size_t(it - sortedCells.begin())];
            if (size_t(w) <= v) continue;  // each pair once
            const Vec3 d = soup.position(size_t(w)) - p;
            if (dot(d, d) <= tolerance2) sets.unite(int32_t(v), w);
          }
        }
  }
  std::vector<int32_t> representative(n);
  for (size_t v = 0; v < n; ++v) representative[v] = sets.find(int32_t(v));
  return representative;
}

}  // namespace

int64_t weldVertices(const Mesh& soup, double tolerance, Mesh& welded, std::vector<int32_t>* remap) {
  const size_t n = soup.numVertices();
  const std::vector<int32_t> representative = tolerance > 0 ? toleranceGroups(soup, tolerance) : exactGroups(soup);
  // A group's representative is its smallest input index, so numbering the
  // representatives in input order numbers groups by first appearance.
  std::vector<int32_t> id(n, -1);
  Mesh out;
  out.positions.reserve(soup.positions.size());
  int32_t next = 0;
  for (size_t v = 0; v < n; ++v) {
    if (representative[v] == int32_t(v)) {
      id[v] = next++;
      out.positions.insert(out.positions.end(), soup.positions.begin() + 3 * v, soup.positions.begin() + 3 * v + 3);
    } else {
      id[v] = id[size_t(representative[v])];
    }
  }
  out.triangles.resize(soup.triangles.size());
  for (size_t i = 0; i < soup.triangles.size(); ++i) out.triangles[i] = id[size_t(soup.triangles[i])];
  if (remap) *remap = std::move(id);
  welded = std::move(out);
  return int64_t(n) - next;
}

}  // namespace toricut

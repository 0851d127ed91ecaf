#include "verify/oracle_mesh.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <numeric>
#include <unordered_map>

namespace toricut {
namespace oracle {
namespace {

struct BitsHash {
  size_t operator()(const std::array<uint64_t, 3>& k) const {
    uint64_t h = 1469598103934665603ull;
    for (uint64_t w : k) h = (h ^ w) * 1099511628211ull ^ (w >> 29);
    return static_cast<size_t>(h);
  }
};

uint64_t canonicalBits(double x) {
  if (x == 0) x = 0.0;  // -0.0 and +0.0 are the same position
  uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return bits;
}

// Edge table over the current faces: halfedges grouped by undirected key,
// edges numbered in (lo, hi) order. Counting sort by lo, then each (small)
// bucket sorted by (hi, halfedge): O(F) for bounded degree, deterministic.
bool buildEdges(OracleMesh& m, std::vector<std::string>& failures) {
  const int32_t nh = 3 * m.numFaces();
  const int32_t nv = m.numVertices;
  std::vector<int32_t> count(nv + 1, 0);
  for (int32_t h = 0; h < nh; ++h) ++count[std::min(m.tail(h), m.head(h)) + 1];
  for (int32_t v = 0; v < nv; ++v) count[v + 1] += count[v];
  std::vector<int32_t> order(nh), fill(count.begin(), count.end() - 1);
  for (int32_t h = 0; h < nh; ++h) order[fill[std::min(m.tail(h), m.head(h))]++] = h;
  m.twin.assign(nh, -1);
  m.edgeOf.assign(nh, -1);
  m.edgeHi.clear();
  m.edgeHalfedge.clear();
  m.edgeStart.assign(nv + 1, 0);
  auto hiOf = [&](int32_t h) { return std::max(m.tail(h), m.head(h)); };
  for (int32_t lo = 0; lo < nv; ++lo) {
    m.edgeStart[lo] = static_cast<int32_t>(m.edgeHi.size());
    const auto first = order.begin() + count[lo], last = order.begin() + count[lo + 1];
    std::sort(first, last, [&](int32_t a, int32_t b) { return hiOf(a) != hiOf(b) ? hiOf(a) < hiOf(b) : a < b; });
    for (auto it = first; it != last;) {
      auto jt = it;
      while (jt != last && hiOf(*jt) == hiOf(*it)) ++jt;
      const int32_t e = static_cast<int32_t>(m.edgeHi.size());
      if (jt - it > 2) {
        failures.push_back("O-0 manifold: edge (" + std::to_string(lo) + ", " + std::to_string(hiOf(*it)) +
                           ") (welded ids) has " + std::to_string(jt - it) + " faces (input triangles " +
                           std::to_string(m.inputFace[*it / 3]) + ", " + std::to_string(m.inputFace[*(it + 1) / 3]) +
                           ", " + std::to_string(m.inputFace[*(it + 2) / 3]) + "); expected at most 2");
        return false;
      }
      m.edgeHi.push_back(hiOf(*it));
      m.edgeHalfedge.push_back(*it);
      for (auto k = it; k != jt; ++k) m.edgeOf[*k] = e;
      if (jt - it == 2) {
        m.twin[*it] = *(it + 1);
        m.twin[*(it + 1)] = *it;
      }
      it = jt;
    }
  }
  m.edgeStart[nv] = static_cast<int32_t>(m.edgeHi.size());
  m.numEdges = static_cast<int32_t>(m.edgeHi.size());
  return true;
}

}  // namespace

int32_t OracleMesh::findEdge(int32_t a, int32_t b) const {
  if (a < 0 || b < 0 || a >= numVertices || b >= numVertices || a == b) return -1;
  const int32_t lo = std::min(a, b), hi = std::max(a, b);
  const auto first = edgeHi.begin() + edgeStart[lo], last = edgeHi.begin() + edgeStart[lo + 1];
  const auto it = std::lower_bound(first, last, hi);
  return it != last && *it == hi ? static_cast<int32_t>(it - edgeHi.begin()) : -1;
}

bool buildOracleMesh(const Mesh& mesh, const std::vector<int32_t>& labels, OracleMesh& m,
                     std::vector<std::string>& failures) {
  const size_t nv = mesh.numVertices(), nf = mesh.numTriangles();
  // 1. Exact weld: bit-identical positions (after -0 -> +0) are one vertex;
  //    welded ids follow the first occurrence, so the result is deterministic.
  m.weld.assign(nv, -1);
  std::unordered_map<std::array<uint64_t, 3>, int32_t, BitsHash> byPosition;
  byPosition.reserve(nv);
  m.numVertices = 0;
  for (size_t v = 0; v < nv; ++v) {
    const std::array<uint64_t, 3> key = {canonicalBits(mesh.positions[3 * v]), canonicalBits(mesh.positions[3 * v + 1]),
                                         canonicalBits(mesh.positions[3 * v + 2])};
    const auto ins = byPosition.emplace(key, m.numVertices);
    if (ins.second) ++m.numVertices;
    m.weld[v] = ins.first->second;
  }
  // 2. Faces: bad indices abort; degenerate faces must be dropped (-2).
  std::vector<std::array<int32_t, 3>> all(nf);
  std::vector<char> degenerate(nf, 0);
  for (size_t f = 0; f < nf; ++f) {
    for (int i = 0; i < 3; ++i) {
      const int32_t v = mesh.triangles[3 * f + i];
      if (v < 0 || static_cast<size_t>(v) >= nv) {
        failures.push_back("O-0 indices: triangle " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                           " of " + std::to_string(nv));
        return false;
      }
      all[f][i] = m.weld[v];
    }
    degenerate[f] = all[f][0] == all[f][1] || all[f][1] == all[f][2] || all[f][2] == all[f][0];
  }
  std::vector<std::array<int32_t, 3>> keptKeys;
  for (size_t f = 0; f < nf; ++f) {
    if (labels[f] == -2) continue;
    if (degenerate[f]) {
      failures.push_back("O-1 labels: triangle " + std::to_string(f) + " is degenerate after welding but has label " +
                         std::to_string(labels[f]) + " (expected -2)");
      continue;
    }
    m.inputFace.push_back(static_cast<int32_t>(f));
    m.faces.push_back(all[f]);
    std::array<int32_t, 3> key = all[f];
    std::sort(key.begin(), key.end());
    keptKeys.push_back(key);
  }
  std::sort(keptKeys.begin(), keptKeys.end());
  // Two-sided sheets (docs/robustness.md): a triangle present in the input with
  // both orientations may be dropped, every copy of it. Orientation class of
  // (a,b,c): with the smallest id rotated to the front, is the rest ascending?
  std::vector<std::pair<std::array<int32_t, 3>, int>> oriented;  // (sorted key, 1 even / 2 odd)
  for (size_t f = 0; f < nf; ++f) {
    if (degenerate[f]) continue;
    std::array<int32_t, 3> r = all[f];
    std::rotate(r.begin(), std::min_element(r.begin(), r.end()), r.end());
    std::array<int32_t, 3> key = all[f];
    std::sort(key.begin(), key.end());
    oriented.push_back({key, r[1] < r[2] ? 1 : 2});
  }
  std::sort(oriented.begin(), oriented.end());
  auto twoSided = [&](const std::array<int32_t, 3>& key) {
    auto lo = std::lower_bound(oriented.begin(), oriented.end(), std::make_pair(key, 0));
    int mask = 0;
    for (auto it = lo; it != oriented.end() && it->first == key; ++it) mask |= it->second;
    return mask == 3;
  };
  for (size_t f = 0; f < nf; ++f) {
    if (labels[f] != -2 || degenerate[f]) continue;
    std::array<int32_t, 3> key = all[f];
    std::sort(key.begin(), key.end());
    if (!std::binary_search(keptKeys.begin(), keptKeys.end(), key) && !twoSided(key))
      failures.push_back("O-1 labels: triangle " + std::to_string(f) +
                         " is labelled -2 (dropped) but is neither degenerate, nor a duplicate of a kept face, nor "
                         "in a two-sided pair");
  }
  if (!buildEdges(m, failures)) return false;

  // 3. Orientation: BFS over faces; across an edge the two faces must run
  //    opposite ways, so flip an unvisited neighbour that runs the same way.
  const int32_t nk = m.numFaces();
  std::vector<int8_t> flip(nk, -1);  // -1 unvisited, 0 keep, 1 flip
  std::vector<int32_t> queue;
  for (int32_t seed = 0; seed < nk; ++seed) {
    if (flip[seed] >= 0) continue;
    flip[seed] = 0;
    queue.assign(1, seed);
    for (size_t qi = 0; qi < queue.size(); ++qi) {
      const int32_t f = queue[qi];
      for (int i = 0; i < 3; ++i) {
        const int32_t h = 3 * f + i, t = m.twin[h];
        if (t < 0) continue;
        const int32_t g = t / 3;
        const bool sameWay = m.tail(h) == m.tail(t);  // as stored, before flips
        const int8_t want = static_cast<int8_t>(flip[f] ^ (sameWay ? 1 : 0));
        if (flip[g] < 0) {
          flip[g] = want;
          queue.push_back(g);
        } else if (flip[g] != want) {
          failures.push_back("O-0 orientation: the surface is not orientable (triangles " +
                             std::to_string(m.inputFace[f]) + " and " + std::to_string(m.inputFace[g]) +
                             " cannot be oriented consistently)");
          return false;
        }
      }
    }
  }
  for (int32_t f = 0; f < nk; ++f)
    if (flip[f]) std::swap(m.faces[f][1], m.faces[f][2]);
  if (!buildEdges(m, failures)) return false;

  // 4. Face components through shared edges.
  std::vector<int32_t> parent(nk);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int32_t(int32_t)> find = [&](int32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int32_t h = 0; h < 3 * nk; ++h)
    if (m.twin[h] >= 0) {
      const int32_t a = find(h / 3), b = find(m.twin[h] / 3);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  m.componentOf.assign(nk, -1);
  m.numComponents = 0;
  std::vector<int32_t> rootId(nk, -1);
  for (int32_t f = 0; f < nk; ++f) {
    const int32_t r = find(f);
    if (rootId[r] < 0) rootId[r] = m.numComponents++;
    m.componentOf[f] = rootId[r];
  }
  return true;
}

}  // namespace oracle
}  // namespace toricut

#include "mesh/subdivide.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <unordered_set>

namespace toricut {

namespace {

struct PositionKey {
  std::array<uint64_t, 3> bits;
  bool operator==(const PositionKey& o) const { return bits == o.bits; }
};

struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    uint64_t h = 1469598103934665603ull;
    for (uint64_t w : k.bits) h = (h ^ w) * 1099511628211ull ^ (w >> 31);
    return static_cast<size_t>(h);
  }
};

PositionKey keyOf(const Vec3& p) {
  PositionKey k;
  for (int i = 0; i < 3; ++i) {
    const double x = p[i] == 0 ? 0.0 : p[i];  // -0 and +0 weld together
    std::memcpy(&k.bits[i], &x, sizeof(double));
  }
  return k;
}

}  // namespace

Mesh subdivide(const Mesh& mesh) {
  Mesh out;
  out.positions = mesh.positions;
  const size_t nt = mesh.numTriangles();
  // One midpoint per undirected edge: sort the 3F corner keys, number unique edges.
  struct Key {
    int32_t lo, hi;
    size_t slot;
  };
  std::vector<Key> keys;
  keys.reserve(3 * nt);
  for (size_t t = 0; t < nt; ++t)
    for (int i = 0; i < 3; ++i) {
      const int32_t a = mesh.corner(t, i), b = mesh.corner(t, (i + 1) % 3);
      keys.push_back({std::min(a, b), std::max(a, b), 3 * t + i});
    }
  std::sort(keys.begin(), keys.end(), [](const Key& x, const Key& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.slot < y.slot;
  });
  std::unordered_set<PositionKey, PositionHash> taken;
  taken.reserve(mesh.numVertices() + keys.size() / 2);
  for (size_t v = 0; v < mesh.numVertices(); ++v) taken.insert(keyOf(mesh.position(static_cast<int32_t>(v))));
  std::vector<int32_t> midpoint(3 * nt, -1);
  int32_t next = static_cast<int32_t>(mesh.numVertices());
  for (size_t i = 0; i < keys.size();) {
    if (keys[i].lo == keys[i].hi) {
      // A face that repeats a vertex has a zero-length edge a-a: its "midpoint"
      // is a itself, so all four children repeat a vertex too and prepare()
      // drops them as it dropped their parent. (A new vertex there would turn
      // each such face into a pair of opposite faces: a two-sided sheet that
      // the input did not have.)
      size_t j = i;
      while (j < keys.size() && keys[j].lo == keys[i].lo && keys[j].hi == keys[i].hi) midpoint[keys[j++].slot] = keys[i].lo;
      i = j;
      continue;
    }
    const Vec3 a = mesh.position(keys[i].lo), b = mesh.position(keys[i].hi);
    Vec3 p = 0.5 * (a + b);
    // Slide a colliding midpoint to 1/2 + k/4096 of its edge (k = 1, -1, 2, -2, ...).
    for (int k = 1; !taken.insert(keyOf(p)).second && k <= 4000; ++k) {
      const double t = 0.5 + (k % 2 ? 1 : -1) * ((k + 1) / 2) / 4096.0;
      p = a + t * (b - a);
    }
    out.positions.insert(out.positions.end(), p.begin(), p.end());
    size_t j = i;
    while (j < keys.size() && keys[j].lo == keys[i].lo && keys[j].hi == keys[i].hi) midpoint[keys[j++].slot] = next;
    ++next;
    i = j;
  }
  out.triangles.reserve(12 * nt);
  for (size_t t = 0; t < nt; ++t) {
    const int32_t a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
    const int32_t ab = midpoint[3 * t], bc = midpoint[3 * t + 1], ca = midpoint[3 * t + 2];
    const int32_t tris[12] = {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca};
    out.triangles.insert(out.triangles.end(), tris, tris + 12);
  }
  return out;
}

}  // namespace toricut

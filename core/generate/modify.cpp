// Mesh modifiers for the tests and the gallery: Gaussian vertex noise (G10 of
// algorithm.md §8, paper Fig. 13b) and uniform 1->4 subdivision.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "generate/generate.h"
#include "generate/mesh_builder.h"

namespace toricut {

Mesh addNoise(const Mesh& mesh, double sigma, uint32_t seed) {
  Mesh out = mesh;
  double total = 0;
  size_t count = 0;
  for (size_t t = 0; t < mesh.numTriangles(); ++t)
    for (int i = 0; i < 3; ++i) {
      total += norm(mesh.position(mesh.corner(t, i)) - mesh.position(mesh.corner(t, (i + 1) % 3)));
      ++count;
    }
  if (count == 0 || sigma == 0) return out;
  const double deviation = sigma * total / count;
  // std::mt19937's output sequence is fixed by the standard, but
  // std::normal_distribution is not (libstdc++ and emscripten's libc++ differ),
  // so the Gaussian is made here with Box-Muller from raw 32-bit draws.
  std::mt19937 rng(seed);
  auto uniform = [&rng]() { return (static_cast<double>(rng()) + 0.5) / 4294967296.0; };  // in (0,1)
  for (size_t k = 0; k < out.positions.size(); k += 2) {
    const double radius = std::sqrt(-2.0 * std::log(uniform()));
    const double angle = 2.0 * generate_detail::kPi * uniform();
    out.positions[k] += deviation * radius * std::cos(angle);
    if (k + 1 < out.positions.size()) out.positions[k + 1] += deviation * radius * std::sin(angle);
  }
  return out;
}

Mesh subdivide(const Mesh& mesh) {
  Mesh out;
  out.positions = mesh.positions;
  const size_t nt = mesh.numTriangles();
  // One midpoint per undirected edge: sort the 3F halfedge keys, number unique edges.
  struct Key { int32_t lo, hi; size_t slot; };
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
  std::vector<int32_t> midpoint(3 * nt, -1);
  int32_t next = static_cast<int32_t>(mesh.numVertices());
  for (size_t i = 0; i < keys.size();) {
    size_t j = i;
    const Vec3 p = 0.5 * (mesh.position(keys[i].lo) + mesh.position(keys[i].hi));
    out.positions.insert(out.positions.end(), p.begin(), p.end());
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

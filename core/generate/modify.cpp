// Mesh modifier for the tests and the gallery: Gaussian vertex noise (G10 of
// docs/algorithm.md §8, paper Fig. 13b). 1->4 subdivision is mesh/subdivide.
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

}  // namespace toricut

// G1 of docs/algorithm.md §8: the parametric torus, each parameter quad split by
// a diagonal.
#include <algorithm>

#include "generate/generate.h"
#include "generate/mesh_builder.h"

namespace toricut {

Mesh makeTorus(double R, double r, int nu, int nv) {
  using namespace generate_detail;
  MeshBuilder b;
  // Fewer than 3 segments either way would not be a simplicial surface.
  appendTorus(b, R, r, std::max(nu, 3), std::max(nv, 3), [](const Vec3& p) { return p; });
  return b.finish();
}

}  // namespace toricut

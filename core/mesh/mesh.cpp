#include "mesh/mesh.h"

#include <cmath>

namespace toricut {

Vec3 normalized(const Vec3& a) {
  const double n = norm(a);
  return n > 0 ? (1.0 / n) * a : Vec3{0, 0, 0};
}

}  // namespace toricut

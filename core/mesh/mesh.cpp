#include "mesh/mesh.h"

#include <algorithm>
#include <cmath>

namespace toricut {

Vec3 normalized(const Vec3& a) {
  const double n = norm(a);
  return n > 0 ? (1.0 / n) * a : Vec3{0, 0, 0};
}

double leastAngleSine(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double twiceArea = norm(cross(b - a, c - a));
  const double ab = norm(b - a), bc = norm(c - b), ca = norm(a - c);
  const double longest = std::max({ab, bc, ca});
  const double second = std::max(std::min(ab, bc), std::max(std::min(ab, ca), std::min(bc, ca)));
  return longest > 0 ? twiceArea / (longest * second) : 0.0;
}

}  // namespace toricut

// G6 of docs/algorithm.md §8: a tube around the trefoil knot
// c(t) = (sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t). The cross-section
// frame is parallel-transported along the samples; transport around a closed
// curve returns rotated by a holonomy angle, which is spread linearly over the
// samples so that the last ring meets the first without a twist seam.
#include <algorithm>
#include <cmath>
#include <vector>

#include "generate/generate.h"
#include "generate/mesh_builder.h"

namespace toricut {

Mesh makeTrefoil(int samples, int nv, double tube) {
  using generate_detail::kPi;
  using generate_detail::MeshBuilder;
  samples = std::max(samples, 24);  // fewer samples let the tube cut through itself
  nv = std::max(nv, 3);
  const double kTwoPi = 2.0 * kPi;
  std::vector<Vec3> center(samples), tangent(samples), normal(samples);
  for (int i = 0; i < samples; ++i) {
    const double t = kTwoPi * i / samples;
    center[i] = {std::sin(t) + 2 * std::sin(2 * t), std::cos(t) - 2 * std::cos(2 * t), -std::sin(3 * t)};
    tangent[i] =
        normalized({std::cos(t) + 4 * std::cos(2 * t), -std::sin(t) + 4 * std::sin(2 * t), -3 * std::cos(3 * t)});
  }
  // Initial normal: the coordinate axis least aligned with the tangent, made orthogonal.
  const Vec3& t0 = tangent[0];
  int axis = 0;
  for (int c = 1; c < 3; ++c)
    if (std::fabs(t0[c]) < std::fabs(t0[axis])) axis = c;
  Vec3 e{0, 0, 0};
  e[axis] = 1;
  normal[0] = normalized(e - dot(e, t0) * t0);
  // Discrete parallel transport: project the previous normal onto the next normal plane.
  auto transport = [](const Vec3& n, const Vec3& t) { return normalized(n - dot(n, t) * t); };
  for (int i = 1; i < samples; ++i) normal[i] = transport(normal[i - 1], tangent[i]);
  const Vec3 back = transport(normal[samples - 1], t0);
  const double holonomy = std::atan2(dot(cross(normal[0], back), t0), dot(normal[0], back));

  MeshBuilder b;
  for (int i = 0; i < samples; ++i) {
    const Vec3 binormal = cross(tangent[i], normal[i]);
    // Undo the holonomy gradually: at i = samples the frame would be rotated by
    // exactly -holonomy, i.e. back onto frame 0.
    const double twist = -holonomy * i / samples;
    for (int j = 0; j < nv; ++j) {
      const double phi = kTwoPi * j / nv + twist;
      b.addVertex(center[i] + tube * (std::cos(phi) * normal[i] + std::sin(phi) * binormal));
    }
  }
  auto vid = [&](int i, int j) { return static_cast<int32_t>((i % samples) * nv + (j % nv)); };
  // phi turns right-handed about the tangent, so (i,j),(i,j+1),(i+1,j+1),(i+1,j) faces outward.
  for (int i = 0; i < samples; ++i)
    for (int j = 0; j < nv; ++j) b.addQuad(vid(i, j), vid(i, j + 1), vid(i + 1, j + 1), vid(i + 1, j));
  return b.finish();
}

}  // namespace toricut

// G3/G7/G8/G12 of docs/algorithm.md §8: tori joined by bridge tubes. On each
// body a small rectangle of parameter quads is removed where the bridge
// attaches, and a tube of rings stitches the two hole loops (equal vertex
// counts, matched by the rotation of minimum total distance). Every genus adds
// up: a chain of k tori has genus k, two bridged tori genus 2.
#include <algorithm>
#include <cmath>
#include <vector>

#include "generate/generate.h"
#include "generate/mesh_builder.h"

namespace toricut {
namespace {

using namespace generate_detail;

int evenAtLeast(int n, int lo) {
  n = std::max(n, lo);
  return n + (n % 2);
}

Vec3 lerp(const Vec3& a, const Vec3& b, double t) { return a + t * (b - a); }

// Parameter resolution shared by the chain and the dumbbell.
struct TubeLayout {
  int nu, nv, wu, wv;
};
TubeLayout layoutFor(int resolution) {
  TubeLayout l;
  l.nu = evenAtLeast(resolution, 12);
  l.nv = evenAtLeast(l.nu / 2, 8);
  // The hole is ~2 u-cells by ~4 v-cells: about square for R = 2, r = 0.6.
  const int q = std::max(1, static_cast<int>(std::lround(l.nu / 32.0)));
  l.wu = 2 * q;
  l.wv = std::min(4 * q, l.nv / 2);
  return l;
}

constexpr double kR = 2.0, kRadius = 0.6;

}  // namespace

Mesh makeTorusChain(int k, int resolution) {
  k = std::max(k, 1);
  const TubeLayout l = layoutFor(resolution);
  const double gap = 0.8;  // surface gap bridged by each tube
  const double pitch = 2 * (kR + kRadius) + gap;
  MeshBuilder b;
  std::vector<TorusGrid> tori;
  for (int i = 0; i < k; ++i) {
    const double cx = (i - 0.5 * (k - 1)) * pitch;  // centred: the chain is symmetric about x = 0
    tori.push_back(appendTorus(b, kR, kRadius, l.nu, l.nv, [cx](const Vec3& p) {
      return Vec3{p[0] + cx, p[1], p[2]};
    }));
  }
  const double du = 2 * kPi * (kR + kRadius) / l.nu;
  const int segments = std::max(2, static_cast<int>(std::lround(gap / du)));
  for (int i = 0; i + 1 < k; ++i) {
    // +x side of torus i (around u = 0, v = 0) to the -x side of torus i+1 (u = pi, v = 0).
    const std::vector<int32_t> a = removePatch(b, tori[i], -l.wu / 2, -l.wv / 2, l.wu, l.wv);
    const std::vector<int32_t> c = removePatch(b, tori[i + 1], l.nu / 2 - l.wu / 2, -l.wv / 2, l.wu, l.wv);
    const std::vector<int32_t> m = matchLoop(b, a, c);
    addTube(b, a, m, segments,
            [&](int s, int kk) { return lerp(b.points[a[kk]], b.points[m[kk]], static_cast<double>(s) / segments); });
  }
  return b.finish();
}

Mesh makeDumbbell(int resolution) {
  const TubeLayout l = layoutFor(resolution);
  const double length = 8.0;  // long bridge: the symmetric cut belongs in its middle
  const double cx = kR + kRadius + 0.5 * length;
  MeshBuilder b;
  auto shift = [cx](const Vec3& p) { return Vec3{p[0] - cx, p[1], p[2]}; };
  // The right torus is the exact mirror image of the left one (x -> -x), so the
  // mesh is bit-exactly symmetric about x = 0.
  const TorusGrid left = appendTorus(b, kR, kRadius, l.nu, l.nv, shift);
  const TorusGrid right = appendTorus(b, kR, kRadius, l.nu, l.nv, shift, /*mirrorX=*/true);
  const std::vector<int32_t> a = removePatch(b, left, -l.wu / 2, -l.wv / 2, l.wu, l.wv);
  const std::vector<int32_t> c = removePatch(b, right, -l.wu / 2, -l.wv / 2, l.wu, l.wv);
  const std::vector<int32_t> m = matchLoop(b, a, c);
  const double du = 2 * kPi * (kR + kRadius) / l.nu;
  const int segments = 2 * std::max(2, static_cast<int>(std::lround(0.5 * length / du)));  // even: a ring at x = 0
  addTube(b, a, m, segments, [&](int s, int k) {
    // x scaled by the integer ratio (n - 2s)/n keeps ring s and ring n-s exact mirrors.
    const Vec3& p = b.points[a[k]];
    return Vec3{p[0] * (segments - 2 * s) / segments, p[1], p[2]};
  });
  return b.finish();
}

Mesh makeLinkedRings(int resolution) {
  const int nu = evenAtLeast(resolution, 12);
  const int nv = evenAtLeast(nu / 2, 8);
  const int q = std::max(1, static_cast<int>(std::lround(nu / 40.0)));
  const int wu = 2 * q, wv = std::min(4 * q, nv / 2);
  const double R = 2.0, r = 0.5;
  MeshBuilder b;
  // Ring A in the xy plane at the origin; ring B in the xz plane centred at
  // (2,0,0) (rotation about x by +90 degrees: (x,y,z) -> (x,-z,y)). The core
  // circles are Hopf-linked at constant distance 2 (surface gap 1.0 all along),
  // so the bridge goes where it is straightest: from A's inner equator at
  // (-1.5,0,0) to B's outer equator at (-0.5,0,0), along +x in the plane y = 0.
  const TorusGrid ringA = appendTorus(b, R, r, nu, nv, [](const Vec3& p) { return p; });
  const TorusGrid ringB = appendTorus(b, R, r, nu, nv, [](const Vec3& p) { return Vec3{p[0] + 2.0, -p[2], p[1]}; });
  const std::vector<int32_t> a = removePatch(b, ringA, nu / 2 - wu / 2, nv / 2 - wv / 2, wu, wv);
  const std::vector<int32_t> c = removePatch(b, ringB, nu / 2 - wu / 2, -wv / 2, wu, wv);
  const std::vector<int32_t> m = matchLoop(b, a, c);
  const double edge = 2 * kPi * R / nu;
  const int segments = std::max(2, static_cast<int>(std::lround(1.0 / edge)));
  addTube(b, a, m, segments,
          [&](int s, int k) { return lerp(b.points[a[k]], b.points[m[k]], static_cast<double>(s) / segments); });
  return b.finish();
}

}  // namespace toricut

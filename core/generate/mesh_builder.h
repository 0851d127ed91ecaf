// Assembly helpers shared by the procedural generators (internal to
// core/generate): an indexed-mesh builder with face removal and vertex
// compaction, the torus parameter grid, and the tube that bridges two hole
// loops (docs/algorithm.md §8, G7: "connected sum / bridge").
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "mesh/mesh.h"

namespace toricut {
namespace generate_detail {

// Not M_PI: that is a POSIX extension, absent under strict -std=c++17 (emscripten).
constexpr double kPi = 3.14159265358979323846;

struct MeshBuilder {
  std::vector<Vec3> points;
  std::vector<std::array<int32_t, 3>> faces;
  std::vector<char> removed;  // per face: dropped by finish()

  int32_t addVertex(const Vec3& p);
  void addTriangle(int32_t a, int32_t b, int32_t c);
  // Quad a,b,c,d (counter-clockwise seen from outside) as triangles abc, acd.
  void addQuad(int32_t a, int32_t b, int32_t c, int32_t d);
  // Drops removed faces and vertices no face uses; keeps the order of the rest.
  Mesh finish() const;
};

// A torus-like parameter grid appended to a builder: vertex (i, j) is
// base + (i mod nu) * nv + (j mod nv); quad (i, j) is the two triangles
// firstFace + 2 * ((i mod nu) * nv + (j mod nv)) + {0, 1}, counter-clockwise
// around (i,j) -> (i+1,j) -> (i+1,j+1) -> (i,j+1).
struct TorusGrid {
  int32_t base = 0;
  int32_t firstFace = 0;
  int nu = 0, nv = 0;
  bool mirrored = false;  // built with x -> -x (faces reversed to stay outward)
  int32_t vertex(int i, int j) const;
  int32_t quadFace(int i, int j) const;
};

// Appends a torus around the z axis through `center`, with vertex (i, j) at
// u = 2 pi i / nu, v = 2 pi j / nv; `place` maps each local point (torus at the
// origin) to its final position and must preserve orientation. With mirrorX
// the placed point's x is negated afterwards and the faces are reversed, so
// the result is the exact mirror image and still outward oriented.
TorusGrid appendTorus(MeshBuilder& b, double R, double r, int nu, int nv, const std::function<Vec3(const Vec3&)>& place,
                      bool mirrorX = false);

// Removes the wu x wv quads with lower corner (i0, j0) and returns the patch's
// boundary loop in the patch's own counter-clockwise order (seen from outside):
// the tube that replaces the patch must traverse these edges the same way.
std::vector<int32_t> removePatch(MeshBuilder& b, const TorusGrid& g, int i0, int j0, int wu, int wv);

// Joins loop a (counter-clockwise patch order on body A, from removePatch) to
// loop m (body B's patch loop *reversed*, rotated so m[k] faces a[k]: see
// matchLoop) with `segments` rings of quads; ring s (0 < s < segments) has its
// vertex k at ringPoint(s, k). Each tube quad then traverses the loop edges the
// way the removed patch did, so the result is consistently oriented. Seen along
// the tube the two patches turn opposite ways, hence the reversal.
void addTube(MeshBuilder& mb, const std::vector<int32_t>& a, const std::vector<int32_t>& m, int segments,
             const std::function<Vec3(int s, int k)>& ringPoint);

// Reverses b and picks the rotation that minimises the summed squared distance
// to a (the matching of G7); the result is addTube's m.
std::vector<int32_t> matchLoop(const MeshBuilder& mb, const std::vector<int32_t>& a, const std::vector<int32_t>& b);

}  // namespace generate_detail
}  // namespace toricut

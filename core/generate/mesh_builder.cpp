#include "generate/mesh_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace toricut {
namespace generate_detail {

int32_t MeshBuilder::addVertex(const Vec3& p) {
  points.push_back(p);
  return static_cast<int32_t>(points.size() - 1);
}

void MeshBuilder::addTriangle(int32_t a, int32_t b, int32_t c) {
  faces.push_back({a, b, c});
  removed.push_back(0);
}

void MeshBuilder::addQuad(int32_t a, int32_t b, int32_t c, int32_t d) {
  addTriangle(a, b, c);
  addTriangle(a, c, d);
}

Mesh MeshBuilder::finish() const {
  std::vector<int32_t> newIndex(points.size(), -1);
  Mesh m;
  for (size_t f = 0; f < faces.size(); ++f) {
    if (removed[f]) continue;
    for (int32_t v : faces[f]) {
      if (newIndex[v] < 0) newIndex[v] = 0;  // mark used; numbered below in vertex order
    }
  }
  int32_t next = 0;
  for (size_t v = 0; v < points.size(); ++v) {
    if (newIndex[v] < 0) continue;
    newIndex[v] = next++;
    m.positions.insert(m.positions.end(), points[v].begin(), points[v].end());
  }
  for (size_t f = 0; f < faces.size(); ++f) {
    if (removed[f]) continue;
    for (int32_t v : faces[f]) m.triangles.push_back(newIndex[v]);
  }
  return m;
}

static int wrap(int i, int n) { return ((i % n) + n) % n; }

int32_t TorusGrid::vertex(int i, int j) const { return base + wrap(i, nu) * nv + wrap(j, nv); }
int32_t TorusGrid::quadFace(int i, int j) const { return firstFace + 2 * (wrap(i, nu) * nv + wrap(j, nv)); }

TorusGrid appendTorus(MeshBuilder& b, double R, double r, int nu, int nv, const std::function<Vec3(const Vec3&)>& place,
                      bool mirrorX) {
  TorusGrid g;
  g.base = static_cast<int32_t>(b.points.size());
  g.firstFace = static_cast<int32_t>(b.faces.size());
  g.nu = nu;
  g.nv = nv;
  g.mirrored = mirrorX;
  const double kTwoPi = 2.0 * kPi;
  for (int i = 0; i < nu; ++i) {
    const double u = kTwoPi * i / nu;
    for (int j = 0; j < nv; ++j) {
      const double v = kTwoPi * j / nv;
      const double rho = R + r * std::cos(v);
      Vec3 p = place({rho * std::cos(u), rho * std::sin(u), r * std::sin(v)});
      if (mirrorX) p[0] = -p[0];
      b.addVertex(p);
    }
  }
  // d/du x d/dv points outward (at u = v = 0: +y x +z = +x), so (i,j),(i+1,j),(i+1,j+1) is ccw.
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const int32_t a = g.vertex(i, j), b1 = g.vertex(i + 1, j), c = g.vertex(i + 1, j + 1), d = g.vertex(i, j + 1);
      if (mirrorX) b.addQuad(a, d, c, b1);
      else b.addQuad(a, b1, c, d);
    }
  return g;
}

std::vector<int32_t> removePatch(MeshBuilder& b, const TorusGrid& g, int i0, int j0, int wu, int wv) {
  for (int i = i0; i < i0 + wu; ++i)
    for (int j = j0; j < j0 + wv; ++j) {
      const int32_t f = g.quadFace(i, j);
      b.removed[f] = 1;
      b.removed[f + 1] = 1;
    }
  std::vector<int32_t> loop;
  for (int i = i0; i < i0 + wu; ++i) loop.push_back(g.vertex(i, j0));
  for (int j = j0; j < j0 + wv; ++j) loop.push_back(g.vertex(i0 + wu, j));
  for (int i = i0 + wu; i > i0; --i) loop.push_back(g.vertex(i, j0 + wv));
  for (int j = j0 + wv; j > j0; --j) loop.push_back(g.vertex(i0, j));
  if (g.mirrored) std::reverse(loop.begin(), loop.end());  // the mirror turns the other way
  return loop;
}

std::vector<int32_t> matchLoop(const MeshBuilder& mb, const std::vector<int32_t>& a, const std::vector<int32_t>& b) {
  const size_t n = a.size();
  std::vector<int32_t> rev(b.rbegin(), b.rend());
  size_t best = 0;
  double bestCost = std::numeric_limits<double>::infinity();
  for (size_t off = 0; off < n; ++off) {
    double cost = 0;
    for (size_t k = 0; k < n; ++k) {
      const Vec3 d = mb.points[a[k]] - mb.points[rev[(k + off) % n]];
      cost += dot(d, d);
    }
    if (cost < bestCost) {  // strict: ties keep the smallest offset (deterministic)
      bestCost = cost;
      best = off;
    }
  }
  std::vector<int32_t> m(n);
  for (size_t k = 0; k < n; ++k) m[k] = rev[(k + best) % n];
  return m;
}

void addTube(MeshBuilder& mb, const std::vector<int32_t>& a, const std::vector<int32_t>& m, int segments,
             const std::function<Vec3(int s, int k)>& ringPoint) {
  const int n = static_cast<int>(a.size());
  std::vector<std::vector<int32_t>> rings;
  rings.push_back(a);
  for (int s = 1; s < segments; ++s) {
    std::vector<int32_t> ring(n);
    for (int k = 0; k < n; ++k) ring[k] = mb.addVertex(ringPoint(s, k));
    rings.push_back(ring);
  }
  rings.push_back(m);
  for (int s = 0; s < segments; ++s)
    for (int k = 0; k < n; ++k) {
      const int k1 = (k + 1) % n;
      mb.addQuad(rings[s][k], rings[s][k1], rings[s + 1][k1], rings[s + 1][k]);
    }
}

}  // namespace generate_detail
}  // namespace toricut

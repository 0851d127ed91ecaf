// Per-vertex principal curvatures and directions.
//
// This work is based on:
//   S. Rusinkiewicz, "Estimating curvatures and their derivatives on triangle
//   meshes", 3DPVT 2004 (per-face second fundamental form by least squares on
//   the normal differences along the three edges, rotated into vertex frames
//   and accumulated with Voronoi / mixed-area weights); docs/algorithm.md
//   §2.1-2.2.
//   M. Meyer et al., "Discrete differential-geometry operators for triangulated
//   2-manifolds", 2003 (mixed Voronoi corner areas).
//
// Steps: 1. face normals and angle-weighted vertex normals; 2. a tangent frame
// per vertex; 3. per-face II by least squares; 4. rotate each face tensor into
// the frames of its corners and accumulate with the corner areas; 5. optional
// ring smoothing of the tensors (again rotating neighbour frames); 6. closed-form
// 2x2 eigen-decomposition.
#include "curvature/curvature.h"
#include "mesh/portable_math.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>

namespace toricut {
namespace {

// A symmetric 2x2 tensor [[ku, kuv], [kuv, kv]] in the frame (u, v).
struct Tensor2 {
  double ku = 0, kuv = 0, kv = 0;
};

// Rotates the frame (u, v) (normal u x v) about the axis perpendicular to both
// normals so that its normal becomes `newNormal` (the minimal rotation; trimesh2's
// rot_coord_sys). Opposite normals flip the frame.
void rotateFrame(Vec3& u, Vec3& v, const Vec3& newNormal) {
  const Vec3 oldNormal = cross(u, v);
  const double ndot = dot(oldNormal, newNormal);
  if (ndot <= -1.0 + 1e-12) {
    u = -1.0 * u;
    v = -1.0 * v;
    return;
  }
  const Vec3 perpOld = newNormal - ndot * oldNormal;
  const Vec3 dperp = (1.0 / (1.0 + ndot)) * (oldNormal + newNormal);
  u = u - dot(u, perpOld) * dperp;
  v = v - dot(v, perpOld) * dperp;
}

// Re-expresses a tensor given in frame (oldU, oldV) in the coplanar frame (newU, newV): R II R^T.
Tensor2 projectTensor(const Vec3& oldU, const Vec3& oldV, const Tensor2& t, const Vec3& newU, const Vec3& newV) {
  const double u1 = dot(newU, oldU), v1 = dot(newU, oldV);
  const double u2 = dot(newV, oldU), v2 = dot(newV, oldV);
  Tensor2 r;
  r.ku = t.ku * u1 * u1 + t.kuv * (2.0 * u1 * v1) + t.kv * v1 * v1;
  r.kuv = t.ku * u1 * u2 + t.kuv * (u1 * v2 + u2 * v1) + t.kv * v1 * v2;
  r.kv = t.ku * u2 * u2 + t.kuv * (2.0 * u2 * v2) + t.kv * v2 * v2;
  return r;
}

// Any unit vector perpendicular to n (n unit or zero).
Vec3 anyPerpendicular(const Vec3& n) {
  const Vec3 axis = std::fabs(n[0]) < 0.6 ? Vec3{1, 0, 0} : std::fabs(n[1]) < 0.6 ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
  Vec3 u = normalized(cross(n, axis));
  if (norm(u) == 0) u = {1, 0, 0};
  return u;
}

bool finite3(const Vec3& a) { return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]); }

// Step 1's output: per face its unit normal, whether it is usable (not a
// needle or zero-area face) and its mixed corner areas; the mean edge length.
struct FaceGeometry {
  std::vector<Vec3> normal;
  std::vector<char> usable;
  std::vector<std::array<double, 3>> cornerArea;
  double meanEdge = 1.0;
};

// Mixed Voronoi areas (Meyer et al.) of a face with squared edge lengths l2
// (edge i opposite corner i): Voronoi for non-obtuse faces, else half the area
// to the obtuse corner and a quarter to the others.
std::array<double, 3> mixedCornerAreas(const Vec3 e[3], const double l2[3], double area) {
  const double ew[3] = {l2[0] * (l2[1] + l2[2] - l2[0]), l2[1] * (l2[2] + l2[0] - l2[1]),
                        l2[2] * (l2[0] + l2[1] - l2[2])};
  std::array<double, 3> ca = {0, 0, 0};
  if (ew[0] <= 0) {
    ca[1] = -0.25 * l2[2] * area / dot(e[0], e[2]);
    ca[2] = -0.25 * l2[1] * area / dot(e[0], e[1]);
    ca[0] = area - ca[1] - ca[2];
  } else if (ew[1] <= 0) {
    ca[2] = -0.25 * l2[0] * area / dot(e[1], e[0]);
    ca[0] = -0.25 * l2[2] * area / dot(e[1], e[2]);
    ca[1] = area - ca[2] - ca[0];
  } else if (ew[2] <= 0) {
    ca[0] = -0.25 * l2[1] * area / dot(e[2], e[1]);
    ca[1] = -0.25 * l2[0] * area / dot(e[2], e[0]);
    ca[2] = area - ca[0] - ca[1];
  } else {
    const double s = 0.5 * area / (ew[0] + ew[1] + ew[2]);
    ca[0] = s * (ew[1] + ew[2]);
    ca[1] = s * (ew[2] + ew[0]);
    ca[2] = s * (ew[0] + ew[1]);
  }
  for (double& x : ca)
    if (!std::isfinite(x) || x < 0) x = area / 3.0;
  return ca;
}

// 1. Face normals, angles, mixed corner areas; the angle-weighted vertex
// normals (pseudo-normals, docs/algorithm.md §2.1) summed into `vertexNormal`.
// A face whose cross product is tiny relative to its squared edge lengths
// (zero-area, needle, duplicated vertex) is marked unusable: its normal is
// round-off, and its normal differences over nearly-collinear edges make the
// 3x3 normal equations singular. A needle has an angle near pi but a normal
// made of round-off, so unusable faces are left out of the vertex normals too.
FaceGeometry faceGeometry(const Mesh& mesh, std::vector<Vec3>& vertexNormal) {
  const size_t nf = mesh.numTriangles();
  FaceGeometry g;
  g.normal.assign(nf, Vec3{0, 0, 0});
  g.usable.assign(nf, 0);
  g.cornerArea.assign(nf, {0, 0, 0});
  double edgeSum = 0;
  size_t edgeCount = 0;
  for (size_t f = 0; f < nf; ++f) {
    const int32_t a = mesh.corner(f, 0), b = mesh.corner(f, 1), c = mesh.corner(f, 2);
    const Vec3 p[3] = {mesh.position(a), mesh.position(b), mesh.position(c)};
    // e[i] is the edge opposite corner i: e0 = p2 - p1, e1 = p0 - p2, e2 = p1 - p0.
    const Vec3 e[3] = {p[2] - p[1], p[0] - p[2], p[1] - p[0]};
    const Vec3 cr = cross(e[0], e[1]);
    const double twiceArea = norm(cr);
    const double l2[3] = {dot(e[0], e[0]), dot(e[1], e[1]), dot(e[2], e[2])};
    for (double x : l2) edgeSum += std::sqrt(x), ++edgeCount;
    const double sumL2 = l2[0] + l2[1] + l2[2];
    if (!(twiceArea > 0) || !std::isfinite(twiceArea)) continue;
    g.normal[f] = (1.0 / twiceArea) * cr;
    // Shape quality 4*sqrt(3)*A / sum(l^2) is 1 for equilateral, 0 for degenerate.
    const double quality = 2.0 * std::sqrt(3.0) * twiceArea / sumL2;
    g.usable[f] = quality > 1e-6 ? 1 : 0;
    g.cornerArea[f] = mixedCornerAreas(e, l2, 0.5 * twiceArea);
    if (!g.usable[f]) continue;
    for (int i = 0; i < 3; ++i) {
      const Vec3 x = p[(i + 1) % 3] - p[i], y = p[(i + 2) % 3] - p[i];
      const double angle = portableAtan2(norm(cross(x, y)), dot(x, y));
      const int32_t v = mesh.corner(f, i);
      vertexNormal[v] = vertexNormal[v] + angle * g.normal[f];
    }
  }
  g.meanEdge = edgeCount ? edgeSum / static_cast<double>(edgeCount) : 1.0;
  return g;
}

// The summed normals made unit; vertices whose faces are all degenerate
// borrow the average normal of their face-neighbours; isolated vertices keep +z.
void finishVertexNormals(const Mesh& mesh, std::vector<Vec3>& normal) {
  const size_t nv = normal.size(), nf = mesh.numTriangles();
  std::vector<char> hasNormal(nv, 0);
  for (size_t v = 0; v < nv; ++v) {
    normal[v] = normalized(normal[v]);
    hasNormal[v] = norm(normal[v]) > 0.5;
  }
  std::vector<Vec3> borrowed(nv, Vec3{0, 0, 0});
  for (size_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const int32_t v = mesh.corner(f, i);
      if (hasNormal[v]) continue;
      for (int j = 1; j < 3; ++j) {
        const int32_t w = mesh.corner(f, (i + j) % 3);
        if (hasNormal[w]) borrowed[v] = borrowed[v] + normal[w];
      }
    }
  for (size_t v = 0; v < nv; ++v) {
    if (hasNormal[v]) continue;
    normal[v] = normalized(borrowed[v]);
    if (norm(normal[v]) < 0.5) normal[v] = {0, 0, 1};
  }
}

// A tangent frame (u, v) per vertex.
struct Frames {
  std::vector<Vec3> u, v;
};

// 2. Vertex frames: first incident edge projected to the tangent plane.
Frames vertexFrames(const Mesh& mesh, const std::vector<Vec3>& normal) {
  const size_t nv = normal.size(), nf = mesh.numTriangles();
  Frames fr;
  fr.u.resize(nv);
  fr.v.resize(nv);
  std::vector<char> frameSet(nv, 0);
  for (size_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const int32_t v = mesh.corner(f, i);
      if (frameSet[v]) continue;
      const Vec3 e = mesh.position(mesh.corner(f, (i + 1) % 3)) - mesh.position(v);
      const Vec3& n = normal[v];
      const Vec3 u = normalized(e - dot(e, n) * n);
      if (norm(u) < 0.5 || !finite3(u)) continue;
      fr.u[v] = u;
      frameSet[v] = 1;
    }
  for (size_t v = 0; v < nv; ++v) {
    if (!frameSet[v]) fr.u[v] = anyPerpendicular(normal[v]);
    fr.v[v] = normalized(cross(normal[v], fr.u[v]));
  }
  return fr;
}

// 3.-4. Per-face second fundamental form by least squares on the normal
// differences along its edges, rotated into the frames of its corners and
// accumulated with the corner areas, then divided by them (`weight`: per
// vertex, the corner areas summed).
std::vector<Tensor2> vertexTensors(const Mesh& mesh, const FaceGeometry& g, const std::vector<Vec3>& normal,
                                   const Frames& fr, std::vector<double>& weight) {
  const size_t nv = normal.size(), nf = mesh.numTriangles();
  std::vector<Tensor2> tensor(nv);
  weight.assign(nv, 0.0);
  for (size_t f = 0; f < nf; ++f) {
    if (!g.usable[f]) continue;
    const int32_t vi[3] = {mesh.corner(f, 0), mesh.corner(f, 1), mesh.corner(f, 2)};
    const Vec3 p[3] = {mesh.position(vi[0]), mesh.position(vi[1]), mesh.position(vi[2])};
    const Vec3 e[3] = {p[2] - p[1], p[0] - p[2], p[1] - p[0]};
    const Vec3& nf3 = g.normal[f];
    const Vec3 t = normalized(e[0]);
    const Vec3 b = normalized(cross(nf3, t));
    // Least squares for [E F G]: edge i runs from corner (i+1) to corner (i+2).
    Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
    Eigen::Vector3d atb = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) {
      const Vec3 dn = normal[vi[(i + 2) % 3]] - normal[vi[(i + 1) % 3]];
      const double et = dot(e[i], t), eb = dot(e[i], b);
      const double nt = dot(dn, t), nb = dot(dn, b);
      // Rows [et, eb, 0] -> nt and [0, et, eb] -> nb.
      ata(0, 0) += et * et;
      ata(0, 1) += et * eb;
      ata(1, 1) += eb * eb + et * et;
      ata(1, 2) += et * eb;
      ata(2, 2) += eb * eb;
      atb(0) += et * nt;
      atb(1) += eb * nt + et * nb;
      atb(2) += eb * nb;
    }
    ata(1, 0) = ata(0, 1);
    ata(2, 1) = ata(1, 2);
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
    if (ldlt.info() != Eigen::Success) continue;
    const Eigen::Vector3d sol = ldlt.solve(atb);
    if (!sol.allFinite()) continue;
    const Tensor2 faceTensor{sol(0), sol(1), sol(2)};
    for (int i = 0; i < 3; ++i) {
      const int32_t v = vi[i];
      Vec3 u = fr.u[v], w = fr.v[v];
      rotateFrame(u, w, nf3);
      const Tensor2 r = projectTensor(t, b, faceTensor, u, w);
      const double a = g.cornerArea[f][i];
      tensor[v].ku += a * r.ku;
      tensor[v].kuv += a * r.kuv;
      tensor[v].kv += a * r.kv;
      weight[v] += a;
    }
  }
  for (size_t v = 0; v < nv; ++v)
    if (weight[v] > 0) {
      tensor[v].ku /= weight[v];
      tensor[v].kuv /= weight[v];
      tensor[v].kv /= weight[v];
    }
  return tensor;
}

// 5. Ring smoothing: each pass averages a vertex's tensor with its edge
// neighbours' (area weighted), the neighbour's frame first rotated so that its
// normal matches this vertex's normal.
void smoothTensors(const Mesh& mesh, const Halfedges& he, const std::vector<Vec3>& normal, const Frames& fr,
                   const std::vector<double>& vertexArea, int rings, std::vector<Tensor2>& tensor) {
  const size_t nv = normal.size();
  for (int ring = 0; ring < rings; ++ring) {
    std::vector<Tensor2> acc(nv);
    std::vector<double> accW(nv, 0.0);
    for (size_t v = 0; v < nv; ++v) {
      acc[v] = {vertexArea[v] * tensor[v].ku, vertexArea[v] * tensor[v].kuv, vertexArea[v] * tensor[v].kv};
      accW[v] = vertexArea[v];
    }
    auto addFrom = [&](int32_t to, int32_t from) {
      if (vertexArea[from] <= 0) return;
      Vec3 u = fr.u[from], w = fr.v[from];
      rotateFrame(u, w, normal[to]);
      const Tensor2 r = projectTensor(u, w, tensor[from], fr.u[to], fr.v[to]);
      acc[to].ku += vertexArea[from] * r.ku;
      acc[to].kuv += vertexArea[from] * r.kuv;
      acc[to].kv += vertexArea[from] * r.kv;
      accW[to] += vertexArea[from];
    };
    for (int32_t e = 0; e < he.numEdges(); ++e) {
      const int32_t a = edgeTail(mesh, he, e), b = edgeHead(mesh, he, e);
      addFrom(a, b);
      addFrom(b, a);
    }
    for (size_t v = 0; v < nv; ++v)
      if (accW[v] > 0) tensor[v] = {acc[v].ku / accW[v], acc[v].kuv / accW[v], acc[v].kv / accW[v]};
  }
}

// 6. Eigen-decomposition of [[ku, kuv], [kuv, kv]] in closed form. The
// confidence denominator gets a floor of 1e-6 / mean edge so that round-off
// curvatures on flat regions do not read as confident directions.
void principalCurvatures(const std::vector<Tensor2>& tensor, const std::vector<double>& weight, const Frames& fr,
                         double meanEdge, Curvature& out) {
  const double kFloor = 1e-6 / meanEdge;
  for (size_t v = 0; v < tensor.size(); ++v) {
    const Tensor2& k = tensor[v];
    if (weight[v] <= 0 || !std::isfinite(k.ku) || !std::isfinite(k.kuv) || !std::isfinite(k.kv)) {
      out.dMin[v] = fr.u[v];
      out.dMax[v] = fr.v[v];
      continue;
    }
    const double mean = 0.5 * (k.ku + k.kv);
    const double half = 0.5 * (k.ku - k.kv);
    const double radius = std::sqrt(half * half + k.kuv * k.kuv);
    const double k1 = mean - radius, k2 = mean + radius;
    // Eigenvector of the smaller eigenvalue: angle phi with tan(2 phi) = 2 kuv / (ku - kv)
    // gives the larger one; the smaller one is perpendicular.
    // cos/sin of phi by the half-angle formulas (sqrt only: identical on every platform).
    const double cos2 = radius > 0 ? half / radius : 1.0;
    const double c = std::sqrt(std::max(0.0, 0.5 * (1 + cos2)));
    const double s = (k.kuv < 0 ? -1.0 : 1.0) * std::sqrt(std::max(0.0, 0.5 * (1 - cos2)));
    const Vec3 dLarge = normalized(c * fr.u[v] + s * fr.v[v]);
    const Vec3 dSmall = normalized(cross(out.normal[v], dLarge));
    out.kMin[v] = k1;
    out.kMax[v] = k2;
    out.dMax[v] = dLarge;
    out.dMin[v] = dSmall;
    out.confidence[v] = std::min(1.0, (k2 - k1) / (std::fabs(k1) + std::fabs(k2) + kFloor));
  }
}

}  // namespace

Curvature computeCurvature(const Mesh& mesh, const Halfedges& he, int smoothRings) {
  const size_t nv = mesh.numVertices();
  Curvature out;
  out.normal.assign(nv, Vec3{0, 0, 0});
  out.kMin.assign(nv, 0.0);
  out.kMax.assign(nv, 0.0);
  out.dMin.assign(nv, Vec3{1, 0, 0});
  out.dMax.assign(nv, Vec3{0, 1, 0});
  out.confidence.assign(nv, 0.0);
  if (nv == 0) return out;
  const FaceGeometry faces = faceGeometry(mesh, out.normal);
  finishVertexNormals(mesh, out.normal);
  const Frames frames = vertexFrames(mesh, out.normal);
  std::vector<double> weight;
  std::vector<Tensor2> tensor = vertexTensors(mesh, faces, out.normal, frames, weight);
  smoothTensors(mesh, he, out.normal, frames, weight, smoothRings, tensor);
  principalCurvatures(tensor, weight, frames, faces.meanEdge, out);
  return out;
}

}  // namespace toricut

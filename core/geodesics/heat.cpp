// Geodesic distance by the heat method.
//
// This work is based on:
//   K. Crane, C. Weischedel, M. Wardetzky, "Geodesics in heat", TOG 2013
//   (heat flow (A - tL) u = delta_S, normalised negative gradient X, Poisson
//   L phi = div X); docs/algorithm.md §2.4.
//   N. Sharp, K. Crane, "A Laplacian for nonmanifold triangle meshes", SGP 2020
//   (intrinsic mollification: add one constant to every edge length so that all
//   triangles satisfy the triangle inequality by a margin, making cotangents
//   finite on zero-area and needle faces).
//
// Both operators share one sparsity pattern, so the AMD ordering is computed
// once and both matrices are factorised in that ordering (SimplicialLDLT with
// the natural ordering on the pre-permuted matrices), concurrently when the
// platform has threads.
#include "geodesics/heat.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <new>
#include <numeric>
#include <system_error>
#include <thread>

#include "mesh/disjoint_sets.h"

namespace toricut {

namespace {
using SpMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Solver = Eigen::SimplicialLDLT<SpMat, Eigen::Lower, Eigen::NaturalOrdering<int>>;
using Perm = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;
}  // namespace

struct HeatGeodesics::Impl {
  Mesh mesh;                                 // positions and triangles (copied: distance() is called later)
  std::vector<std::array<double, 3>> cotan;  // per face, cot of the angle at corner i (mollified)
  std::vector<double> faceArea;              // true (embedded) area, for gradients
  std::vector<int32_t> component;            // per vertex; -1 for vertices with no face
  int32_t numComponents = 0;
  Perm perm;  // AMD: permuted = P A P^T
  Solver heat, poisson;
};

HeatGeodesics::HeatGeodesics() = default;
HeatGeodesics::~HeatGeodesics() = default;
HeatGeodesics::HeatGeodesics(HeatGeodesics&&) noexcept = default;
HeatGeodesics& HeatGeodesics::operator=(HeatGeodesics&&) noexcept = default;

Status HeatGeodesics::build(const Mesh& mesh, const Halfedges& he, double timeScale) try {
  impl_.reset();
  if (!(timeScale > 0) || !std::isfinite(timeScale)) return fail(Code::InvalidArgument, "heat timeScale must be > 0");
  const int32_t nv = static_cast<int32_t>(mesh.numVertices());
  const size_t nf = mesh.numTriangles();
  if (nv == 0 || nf == 0) return fail(Code::NoTriangles, "heat geodesics need at least one triangle");
  auto impl = std::make_unique<Impl>();
  impl->mesh = mesh;

  // 1. Edge lengths, mean edge length h, mollification constant.
  std::vector<std::array<double, 3>> len(nf);  // len[f][i] = length of the edge opposite corner i
  double sum = 0;
  for (size_t f = 0; f < nf; ++f) {
    const Vec3 p0 = mesh.position(mesh.corner(f, 0)), p1 = mesh.position(mesh.corner(f, 1)),
               p2 = mesh.position(mesh.corner(f, 2));
    len[f] = {norm(p2 - p1), norm(p0 - p2), norm(p1 - p0)};
    sum += len[f][0] + len[f][1] + len[f][2];
  }
  const double h = sum / (3.0 * static_cast<double>(nf));
  if (!(h > 0) || !std::isfinite(h)) return fail(Code::InvalidArgument, "heat geodesics: all edges have zero length");
  const double margin = 1e-5 * h;
  double delta = 0;
  for (const auto& l : len)
    for (int i = 0; i < 3; ++i) delta = std::max(delta, margin - (l[(i + 1) % 3] + l[(i + 2) % 3] - l[i]));

  // 2. Cotangents from the mollified lengths: cot at corner i = (b^2 + c^2 - a^2) / (4 A),
  // with A from Kahan's stable Heron formula (sorted lengths), never 0 after mollification.
  impl->cotan.resize(nf);
  impl->faceArea.resize(nf);
  std::vector<double> mollifiedArea(nf);
  for (size_t f = 0; f < nf; ++f) {
    const double l[3] = {len[f][0] + delta, len[f][1] + delta, len[f][2] + delta};
    double s[3] = {l[0], l[1], l[2]};
    std::sort(s, s + 3, [](double x, double y) { return x > y; });
    const double a = s[0], b = s[1], c = s[2];
    const double q = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
    const double area = 0.25 * std::sqrt(std::max(q, 0.0));
    mollifiedArea[f] = area;
    for (int i = 0; i < 3; ++i) {
      const double li = l[i], lj = l[(i + 1) % 3], lk = l[(i + 2) % 3];
      impl->cotan[f][i] = area > 0 ? (lj * lj + lk * lk - li * li) / (4.0 * area) : 0.0;
    }
    const Vec3 p0 = mesh.position(mesh.corner(f, 0));
    impl->faceArea[f] = 0.5 * norm(cross(mesh.position(mesh.corner(f, 1)) - p0, mesh.position(mesh.corner(f, 2)) - p0));
  }

  // 3. Components (union-find over faces) and unused vertices.
  DisjointSets sets(static_cast<size_t>(nv));
  std::vector<char> used(nv, 0);
  for (size_t f = 0; f < nf; ++f) {
    const int32_t a = mesh.corner(f, 0), b = mesh.corner(f, 1), c = mesh.corner(f, 2);
    used[a] = used[b] = used[c] = 1;
    sets.unite(a, b);
    sets.unite(a, c);
  }
  impl->component.assign(nv, -1);
  std::vector<int32_t> rootId(nv, -1);
  for (int32_t v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    const int32_t r = sets.find(v);
    if (rootId[r] < 0) rootId[r] = impl->numComponents++;
    impl->component[v] = rootId[r];
  }

  // 4. Assemble -L (positive semidefinite: off-diagonals -w_ij, w_ij = (cot a + cot b)/2)
  // and the lumped (barycentric) mass, lower triangle only.
  std::vector<double> mass(nv, 0.0), diag(nv, 0.0);
  std::vector<Eigen::Triplet<double, int>> offDiag;
  offDiag.reserve(3 * nf);
  for (size_t f = 0; f < nf; ++f) {
    for (int i = 0; i < 3; ++i) {
      const int32_t a = mesh.corner(f, (i + 1) % 3), b = mesh.corner(f, (i + 2) % 3);
      if (a == b) continue;
      const double w = 0.5 * impl->cotan[f][i];
      offDiag.emplace_back(std::max(a, b), std::min(a, b), -w);
      diag[a] += w;
      diag[b] += w;
    }
    for (int i = 0; i < 3; ++i) mass[mesh.corner(f, i)] += mollifiedArea[f] / 3.0;
  }
  const double t = timeScale * h * h;
  // The Poisson operator -L + eps A is singular on constants per component;
  // eps = 1e-10 / h^2 makes eps*A about 1e-10 of the cotan diagonal, enough for
  // LDLT pivots to stay positive, small enough not to bias the distances (the
  // constant offset is removed per component in distance()). Unused vertices
  // get an identity row in both operators.
  const double eps = 1e-10 / (h * h);
  std::vector<Eigen::Triplet<double, int>> heatT, poissonT;
  heatT.reserve(offDiag.size() + nv);
  poissonT.reserve(offDiag.size() + nv);
  for (const auto& tr : offDiag) {
    heatT.emplace_back(tr.row(), tr.col(), t * tr.value());
    poissonT.emplace_back(tr.row(), tr.col(), tr.value());
  }
  std::vector<Eigen::Triplet<double, int>>().swap(offDiag);
  for (int32_t v = 0; v < nv; ++v) {
    if (!used[v]) {
      heatT.emplace_back(v, v, 1.0);
      poissonT.emplace_back(v, v, 1.0);
      continue;
    }
    heatT.emplace_back(v, v, mass[v] + t * diag[v]);
    poissonT.emplace_back(v, v, diag[v] + eps * mass[v]);
  }
  SpMat heatM(nv, nv), poissonM(nv, nv);
  heatM.setFromTriplets(heatT.begin(), heatT.end());
  std::vector<Eigen::Triplet<double, int>>().swap(heatT);
  poissonM.setFromTriplets(poissonT.begin(), poissonT.end());
  std::vector<Eigen::Triplet<double, int>>().swap(poissonT);

  // 5. One AMD ordering for both (they share the pattern), then factorise.
  {
    SpMat full = heatM.selfadjointView<Eigen::Lower>();
    Perm pinv;
    Eigen::AMDOrdering<int> amd;
    amd(full, pinv);
    impl->perm = pinv.inverse();
  }
  auto factor = [&](SpMat& m, Solver& solver) {
    SpMat permuted(nv, nv);
    permuted.selfadjointView<Eigen::Lower>() = m.selfadjointView<Eigen::Lower>().twistedBy(impl->perm);
    m = SpMat();
    solver.compute(permuted);
    return solver.info() == Eigen::Success;
  };
  // The two factorisations are independent: run the Poisson one on a second
  // thread where threads exist (halves the wall time of build()).
  enum class Outcome { Ok, Failed, NoMemory };
  Outcome poissonOutcome = Outcome::Failed;
  auto factorPoisson = [&]() noexcept {
    try {
      poissonOutcome = factor(poissonM, impl->poisson) ? Outcome::Ok : Outcome::Failed;
    } catch (const std::bad_alloc&) {
      poissonOutcome = Outcome::NoMemory;
    }
  };
  bool heatOk = false;
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
  factorPoisson();
  heatOk = factor(heatM, impl->heat);
#else
  std::thread worker;
  try {
    worker = std::thread(factorPoisson);
  } catch (const std::system_error&) {
    factorPoisson();  // no thread available: sequentially
  }
  try {
    heatOk = factor(heatM, impl->heat);
  } catch (...) {
    if (worker.joinable()) worker.join();
    throw;
  }
  if (worker.joinable()) worker.join();
#endif
  if (poissonOutcome == Outcome::NoMemory) throw std::bad_alloc();
  if (!heatOk) return fail(Code::InvalidArgument, "heat operator factorisation failed");
  if (poissonOutcome != Outcome::Ok) return fail(Code::InvalidArgument, "Poisson operator factorisation failed");
  impl_ = std::move(impl);
  return Status::success();
} catch (const std::bad_alloc&) {
  impl_.reset();
  return fail(Code::OutOfMemory, "out of memory while factorising the heat-method operators");
}

std::vector<double> HeatGeodesics::distance(const std::vector<int32_t>& sources) const {
  if (!impl_) return {};
  const Impl& im = *impl_;
  const Mesh& mesh = im.mesh;
  const int32_t nv = static_cast<int32_t>(mesh.numVertices());
  const size_t nf = mesh.numTriangles();
  std::vector<double> result(nv, 0.0);
  std::vector<char> isSource(nv, 0);
  std::vector<char> componentHasSource(im.numComponents, 0);
  for (int32_t s : sources)
    if (s >= 0 && s < nv) {
      isSource[s] = 1;
      if (im.component[s] >= 0) componentHasSource[im.component[s]] = 1;
    }

  auto solve = [&](const Solver& solver, const Eigen::VectorXd& b) -> Eigen::VectorXd {
    const Eigen::VectorXd y = solver.solve(im.perm * b);
    return im.perm.inverse() * y;
  };

  // 1. Heat flow from the source indicator.
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(nv);
  for (int32_t v = 0; v < nv; ++v)
    if (isSource[v] && im.component[v] >= 0) delta[v] = 1.0;
  const Eigen::VectorXd u = solve(im.heat, delta);

  // 2.-3. Normalised negative gradient per face and its integrated divergence.
  Eigen::VectorXd div = Eigen::VectorXd::Zero(nv);
  for (size_t f = 0; f < nf; ++f) {
    if (!(im.faceArea[f] > 0)) continue;
    const int32_t vi[3] = {mesh.corner(f, 0), mesh.corner(f, 1), mesh.corner(f, 2)};
    const Vec3 p[3] = {mesh.position(vi[0]), mesh.position(vi[1]), mesh.position(vi[2])};
    const Vec3 n = normalized(cross(p[1] - p[0], p[2] - p[0]));
    Vec3 grad{0, 0, 0};
    for (int i = 0; i < 3; ++i) grad = grad + u[vi[i]] * cross(n, p[(i + 2) % 3] - p[(i + 1) % 3]);
    // Far from the sources u is tiny (1e-200 and below): squaring it would
    // underflow, so normalise by the largest component first.
    const double big = std::max({std::fabs(grad[0]), std::fabs(grad[1]), std::fabs(grad[2])});
    if (!(big > 0) || !std::isfinite(big)) continue;
    const Vec3 x = -1.0 * normalized((1.0 / big) * grad);
    for (int i = 0; i < 3; ++i) {
      // Edges from corner i to the two others; the angle opposite each edge.
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      const Vec3 e1 = p[j] - p[i], e2 = p[k] - p[i];
      div[vi[i]] += 0.5 * (im.cotan[f][k] * dot(e1, x) + im.cotan[f][j] * dot(e2, x));
    }
  }

  // 4. Poisson: (-L + eps A) phi = -div, then per-component shift to the sources.
  const Eigen::VectorXd phi = solve(im.poisson, -div);
  std::vector<double> shift(im.numComponents, 0.0), count(im.numComponents, 0.0);
  for (int32_t v = 0; v < nv; ++v)
    if (isSource[v] && im.component[v] >= 0) shift[im.component[v]] += phi[v], count[im.component[v]] += 1;
  for (int32_t c = 0; c < im.numComponents; ++c)
    if (count[c] > 0) shift[c] /= count[c];
  double maxValue = 0;
  for (int32_t v = 0; v < nv; ++v) {
    const int32_t c = im.component[v];
    if (c < 0 || !componentHasSource[c]) continue;
    double d = isSource[v] ? 0.0 : phi[v] - shift[c];
    if (!std::isfinite(d) || d < 0) d = 0;
    result[v] = d;
    maxValue = std::max(maxValue, d);
  }
  for (int32_t v = 0; v < nv; ++v) {
    const int32_t c = im.component[v];
    if (c < 0 || !componentHasSource[c]) result[v] = maxValue;
  }
  return result;
}

}  // namespace toricut

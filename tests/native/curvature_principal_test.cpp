// Principal curvatures (Rusinkiewicz) against analytic values on a sphere and a
// torus, plus robustness on flat, degenerate and isolated input.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include "curvature/curvature.h"
#include "generate/generate.h"
#include "mesh/halfedges.h"
#include "support/shapes.h"

namespace toricut {
namespace {

constexpr double kPi = 3.14159265358979323846;

using toricut::testing::icosphere;
using toricut::testing::torus;

Curvature curvatureOf(const Mesh& m, int rings) {
  Halfedges he;
  EXPECT_TRUE(buildHalfedges(m, he).ok());
  return computeCurvature(m, he, rings);
}

bool allFinite(const Curvature& c) {
  for (size_t v = 0; v < c.kMin.size(); ++v) {
    if (!std::isfinite(c.kMin[v]) || !std::isfinite(c.kMax[v]) || !std::isfinite(c.confidence[v])) return false;
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(c.normal[v][k]) || !std::isfinite(c.dMin[v][k]) || !std::isfinite(c.dMax[v][k])) return false;
    if (std::fabs(norm(c.normal[v]) - 1) > 1e-9 || std::fabs(norm(c.dMin[v]) - 1) > 1e-9) return false;
  }
  return true;
}

TEST(Curvature, SphereIsUmbilicWithCurvatureOneOverRadius) {
  const double r = 2.0;
  const Mesh m = icosphere(r, 4);
  for (int rings : {0, 1}) {
    const Curvature c = curvatureOf(m, rings);
    ASSERT_TRUE(allFinite(c));
    double worst = 0, worstConfidence = 0;
    for (size_t v = 0; v < m.numVertices(); ++v) {
      EXPECT_LE(c.kMin[v], c.kMax[v]);
      worst = std::max({worst, std::fabs(c.kMin[v] - 1 / r), std::fabs(c.kMax[v] - 1 / r)});
      worstConfidence = std::max(worstConfidence, c.confidence[v]);
      EXPECT_GT(dot(c.normal[v], m.position(v)), 0.999 * r) << "normal not outward at " << v;
    }
    EXPECT_LT(worst, (rings == 0 ? 0.04 : 0.02) / r) << "rings " << rings;
    EXPECT_LT(worstConfidence, 0.05) << "rings " << rings;
  }
}

TEST(Curvature, TorusCurvaturesMatchAnalyticValuesWithOutwardSigns) {
  const double R = 2.0, r = 0.6;
  const int nu = 96, nv = 32;
  const Mesh m = torus(R, r, nu, nv);
  for (int rings : {0, 1}) {
    const Curvature c = curvatureOf(m, rings);
    ASSERT_TRUE(allFinite(c));
    double worstMax = 0, worstMin = 0;
    int aligned = 0;
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        const int v = i * nv + j;
        const double u = 2 * kPi * i / nu, tube = 2 * kPi * j / nv;
        // Meridian (tube) curvature 1/r; longitude normal curvature cos(v) / (R + r cos v).
        worstMax = std::max(worstMax, std::fabs(c.kMax[v] - 1 / r));
        worstMin = std::max(worstMin, std::fabs(c.kMin[v] - std::cos(tube) / (R + r * std::cos(tube))));
        const Vec3 longitude{-std::sin(u), std::cos(u), 0};
        if (std::fabs(dot(c.dMin[v], longitude)) > std::cos(10 * kPi / 180)) ++aligned;
      }
    EXPECT_LT(worstMax, 0.03 / r) << "rings " << rings;
    EXPECT_LT(worstMin, 0.02) << "rings " << rings;
    EXPECT_GE(aligned, 0.95 * nu * nv) << "rings " << rings;
    // Outer equator (j = 0) and inner equator (j = nv/2) explicitly.
    EXPECT_NEAR(c.kMin[0], 1 / (R + r), 0.01);
    EXPECT_NEAR(c.kMin[nv / 2], -1 / (R - r), 0.02);
    EXPECT_LT(c.kMin[nv / 2], 0);
    EXPECT_GT(c.confidence[nv / 2], 0.9);
  }
}

TEST(Curvature, GeneratorTorusMinDirectionFollowsTheLongitude) {
  // The project's default torus (R = 2, r = 0.6, 48 x 16): coarse, so only
  // directions and signs are checked, with the layout read from the positions.
  const double R = 2.0, r = 0.6;
  const Mesh m = makeTorus(R, r, 48, 16);
  // Values without smoothing (a 1-ring average over 22.5 degrees of tube biases
  // them on this coarse mesh), directions with the default smoothing.
  const Curvature c0 = curvatureOf(m, 0);
  const Curvature c = curvatureOf(m, 1);
  ASSERT_TRUE(allFinite(c0));
  ASSERT_TRUE(allFinite(c));
  size_t aligned = 0;
  for (size_t v = 0; v < m.numVertices(); ++v) {
    const Vec3 p = m.position(v);
    const Vec3 longitude = normalized(Vec3{-p[1], p[0], 0});
    if (std::fabs(dot(c.dMin[v], longitude)) > std::cos(10 * kPi / 180)) ++aligned;
    const double rho = std::hypot(p[0], p[1]);
    EXPECT_NEAR(c0.kMax[v], 1 / r, 0.05 / r);
    if (rho > R + 0.99 * r) {
      EXPECT_NEAR(c0.kMin[v], 1 / (R + r), 0.03);  // outer equator
    }
    if (rho < R - 0.99 * r) {
      EXPECT_NEAR(c0.kMin[v], -1 / (R - r), 0.05);  // inner equator
    }
  }
  EXPECT_GE(aligned, 0.95 * m.numVertices());
}

TEST(Curvature, FlatPlateHasZeroCurvatureAndZeroConfidence) {
  Mesh m;
  const int n = 12;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) m.positions.insert(m.positions.end(), {0.1 * x, 0.1 * y + 0.013 * x, 0.0});
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x;
      m.triangles.insert(m.triangles.end(), {a, a + 1, a + n + 2});
      m.triangles.insert(m.triangles.end(), {a, a + n + 2, a + n + 1});
    }
  const Curvature c = curvatureOf(m, 1);
  ASSERT_TRUE(allFinite(c));
  for (size_t v = 0; v < m.numVertices(); ++v) {
    EXPECT_NEAR(c.kMin[v], 0, 1e-9);
    EXPECT_NEAR(c.kMax[v], 0, 1e-9);
    EXPECT_LT(c.confidence[v], 1e-3);
    EXPECT_NEAR(c.normal[v][2], 1, 1e-12);
    EXPECT_NEAR(dot(c.dMin[v], c.normal[v]), 0, 1e-9);
  }
}

// Splits face f = (a, b, c) into (a, b, d), (b, c, d), (c, a, d) with d at `pos`:
// the mesh stays closed and manifold whatever the position.
void splitFace(Mesh& m, size_t f, const Vec3& pos) {
  const int32_t a = m.corner(f, 0), b = m.corner(f, 1), c = m.corner(f, 2);
  const int32_t d = static_cast<int32_t>(m.numVertices());
  m.positions.insert(m.positions.end(), pos.begin(), pos.end());
  m.triangles[3 * f + 2] = d;
  m.triangles.insert(m.triangles.end(), {b, c, d, c, a, d});
}

TEST(Curvature, ZeroAreaFacesNeedlesDuplicatedPositionAndIsolatedVertexStayFinite) {
  Mesh m = icosphere(1.0, 3);
  const int32_t n = static_cast<int32_t>(m.numVertices());
  splitFace(m, 0, m.position(m.corner(0, 0)));  // duplicated position: two zero-area faces
  const Vec3 mid = 0.5 * (m.position(m.corner(7, 1)) + m.position(m.corner(7, 2)));
  splitFace(m, 7, mid);  // exactly on an edge: one collinear face
  const Vec3 p0 = m.position(m.corner(30, 0)), p1 = m.position(m.corner(30, 1)), p2 = m.position(m.corner(30, 2));
  const Vec3 centroid = (1.0 / 3) * (p0 + p1 + p2);
  const Vec3 edgeMid = 0.5 * (p1 + p2);
  splitFace(m, 30, edgeMid + 1e-9 * (centroid - edgeMid));  // needles
  m.positions.insert(m.positions.end(), {5.0, 5.0, 5.0});   // isolated vertex
  const int32_t isolated = static_cast<int32_t>(m.numVertices()) - 1;
  Halfedges he;
  ASSERT_TRUE(buildHalfedges(m, he).ok());
  for (int rings : {0, 1, 2}) {
    const Curvature c = computeCurvature(m, he, rings);
    ASSERT_EQ(c.kMin.size(), m.numVertices());
    EXPECT_TRUE(allFinite(c)) << "rings " << rings;
    EXPECT_EQ(c.kMin[isolated], 0.0);
    EXPECT_EQ(c.kMax[isolated], 0.0);
    EXPECT_EQ(c.confidence[isolated], 0.0);
    for (int32_t v = n; v < isolated; ++v) EXPECT_GT(dot(c.normal[v], m.position(v)), 0.9) << v;
    // Away from the defects the sphere is still recovered.
    int good = 0;
    for (int32_t v = 0; v < n; ++v) good += std::fabs(c.kMax[v] - 1.0) < 0.1 && std::fabs(c.kMin[v] - 1.0) < 0.1;
    EXPECT_GT(good, 0.9 * n) << "rings " << rings;
  }
}

TEST(Curvature, EmptyMeshGivesEmptyResult) {
  Mesh m;
  Halfedges he;
  ASSERT_TRUE(buildHalfedges(m, he).ok());
  const Curvature c = computeCurvature(m, he, 1);
  EXPECT_TRUE(c.kMin.empty());
}

}  // namespace
}  // namespace toricut

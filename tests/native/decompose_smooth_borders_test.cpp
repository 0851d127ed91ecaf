// --smooth-borders (issue 18 item 3; docs/algorithm.md §6.9): the borders are
// straightened inside the faces next to them, the faces they cross are split,
// and the result on that refined mesh is certified again. Properties, counted
// independently (support/part_count.h) and measured by core/verify/border_measures.h.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "decompose/decompose.h"
#include "generate/generate.h"
#include "smooth/smooth_borders.h"
#include "support/part_count.h"
#include "verify/border_measures.h"

using namespace toricut;
using toricut::testing::countPart;

namespace {

double triangleArea(const Mesh& m, size_t t) {
  const Vec3 a = m.position(m.corner(t, 0)), b = m.position(m.corner(t, 1)), c = m.position(m.corner(t, 2));
  return 0.5 * norm(cross(b - a, c - a));
}

Mesh noisyPlate(int holes, double noise) { return addNoise(makeHolePlate(holes), noise, 7); }

struct Both {
  DecomposeResult plain, smooth;
};

Both decomposeBoth(const Mesh& m) {
  Both b;
  DecomposeOptions o;
  EXPECT_TRUE(decompose(m, o, b.plain).ok());
  o.smoothBorders = true;
  const Status s = decompose(m, o, b.smooth);
  EXPECT_TRUE(s.ok()) << s.message;
  return b;
}

void expectEveryPartATorus(const DecomposeResult& r) {
  for (int32_t p = 0; p < r.numParts; ++p) {
    const auto c = countPart(r.mesh, r.labels, p);
    EXPECT_EQ(c.components, 1) << "part " << p;
    EXPECT_EQ(c.genus, 1) << "part " << p;
  }
}

}  // namespace

TEST(SmoothBorders, NoisyPlateIsCertifiedEveryPartGenusOneAndTheBordersTurnLess) {
  const Mesh m = noisyPlate(4, 0.1);
  const Both b = decomposeBoth(m);
  ASSERT_TRUE(b.plain.certificate.ok);
  ASSERT_TRUE(b.smooth.certificate.ok);
  EXPECT_GT(b.smooth.smoothedBorders, 0);
  EXPECT_GT(b.smooth.mesh.numTriangles(), m.numTriangles());  // faces were split
  ASSERT_EQ(b.smooth.numParts, 4);
  expectEveryPartATorus(b.smooth);
  const BorderMeasures before = measureBorders(b.plain.mesh, b.plain.labels, b.plain.terminals);
  const BorderMeasures after = measureBorders(b.smooth.mesh, b.smooth.labels, b.smooth.terminals);
  ASSERT_GT(before.turnVertices, 0);
  ASSERT_GT(after.turnVertices, 0);
  // Clearly lower: under two thirds of the mean turn, and a lower 95th percentile
  // (borders on the noise's concave creases stay where they are, §6.9).
  EXPECT_LT(after.turnMeanDegrees, 2.0 / 3.0 * before.turnMeanDegrees)
      << "mean turn " << before.turnMeanDegrees << " -> " << after.turnMeanDegrees;
  EXPECT_LT(after.turnP95Degrees, before.turnP95Degrees)
      << "p95 turn " << before.turnP95Degrees << " -> " << after.turnP95Degrees;
  EXPECT_LT(after.sharpTurnFraction, before.sharpTurnFraction);
}

TEST(SmoothBorders, GridPlateWithJunctionsIsCertifiedAndEveryPartGenusOne) {
  // A 2 x 2 grid of holes: borders meet at junctions, which the bands avoid.
  const Mesh m = addNoise(makeGridPlate(2, 2), 0.05, 3);
  const Both b = decomposeBoth(m);
  ASSERT_TRUE(b.smooth.certificate.ok);
  expectEveryPartATorus(b.smooth);
  const BorderMeasures before = measureBorders(b.plain.mesh, b.plain.labels, b.plain.terminals);
  const BorderMeasures after = measureBorders(b.smooth.mesh, b.smooth.labels, b.smooth.terminals);
  EXPECT_GT(b.smooth.smoothedBorders, 0);
  EXPECT_LT(after.turnMeanDegrees, before.turnMeanDegrees);
}

TEST(SmoothBorders, TheChildrenOfEveryInputTriangleTileIt) {
  const Mesh m = noisyPlate(3, 0.1);
  DecomposeOptions o;
  o.smoothBorders = true;
  DecomposeResult r;
  ASSERT_TRUE(decompose(m, o, r).ok());
  ASSERT_GT(r.smoothedBorders, 0);
  ASSERT_EQ(r.inputTriangle.size(), r.mesh.numTriangles());
  ASSERT_EQ(r.labels.size(), r.mesh.numTriangles());
  std::vector<double> area(m.numTriangles(), 0.0);
  for (size_t t = 0; t < r.mesh.numTriangles(); ++t) {
    ASSERT_GE(r.inputTriangle[t], 0);
    ASSERT_LT(static_cast<size_t>(r.inputTriangle[t]), m.numTriangles());
    if (t > 0) {
      EXPECT_LE(r.inputTriangle[t - 1], r.inputTriangle[t]) << "children follow in input order";
    }
    area[r.inputTriangle[t]] += triangleArea(r.mesh, t);
  }
  for (size_t t = 0; t < m.numTriangles(); ++t)
    EXPECT_NEAR(area[t], triangleArea(m, t), 1e-9 * (1 + triangleArea(m, t))) << "input triangle " << t;
  // The input vertices keep their ids and positions.
  for (size_t i = 0; i < m.positions.size(); ++i) ASSERT_EQ(r.mesh.positions[i], m.positions[i]);
}

TEST(SmoothBorders, WithoutTheOptionTheLabelsStayPerInputTriangle) {
  const Mesh m = noisyPlate(4, 0.1);
  DecomposeResult r;
  ASSERT_TRUE(decompose(m, {}, r).ok());
  EXPECT_EQ(r.smoothedBorders, 0);
  EXPECT_EQ(r.mesh.triangles, m.triangles);
  EXPECT_EQ(r.mesh.positions, m.positions);
  ASSERT_EQ(r.labels.size(), m.numTriangles());
  for (size_t t = 0; t < r.inputTriangle.size(); ++t) EXPECT_EQ(r.inputTriangle[t], static_cast<int32_t>(t));
}

TEST(SmoothBorders, AStaircaseBetweenTwoLabelsBecomesAStraighterBorderWithoutIslands) {
  // The stage alone: a 2-hole plate labelled by a zig-zag across its middle
  // bar. Each side must stay one piece of the same topology, and turn less.
  const Mesh m = addNoise(makeHolePlate(2), 0.05, 11);
  std::vector<int32_t> labels(m.numTriangles());
  for (size_t f = 0; f < labels.size(); ++f) {
    double x = 0, y = 0;
    for (int j = 0; j < 3; ++j) x += m.positions[3 * m.corner(f, j)] / 3, y += m.positions[3 * m.corner(f, j) + 1] / 3;
    labels[f] = x < 0.3 * std::sin(6 * y) ? 0 : 1;
  }
  const auto c0 = countPart(m, labels, 0), c1 = countPart(m, labels, 1);
  SmoothBordersInput in;
  in.mesh = &m;
  in.labels = &labels;
  SmoothBordersOutput out;
  ASSERT_TRUE(smoothBorders(in, out).ok());
  ASSERT_EQ(out.labels.size(), out.mesh.numTriangles());
  EXPECT_GT(out.bordersSmoothed, 0);
  for (int32_t l : {0, 1}) {
    const auto before = l == 0 ? c0 : c1;
    const auto after = countPart(out.mesh, out.labels, l);
    EXPECT_EQ(after.components, before.components) << "label " << l;
    EXPECT_EQ(after.genus, before.genus) << "label " << l;
    EXPECT_EQ(after.boundary, before.boundary) << "label " << l;
  }
  const BorderMeasures b = measureBorders(m, labels, {}), a = measureBorders(out.mesh, out.labels, {});
  EXPECT_LT(a.turnMeanDegrees, b.turnMeanDegrees);
}

TEST(SmoothBorders, ABorderOnAConcaveCreaseStaysOnIt) {
  // The V-groove of decompose_border_balance_test.cpp round the bar of a
  // 2-hole plate, off the midpoint: with a large beta the border lies in the
  // groove, and smoothing must not pull it out.
  Mesh m = makeHolePlate(2, 12, 4);
  const double groove = 0.3, width = 0.12, depth = 0.06;
  for (size_t v = 0; v < m.numVertices(); ++v) {
    const double t = 1 - std::abs(m.positions[3 * v] - groove) / width;
    if (t <= 0) continue;
    m.positions[3 * v + 1] *= 1 - depth * t;
    m.positions[3 * v + 2] *= 1 - depth * t;
  }
  DecomposeOptions o;
  o.beta = 8;
  o.smoothBorders = true;
  DecomposeResult r;
  ASSERT_TRUE(decompose(m, o, r).ok());
  ASSERT_TRUE(r.certificate.ok);
  // Length-weighted mean x of the border (edges between the two parts).
  double sum = 0, length = 0;
  for (const auto& cut : r.cuts)
    for (size_t i = 0; i + 1 < cut.size(); ++i) {
      const Vec3 a = r.mesh.position(cut[i]), b = r.mesh.position(cut[i + 1]);
      const double l = norm(b - a);
      sum += l * 0.5 * (a[0] + b[0]);
      length += l;
    }
  ASSERT_GT(length, 0);
  EXPECT_LT(std::abs(sum / length - groove), 0.05) << "border at x = " << sum / length;
  DecomposeResult plain;
  o.smoothBorders = false;
  ASSERT_TRUE(decompose(m, o, plain).ok());
  const double before = measureBorders(plain.mesh, plain.labels, plain.terminals).creaseFraction;
  const double after = measureBorders(r.mesh, r.labels, r.terminals).creaseFraction;
  EXPECT_GE(after, 0.9 * before) << "crease fraction " << before << " -> " << after;
}

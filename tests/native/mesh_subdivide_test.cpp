// mesh/subdivide: 1->4 midpoint subdivision keeps the topology and stays
// weld-stable (the refinement fallback of the decomposition relies on it).
#include <gtest/gtest.h>

#include <array>
#include <set>

#include "mesh/subdivide.h"

namespace toricut {
namespace {

std::set<std::array<double, 3>> distinctPositions(const Mesh& m) {
  std::set<std::array<double, 3>> s;
  for (size_t v = 0; v < m.numVertices(); ++v) s.insert(m.position(v));
  return s;
}

TEST(Subdivide, ChildrenOfTriangleTAreFourTToFourTPlusThree) {
  Mesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  m.triangles = {0, 1, 2, 1, 3, 2};
  const Mesh s = subdivide(m);
  ASSERT_EQ(s.numTriangles(), 8u);
  EXPECT_EQ(s.numVertices(), 4u + 5u);  // 5 edges
  for (size_t t = 0; t < 2; ++t)
    for (int c = 0; c < 3; ++c) {
      // Corner c of the parent is corner c of child 4t + c.
      EXPECT_EQ(s.corner(4 * t + c, c), m.corner(t, c));
    }
}

TEST(Subdivide, TwoEdgesWithTheSameMidpointGetDistinctVertices) {
  // Edges (0,1) and (3,4) of two separate triangles cross at (1,1,0): their
  // midpoints would be the same point, and an exact weld would fuse them.
  Mesh m;
  m.positions = {0, 0, 0, 2, 2, 0, 5, 0, 0,   // triangle 0
                 0, 2, 0, 2, 0, 0, 1, 1, 5};  // triangle 1
  m.triangles = {0, 1, 2, 3, 4, 5};
  const Mesh s = subdivide(m);
  EXPECT_EQ(distinctPositions(s).size(), s.numVertices());
  // Each midpoint still lies on its own edge.
  const Vec3 ab = s.position(s.corner(0, 1));
  EXPECT_NEAR(ab[0], ab[1], 1e-12);
  EXPECT_NEAR(ab[0], 1.0, 1e-3);
}

}  // namespace
}  // namespace toricut

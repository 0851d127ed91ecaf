// decompose/drop_vertices: the refined vertices no border and no loop needs
// are dropped inside each input triangle, and a border bent inside one becomes
// its chord (docs/algorithm.md §6.6), on tiny literal meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include "decompose/drop_vertices.h"
#include "mesh/subdivide.h"

namespace toricut {
namespace {

int32_t vertexAt(const Mesh& m, double x, double y) {
  for (size_t v = 0; v < m.numVertices(); ++v)
    if (std::abs(m.positions[3 * v] - x) < 1e-12 && std::abs(m.positions[3 * v + 1] - y) < 1e-12)
      return static_cast<int32_t>(v);
  return -1;
}

double area(const Mesh& m, size_t f) {
  const Vec3 a = m.position(m.corner(f, 0)), b = m.position(m.corner(f, 1)), c = m.position(m.corner(f, 2));
  return 0.5 * cross(b - a, c - a)[2];  // signed, the meshes lie in z = 0
}

// Every triangle keeps the orientation (positive area), every edge has at most
// one face on each side, and no vertex lies inside an edge (no T-junction).
void expectConforming(const Mesh& m) {
  std::map<std::pair<int32_t, int32_t>, int> directed;
  for (size_t f = 0; f < m.numTriangles(); ++f) {
    EXPECT_GT(area(m, f), 1e-12) << "triangle " << f;
    for (int k = 0; k < 3; ++k) ++directed[{m.corner(f, k), m.corner(f, (k + 1) % 3)}];
  }
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1) << "edge " << e.first << "-" << e.second;
    const Vec3 p = m.position(e.first), q = m.position(e.second);
    for (size_t v = 0; v < m.numVertices(); ++v) {
      if (static_cast<int32_t>(v) == e.first || static_cast<int32_t>(v) == e.second) continue;
      const Vec3 x = m.position(v);
      const double t = dot(x - p, q - p) / dot(q - p, q - p);
      EXPECT_FALSE(t > 1e-9 && t < 1 - 1e-9 && norm(p + t * (q - p) - x) < 1e-9)
          << "vertex " << v << " inside edge " << e.first << "-" << e.second;
    }
  }
}

double labelArea(const DecomposeResult& r, int32_t label) {
  double sum = 0;
  for (size_t f = 0; f < r.mesh.numTriangles(); ++f) sum += r.labels[f] == label ? area(r.mesh, f) : 0;
  return sum;
}

TEST(DropVertices, TwoSplitTrianglesKeepOnlyTheVerticesOfTheirBorder) {
  // The square (0,0)-(2,2) as triangles ABC, ACD, each split 1 -> 4; the
  // corner piece at A of ABC is part 1, the rest part 0. Its border (the
  // segment between the midpoints of AB and AC, then AC up to A) needs those
  // two midpoints only.
  Mesh input;
  input.positions = {0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0};
  input.triangles = {0, 1, 2, 0, 2, 3};
  DecomposeResult r;
  r.mesh = subdivide(input);
  r.labels.assign(8, 0);
  r.labels[0] = 1;  // (A, mid AB, mid CA)
  r.inputTriangle = {0, 0, 0, 0, 1, 1, 1, 1};
  const std::vector<int32_t> ancestor = r.inputTriangle;
  const double area1 = labelArea(r, 1);

  EXPECT_EQ(dropUnneededVertices(input.triangles, 4, ancestor, {}, r).count, 3u);  // mid BC, CD, DA
  EXPECT_EQ(r.mesh.numVertices(), 6u);
  EXPECT_EQ(r.mesh.numTriangles(), 5u);  // part 1: one; the rest of ABC: two; ACD and mid AC: two
  EXPECT_GE(vertexAt(r.mesh, 1, 0), 0);
  EXPECT_GE(vertexAt(r.mesh, 1, 1), 0);
  EXPECT_EQ(vertexAt(r.mesh, 2, 1), -1);
  expectConforming(r.mesh);
  EXPECT_NEAR(labelArea(r, 1), area1, 1e-12);
  EXPECT_NEAR(labelArea(r, 0) + labelArea(r, 1), 4, 1e-12);
  ASSERT_EQ(r.inputTriangle.size(), 5u);
  for (size_t f = 0; f < 5; ++f) {  // each triangle inside its input triangle (ABC: below the diagonal)
    const Vec3 c = (1.0 / 3) * (r.mesh.position(r.mesh.corner(f, 0)) + r.mesh.position(r.mesh.corner(f, 1)) +
                                r.mesh.position(r.mesh.corner(f, 2)));
    EXPECT_EQ(r.inputTriangle[f], c[1] < c[0] ? 0 : 1) << "triangle " << f;
  }
}

// One input triangle (0,0), (4,0), (0,4) split twice (a grid of unit steps);
// part 1 is the corner x + y < 2 and the small triangle (2,0), (2,1), (1,1)
// beside it, so its border bends at (2,1) and (1,1) on its way from (2,0) to (0,2).
DecomposeResult bentBorder(Mesh& input) {
  input.positions = {0, 0, 0, 4, 0, 0, 0, 4, 0};
  input.triangles = {0, 1, 2};
  DecomposeResult r;
  r.mesh = subdivide(subdivide(input));
  r.labels.assign(16, 0);
  for (size_t f = 0; f < 16; ++f) {
    double x = 0, y = 0;
    for (int k = 0; k < 3; ++k)
      x += r.mesh.position(r.mesh.corner(f, k))[0] / 3, y += r.mesh.position(r.mesh.corner(f, k))[1] / 3;
    const bool corner = x + y < 2, beside = std::abs(x - 5.0 / 3) < 1e-9 && std::abs(y - 2.0 / 3) < 1e-9;
    r.labels[f] = corner || beside ? 1 : 0;
  }
  r.inputTriangle.assign(16, 0);
  return r;
}

TEST(DropVertices, ABorderBentInsideATriangleBecomesItsChord) {
  Mesh input;
  DecomposeResult r = bentBorder(input);
  EXPECT_NEAR(labelArea(r, 1), 2.5, 1e-12);
  const DroppedVertices d = dropUnneededVertices(input.triangles, 3, std::vector<int32_t>(16, 0), {}, r);
  EXPECT_EQ(d.count, 10u);
  ASSERT_EQ(d.rim.size(), 1u);
  EXPECT_EQ(d.rim[0].size(), 5u);       // the triangle's rim: its corners and the border's ends
  EXPECT_EQ(r.mesh.numVertices(), 5u);  // the corners and the border's ends (2,0), (0,2)
  EXPECT_EQ(r.mesh.numTriangles(), 3u);
  expectConforming(r.mesh);
  EXPECT_NEAR(labelArea(r, 1), 2.0, 1e-12);  // the corner triangle cut off by the chord
  EXPECT_NEAR(labelArea(r, 0), 6.0, 1e-12);
}

// Per vertex of r's mesh: whether it lies on one of `loops`.
std::vector<uint8_t> pinnedBy(const DecomposeResult& r, const std::vector<std::vector<int32_t>>& loops) {
  std::vector<uint8_t> pinned(r.mesh.numVertices(), 0);
  for (const auto& loop : loops)
    for (int32_t v : loop) pinned[v] = 1;
  return pinned;
}

TEST(DropVertices, APinnedLoopAcrossAPartKeepsItsTriangleAsItIs) {
  // A loop (as the tunnels and handles the result reports) through (1,2),
  // (2,1), (1,1), pinned: its edge (1,2)-(2,1) runs inside part 0, so nothing
  // in this triangle may be dropped.
  Mesh input;
  DecomposeResult r = bentBorder(input);
  const DecomposeResult before = r;
  r.tunnels = {{vertexAt(r.mesh, 1, 2), vertexAt(r.mesh, 2, 1), vertexAt(r.mesh, 1, 1)}};
  EXPECT_EQ(dropUnneededVertices(input.triangles, 3, std::vector<int32_t>(16, 0), pinnedBy(r, r.tunnels), r).count, 0u);
  EXPECT_EQ(r.mesh.triangles, before.mesh.triangles);
  EXPECT_EQ(r.labels, before.labels);
}

TEST(DropVertices, PinnedVerticesStayAndKeepTheBorderBentThere) {
  // A loop along the border, pinned: its bends stay, the map gives their new
  // ids, and the border keeps its shape.
  Mesh input;
  DecomposeResult r = bentBorder(input);
  const std::vector<std::vector<int32_t>> loop = {
      {vertexAt(r.mesh, 0, 0), vertexAt(r.mesh, 1, 0), vertexAt(r.mesh, 2, 0), vertexAt(r.mesh, 2, 1),
       vertexAt(r.mesh, 1, 1), vertexAt(r.mesh, 0, 2), vertexAt(r.mesh, 0, 1)}};
  const Mesh before = r.mesh;
  const DroppedVertices d = dropUnneededVertices(input.triangles, 3, std::vector<int32_t>(16, 0), pinnedBy(r, loop), r);
  EXPECT_GT(d.count, 0u);
  expectConforming(r.mesh);
  for (int32_t v : loop[0]) {
    ASSERT_GE(d.id[v], 0);
    EXPECT_EQ(r.mesh.position(d.id[v]), before.position(v));
  }
  EXPECT_NEAR(labelArea(r, 1), 2.5, 1e-12);
}

}  // namespace
}  // namespace toricut

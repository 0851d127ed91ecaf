// Tree-cotree generators and Z2 homology coordinates on surfaces of known genus.
#include <gtest/gtest.h>

#include <set>

#include "cycles/homology.h"
#include "cycles/tree_cotree.h"
#include "generate/generate.h"
#include "mesh/cone.h"

using namespace toricut;

namespace {

struct Closed {
  Mesh mesh;
  Halfedges he;
  std::vector<uint8_t> isVirtual;
};

Closed closedSurface(Mesh m) {
  Closed c{std::move(m), {}, {}};
  EXPECT_TRUE(buildHalfedges(c.mesh, c.he).ok());
  EXPECT_TRUE(coneBoundaries(c.mesh, c.he, c.isVirtual).ok());
  return c;
}

void expectSimpleClosedLoop(const Closed& s, const Cycle& c) {
  ASSERT_GE(c.size(), 3u);
  std::set<int32_t> distinct(c.begin(), c.end());
  EXPECT_EQ(distinct.size(), c.size()) << "loop revisits a vertex";
  for (int32_t e : cycleEdges(s.mesh, s.he, c)) EXPECT_GE(e, 0) << "consecutive loop vertices are not adjacent";
  for (int32_t v : c) EXPECT_FALSE(s.isVirtual[v]) << "loop passes through a cone apex";
}

void expectBasis(const Mesh& m, int genus) {
  const Closed s = closedSurface(m);
  TreeCotree tc(s.mesh, s.he, s.isVirtual);
  std::vector<double> w(s.he.numEdges(), 1.0);
  const auto gens = tc.run(w, 0);
  ASSERT_EQ(static_cast<int>(gens.size()), 2 * genus);
  const HomologyCoords coords(s.mesh, s.he, s.isVirtual);
  ASSERT_EQ(coords.rank(), 2 * genus);
  Gf2Span span;
  for (int32_t e : gens) {
    const Cycle c = tc.generatorCycle(e);
    expectSimpleClosedLoop(s, c);
    EXPECT_TRUE(span.add(coords.coords(c))) << "generator loops are dependent";
  }
  EXPECT_EQ(span.size(), 2 * genus);
  // A face boundary is null-homologous.
  const Cycle face = {s.mesh.corner(0, 0), s.mesh.corner(0, 1), s.mesh.corner(0, 2)};
  for (uint64_t word : coords.coords(face)) EXPECT_EQ(word, 0u);
}

}  // namespace

TEST(TreeCotree, TorusHasTwoIndependentGeneratorLoops) { expectBasis(makeTorus(), 1); }
TEST(TreeCotree, ThreeHolePlateHasSixIndependentGeneratorLoops) { expectBasis(makeHolePlate(3), 3); }
TEST(TreeCotree, GridPlateGenusSixtyFourHas128IndependentLoops) { expectBasis(makeGridPlate(8, 8, 3, 1), 64); }

TEST(TreeCotree, TorusWithAHoleInItsSkinStillHasTwoGenerators) {
  // Two triangles (one quad) removed: a boundary loop, filled by a cone.
  Mesh m = makeTorus();
  m.triangles.erase(m.triangles.begin(), m.triangles.begin() + 6);
  expectBasis(m, 1);
}

TEST(Gf2Span, DetectsDependentVectors) {
  Gf2Span s;
  EXPECT_TRUE(s.add({0b011}));
  EXPECT_TRUE(s.add({0b110}));
  EXPECT_FALSE(s.independent({0b101}));
  EXPECT_TRUE(s.add({0b100}));
  EXPECT_EQ(s.size(), 3);
}

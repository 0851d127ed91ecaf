// The seed system (core/decompose/seed_system.h) on its own: g disjoint
// one-holed tori, then their Voronoi cells; and seeds carried across a 1->4
// refinement, rebuilt inside themselves. Every part is counted independently.
#include <gtest/gtest.h>

#include <memory>

#include "cycles/homology.h"
#include "decompose/seed_system.h"
#include "decompose/surface.h"
#include "generate/generate.h"
#include "mesh/subdivide.h"
#include "support/part_count.h"
#include "topology/prepare.h"

using namespace toricut;
using toricut::testing::countPart;
using toricut::testing::PartCount;

namespace {

// A closed, connected mesh ready for the seed system.
struct Prepared {
  PreparedMesh prep;
  Surface s;
  std::unique_ptr<HomologyCoords> coords;
  int32_t genus = 0;
  explicit Prepared(const Mesh& m) {
    EXPECT_TRUE(prepare(m, prep).ok());
    EXPECT_EQ(prep.components.size(), 1u);
    EXPECT_TRUE(buildSurface(prep, 0, s).ok());
    coords = std::make_unique<HomologyCoords>(s.mesh, s.he, s.isVirtual);
    genus = prep.components[0].genus;
  }
  int32_t inputTriangle(int32_t f) const { return prep.inputTriangle[s.faceOrigin[f]]; }
  Status run(const std::vector<int32_t>& initialOwner, bool strict, SeedSystemResult& out) const {
    SeedSystemInput in;
    in.mesh = &s.mesh;
    in.halfedges = &s.he;
    in.coords = coords.get();
    in.uncuttable.assign(s.he.numEdges(), 0);
    in.genus = genus;
    in.initialOwner = initialOwner;
    in.strict = strict;
    return splitBySeedSystem(in, out);
  }
};

void expectGenusOneParts(const Mesh& m, const std::vector<int32_t>& labels, int32_t parts) {
  for (int32_t k = 0; k < parts; ++k) {
    const PartCount c = countPart(m, labels, k);
    EXPECT_EQ(c.components, 1) << "part " << k;
    EXPECT_EQ(c.genus, 1) << "part " << k;
  }
  for (int32_t l : labels) EXPECT_TRUE(l >= 0 && l < parts);
}

}  // namespace

TEST(SeedSystem, EveryCellOfANineHoleGridHasGenusOne) {
  const Prepared p(makeGridPlate(3, 3, 4, 2));
  ASSERT_EQ(p.genus, 9);
  SeedSystemResult r;
  const Status st = p.run({}, false, r);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(r.seeds, 9);
  ASSERT_EQ(r.faceLabel.size(), p.s.mesh.numTriangles());
  expectGenusOneParts(p.s.mesh, r.faceLabel, 9);
  ASSERT_EQ(r.terminals.size(), 9u);
  for (int32_t k = 0; k < 9; ++k) {
    // Each seed alone is a one-holed torus, and its loop runs inside it.
    const PartCount c = countPart(p.s.mesh, r.owner, k);
    EXPECT_EQ(c.components, 1) << "seed " << k;
    EXPECT_EQ(c.genus, 1) << "seed " << k;
    EXPECT_EQ(c.boundary, 1) << "seed " << k;
    EXPECT_FALSE(r.terminals[k].empty());
  }
}

TEST(SeedSystem, SeedsCarriedAcrossARefinementAreRebuiltInsideThemselvesAndStayTori) {
  const Mesh coarse = makeGridPlate(2, 2, 4, 2);
  const Prepared a(coarse);
  ASSERT_EQ(a.genus, 4);
  SeedSystemResult first;
  ASSERT_TRUE(a.run({}, true, first).ok());
  std::vector<int32_t> seedOfInput(coarse.numTriangles(), -1);
  for (int32_t f = 0; f < a.s.realFaces; ++f) seedOfInput[a.inputTriangle(f)] = first.owner[f];

  const Prepared b(subdivide(coarse));  // input triangle t became 4t .. 4t+3
  std::vector<int32_t> carried(b.s.mesh.numTriangles(), -1);
  size_t carriedFaces = 0;
  for (int32_t f = 0; f < b.s.realFaces; ++f) {
    carried[f] = seedOfInput[b.inputTriangle(f) / 4];
    carriedFaces += carried[f] >= 0;
  }
  SeedSystemResult second;
  const Status st = b.run(carried, true, second);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(second.seeds, 4);
  expectGenusOneParts(b.s.mesh, second.faceLabel, 4);
  size_t seedFaces = 0;
  for (size_t f = 0; f < carried.size(); ++f) {
    if (second.owner[f] < 0) continue;
    ++seedFaces;
    EXPECT_EQ(second.owner[f], carried[f]) << "face " << f << " left its seed";
  }
  EXPECT_LT(seedFaces, carriedFaces);  // the rebuilt seeds are thinner
  for (int32_t k = 0; k < 4; ++k) {
    const PartCount c = countPart(b.s.mesh, second.owner, k);
    EXPECT_EQ(c.genus, 1) << "seed " << k;
    EXPECT_EQ(c.boundary, 1) << "seed " << k;
  }
}

TEST(SeedSystem, AGivenSeedThatIsNotAOneHoledTorusIsRejected) {
  const Prepared p(makeGridPlate(2, 2, 4, 2));
  std::vector<int32_t> owner(p.s.mesh.numTriangles(), -1);
  owner[0] = 0;  // one triangle: a disk
  SeedSystemResult r;
  const Status st = p.run(owner, false, r);
  EXPECT_EQ(st.code, Code::InvalidArgument);
  EXPECT_NE(st.message.find("seed 0"), std::string::npos) << st.message;
}

// Seeds (core/seeds/seeds.h) on their own: g pairwise face-disjoint one-holed
// tori, made round the terminal tunnels where those fit and round shortest loops
// elsewhere; and seeds carried across a local refinement of their own faces,
// rebuilt inside themselves. Every seed is counted independently.
#include <gtest/gtest.h>

#include <memory>

#include "curvature/curvature.h"
#include "cycles/fundamental_cycles.h"
#include "cycles/homology.h"
#include "cycles/terminals.h"
#include "generate/generate.h"
#include "mesh/subdivide.h"
#include "seeds/seeds.h"
#include "support/part_count.h"
#include "topology/prepare.h"
#include "topology/surface.h"

using namespace toricut;
using toricut::testing::countPart;
using toricut::testing::PartCount;

namespace {

// A closed, connected mesh ready for the seeds.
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
  // The terminal tunnels of Algorithm 1's basis (core/cycles/terminals.h).
  std::vector<std::vector<int32_t>> terminals() const {
    const Curvature k = computeCurvature(s.mesh, s.he, 1);
    const SurfaceIndex index(s.mesh);
    const FundamentalCycles fc = computeFundamentalCycles(s.mesh, s.he, s.isVirtual, k, *coords, index, {});
    std::vector<std::vector<int32_t>> t;
    TerminalStats ts;
    selectTerminals(s.mesh, s.he, s.isVirtual, k, *coords, fc, index, genus, t, ts);
    return t;
  }
  Status run(SeedSet& out, std::vector<std::vector<int32_t>> terminals = {},
             std::vector<int32_t> initialOwner = {}) const {
    SeedInput in;
    in.mesh = &s.mesh;
    in.halfedges = &s.he;
    in.coords = coords.get();
    in.genus = genus;
    in.terminals = std::move(terminals);
    in.initialOwner = std::move(initialOwner);
    return placeSeeds(in, out);
  }
};

void expectOneHoledTori(const Mesh& m, const SeedSet& seeds, int32_t genus) {
  ASSERT_EQ(seeds.count(), genus);
  ASSERT_EQ(seeds.owner.size(), m.numTriangles());
  for (int32_t k = 0; k < genus; ++k) {
    const PartCount c = countPart(m, seeds.owner, k);
    EXPECT_EQ(c.components, 1) << "seed " << k;
    EXPECT_EQ(c.genus, 1) << "seed " << k;
    EXPECT_EQ(c.boundary, 1) << "seed " << k;
    EXPECT_FALSE(seeds.loops[k].empty()) << "seed " << k;
  }
}

}  // namespace

TEST(Seeds, OnANineHoleGridTheyArePairwiseFaceDisjointOneHoledTori) {
  const Prepared p(makeGridPlate(3, 3, 4, 2));
  ASSERT_EQ(p.genus, 9);
  SeedSet seeds;
  const Status st = p.run(seeds);
  ASSERT_TRUE(st.ok()) << st.message;
  expectOneHoledTori(p.s.mesh, seeds, 9);  // one owner per face: disjoint by construction
  EXPECT_EQ(seeds.fromTerminals(), 0);     // none given
}

TEST(Seeds, TheyAreMadeRoundTheTerminalTunnelsThatFit) {
  const Prepared p(makeHolePlate(4, 4, 2));
  ASSERT_EQ(p.genus, 4);
  const auto terminals = p.terminals();
  ASSERT_EQ(terminals.size(), 4u);
  SeedSet seeds;
  const Status st = p.run(seeds, terminals);
  ASSERT_TRUE(st.ok()) << st.message;
  expectOneHoledTori(p.s.mesh, seeds, 4);
  EXPECT_EQ(seeds.fromTerminals(), 4);
  // Each terminal loop runs inside its seed: both faces of each of its edges are the seed's.
  for (int32_t k = 0; k < 4; ++k)
    for (size_t j = 0; j < seeds.loops[k].size(); ++j) {
      const int32_t a = seeds.loops[k][j], b = seeds.loops[k][(j + 1) % seeds.loops[k].size()];
      int faces = 0;
      forEachOutgoing(p.s.he, a, [&](int32_t h) {
        if (headVertex(p.s.mesh, h) != b) return;
        faces += seeds.owner[faceOf(h)] == k;
        faces += p.s.he.twin[h] >= 0 && seeds.owner[faceOf(p.s.he.twin[h])] == k;
      });
      EXPECT_EQ(faces, 2) << "seed " << k << " edge " << a << "-" << b;
    }
}

TEST(Seeds, CarriedAcrossALocalRefinementOfTheirFacesTheyAreRebuiltInsideThemselves) {
  const Mesh coarse = makeGridPlate(2, 2, 4, 2);
  const Prepared a(coarse);
  ASSERT_EQ(a.genus, 4);
  SeedSet first;
  ASSERT_TRUE(a.run(first).ok());
  std::vector<int32_t> seedOfInput(coarse.numTriangles(), -1);
  std::vector<uint8_t> red(coarse.numTriangles(), 0);
  for (int32_t f = 0; f < a.s.realFaces; ++f) {
    seedOfInput[a.inputTriangle(f)] = first.owner[f];
    red[a.inputTriangle(f)] = first.owner[f] >= 0;
  }
  const RefinedMesh refined = refineLocally(coarse, red);
  EXPECT_LT(refined.mesh.numTriangles(), 4 * coarse.numTriangles());  // only the seeds (and their closure)
  const Prepared b(refined.mesh);
  std::vector<int32_t> carried(b.s.mesh.numTriangles(), -1);
  size_t carriedFaces = 0;
  for (int32_t f = 0; f < b.s.realFaces; ++f) {
    carried[f] = seedOfInput[refined.parent[b.inputTriangle(f)]];
    carriedFaces += carried[f] >= 0;
  }
  SeedSet second;
  const Status st = b.run(second, {}, carried);
  ASSERT_TRUE(st.ok()) << st.message;
  expectOneHoledTori(b.s.mesh, second, 4);
  size_t seedFaces = 0;
  for (size_t f = 0; f < carried.size(); ++f) {
    if (second.owner[f] < 0) continue;
    ++seedFaces;
    EXPECT_EQ(second.owner[f], carried[f]) << "face " << f << " left its seed";
  }
  EXPECT_LT(seedFaces, carriedFaces);  // the rebuilt seeds are thinner
}

TEST(Seeds, AGivenSeedThatIsNotAOneHoledTorusIsRejected) {
  const Prepared p(makeGridPlate(2, 2, 4, 2));
  std::vector<int32_t> owner(p.s.mesh.numTriangles(), -1);
  owner[0] = 0;  // one triangle: a disk
  SeedSet seeds;
  const Status st = p.run(seeds, {}, owner);
  EXPECT_EQ(st.code, Code::InvalidArgument);
  EXPECT_NE(st.message.find("seed 0"), std::string::npos) << st.message;
}

// The seed lemma (docs/algorithm.md §6.0): once g face-disjoint one-holed tori
// are placed (core/seeds), every partition into connected cells holding one
// seed each has parts of genus 1. The min-cuts of core/partition only choose
// where the borders go, whatever the capacities: shown here with eq. (1)
// replaced by random ones, on procedural meshes with knotted and interlocked
// tunnels, noise and boundaries (cut anywhere, even at a boundary's
// vertices); every cell is counted independently.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "cycles/homology.h"
#include "decompose/decompose.h"
#include "generate/generate.h"
#include "partition/partition.h"
#include "seeds/seeds.h"
#include "support/part_count.h"
#include "topology/prepare.h"
#include "topology/surface.h"

using namespace toricut;
using toricut::testing::countPart;
using toricut::testing::PartCount;

namespace {

struct LemmaCase {
  const char* name;
  Mesh (*make)();
};

// Drops the faces around a few vertices: boundary loops (the paper's Fig. 13a).
Mesh punched(const Mesh& m, int holes) {
  std::vector<uint8_t> drop(m.numTriangles(), 0);
  for (int h = 0; h < holes; ++h) {
    const int32_t v = m.corner((h + 1) * m.numTriangles() / (holes + 1), 0);
    for (size_t t = 0; t < m.numTriangles(); ++t)
      for (int c = 0; c < 3; ++c) drop[t] = drop[t] || m.corner(t, c) == v;
  }
  Mesh out;
  out.positions = m.positions;
  for (size_t t = 0; t < m.numTriangles(); ++t)
    if (!drop[t])
      out.triangles.insert(out.triangles.end(), m.triangles.begin() + 3 * t, m.triangles.begin() + 3 * t + 3);
  return out;
}

Mesh grid3x3() { return makeGridPlate(3, 3, 4, 2); }
Mesh noisyPlate() { return addNoise(makeHolePlate(5, 4, 2), 0.15, 7); }
Mesh chain() { return makeTorusChain(4, 24); }
Mesh rings() { return makeLinkedRings(40); }
Mesh punchedPlate() { return punched(makeHolePlate(3, 5, 2), 3); }

class SeedLemma : public ::testing::TestWithParam<LemmaCase> {};

}  // namespace

TEST_P(SeedLemma, EveryCellHoldingOneSeedHasGenusOneWhateverTheCapacities) {
  PreparedMesh prep;
  ASSERT_TRUE(prepare(GetParam().make(), prep).ok());
  ASSERT_EQ(prep.components.size(), 1u);
  Surface s;
  ASSERT_TRUE(buildSurface(prep, 0, s).ok());
  const int32_t g = prep.components[0].genus;
  ASSERT_GE(g, 2);
  const HomologyCoords coords(s.mesh, s.he, s.isVirtual);

  SeedInput si;
  si.mesh = &s.mesh;
  si.halfedges = &s.he;
  si.coords = &coords;
  si.realFaces = s.realFaces;
  si.genus = g;
  SeedSet seeds;
  const Status st = placeSeeds(si, seeds);
  ASSERT_TRUE(st.ok()) << st.message;
  ASSERT_EQ(seeds.count(), g);
  // The cells are cut on the real faces alone (the cones dropped), as in decompose:
  // the lemma holds on the surface with its boundaries, so any edge may be cut.
  Mesh real;
  real.positions = s.mesh.positions;
  real.triangles.assign(s.mesh.triangles.begin(), s.mesh.triangles.begin() + 3 * s.realFaces);
  Halfedges rhe;
  ASSERT_TRUE(buildHalfedges(real, rhe).ok());
  const std::vector<int32_t> owner(seeds.owner.begin(), seeds.owner.begin() + s.realFaces);

  for (uint32_t trial = 1; trial <= 3; ++trial) {
    std::mt19937 random(trial);
    std::uniform_real_distribution<double> capacity(0.01, 10.0);
    PartitionInput pi;
    pi.mesh = &real;
    pi.halfedges = &rhe;
    pi.capacity.resize(rhe.numEdges());
    for (double& c : pi.capacity) c = capacity(random);
    pi.owner = owner;
    pi.seeds = g;
    pi.disjoint = trial == 3;
    PartitionResult part;
    const Status ps = partitionBySeeds(pi, part);
    ASSERT_TRUE(ps.ok()) << ps.message;
    for (int32_t k = 0; k < g; ++k) {
      const PartCount c = countPart(real, part.faceLabel, k);
      EXPECT_EQ(c.components, 1) << "cell " << k << ", trial " << trial;
      EXPECT_EQ(c.genus, 1) << "cell " << k << ", trial " << trial;
    }
    for (size_t f = 0; f < part.faceLabel.size(); ++f)
      if (owner[f] >= 0) {
        EXPECT_EQ(part.faceLabel[f], owner[f]) << "seed face " << f << " left its cell";
      }
  }
}

INSTANTIATE_TEST_SUITE_P(Procedural, SeedLemma,
                         ::testing::Values(LemmaCase{"grid3x3", grid3x3}, LemmaCase{"noisyPlate", noisyPlate},
                                           LemmaCase{"chain", chain}, LemmaCase{"linkedRings", rings},
                                           LemmaCase{"punchedPlate", punchedPlate}),
                         [](const ::testing::TestParamInfo<LemmaCase>& i) { return std::string(i.param.name); });

// Eq. (1)'s distance term moves the borders: with alpha the cuts are not those of
// edge length alone (on a plate whose holes are not evenly spaced from its ends).
TEST(SeedRoute, TheDistanceTermMovesTheBorders) {
  const Mesh plate = makeHolePlate(4, 4, 2);
  DecomposeOptions lengthOnly;
  lengthOnly.alpha = 0;
  lengthOnly.beta = 0;
  DecomposeOptions far = lengthOnly;
  far.alpha = 5;
  DecomposeResult a, b;
  ASSERT_TRUE(decompose(plate, lengthOnly, a).ok());
  ASSERT_TRUE(decompose(plate, far, b).ok());
  EXPECT_TRUE(a.certificate.ok && b.certificate.ok);
  EXPECT_NE(a.labels, b.labels);
}

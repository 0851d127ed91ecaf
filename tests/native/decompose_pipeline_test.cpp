// End-to-end: every procedural mesh of known genus g decomposes into g parts,
// each of genus 1 counted independently here from the part's own faces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "decompose/decompose.h"
#include "generate/generate.h"
#include "support/fixtures.h"
#include "support/part_count.h"

using namespace toricut;
using toricut::testing::countPart;
using toricut::testing::PartCount;

namespace {

// Decomposes `input` into `r` and checks every part from its own faces.
void expectTori(const Mesh& input, int genus, DecomposeResult& r, const DecomposeOptions& options = {}) {
  const Status s = decompose(input, options, r);
  ASSERT_TRUE(s.ok()) << codeName(s.code) << ": " << s.message;
  EXPECT_TRUE(r.certificate.ok);
  EXPECT_EQ(r.genus, genus);
  ASSERT_EQ(r.numParts, genus);
  ASSERT_EQ(r.labels.size(), r.mesh.numTriangles());
  for (int32_t l = 0; l < genus; ++l) {
    const PartCount c = countPart(r.mesh, r.labels, l);
    EXPECT_EQ(c.components, 1) << "part " << l;
    EXPECT_EQ(c.genus, 1) << "part " << l;
  }
  for (int32_t l : r.labels) EXPECT_TRUE(l >= 0 && l < genus);
}

void expectTori(const Mesh& input, int genus, const DecomposeOptions& options = {}) {
  DecomposeResult r;
  expectTori(input, genus, r, options);
}

// A coarse grid plate of `rows` x `cols` holes (one triangle across each bar),
// with vertex noise of that fraction: its seeds need refinement.
struct CoarsePlate {
  int rows, cols;
  double noise;
  std::string name() const {
    return std::to_string(rows) + " x " + std::to_string(cols) + ", noise " + std::to_string(noise);
  }
  Mesh mesh() const {
    const Mesh plate = makeGridPlate(rows, cols, 1, 1);
    return noise > 0 ? addNoise(plate, noise) : plate;
  }
};

// `input` decomposed twice: with its refinement kept, and taken back (the default).
void decomposeRefinedAndTakenBack(const Mesh& input, int genus, DecomposeResult& refined, DecomposeResult& coarse) {
  DecomposeOptions keep;
  keep.keepRefinement = true;
  expectTori(input, genus, refined, keep);
  expectTori(input, genus, coarse);
  ASSERT_GT(refined.refinementLevels, 0);
}

}  // namespace

TEST(DecomposePipeline, TorusIsOnePart) { expectTori(makeTorus(), 1); }
TEST(DecomposePipeline, TwoHolePlateGivesTwoTori) { expectTori(makeHolePlate(2), 2); }
TEST(DecomposePipeline, ThreeHolePlateGivesThreeTori) { expectTori(makeHolePlate(3), 3); }
TEST(DecomposePipeline, EightHolePlateGivesEightTori) { expectTori(makeHolePlate(8), 8); }
TEST(DecomposePipeline, TorusChainGivesOneTorusPerLink) { expectTori(makeTorusChain(4), 4); }
TEST(DecomposePipeline, DumbbellGivesTwoTori) { expectTori(makeDumbbell(), 2); }
TEST(DecomposePipeline, LinkedRingsGiveTwoTori) { expectTori(makeLinkedRings(), 2); }
TEST(DecomposePipeline, TrefoilTubeIsOnePart) { expectTori(makeTrefoil(), 1); }
TEST(DecomposePipeline, TwoByTwoGridGivesFourTori) { expectTori(makeGridPlate(2, 2, 4, 2), 4); }
TEST(DecomposePipeline, NoisyFiveHolePlateGivesFiveTori) { expectTori(addNoise(makeHolePlate(5), 0.05), 5); }
TEST(DecomposePipeline, FourByFourGridGivesSixteenTori) { expectTori(makeGridPlate(4, 4, 4, 2), 16); }
TEST(DecomposePipeline, ThreeByThreeGridGivesNineTori) { expectTori(makeGridPlate(3, 3, 4, 2), 9); }
TEST(DecomposePipeline, EightByEightGridGivesSixtyFourTori) { expectTori(makeGridPlate(8, 8, 6, 1), 64); }
// Coarse enough that the rim tunnels leave no room for 64 disjoint handles:
// the pipeline must refine and still certify.
TEST(DecomposePipeline, CoarseEightByEightGridIsRefinedAndGivesSixtyFourTori) {
  expectTori(makeGridPlate(8, 8, 3, 1), 64);
}

// A coarse 4 x 4 grid plate (one cell between neighbouring holes): greedy
// placement stalls on seeds squeezed between seeds, and the rip-up places them
// (docs/algorithm.md §6.2), so the tori are made of the input's own triangles.
TEST(DecomposePipeline, CoarseFourByFourGridIsCutOnItsOwnTriangles) {
  DecomposeResult r;
  expectTori(makeGridPlate(4, 4, 1, 1), 16, r);
  EXPECT_EQ(r.refinementLevels, 0);
}

// A coarse 6 x 6 grid plate needs a refinement for its seeds. The seeds kept
// from one sampling to the next must still be free when reused (a seed that
// overlapped a later one failed the next level: docs/algorithm.md §6.2).
TEST(DecomposePipeline, CoarseSixBySixGridIsCertifiedAfterARefinement) {
  DecomposeResult r;
  expectTori(makeGridPlate(6, 6, 1, 1), 36, r);
}

// The refinement is taken back where no border or terminal needs it
// (docs/algorithm.md §6.6): fewer triangles than the mesh the seeds were placed
// on, every part still a torus, and inside each input triangle no label that
// the refined result did not have there (the same one where it had one).
TEST(DecomposePipeline, RefinementIsTakenBackWhereNoBorderNeedsIt) {
  const Mesh plate = makeGridPlate(6, 6, 1, 1);
  DecomposeResult coarse, refined;
  ASSERT_NO_FATAL_FAILURE(decomposeRefinedAndTakenBack(plate, 36, refined, coarse));
  EXPECT_LT(coarse.mesh.numTriangles(), refined.mesh.numTriangles());
  const size_t n = plate.numTriangles();
  std::vector<std::set<int32_t>> before(n), after(n);
  for (size_t t = 0; t < refined.labels.size(); ++t) before[refined.inputTriangle[t]].insert(refined.labels[t]);
  ASSERT_EQ(coarse.inputTriangle.size(), coarse.mesh.numTriangles());
  for (size_t t = 0; t < coarse.labels.size(); ++t) after[coarse.inputTriangle[t]].insert(coarse.labels[t]);
  size_t whole = 0;
  for (size_t t = 0; t < n; ++t) {
    for (int32_t l : after[t]) EXPECT_TRUE(before[t].count(l)) << "input triangle " << t << " label " << l;
    if (before[t].size() == 1) {
      EXPECT_EQ(after[t], before[t]) << "input triangle " << t;
    }
  }
  for (size_t t = 0; t < coarse.mesh.numTriangles(); ++t) {
    const int32_t u = coarse.inputTriangle[t];
    std::set<int32_t> a{coarse.mesh.corner(t, 0), coarse.mesh.corner(t, 1), coarse.mesh.corner(t, 2)};
    std::set<int32_t> b{plate.corner(u, 0), plate.corner(u, 1), plate.corner(u, 2)};
    whole += a == b;
  }
  EXPECT_GT(whole, 0u);
}

// Where the refined result split an input triangle between parts, the border
// is moved onto the input's edges when the seeds allow it, and the terminals
// and Algorithm 1's cycles are carried onto the coarser mesh rather than
// keeping their triangles split (docs/algorithm.md §6.6): fewer input
// triangles shared by two parts, fewer terminal vertices off the input's.
TEST(DecomposePipeline, BordersAndLoopsAreMovedOntoTheInputsEdgesWhereTheSeedsAllow) {
  const Mesh plate = makeGridPlate(6, 6, 1, 1);
  DecomposeResult coarse, refined;
  ASSERT_NO_FATAL_FAILURE(decomposeRefinedAndTakenBack(plate, 36, refined, coarse));
  auto shared = [&](const DecomposeResult& r) {  // input triangles holding pieces of two parts
    std::vector<std::set<int32_t>> labels(plate.numTriangles());
    for (size_t t = 0; t < r.labels.size(); ++t) labels[r.inputTriangle[t]].insert(r.labels[t]);
    return std::count_if(labels.begin(), labels.end(), [](const std::set<int32_t>& l) { return l.size() > 1; });
  };
  auto offInput = [&](const DecomposeResult& r) {  // terminal vertices that are not input vertices
    size_t n = 0;
    for (const auto& loop : r.terminals)
      for (int32_t v : loop) n += v >= static_cast<int32_t>(plate.numVertices());
    return n;
  };
  EXPECT_GT(shared(refined), 0);
  EXPECT_LT(shared(coarse), shared(refined));
  EXPECT_LT(offInput(coarse), offInput(refined));
  EXPECT_EQ(coarse.terminals.size(), 36u);
}

// Rounding the borders needs no genus count of the parts, only the witnesses
// of the seed lemma (docs/algorithm.md §6.6): on coarse grid plates, clean and
// noisy, the rounded result is what the certificate accepts, not the fallback.
TEST(DecomposePipeline, RoundedBordersKeepEveryPartATorusOnCoarseGrids) {
  for (const CoarsePlate& p : {CoarsePlate{5, 5, 0.05}, CoarsePlate{4, 8, 0.0}, CoarsePlate{6, 6, 0.1}}) {
    SCOPED_TRACE(p.name());
    const Mesh plate = p.mesh();
    DecomposeResult r;
    expectTori(plate, p.rows * p.cols, r);
    for (const std::string& w : r.warnings) {
      EXPECT_EQ(w.find("not rounded"), std::string::npos) << w;
      EXPECT_EQ(w.find("kept as it is"), std::string::npos) << w;
    }
    std::vector<std::set<int32_t>> labels(plate.numTriangles());
    for (size_t t = 0; t < r.labels.size(); ++t) labels[r.inputTriangle[t]].insert(r.labels[t]);
    const auto shared =
        std::count_if(labels.begin(), labels.end(), [](const std::set<int32_t>& l) { return l.size() > 1; });
    EXPECT_LT(shared, static_cast<long>(plate.numTriangles() / 4));
  }
}

// When the refinement is taken back, an input triangle stays shared by two
// parts only where it must (docs/algorithm.md §6.6, move 1): giving all its
// pieces to any one of its parts would leave a part that is not one piece of
// genus 1 (counted here from the parts' own faces), or would make the border
// at the triangle longer, or a terminal runs through it and must stay in its
// part. On coarse grid plates, where the seeds need refinement and the
// witnesses alone keep many triangles shared.
TEST(DecomposePipeline, NoInputTriangleStaysSharedThatOneOfItsPartsCouldTakeWhole) {
  for (const CoarsePlate& p : {CoarsePlate{6, 6, 0.0}, CoarsePlate{5, 5, 0.05}, CoarsePlate{4, 8, 0.0}}) {
    SCOPED_TRACE(p.name());
    const Mesh plate = p.mesh();
    DecomposeResult r;
    expectTori(plate, p.rows * p.cols, r);
    ASSERT_EQ(r.inputTriangle.size(), r.mesh.numTriangles()) << "the plate must have been refined";
    std::set<std::pair<int32_t, int32_t>> terminalEdges;
    for (const auto& loop : r.terminals)
      for (size_t k = 0; k < loop.size(); ++k) terminalEdges.insert(std::minmax(loop[k], loop[(k + 1) % loop.size()]));
    std::map<int32_t, std::vector<int32_t>> piecesOf;  // input triangle -> its triangles in r.mesh
    for (size_t f = 0; f < r.mesh.numTriangles(); ++f) piecesOf[r.inputTriangle[f]].push_back(static_cast<int32_t>(f));
    std::map<std::pair<int32_t, int32_t>, std::vector<int32_t>> facesAt;  // edge -> its faces
    for (size_t f = 0; f < r.mesh.numTriangles(); ++f)
      for (int c = 0; c < 3; ++c)
        facesAt[std::minmax(r.mesh.corner(f, c), r.mesh.corner(f, (c + 1) % 3))].push_back(static_cast<int32_t>(f));
    auto borderAt = [&](const std::vector<int32_t>& faces, const std::vector<int32_t>& labels) {
      std::set<std::pair<int32_t, int32_t>> edges;  // the border edges of these faces
      for (int32_t f : faces)
        for (int c = 0; c < 3; ++c) {
          const auto e = std::minmax(r.mesh.corner(f, c), r.mesh.corner(f, (c + 1) % 3));
          for (int32_t g : facesAt[e])
            if (labels[g] != labels[f]) edges.insert(e);
        }
      double length = 0;
      for (const auto& [a, b] : edges) {
        const Vec3 d = r.mesh.position(a) - r.mesh.position(b);
        length += std::sqrt(dot(d, d));
      }
      return length;
    };
    int shared = 0, onTerminal = 0;
    for (const auto& [t, faces] : piecesOf) {
      std::set<int32_t> parts;
      bool terminal = false;
      for (int32_t f : faces) {
        parts.insert(r.labels[f]);
        for (int c = 0; c < 3; ++c)
          terminal = terminal || terminalEdges.count(std::minmax(r.mesh.corner(f, c), r.mesh.corner(f, (c + 1) % 3)));
      }
      if (parts.size() < 2) continue;
      ++shared;
      if (terminal) {
        ++onTerminal;
        continue;
      }
      for (int32_t to : parts) {
        std::vector<int32_t> labels = r.labels;
        for (int32_t f : faces) labels[f] = to;
        bool allTori = true;
        for (int32_t l : parts) {
          const PartCount c = countPart(r.mesh, labels, l);
          allTori = allTori && c.components == 1 && c.genus == 1;
        }
        EXPECT_FALSE(allTori && borderAt(faces, labels) <= borderAt(faces, r.labels))
            << "input triangle " << t << " could go whole to part " << to << " with no longer a border";
      }
    }
    EXPECT_GT(shared, 0) << "no triangle shared: the test would mean nothing";
    EXPECT_LT(onTerminal, shared) << "every shared triangle is on a terminal: the test would mean nothing";
  }
}

// Faces that repeat a vertex are dropped before the decomposition (label -2,
// docs/algorithm.md §1.2) but refined with their neighbours; taking the
// refinement back gives each one back as it was, so it holds no refined
// vertex on its edges and its neighbours stay whole (as in CAD exports, where
// such faces sit all over the mesh).
TEST(DecomposePipeline, AFaceThatRepeatsAVertexComesBackAsOneTriangle) {
  Mesh plate = makeGridPlate(4, 8, 1, 1);
  const size_t real = plate.numTriangles();
  std::vector<size_t> repeats;
  for (size_t t = 0; t < real; t += 5) {
    repeats.push_back(plate.numTriangles());
    plate.triangles.insert(plate.triangles.end(), {plate.corner(t, 0), plate.corner(t, 0), plate.corner(t, 1)});
  }
  DecomposeResult r;
  ASSERT_TRUE(decompose(plate, {}, r).ok());
  EXPECT_TRUE(r.certificate.ok);
  ASSERT_EQ(r.numParts, 32);
  EXPECT_TRUE(std::any_of(r.warnings.begin(), r.warnings.end(),
                          [](const std::string& w) { return w.find("refinement taken back") != std::string::npos; }))
      << "the plate must have been refined for this test to mean anything: "
      << (r.warnings.empty() ? "" : r.warnings.back());
  for (int32_t l = 0; l < r.numParts; ++l) EXPECT_EQ(countPart(r.mesh, r.labels, l).genus, 1) << "part " << l;
  std::map<int32_t, int> pieces;
  for (size_t f = 0; f < r.mesh.numTriangles(); ++f)
    ++pieces[r.inputTriangle.empty() ? static_cast<int32_t>(f) : r.inputTriangle[f]];
  for (size_t t : repeats) {
    EXPECT_EQ(pieces[static_cast<int32_t>(t)], 1) << "input triangle " << t;
  }
  size_t split = 0;  // the real triangles: whole but where a border or a loop needs them split
  for (size_t t = 0; t < real; ++t) split += pieces[static_cast<int32_t>(t)] > 1;
  EXPECT_LT(split, real / 4);
}

// A field of 70 holes close together, coarse (3 cells per unit, one wall layer):
// the seeds collide, the mesh is refined where they do, and every part is a torus.
TEST(DecomposePipeline, AFieldOfSeventyHolesCloseTogetherGivesSeventyTori) {
  DecomposeResult r;
  const Mesh field = makeGridPlate(7, 10, 3, 1);
  expectTori(field, 70, r);
  EXPECT_GT(r.refinementLevels, 0);
  ASSERT_EQ(r.inputTriangle.size(), r.mesh.numTriangles());
  for (int32_t t : r.inputTriangle) ASSERT_TRUE(t >= 0 && t < static_cast<int32_t>(field.numTriangles()));
}

// A crack on a hole's rim (as in CAD exports): the faces at one vertex of the
// rim are missing, so the tunnel's shortest loops run next to a boundary. The
// seed round it holds that boundary's cone whole (docs/algorithm.md §6.3), so
// the plate needs no refinement.
TEST(DecomposePipeline, ABoundaryOnAHolesRimNeedsNoRefinement) {
  const Mesh plate = makeHolePlate(3, 2, 1);
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (size_t v = 0; v < plate.numVertices(); ++v)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], plate.position(v)[k]);
      hi[k] = std::max(hi[k], plate.position(v)[k]);
    }
  // A top-skin vertex on a wall inside the plate's outline: a hole's rim.
  int32_t rim = -1;
  for (size_t t = 0; t < plate.numTriangles() && rim < 0; ++t)
    for (int c = 0; c < 3 && rim < 0; ++c) {
      const int32_t v = plate.corner(t, c), w = plate.corner(t, (c + 1) % 3);
      const Vec3 p = plate.position(v);
      if (p[2] == hi[2] && plate.position(w)[2] < hi[2] && p[0] > lo[0] && p[0] < hi[0] && p[1] > lo[1] && p[1] < hi[1])
        rim = v;
    }
  ASSERT_GE(rim, 0);
  Mesh cracked;
  cracked.positions = plate.positions;
  for (size_t t = 0; t < plate.numTriangles(); ++t)
    if (plate.corner(t, 0) != rim && plate.corner(t, 1) != rim && plate.corner(t, 2) != rim)
      cracked.triangles.insert(cracked.triangles.end(), plate.triangles.begin() + 3 * t,
                               plate.triangles.begin() + 3 * t + 3);
  DecomposeOptions o;
  o.maxRefinements = 0;
  expectTori(plate, 3, o);  // the plate itself has the room
  expectTori(cracked, 3, o);
}

TEST(DecomposePipeline, WithoutRefinementTheCoarseGridIsReportedAsTooCoarse) {
  DecomposeOptions o;
  o.maxRefinements = 0;
  DecomposeResult r;
  const Status s = decompose(makeGridPlate(8, 8, 3, 1), o, r);
  EXPECT_EQ(s.code, Code::SplitFailed) << s.message;
  EXPECT_EQ(r.refinementLevels, 0);
}

// The procedural family again with 1 % vertex noise (sigma = 1 % of the mean edge).
struct NoisyCase {
  const char* name;
  Mesh (*make)();
  int genus;
};
class NoisyFamily : public ::testing::TestWithParam<NoisyCase> {};
TEST_P(NoisyFamily, EveryPartHasGenusOneWithOnePercentNoise) {
  expectTori(addNoise(GetParam().make(), 0.01, 7), GetParam().genus);
}
INSTANTIATE_TEST_SUITE_P(Procedural, NoisyFamily,
                         ::testing::Values(NoisyCase{"torus", [] { return makeTorus(); }, 1},
                                           NoisyCase{"plate2", [] { return makeHolePlate(2); }, 2},
                                           NoisyCase{"plate5", [] { return makeHolePlate(5); }, 5},
                                           NoisyCase{"plate8", [] { return makeHolePlate(8); }, 8},
                                           NoisyCase{"chain4", [] { return makeTorusChain(4); }, 4},
                                           NoisyCase{"trefoil", [] { return makeTrefoil(); }, 1},
                                           NoisyCase{"rings", [] { return makeLinkedRings(); }, 2},
                                           NoisyCase{"dumbbell", [] { return makeDumbbell(); }, 2},
                                           NoisyCase{"grid8x8", [] { return makeGridPlate(8, 8, 6, 1); }, 64}),
                         [](const ::testing::TestParamInfo<NoisyCase>& info) { return std::string(info.param.name); });

TEST(DecomposePipeline, DisjointModeStillGivesTori) {
  DecomposeOptions o;
  o.disjoint = true;
  expectTori(makeHolePlate(4), 4, o);
}

TEST(DecomposePipeline, SphereIsRejectedAsGenusZero) {
  // An octahedron.
  Mesh m;
  m.positions = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  m.triangles = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  DecomposeResult r;
  EXPECT_EQ(decompose(m, {}, r).code, Code::GenusZero);
}

TEST(DecomposePipeline, InputIsNotModifiedAndResultIsDeterministic) {
  const Mesh m = makeHolePlate(3);
  const Mesh copy = m;
  DecomposeResult a, b;
  ASSERT_TRUE(decompose(m, {}, a).ok());
  ASSERT_TRUE(decompose(m, {}, b).ok());
  EXPECT_EQ(m.positions, copy.positions);
  EXPECT_EQ(m.triangles, copy.triangles);
  EXPECT_EQ(a.labels, b.labels);
}

TEST(DecomposePipeline, DumbbellCutLiesOnTheSymmetryPlane) {
  // Paper Fig. 11: two equal tori joined by a tube, mirror-symmetric about x = 0.
  const Mesh m = makeDumbbell();
  DecomposeResult r;
  ASSERT_TRUE(decompose(m, {}, r).ok());
  ASSERT_EQ(r.cuts.size(), 1u);
  double lo = 1e300, hi = -1e300;
  for (size_t v = 0; v < m.numVertices(); ++v)
    lo = std::min(lo, m.positions[3 * v]), hi = std::max(hi, m.positions[3 * v]);
  double meanX = 0;
  for (int32_t v : r.cuts[0]) meanX += r.mesh.positions[3 * v];
  meanX /= r.cuts[0].size();
  EXPECT_LT(std::abs(meanX), 0.02 * (hi - lo)) << "cut centre x = " << meanX;
}

// The rest's genus once a seed is taken, counted near the seed
// (core/seeds/rest_genus.h), against an independent count of the whole rest
// from its own faces (support/part_count.h), on random rests and seeds.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "generate/generate.h"
#include "mesh/halfedges.h"
#include "seeds/rest_genus.h"
#include "support/part_count.h"

using namespace toricut;
using toricut::testing::countPart;

namespace {

// A connected face set grown across edges from `start` over faces with
// free[f] (random order), up to `size` faces.
std::vector<int32_t> growBlob(const Halfedges& he, int32_t start, size_t size, const std::vector<uint8_t>& free,
                              std::mt19937& rng) {
  std::vector<int32_t> blob{start}, frontier{start};
  std::vector<uint8_t> in(free.size(), 0);
  in[start] = 1;
  while (!frontier.empty() && blob.size() < size) {
    const size_t i = rng() % frontier.size();
    const int32_t f = frontier[i];
    bool grew = false;
    for (int k = 0; k < 3 && !grew; ++k) {
      const int32_t t = he.twin[3 * f + ((k + rng()) % 3)];
      if (t < 0 || in[faceOf(t)] || !free[faceOf(t)]) continue;
      in[faceOf(t)] = 1;
      blob.push_back(faceOf(t));
      frontier.push_back(faceOf(t));
      grew = true;
    }
    if (!grew) frontier.erase(frontier.begin() + i);
  }
  return blob;
}

// The genus of the faces with owner < 0 (and below realFaces) minus `taken`,
// counted independently.
int genusOf(const Mesh& m, const std::vector<int32_t>& owner, int32_t realFaces, const std::vector<int32_t>& taken) {
  std::vector<int32_t> labels(m.numTriangles(), 1);
  for (size_t f = 0; f < labels.size(); ++f)
    if (owner[f] < 0 && (realFaces < 0 || static_cast<int32_t>(f) < realFaces)) labels[f] = 0;
  for (int32_t f : taken) labels[f] = 1;
  return countPart(m, labels, 0).genus;
}

void checkRandomRests(const Mesh& m, int32_t virtualFaces, uint32_t seedValue) {
  Halfedges he;
  ASSERT_TRUE(buildHalfedges(m, he).ok());
  const int32_t nf = static_cast<int32_t>(m.numTriangles());
  const int32_t realFaces = virtualFaces > 0 ? nf - virtualFaces : -1;
  std::mt19937 rng(seedValue);
  RestGenusScratch scratch;
  std::vector<int32_t> owner(nf, -1);
  for (uint64_t version = 0; version < 12; ++version) {
    // A new rest: a few random blobs taken.
    std::fill(owner.begin(), owner.end(), -1);
    std::vector<uint8_t> free(nf, 1);
    for (int b = 0; b < 1 + static_cast<int>(version % 6); ++b) {
      const int32_t start = static_cast<int32_t>(rng() % nf);
      if (!free[start]) continue;
      for (int32_t f : growBlob(he, start, 20 + rng() % (nf / 6), free, rng)) {
        owner[f] = b;
        free[f] = 0;
      }
    }
    for (int32_t f = 0; f < nf; ++f)
      if (realFaces >= 0 && f >= realFaces) free[f] = 0;
    const int genusBefore = genusOf(m, owner, realFaces, {});
    const RestFaces rest{&m, &he, &owner, realFaces, version};
    for (int trial = 0; trial < 10; ++trial) {
      int32_t start = static_cast<int32_t>(rng() % nf);
      while (!free[start]) start = static_cast<int32_t>(rng() % nf);
      const std::vector<int32_t> seed = growBlob(he, start, 1 + rng() % (nf / 4), free, rng);
      const int after = genusOf(m, owner, realFaces, seed);
      SCOPED_TRACE("version " + std::to_string(version) + " trial " + std::to_string(trial) + ": seed of " +
                   std::to_string(seed.size()) + " faces, genus " + std::to_string(genusBefore) + " -> " +
                   std::to_string(after));
      EXPECT_TRUE(restGenusAfterIs(rest, seed, genusBefore, after, scratch));
      EXPECT_FALSE(restGenusAfterIs(rest, seed, genusBefore, after - 1, scratch));
      EXPECT_FALSE(restGenusAfterIs(rest, seed, genusBefore, after + 1, scratch));
    }
  }
}

}  // namespace

TEST(RestGenus, CountedNearTheSeedItIsTheGenusOfTheWholeRestOnAGridPlate) {
  checkRandomRests(makeGridPlate(3, 3, 2, 1), 0, 1);
}

TEST(RestGenus, CountedNearTheSeedItIsTheGenusOfTheWholeRestOnAChainOfTori) {
  checkRandomRests(makeTorusChain(4, 16), 0, 2);
}

// The last faces stand for boundary cones (not in the rest), as in the seeds stage.
TEST(RestGenus, CountedNearTheSeedItIsTheGenusOfTheWholeRestWithFacesLeftOut) {
  const Mesh plate = makeHolePlate(4, 2, 1);
  checkRandomRests(plate, static_cast<int32_t>(plate.numTriangles() / 10), 3);
}

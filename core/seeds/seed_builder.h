// The seed builder's state, shared by the files of core/seeds that place the
// seeds (seeds.cpp: set-up, the checks on every seed, terminal and given seeds;
// loop_seeds.cpp: seeds round shortest loops; rip_up.cpp: making room by
// taking seeds up again). Internal to core/seeds: callers use seeds.h.
#pragma once

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "cut/dual_dijkstra.h"
#include "cycles/fundamental_cycles.h"
#include "cycles/shortest_loop.h"
#include "seeds/rest_genus.h"
#include "seeds/seeds.h"
#include "topology/face_topology.h"

namespace toricut {
namespace seeds_detail {

struct LoopSearch;  // the state of one placement of loop seeds (loop_seeds.cpp)

class SeedBuilder {
 public:
  SeedBuilder(const SeedInput& in, SeedSet& out)
      : in_(in),
        mesh_(*in.mesh),
        he_(*in.halfedges),
        numFaces_(static_cast<int32_t>(in.mesh->numTriangles())),
        out_(out),
        loops_(*in.mesh, *in.halfedges, *in.coords),
        dijkstra_(*in.halfedges) {}

  Status run();

 private:
  Status setUp();
  Status placeGivenSeeds();
  Status placeLoopSeeds();
  Status findGivenSeedLoops();
  // The steps of placeLoopSeeds (loop_seeds.cpp), over the state of one search.
  const std::vector<uint8_t>* modeMask(const LoopSearch& ls) const;
  bool loopValid(const LoopSearch& ls, const Cycle& c) const;
  void refreshRoot(LoopSearch& ls, int32_t s);
  void sampleRoots(LoopSearch& ls);
  bool seedOfRoot(LoopSearch& ls, int32_t s, std::vector<int32_t>& seed);
  bool ripUpAtStall(LoopSearch& ls);
  Status loopSeedsExhausted(LoopSearch& ls);
  int32_t smallestCandidate(LoopSearch& ls, std::vector<int32_t>& bestSeed);
  void placeOrSqueeze(LoopSearch& ls, int32_t s, const std::vector<int32_t>& seed);
  bool isVirtual(int32_t f) const { return in_.realFaces >= 0 && f >= in_.realFaces; }
  bool touches(const std::vector<uint8_t>& flag, int32_t f) const {
    return flag[mesh_.corner(f, 0)] || flag[mesh_.corner(f, 1)] || flag[mesh_.corner(f, 2)];
  }
  bool buildSeed(const Cycle& a, std::vector<int32_t>& seed, const std::vector<uint8_t>* within = nullptr);
  // The seed of loop a, if it is a clean one-holed torus.
  bool cleanSeedOf(const Cycle& a, std::vector<int32_t>& seed) { return buildSeed(a, seed) && cleanSeed(seed); }
  bool cleanSeed(const std::vector<int32_t>& seed);
  void closeGaps(std::vector<int32_t>& seed);
  int32_t restGenus();
  bool restGenusAfterIs(const std::vector<int32_t>& seed, int32_t target);
  void place(int32_t k, const std::vector<int32_t>& seed);
  void takeLoop(const Cycle& loop);
  void block(const std::vector<int32_t>& seed);
  std::vector<int32_t> seedsTouching(const std::vector<int32_t>& seed) const;
  void refreshRestMasks();
  bool ripUpFor(const std::vector<int32_t>& squeezed, const Cycle& loop);
  void placeTerminalSeeds();
  // No vertex of the seed is on another seed or on an input boundary: the rest
  // then stays a surface without pinches, the seed meets it along its one
  // boundary loop, and the rest loses exactly one handle (docs/algorithm.md §6.3).
  bool apartFromSeeds(const std::vector<int32_t>& seed) const {
    for (int32_t f : seed)
      if (crowded_[f]) return false;
    return true;
  }
  // A face a strip of terminal current_ may not enter: another terminal's band.
  bool reservedElsewhere(int32_t f) const {
    return !reservedBy_.empty() && reservedBy_[f] >= 0 && reservedBy_[f] != current_;
  }
  bool nearReservedElsewhere(int32_t f) const {
    if (reservedV_.empty()) return false;
    for (int c = 0; c < 3; ++c) {
      const int32_t o = reservedV_[mesh_.corner(f, c)];
      if (o == -2 || (o >= 0 && o != current_)) return true;
    }
    return false;
  }

  const SeedInput& in_;
  const Mesh& mesh_;
  const Halfedges& he_;
  const int32_t numFaces_;
  SeedSet& out_;
  ShortestLoopFinder loops_;
  DualDijkstra dijkstra_;
  FaceTopologyContext topoCtx_;
  std::unique_ptr<FaceSetAnalyzer> analyzer_;
  Gf2Span everything_;  // every class counts: any non-trivial loop is a candidate
  Bits zero_;
  RestGenusScratch restScratch_;
  int32_t restGenus_ = -1;  // the rest's genus, -1 until counted since the rest last changed
  uint64_t restVersion_ = 0;
  void restChanged() {
    restGenus_ = -1;
    ++restVersion_;
  }

  std::vector<int32_t> owner_;  // per face: seed index, -1 in the rest
  std::vector<uint8_t>
      forbidden_;  // per vertex: a cone's apex, or a copy of an input vertex on a loop (no loop passes it)
  std::vector<uint8_t> baseForbidden_, baseForbiddenNear_;  // the same before any loop was taken
  std::vector<std::pair<int32_t, int32_t>> copies_;  // (input vertex, vertex) of the vertices with copies, sorted
  std::vector<uint8_t> blocked_;                     // per vertex: on a seed
  std::vector<int32_t> takenAt_;  // per vertex: the number of seeds placed when a face at it was last taken (0: never)
  int32_t placed_ = 0;            // seeds placed so far
  std::vector<uint8_t> onBoundary_;  // per vertex: on an input boundary (a vertex of a cone)
  std::vector<uint8_t> crowded_,
      baseCrowded_;                     // per face: at a vertex on a seed or on an input boundary; the latter only
  std::vector<double> crossing_;        // per halfedge: distance between the centroids of its two faces
  std::vector<uint8_t> allowed_;        // per vertex: not forbidden, and no face of its star is in a seed
  std::vector<uint8_t> apart_;          // per vertex: it and its ring unblocked (its star keeps off every seed)
  std::vector<uint8_t> forbiddenNear_;  // per vertex: forbidden or next to a forbidden vertex
  uint64_t loopsVersion_ = 0;           // bumped whenever loops are taken (forbidden_ / forbiddenNear_ change)
  // What a loop may use in mode 2 of the loop search (docs/algorithm.md §6.2): the
  // vertices not forbidden nor next to one with a face in the rest, and the edges
  // with the rest on both sides; remade when the rest or the loops have changed.
  std::vector<uint8_t> restVertex_, restEdge_;
  std::pair<uint64_t, uint64_t> restMasksAt_{~0ull, ~0ull};  // (restVersion_, loopsVersion_) they were made at
  std::vector<uint8_t> side_;                                // per face, scratch: 1 left of the loop, 2 right, 3 both
  std::vector<uint8_t> inSet_;                               // per face, scratch
  // While the terminal seeds are placed: per face / vertex, the terminal whose
  // band holds it (-1 none, -2 several vertices' owners), and the terminal routed now.
  std::vector<int32_t> reservedBy_, reservedV_;
  int32_t current_ = -1;
};

}  // namespace seeds_detail
}  // namespace toricut

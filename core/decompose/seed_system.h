// Tori decomposition without min-cuts: g pairwise disjoint one-holed tori
// ("seeds") built one at a time by surgery, then the surface split into their
// geodesic-Voronoi cells. Not in the paper (Chen & Gopi's §5 route is the
// min-cut split of core/cut/split.h); decompose runs this when that route
// fails on a refined mesh (README "Seed system"). The argument:
//   * a simple loop a in the rest R (the surface minus the seeds so far) whose
//     Z2 class in the whole surface is non-zero does not separate R, since it
//     meets every earlier seed's loops zero times and so is independent of them;
//   * so a dual path joins a's two sides outside a's band, and band plus path
//     is a one-holed torus T (checked: one component, genus 1, one boundary
//     loop, no pinch); R minus T has genus one less (checked);
//   * with g seeds placed, the surface minus them is planar, and a Voronoi cell
//     (a seed and the planar pieces it reaches first) has genus exactly 1: at
//     least 1 for the seed inside, at most 1 as the cells' genera add up to g.
// The loop a is the shortest non-trivial loop through one of a set of sample
// roots (Erickson & Whittlesey 2005, core/cycles/shortest_loop.h), taken
// greedily, shortest first, so the seeds are small and leave room for the rest.
// Room runs out on coarse meshes with many handles (cheese.off, g133: 89 seeds
// at refinement level 1). In strict mode the builder then stops, and the caller
// refines the mesh and passes the seeds back in: each is rebuilt inside itself
// from its own shortest loop, about half as wide, so the rest gains room
// (cheese: 89, 111, 124 seeds at levels 1-3, all 133 at level 4). Seeds keep
// their loops a vertex apart from other seeds, so the rest never gets pinched
// and refining it always helps.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cycles/homology.h"
#include "mesh/halfedges.h"
#include "mesh/mesh.h"
#include "mesh/status.h"

namespace toricut {

struct SeedSystemInput {
  // A closed, oriented, connected surface (boundaries coned), its halfedges and
  // Z2 homology coordinates; genus >= 1.
  const Mesh* mesh = nullptr;
  const Halfedges* halfedges = nullptr;
  const HomologyCoords* coords = nullptr;
  std::vector<uint8_t> uncuttable;  // per edge: never cut (cone spokes, input boundaries); seeds keep off them
  int32_t genus = 0;
  int32_t samplesPerGenus = 16;     // sample roots for the loops
  int32_t candidatesPerSeed = 6;    // shortest free loops compared by the size of their seed
  // Seeds placed before (per face: seed index, -1 in the rest; empty for none),
  // e.g. on the mesh before it was refined. They must be pairwise vertex-disjoint
  // one-holed tori.
  std::vector<int32_t> initialOwner;
  // Seeds only a vertex apart from each other (the rest stays a surface without
  // pinches, so refining it always makes room); on a stall the seeds so far are
  // returned in `owner` for the caller to refine and go on.
  bool strict = false;
};

struct SeedSystemResult {
  std::vector<int32_t> faceLabel;  // per face: its part (the cell of seed k)
  std::vector<std::vector<int32_t>> terminals;  // per part: the seed's loop a (a closed vertex loop inside it)
  int32_t seeds = 0;       // seeds placed (== genus on success)
  int32_t rejected = 0;    // candidate loops whose seed failed a check
  std::vector<int32_t> owner;  // per face: seed index or -1, before the fill (on success and on a strict stall)
  bool stalled = false;        // strict mode ran out of room (owner holds the seeds so far)
};

// Fails with SplitFailed (how many seeds were placed, and why no more) when
// the mesh is too coarse for g disjoint seeds; the caller may refine it.
Status splitBySeedSystem(const SeedSystemInput& in, SeedSystemResult& out);

}  // namespace toricut

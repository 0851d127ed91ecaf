// Seeds: g pairwise face-disjoint one-holed tori in a surface of genus g, the
// stage that makes every later partition valid (the seed lemma,
// docs/algorithm.md §6.0): once they exist, every connected face set holding
// all of one seed and no face of another has genus exactly 1, so the min-cuts
// of core/partition only choose where the borders go.
//
// Not in the paper as such: its terminals (paper §5.1, the faces around each
// tunnel) are the bands here, and a band plus a dual strip joining its two
// sides (the handle through the tunnel) is the seed. Seeds are made
//   1. from the terminal tunnels (core/cycles/terminals.h), so the tori are
//      "the region around one hole" as in the paper, and
//   2. where a terminal does not fit, from the shortest non-trivial loops of
//      the rest (Erickson & Whittlesey 2005, core/cycles/shortest_loop.h),
//      taken greedily, shortest first.
// Each seed is checked when placed: one component, genus 1, one boundary loop,
// no pinch; and the rest loses exactly one handle (implied, and not
// recounted, when the seed keeps a vertex apart from every other seed).
// Room runs out on coarse meshes with many handles; the caller then refines the
// rest (where the seeds still to come must fit) and passes the seeds so far
// back in. In strict mode the builder stops as soon as no seed fits a vertex
// apart from the others.
#pragma once

#include <cstdint>
#include <vector>

#include "cycles/homology.h"
#include "mesh/halfedges.h"
#include "mesh/mesh.h"
#include "mesh/status.h"

namespace toricut {

enum class SeedSource : uint8_t { Terminal = 0, Loop = 1 };

struct SeedInput {
  // A closed, oriented, connected surface (boundaries coned), its halfedges and
  // Z2 homology coordinates; genus >= 1.
  const Mesh* mesh = nullptr;
  const Halfedges* halfedges = nullptr;
  const HomologyCoords* coords = nullptr;
  // Faces from here on are the cones' (virtual; -1: none). Seeds hold real faces
  // only, loops keep off the apexes, and the rest's genus is counted on its real
  // faces, where the partition runs (docs/algorithm.md §6.0, §6.3).
  int32_t realFaces = -1;
  int32_t genus = 0;
  // Per vertex (empty: each vertex is its own): the input vertex of which it is
  // one of several copies (a non-manifold vertex split apart), -1 where it is
  // the only one; and per vertex, whether a loop placed before (in another
  // component) passes a copy of its input vertex. Seed loops pass at most one
  // copy of an input vertex, so they are disjoint in the input too, not only on
  // this surface (docs/algorithm.md §7.7 e).
  std::vector<int32_t> copyOf;
  std::vector<uint8_t> copyTaken;
  // Pairwise disjoint, Z2-independent tunnel loops, tried first (may be fewer than genus, or none).
  std::vector<std::vector<int32_t>> terminals;
  int32_t samplesPerGenus = 16;   // sample roots for the shortest loops
  int32_t candidatesPerSeed = 6;  // shortest free loops compared by the size of their seed
  // Seeds placed before (per face: seed index, -1 in the rest; empty for none),
  // e.g. on the mesh before its rest was refined: face-disjoint one-holed tori,
  // kept as they are; and how each was made.
  std::vector<int32_t> initialOwner;
  std::vector<SeedSource> initialSource;
  // Seeds only a vertex apart from each other (the rest stays a surface without
  // pinches, so refining it always makes room); on a stall the seeds so far are
  // returned (SeedSet::stalled) for the caller to refine and go on.
  bool strict = false;
};

struct SeedSet {
  std::vector<int32_t> owner;  // per face: seed index, -1 in the rest (on a failure: the seeds so far)
  std::vector<std::vector<int32_t>>
      loops;                       // per seed: a closed vertex loop inside it (its terminal or its shortest loop)
  std::vector<SeedSource> source;  // per seed: how it was made
  int32_t rejected = 0;            // candidates whose seed failed a check
  int32_t tookMore = 0;            // of those: clean seeds that would have cost the rest more than one handle
  int32_t rippedUp = 0;            // such seeds placed after all, the seeds they touched taken out and placed again
  bool stalled = false;            // strict mode ran out of room
  int32_t count() const { return static_cast<int32_t>(loops.size()); }
  int32_t fromTerminals() const {
    int32_t n = 0;
    for (SeedSource s : source) n += s == SeedSource::Terminal;
    return n;
  }
};

// Fails with SplitFailed (how many seeds were placed, and why no more) when
// the mesh is too coarse for g disjoint seeds; the caller may refine it.
Status placeSeeds(const SeedInput& in, SeedSet& out);

}  // namespace toricut

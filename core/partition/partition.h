// The partition between seeds: the paper's Algorithm 2 (§5.1-5.2) and the
// recursion over all g-1 cuts (§5.3), with the seeds of core/seeds as the
// terminals. Seed i's faces are the source, every other seed's faces the sink,
// and Boost.Graph's Boykov-Kolmogorov max-flow (core/cut/min_cut.h) finds the
// cheapest border under eq. (1)'s capacities. By the seed lemma
// (docs/algorithm.md §6.0) every connected face set holding all of one seed and no
// face of another has genus 1, so each cut is accepted as it comes: the cell
// is the source side's component holding seed i, plus the pieces of the rest
// that hold no seed (each touches the cell across an edge). There is no genus
// bookkeeping, no growth round and no retry; the genus of every cell is still
// counted, as an assertion.
// Each max-flow runs on a window, the seed's geodesic-Voronoi cell among the
// seeds of its region plus a margin of face rings, everything beyond tied to
// the sink (§5.3's cost, made local).
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/halfedges.h"
#include "mesh/mesh.h"
#include "mesh/status.h"

namespace toricut {

struct PartitionInput {
  // An oriented surface, connected across edges (boundaries allowed: the real
  // faces, docs/algorithm.md §6.5), and its halfedges.
  const Mesh* mesh = nullptr;
  const Halfedges* halfedges = nullptr;
  std::vector<double> capacity;  // per edge: eq. (1), > 0 and finite
  std::vector<int32_t> owner;    // per face: its seed (0 .. seeds-1) or -1 (core/seeds/seeds.h)
  int32_t seeds = 0;
  // Disjoint mode (Chambers et al.): edges at an earlier border cost this much
  // more, so later cuts keep off earlier ones (best effort).
  bool disjoint = false;
  double disjointPenalty = 1e3;
  int windowMargin = 8;  // face rings around the seed's Voronoi cell
};

struct PartitionStats {
  int maxFlows = 0;
  long long flowNodes = 0;  // nodes over all max-flow graphs
  int mergedPieces = 0;     // seedless pieces of the rest joined to a cell
};

struct PartitionResult {
  std::vector<int32_t> faceLabel;  // per face: the seed whose cell holds it
  PartitionStats stats;
};

// Fails with InvalidArgument for inconsistent input, and with SplitFailed if a
// cell is not of genus 1 (the seeds were not disjoint one-holed tori).
Status partitionBySeeds(const PartitionInput& in, PartitionResult& out);

}  // namespace toricut

// Z2 homology coordinates from a fixed reference tree-cotree (docs/algorithm.md
// §3.4, after Eppstein 2003): every edge gets a 2g-bit vector so that the class
// of any cycle in H1(M; Z2) is the XOR over its edges. Used to guarantee the
// independence the paper's Algorithm 1 (§4.2) only hopes for, and to pick
// independent terminals (docs/algorithm.md §5).
#pragma once

#include <cstdint>
#include <vector>

#include "cycles/tree_cotree.h"

namespace toricut {

using Bits = std::vector<uint64_t>;

class HomologyCoords {
 public:
  // Reference basis: unit-weight tree-cotree from the first non-virtual vertex.
  // `tc`, when given, is a TreeCotree of the same surface to run (its graphs
  // are then built once for this and Algorithm 1, computeFundamentalCycles).
  HomologyCoords(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& virtualVertex,
                 TreeCotree* tc = nullptr);
  int32_t rank() const { return rank_; }  // 2g
  Bits coords(const Cycle& c) const;      // XOR over the loop's edges
  Bits edgeCoords(int32_t e) const;
  const uint64_t* edgeBits(int32_t e) const { return &bits_[static_cast<size_t>(e) * words_]; }  // words() of them
  int32_t words() const { return words_; }
  // Whether edge e's coordinates are all zero (most edges: the tree's and the
  // cotree's away from the generators' dual paths); one byte per edge, so a
  // search can skip reading the bits.
  bool edgeIsZero(int32_t e) const { return zero_[e] != 0; }

 private:
  const Mesh& mesh_;
  const Halfedges& he_;
  int32_t rank_ = 0, words_ = 0;
  std::vector<uint64_t> bits_;  // words_ per edge
  std::vector<uint8_t> zero_;   // per edge: all of its words are 0
};

// Incremental GF(2) row echelon form: add() inserts a vector if it is not in
// the span of the ones already inserted, and says whether it was.
class Gf2Span {
 public:
  bool independent(const Bits& v) const;
  bool add(const Bits& v);
  int32_t size() const { return static_cast<int32_t>(rows_.size()); }

 private:
  Bits reduce(Bits v) const;
  std::vector<Bits> rows_;
  std::vector<int32_t> pivots_;
};

}  // namespace toricut

// Shortest homologically independent loop through a basepoint (Erickson &
// Whittlesey 2005, "Greedy optimal homotopy and homology generators", §3: the
// shortest non-trivial loop through x is two shortest paths from x closed by
// one edge). Used to straighten the terminal tunnels of the paper's §5: a loop
// found in the complement of the chosen terminals is replaced by the shortest
// loop, in the allowed region, homologous to it up to the chosen ones (so a
// tunnel stays a tunnel of the same hole), re-rooted on its own far side until
// it stops shrinking (a local shortest loop).
#pragma once

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "cycles/homology.h"
#include "cycles/tree_cotree.h"

namespace toricut {

class ShortestLoopFinder {
 public:
  ShortestLoopFinder(const Mesh& mesh, const Halfedges& he, const HomologyCoords& coords);

  // Shortest non-trivial simple loop through r over vertices with allowed(v), of
  // length at most maxLength, whose Z2 class lies in target + span (homologous
  // to the target up to the chosen loops). Empty if there is none.
  // `edgeAllowed`, when given, filters the edges too.
  Cycle through(int32_t r, const std::function<bool(int32_t)>& allowed, const Gf2Span& span, const Bits& target,
                double maxLength, const std::function<bool(int32_t)>* edgeAllowed = nullptr);
  // The same over the vertices v with allowed[v] != 0 (no call per vertex reached).
  Cycle through(int32_t r, const std::vector<uint8_t>& allowed, const Gf2Span& span, const Bits& target,
                double maxLength);
  // The same over the edges e with edgeAllowed[e] != 0 too.
  Cycle through(int32_t r, const std::vector<uint8_t>& allowed, const std::vector<uint8_t>& edgeAllowed,
                const Gf2Span& span, const Bits& target, double maxLength);

  // Starting from loop c: the shortest loop in c's class + span through one of
  // its allowed vertices (allowed[v] != 0), then through the far side of each
  // new loop, while it gets shorter (at most `rounds` re-roots). Returns c
  // itself if nothing shorter (or nothing allowed) is found.
  Cycle shorten(const Cycle& c, const std::vector<uint8_t>& allowed, const Gf2Span& span, int rounds = 3);

 private:
  template <class Allowed, class EdgeAllowed>
  Cycle search(int32_t r, const Allowed& allowed, const EdgeAllowed& edgeAllowed, const Gf2Span& span,
               const Bits& target, double maxLength);
  static bool anyEdge(int32_t) { return true; }

  const Mesh& mesh_;
  const Halfedges& he_;
  const HomologyCoords& coords_;
  int32_t words_ = 0;
  std::vector<double> edgeLength_;  // per edge
  // Per vertex, together (one cache line touched per vertex a search reaches,
  // not four): distance, the halfedge into v from its parent (-1 at the root),
  // and the stamps of the search that settled and reached it.
  struct VertexState {
    double dist = 0.0;
    int32_t parentHalfedge = -1;
    uint32_t settled = 0, mark = 0;
  };
  std::vector<VertexState> state_;
  uint32_t stamp_ = 0;
  std::vector<uint64_t> potential_;  // words_ per vertex: class of the tree path from the root
  // Scratch reused by every call (no per-call allocation): the Dijkstra queue,
  // the closing-edge candidates (both min-heaps), a class and a path.
  std::vector<std::pair<double, int32_t>> queue_, closing_;
  Bits cls_;
  std::vector<int32_t> fromB_;
};

}  // namespace toricut

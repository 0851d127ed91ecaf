// Cycle tightening: homotopy-preserving local shortening (the paper's
// "localized" cycles, paper §4.2 via [CJG18]; docs/algorithm.md §3.8). A window
// of consecutive loop vertices is replaced by a shorter path inside the star of
// its interior vertices, but only when that star is an embedded disk (one
// component, Euler characteristic 1, one boundary loop, no pinch vertex), so
// old and new paths are homotopic and the loop keeps its class.
#pragma once

#include <cstdint>
#include <vector>

#include "cycles/tree_cotree.h"
#include "topology/face_topology.h"

namespace toricut {

class CycleTightener {
 public:
  // Loops never pass through forbidden vertices (cone apexes).
  CycleTightener(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& forbidden);
  // Returns the tightened loop (simple, same homotopy class); at most `passes` sweeps.
  Cycle tighten(const Cycle& c, int window = 8, int passes = 20);

 private:
  // c's vertices must be stamped (stampCycle) when it is called.
  bool shorterPath(const Cycle& c, size_t start, int window, std::vector<int32_t>& path);

  const Mesh& mesh_;
  const Halfedges& he_;
  const std::vector<uint8_t>& forbidden_;
  FaceTopologyContext ctx_;
  FaceSetAnalyzer analyzer_;
  std::vector<uint32_t> onCycle_, inDisk_, faceMark_, seen_;
  uint32_t stamp_ = 0;
  // onCycle_[v] == cycleStamp_: v is on the loop being tightened; stamped by
  // tighten() once per version of the loop, not by every window's search.
  uint32_t cycleStamp_ = 0;
  void stampCycle(const Cycle& c);
  std::vector<double> dist_;
  std::vector<int32_t> prev_;
};

}  // namespace toricut

// Reported vertex loops (cut pieces, tunnel/handle cycles) turned into the
// oracle's own edges, with the well-formedness checks of docs/algorithm.md §7.5
// and §7.7 a: ids in range, consecutive vertices joined by a mesh edge, and (on
// bow-tie vertices) consecutive edges meeting in the same vertex copy.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "verify/oracle_mesh.h"
#include "verify/wedge_topology.h"

namespace toricut {
namespace oracle {

struct LoopEdges {
  std::vector<int32_t> welded;  // the loop's vertices, welded ids (a repeated closing vertex removed)
  std::vector<int32_t> edges;   // edge i joins welded[i] and welded[i+1] (and, if closed, last and first)
  bool closed = false;          // the closing edge exists and was appended
};

// `closeIfPossible`: a loop whose last and first vertices are joined by an
// edge (or repeat) is closed; otherwise it is an open chain. Returns an empty
// string on success, else what is wrong (first defect only).
std::string loopEdges(const OracleMesh& mesh, const GroupTopology& components,
                      const std::vector<int32_t>& inputVertices, size_t numInputVertices, LoopEdges& out,
                      int declaredClosed = -1);

}  // namespace oracle
}  // namespace toricut

// O-2/O-3 core routine of the certificate (docs/algorithm.md §7.3): the
// topology of face sets *as their own surfaces*. Every group of faces (a
// component, or a part = label class) is cut open along the edges where its
// faces meet faces of another group; a vertex then splits into one copy
// ("wedge") per fan of group faces joined through edges whose both faces are in
// the group. So a part that touches itself at a single vertex counts that
// vertex twice, as the cut-open surface does. chi = wedges - edges + faces;
// boundary loops are the cycles of the permutation wedge -> wedge given by the
// group's boundary halfedges.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "verify/oracle_mesh.h"

namespace toricut {
namespace oracle {

struct GroupTopology {
  std::vector<int64_t> wedges, edges, faces, boundaryLoops;  // per group
  std::vector<int32_t> pieces;                               // per group: edge-connected pieces of its faces
  std::vector<int32_t> cornerWedge;  // per corner 3f+i: its wedge id (-1 for faces outside every group)
  int32_t numWedges = 0;
  bool surface = true;  // every wedge has at most one outgoing boundary halfedge and loops close
  std::string defect;

  int64_t euler(int32_t g) const { return wedges[g] - edges[g] + faces[g]; }
};

// groupOfFace[f] in [0, numGroups) or -1 (face belongs to no group). O(F).
GroupTopology groupTopology(const OracleMesh& mesh, const std::vector<int32_t>& groupOfFace, int32_t numGroups);

}  // namespace oracle
}  // namespace toricut

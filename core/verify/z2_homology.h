// O-7b of the certificate (docs/algorithm.md §7.7 b, §3.4): Z2 homology
// coordinates of closed edge loops from the oracle's own reference tree-cotree.
// The oracle cones every boundary loop of its own copy (one apex per loop,
// after bow-tie vertices are split into wedges) so the basis lives on a closed
// surface; the primal tree is a BFS tree on real edges with each apex hung on
// one spoke, the other spokes are taken into the dual cotree first, so no
// generator is a spoke. Each edge gets a 2g-bit vector h(e): e_k on the k-th
// generator, 0 on tree edges, and on cotree edges the XOR of the other two
// edges of the child face, processed leaves-first. A loop's coordinates are the
// XOR of h over its edges.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "verify/oracle_mesh.h"
#include "verify/wedge_topology.h"

namespace toricut {
namespace oracle {

struct Z2Coordinates {
  std::vector<int32_t> generatorsPerComponent;  // = 2 g_c on a correct count
  int32_t numGenerators = 0;                    // all components together
  std::vector<std::vector<uint64_t>> coords;    // per loop: numGenerators bits
  std::vector<std::string> selfTestFailures;    // the oracle's own consistency checks
};

// components: groupTopology with groupOfFace = componentOf. loops: per loop,
// its undirected edge ids. Time O(F * ceil(2g / 64) + sum |loop|), memory O(F)
// (the bit vectors are computed 64 generators at a time).
Z2Coordinates z2Coordinates(const OracleMesh& mesh, const GroupTopology& components,
                            const std::vector<std::vector<int32_t>>& loops);

// Rank over GF(2) of bit vectors of equal length.
int32_t rankGF2(std::vector<std::vector<uint64_t>> rows);

}  // namespace oracle
}  // namespace toricut

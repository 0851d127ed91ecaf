// Handle strips for all terminals at once, pairwise apart (no shared vertex):
// negotiated-congestion routing (PathFinder, McMurchie & Ebeling, FPGA '95).
// The handle reservation of Algorithm 2's seeds (shared/design/algorithm.md
// §6.5) routed one strip after the other; on hole fields (a connector's pin
// field, a cheese) the first strips wall in the rest although disjoint strips
// exist. Here every strip is routed, vertices used by several strips get
// dearer round after round (the present overuse, and a history that remembers
// contested vertices), and the contested strips are routed again until none
// share a vertex.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "mesh/halfedges.h"
#include "mesh/mesh.h"

namespace toricut {

struct StripNet {
  std::vector<int32_t> from, to;  // faces: a strip runs from one of `from` to one of `to`
};

// What two strips may not share: a vertex (apart, the default) or a face (they
// may touch along edges and at vertices).
enum class StripsApart { ByVertex, ByFace };

struct StripRouting {
  std::vector<std::vector<int32_t>> strips;  // per net: its faces (sorted), empty when not routed
  int rounds = 0;     // negotiation rounds run
  int contested = 0;  // vertices (faces) still shared when it stopped (0: all strips apart)
};

// allowed(net, f): hard limits per net; cost(net, h) > 0: the price of the step
// faceOf(h) -> faceOf(twin(h)). When vertices stay contested after maxRounds,
// a conflict-free subset is kept (nets in `order`, first come first kept).
StripRouting routeStripsApart(const Mesh& mesh, const Halfedges& he, const std::vector<StripNet>& nets,
                              const std::vector<int32_t>& order,
                              const std::function<bool(int32_t, int32_t)>& allowed,
                              const std::function<double(int32_t, int32_t)>& cost, int maxRounds = 30,
                              StripsApart apart = StripsApart::ByVertex);

}  // namespace toricut

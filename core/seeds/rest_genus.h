// The rest's genus once a seed is taken from it, counted near the seed
// (docs/algorithm.md §6.3): the seeds stage asks this of every candidate seed
// that touches another seed, and a count over the whole rest made that the
// stage's largest cost on fields of holes.
//
// The rest R is a face set taken as its own surface (wedges, as in
// core/topology/face_topology.h): genus(R) = (2C - chi - B) / 2 with C
// components, chi = F - E_int + (vertices whose whole fan is in R) and B
// boundary loops. Taking a connected seed S from R changes
//   chi by -|S| + (edges of R at a face of S) - (full vertices of S),
//   B   by the loops through S's vertices after, less those before (every
//       other loop keeps its halfedges and their successors),
//   C   by k - 1, k the components of R \ S next to S (every component of
//       R \ S not next to S is one of R's).
// R's boundary loops are numbered once per version of R; a call then walks
// the loops of R \ S only at S's vertices, jumping along R's loops between,
// and, when the count needs it, counts k by searches from the faces next to
// S, grown in turn, which stop once all but one have met or run dry.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/halfedges.h"
#include "mesh/mesh.h"

namespace toricut {

// The rest: faces f with owner[f] < 0 and f < realFaces (realFaces < 0: all).
struct RestFaces {
  const Mesh* mesh = nullptr;
  const Halfedges* halfedges = nullptr;
  const std::vector<int32_t>* owner = nullptr;
  int32_t realFaces = -1;
  uint64_t version = 0;  // changed by the caller whenever the rest changes
};

// Per-mesh scratch, sized once; every call leaves it ready for the next.
struct RestGenusScratch {
  std::vector<uint8_t> inSeed;         // per face
  std::vector<uint32_t> loopStamp;     // per halfedge: walked in this call
  std::vector<int32_t> loopOf, posOf;  // per halfedge on R's boundary: its loop, and its place along it (else -1)
  uint64_t labelled = ~uint64_t{0};    // the rest's version the loops were numbered for
  std::vector<uint32_t> faceStamp;     // per face: reached by a search in this call
  std::vector<int32_t> region;         // per face, valid where faceStamp is current: its search
  std::vector<uint8_t> vertexSeen;     // per vertex
  uint32_t stamp = 0;
};

// Whether R \ seed has genus `target` (summed over its components), given R's
// genus. `seed`: distinct faces of R, connected across edges, of genus >= 1.
bool restGenusAfterIs(const RestFaces& rest, const std::vector<int32_t>& seed, int32_t genusBefore, int32_t target,
                      RestGenusScratch& scratch);

}  // namespace toricut

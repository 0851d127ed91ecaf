// Components and cut-open topology of face sets of a triangle mesh (the
// "wedge" construction of docs/algorithm.md §7.3), computed in time
// proportional to the set, not the mesh: the seeds analyse many small face sets
// (candidate seeds) and some large ones (the rest) per seed.
//
// For a face set P taken as its own surface (cut open along its border):
//   wedges(v) = corners_P(v) - interiorEdges_P(v) + [the whole closed fan of v is in P]
// so V_P = 3F - 2E_int + full and, with 3F = 2E_int + E_bnd,
//   chi_P = V_P - E_P + F_P = F - E_int + full.
// Boundary loops are the cycles of "next boundary halfedge of P" (rotate around
// the head vertex through P-interior edges), which is the wedge permutation.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/halfedges.h"
#include "mesh/mesh.h"

namespace toricut {

// Topology of a face set taken as its own surface, cut open along its border
// (vertex copies per fan: "wedges").
struct PartTopology {
  int32_t vertices = 0, edges = 0, faces = 0, boundaryLoops = 0, components = 0;
  int32_t euler() const { return vertices - edges + faces; }
  int32_t genus() const { return (2 * components - euler() - boundaryLoops) / 2; }  // summed over components
};
// inPart[f] != 0 marks the faces of the part.
PartTopology partTopology(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& inPart);

// Per-vertex facts about the mesh that the analysis needs, computed once.
struct FaceTopologyContext {
  const Mesh* mesh = nullptr;
  const Halfedges* he = nullptr;
  std::vector<int32_t> valence;       // faces around each vertex
  std::vector<uint8_t> meshBoundary;  // vertex lies on a boundary of the mesh itself
};
void buildFaceTopologyContext(const Mesh& mesh, const Halfedges& he, FaceTopologyContext& ctx);

// Result of one analysis; component ids index `components`.
struct FaceSetComponents {
  std::vector<PartTopology> components;  // per component (each has components = 1)
  // componentOf[f] for the faces of the analysed list (other entries are stale).
  const std::vector<int32_t>* componentOf = nullptr;
};

// Reusable scratch (sized to the mesh once; every call resets only what it touched).
class FaceSetAnalyzer {
 public:
  explicit FaceSetAnalyzer(const FaceTopologyContext& ctx);

  // Analyses the faces in `faces` (distinct ids); `member(f)` must be true exactly
  // for them. Labels components by breadth-first search across P-interior edges
  // in list order, so component 0 holds faces[0] (deterministic).
  template <class Member>
  FaceSetComponents analyze(const std::vector<int32_t>& faces, Member&& member);

  const std::vector<int32_t>& componentOf() const { return componentOf_; }

 private:
  const FaceTopologyContext& ctx_;
  std::vector<int32_t> componentOf_;  // per face
  std::vector<int32_t> cornerCount_;  // per vertex, zero between calls
  std::vector<uint32_t> heStamp_;     // per halfedge: visited in the loop walk
  uint32_t stamp_ = 0;
  std::vector<int32_t> queue_;
};

template <class Member>
FaceSetComponents FaceSetAnalyzer::analyze(const std::vector<int32_t>& faces, Member&& member) {
  const Mesh& mesh = *ctx_.mesh;
  const Halfedges& he = *ctx_.he;
  FaceSetComponents out;
  out.componentOf = &componentOf_;
  for (int32_t f : faces) componentOf_[f] = -1;
  // 1. Components: BFS across edges whose both faces are in P.
  for (int32_t f0 : faces) {
    if (componentOf_[f0] >= 0) continue;
    const int32_t c = static_cast<int32_t>(out.components.size());
    out.components.push_back(PartTopology{});
    out.components.back().components = 1;
    componentOf_[f0] = c;
    queue_.clear();
    queue_.push_back(f0);
    for (size_t q = 0; q < queue_.size(); ++q) {
      const int32_t f = queue_[q];
      for (int k = 0; k < 3; ++k) {
        const int32_t t = he.twin[3 * f + k];
        if (t < 0) continue;
        const int32_t g = faceOf(t);
        if (componentOf_[g] < 0 && member(g)) {
          componentOf_[g] = c;
          queue_.push_back(g);
        }
      }
    }
  }
  // 2. Faces, interior edges, boundary edges; corner counts for the full-fan test.
  for (int32_t f : faces) {
    PartTopology& p = out.components[componentOf_[f]];
    ++p.faces;
    for (int k = 0; k < 3; ++k) {
      const int32_t h = 3 * f + k;
      const int32_t t = he.twin[h];
      if (t >= 0 && member(faceOf(t))) {
        if (h < t) ++p.edges;
      } else {
        ++p.edges;
      }
      ++cornerCount_[mesh.triangles[h]];
    }
  }
  // 3. Wedges = boundary edges + vertices whose whole closed fan is in P (see top).
  for (int32_t f : faces) {
    PartTopology& p = out.components[componentOf_[f]];
    for (int k = 0; k < 3; ++k) {
      const int32_t h = 3 * f + k;
      const int32_t v = mesh.triangles[h];
      if (cornerCount_[v] > 0) {
        if (cornerCount_[v] == ctx_.valence[v] && !ctx_.meshBoundary[v]) ++p.vertices;
        cornerCount_[v] = 0;  // count each vertex once, and leave the scratch clean
      }
      const int32_t t = he.twin[h];
      if (t < 0 || !member(faceOf(t))) ++p.vertices;  // one wedge per boundary halfedge tail
    }
  }
  // 4. Boundary loops: cycles of the next-boundary-halfedge permutation.
  if (++stamp_ == 0) {
    std::fill(heStamp_.begin(), heStamp_.end(), 0u);
    stamp_ = 1;
  }
  auto isBoundary = [&](int32_t h) {
    const int32_t t = he.twin[h];
    return t < 0 || !member(faceOf(t));
  };
  for (int32_t f : faces) {
    for (int k = 0; k < 3; ++k) {
      const int32_t h0 = 3 * f + k;
      if (heStamp_[h0] == stamp_ || !isBoundary(h0)) continue;
      ++out.components[componentOf_[f]].boundaryLoops;
      int32_t h = h0;
      do {
        heStamp_[h] = stamp_;
        int32_t n = nextHalfedge(h);
        while (!isBoundary(n)) n = nextHalfedge(he.twin[n]);
        h = n;
      } while (h != h0);
    }
  }
  return out;
}

// Whether `faces` (distinct ids) are a one-holed torus embedded without pinches:
// one component of genus 1 with one boundary loop, and as many wedges as
// distinct vertices. `mark` is per-face scratch, all zero, and left so.
bool isEmbeddedOneHoledTorus(FaceSetAnalyzer& analyzer, const Mesh& mesh, const std::vector<int32_t>& faces,
                             std::vector<uint8_t>& mark);

}  // namespace toricut

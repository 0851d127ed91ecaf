// The diagnosis report (`toricut info`): what is in a welded mesh and whether it
// can be decomposed. Unlike prepare() it never fails -- it is computed for
// non-manifold and non-orientable meshes too, marking genus undefined there.
// JSON schema: docs/info-schema.md.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "io/read.h"
#include "mesh/mesh.h"
#include "mesh/status.h"
#include "topology/repairs.h"

namespace toricut {

// One face-connected component (bow-tie vertices split, as prepare() does).
struct ReportComponent {
  int32_t faces = 0, vertices = 0, edges = 0;
  int32_t boundaryEdges = 0, boundaryLoops = 0;
  int64_t euler = 0;
  bool manifold = true;  // no edge with more than two faces (two-sided pairs already dropped)
  // No orientation conflict over its two-face edges. For a non-manifold
  // component without a conflict orientability is undefined (JSON null): an
  // edge with more than two faces has no "other side" to agree with.
  bool orientable = true;
  bool genusDefined = true;
  int32_t genus = 0;  // valid when genusDefined
  std::string genusUndefinedReason;
  ComponentRepairs repaired;  // faces dropped next to it, vertices split in it (topology/repairs.h)
};

struct Report {
  // After welding, over the faces that remain (no repeated vertex, no duplicate,
  // no two-sided pair).
  int64_t vertices = 0;  // welded vertices used by those faces
  int64_t edges = 0;
  int64_t faces = 0;
  int64_t inputTriangles = 0;          // before dropping anything
  int64_t unreferencedVertices = 0;    // welded vertices no remaining face uses
  int64_t invalidFaces = 0;            // faces naming a vertex that does not exist (dropped)
  int64_t degenerateFaces = 0;         // repeated vertex (dropped)
  int64_t zeroAreaFaces = 0;           // kept, but area <= kZeroAreaFraction * (mean edge length)^2
  int64_t duplicateFaces = 0;          // same vertices and orientation as an earlier face (dropped)
  int64_t oppositeDuplicateFaces = 0;  // pairs: same vertices as an earlier face, opposite orientation
  int64_t twoSidedFaces = 0;           // the faces of those pairs (2 per pair, dropped)
  int64_t detachedDroppedFaces = 0;    // dropped faces sharing no vertex with a kept face
  int64_t boundaryEdges = 0;           // edges with exactly one face
  int64_t boundaryLoops = 0;
  int64_t nonManifoldEdges = 0;                               // edges with more than two faces
  std::vector<std::array<int32_t, 2>> firstNonManifoldEdges;  // up to kListed, ascending
  int64_t nonManifoldVertices = 0;                            // more than one fan, or on a non-manifold edge
  std::vector<int32_t> firstNonManifoldVertices;              // up to kListed, ascending
  int64_t splitVertices = 0;                                  // extra copies made for vertices with several fans
  bool orientable = true;                                     // no component has an orientation conflict
  bool orientabilityDefined = true;  // false when orientable but some component is not a manifold
  bool consistentlyOriented = true;  // every two-face edge is traversed oppositely by its faces
  int64_t inconsistentEdges = 0;     // two-face edges traversed the same way by both faces
  bool flippedFacesDefined = false;  // only when prepare() succeeds
  int64_t flippedFaces = 0;          // faces prepare() reverses (consistent, then outward)
  int64_t euler = 0;                 // V - E + F of the welded mesh (before bow-tie splitting)
  std::vector<ReportComponent> components;
  bool genusDefined = true;
  int64_t genus = 0;  // sum over components, valid when genusDefined
  bool hasBoundingBox = false;
  Vec3 boundingBoxMin{0, 0, 0}, boundingBoxMax{0, 0, 0};
  bool decomposable = false;
  Code reasonCode = Code::Ok;         // why not decomposable (Ok when decomposable)
  std::string reason;                 // in words a user understands
  std::vector<std::string> warnings;  // the reader's, then the diagnosis'

  static constexpr size_t kListed = 10;
  static constexpr double kZeroAreaFraction = 1e-14;
};

// On std::bad_alloc the report is empty with reasonCode OutOfMemory.
Report diagnose(const Mesh& welded, const ReadInfo& info);

// Stable JSON (docs/info-schema.md): {"ok":true,"input":{...},"mesh":{...},...}.
std::string reportToJson(const Report& report, const ReadInfo& info);

// {"degenerateFaces","duplicateFaces","twoSidedFaces","splitVertices"}: the
// "repaired" object of a component in info's and decompose's JSON.
std::string repairsToJsonText(const ComponentRepairs& repaired);

}  // namespace toricut

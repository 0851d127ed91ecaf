// The diagnosis report of `toricut info` (docs/info-schema.md): counts, defects
// and per-component genus of a welded mesh, from the same tolerant building
// blocks prepare() uses (docs/algorithm.md §1),
// plus prepare() itself to decide whether the mesh can be decomposed.
#include "topology/report.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <string>

#include "mesh/halfedges.h"
#include "topology/component_topology.h"
#include "topology/edge_table.h"
#include "topology/face_filter.h"
#include "topology/face_orientation.h"
#include "topology/prepare.h"
#include "topology/repairs.h"
#include "topology/vertex_fans.h"

namespace toricut {
namespace {

std::string plural(int64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

void countZeroArea(const Mesh& mesh, const FaceFilter& filter, const EdgeTable& edges, Report& r) {
  if (edges.numEdges() == 0) return;
  double total = 0;
  for (int32_t e = 0; e < edges.numEdges(); ++e) total += norm(mesh.position(edges.hi[e]) - mesh.position(edges.lo[e]));
  const double mean = total / edges.numEdges();
  // Relative to the mean edge length, so the test does not depend on the model's units.
  const double limit = Report::kZeroAreaFraction * mean * mean;
  for (size_t t = 0; t < mesh.numTriangles(); ++t) {
    if (!filter.keep[t]) continue;
    const Vec3 a = mesh.position(mesh.corner(t, 0));
    const double area = 0.5 * norm(cross(mesh.position(mesh.corner(t, 1)) - a, mesh.position(mesh.corner(t, 2)) - a));
    if (!(area > limit)) ++r.zeroAreaFaces;
  }
}

void markNonManifoldVertices(const EdgeTable& edges, const VertexFans& fans, size_t numVertices, Report& r) {
  std::vector<char> bad(numVertices, 0);
  for (int32_t v : fans.multiFan) bad[v] = 1;
  for (int32_t e = 0; e < edges.numEdges(); ++e) {
    if (edges.degree(e) <= 2) continue;
    if (++r.nonManifoldEdges <= int64_t(Report::kListed)) r.firstNonManifoldEdges.push_back({edges.lo[e], edges.hi[e]});
    bad[edges.lo[e]] = bad[edges.hi[e]] = 1;
  }
  for (size_t v = 0; v < numVertices; ++v) {
    if (!bad[v]) continue;
    if (++r.nonManifoldVertices <= int64_t(Report::kListed)) r.firstNonManifoldVertices.push_back(int32_t(v));
  }
}

void fillComponents(const Mesh& mesh, const FaceFilter& filter, const EdgeTable& edges,
                    const FaceOrientation& orientation, const ComponentTopology& topo, Report& r) {
  r.components.resize(orientation.numComponents);
  std::vector<int32_t> firstBadEdge(orientation.numComponents, -1);
  for (int32_t e = 0; e < edges.numEdges(); ++e) {
    const int32_t c = orientation.component[faceOf(edges.halfedges[edges.offset[e]])];
    if (edges.degree(e) > 2 && firstBadEdge[c] < 0) firstBadEdge[c] = e;
  }
  r.genusDefined = true;
  r.genus = 0;
  for (int32_t c = 0; c < orientation.numComponents; ++c) {
    const ComponentCounts& k = topo.components[c];
    ReportComponent& out = r.components[c];
    out.faces = k.numFaces;
    out.vertices = k.numVertices;
    out.edges = k.numEdges;
    out.boundaryEdges = k.boundaryEdges;
    out.boundaryLoops = k.boundaryLoops;
    out.euler = k.euler();
    out.manifold = firstBadEdge[c] < 0;
    out.orientable = orientation.conflictFace[c] < 0;
    out.genusDefined = out.manifold && out.orientable;
    if (firstBadEdge[c] >= 0) {
      const int32_t e = firstBadEdge[c];
      out.genusUndefinedReason = "not a manifold: edge " + std::to_string(edges.lo[e]) + "-" +
                                 std::to_string(edges.hi[e]) + " is shared by " + std::to_string(edges.degree(e)) +
                                 " faces";
    } else if (!out.orientable) {
      out.genusUndefinedReason = "not orientable: orientation cannot be made consistent at face " +
                                 std::to_string(orientation.conflictFace[c]);
    } else {
      out.genus = static_cast<int32_t>(k.twiceGenus() / 2);
      r.genus += out.genus;
    }
    if (!out.genusDefined) r.genusDefined = false;
    if (!out.orientable) r.orientable = false;
    if (!out.manifold) r.orientabilityDefined = false;
  }
  if (!r.orientable) r.orientabilityDefined = true;  // one conflict decides it
  if (!r.genusDefined) r.genus = 0;
}

// The decision and its reason are prepareForDecomposition()'s, the function
// decompose() runs (topology/prepare.h): `info` and `decompose` accept and
// refuse the same meshes with the same code and message.
void decide(const Mesh& welded, Report& r, PreparedMesh& prepared, bool& prepared_ok) {
  const Status status = prepareForDecomposition(welded, prepared);
  prepared_ok = status.ok() || status.code == Code::GenusZero;
  if (prepared_ok) {
    r.flippedFacesDefined = true;
    r.flippedFaces = prepared.flippedFaces;
  }
  if (!status.ok()) {
    r.decomposable = false;
    r.reasonCode = status.code;
    r.reason = status.message;
    return;
  }
  int64_t positive = 0;
  for (const ReportComponent& c : r.components) positive += c.genus > 0 ? 1 : 0;
  r.decomposable = true;
  r.reasonCode = Code::Ok;
  r.reason =
      "genus " + std::to_string(r.genus) + ": can be cut into " + plural(r.genus, "part", "parts") + " of genus 1";
  if (r.components.size() > 1)
    r.reason += " (" + plural(positive, "component", "components") + " of genus >= 1 out of " +
                std::to_string(r.components.size()) + "; genus-0 components stay whole)";
}

// When preparation got through (decomposable or genus 0), its own repair lines
// (the ones `decompose` reports too); otherwise the same kinds from the counts.
void addWarnings(Report& r, const PreparedMesh* prepared) {
  if (r.unreferencedVertices > 0)
    r.warnings.push_back(plural(r.unreferencedVertices, "vertex is", "vertices are") +
                         " not used by any face (ignored)");
  if (prepared) {
    r.warnings.insert(r.warnings.end(), prepared->warnings.begin(), prepared->warnings.end());
    if (r.zeroAreaFaces > 0)
      r.warnings.push_back(plural(r.zeroAreaFaces, "face has", "faces have") + " zero area (kept)");
    return;
  }
  if (r.twoSidedFaces > 0)
    r.warnings.push_back(plural(r.twoSidedFaces, "face is", "faces are") +
                         " in two-sided pairs (the same triangle twice with opposite orientation; dropped)");
  if (r.degenerateFaces > 0)
    r.warnings.push_back(plural(r.degenerateFaces, "face repeats a vertex", "faces repeat a vertex") + " (dropped)");
  if (r.duplicateFaces > 0)
    r.warnings.push_back(plural(r.duplicateFaces, "face is a duplicate", "faces are duplicates") + " (dropped)");
  if (r.zeroAreaFaces > 0)
    r.warnings.push_back(plural(r.zeroAreaFaces, "face has", "faces have") + " zero area (kept)");
  if (r.splitVertices > 0 && r.nonManifoldEdges == 0)
    r.warnings.push_back(plural(r.nonManifoldVertices, "non-manifold vertex is", "non-manifold vertices are") +
                         " split into one copy per fan (" + plural(r.splitVertices, "extra vertex", "extra vertices") +
                         ")");
  if (r.flippedFacesDefined && r.flippedFaces > 0)
    r.warnings.push_back(plural(r.flippedFaces, "face was", "faces were") + " re-oriented (consistent and outward)");
}

}  // namespace

static Report diagnoseImpl(const Mesh& welded, const ReadInfo& info) {
  Report r;
  r.warnings = info.warnings;
  r.inputTriangles = static_cast<int64_t>(welded.numTriangles());
  const FaceFilter filter = filterFaces(welded);
  r.invalidFaces = filter.invalid;
  r.degenerateFaces = filter.degenerate;
  r.duplicateFaces = filter.duplicate;
  r.oppositeDuplicateFaces = static_cast<int64_t>(filter.oppositePairs.size());
  r.twoSidedFaces = 2 * r.oppositeDuplicateFaces;
  r.faces = r.inputTriangles - filter.invalid - filter.degenerate - filter.duplicate - r.twoSidedFaces;

  const EdgeTable edges = buildEdgeTable(welded, filter.keep);
  r.edges = edges.numEdges();
  for (int32_t e = 0; e < edges.numEdges(); ++e) r.boundaryEdges += edges.degree(e) == 1 ? 1 : 0;
  const VertexFans fans = splitVertexFans(welded, filter.keep, edges);
  r.vertices = fans.numVertices() - fans.extraCopies;
  r.unreferencedVertices = static_cast<int64_t>(welded.numVertices()) - r.vertices;
  r.splitVertices = fans.extraCopies;
  r.euler = r.vertices - r.edges + r.faces;
  markNonManifoldVertices(edges, fans, welded.numVertices(), r);

  const FaceOrientation orientation = orientFaces(welded, filter.keep, edges);
  r.inconsistentEdges = orientation.inconsistentEdges;
  r.consistentlyOriented = orientation.inconsistentEdges == 0;
  const ComponentTopology topo = countComponents(welded, edges, fans, orientation);
  r.boundaryLoops = topo.numLoops;
  fillComponents(welded, filter, edges, orientation, topo, r);
  countZeroArea(welded, filter, edges, r);
  int32_t detached = 0;
  const std::vector<ComponentRepairs> repairs = countComponentRepairs(welded, filter, fans, orientation, detached);
  for (size_t c = 0; c < repairs.size() && c < r.components.size(); ++c) r.components[c].repaired = repairs[c];
  r.detachedDroppedFaces = detached;

  for (int32_t v = 0; v < fans.numVertices(); ++v) {
    const Vec3 p = welded.position(fans.origin[v]);
    for (int k = 0; k < 3; ++k) {
      r.boundingBoxMin[k] = r.hasBoundingBox ? std::min(r.boundingBoxMin[k], p[k]) : p[k];
      r.boundingBoxMax[k] = r.hasBoundingBox ? std::max(r.boundingBoxMax[k], p[k]) : p[k];
    }
    r.hasBoundingBox = true;
  }
  PreparedMesh prepared;
  bool preparedOk = false;
  decide(welded, r, prepared, preparedOk);
  addWarnings(r, preparedOk ? &prepared : nullptr);
  return r;
}

Report diagnose(const Mesh& welded, const ReadInfo& info) {
  try {
    return diagnoseImpl(welded, info);
  } catch (const std::bad_alloc&) {
    Report r;
    r.reasonCode = Code::OutOfMemory;
    r.reason = "out of memory while diagnosing the mesh";
    return r;
  }
}

}  // namespace toricut

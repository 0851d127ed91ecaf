// Input preparation, docs/algorithm.md §1.2–1.6: drop degenerate and
// duplicate faces and two-sided face pairs (docs/robustness.md), reject
// non-manifold edges, split bow-tie vertices, orient
// every component consistently (BFS) and then outward (signed volume of the
// component with its boundary loops coned), count V, E, F, loops and genus.
#include "topology/prepare.h"

#include <algorithm>
#include <new>
#include <string>

#include "mesh/halfedges.h"
#include "topology/component_topology.h"
#include "topology/edge_table.h"
#include "topology/face_filter.h"
#include "topology/face_orientation.h"
#include "topology/vertex_fans.h"

namespace toricut {
namespace {

std::string edgeName(const EdgeTable& edges, int32_t e) {
  return std::to_string(edges.lo[e]) + "-" + std::to_string(edges.hi[e]);
}

std::string plural(int64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string pairName(const FaceFilter& filter) {
  const auto& p = filter.oppositePairs.front();
  return "faces " + std::to_string(p.first) + " and " + std::to_string(p.second);
}

// Two-sided pairs are already dropped (topology/face_filter.h): what remains
// must have at most two faces per edge.
Status checkManifoldEdges(const EdgeTable& edges, const FaceFilter& filter) {
  int32_t count = 0, first = -1;
  for (int32_t e = 0; e < edges.numEdges(); ++e)
    if (edges.degree(e) > 2 && count++ == 0) first = e;
  if (count > 0) {
    std::string faces;
    for (int32_t k = edges.offset[first]; k < edges.offset[first + 1]; ++k)
      faces += (faces.empty() ? "" : ", ") + std::to_string(faceOf(edges.halfedges[k]));
    std::string message = std::to_string(count) + (count == 1 ? " edge is" : " edges are") +
                          " shared by more than two faces (first: edge " + edgeName(edges, first) + " with faces " +
                          faces + ")";
    if (!filter.oppositePairs.empty())
      message += ", even after dropping " +
                 plural(int64_t(filter.oppositePairs.size()), "two-sided face pair", "two-sided face pairs") + " (" +
                 pairName(filter) + " are the same triangle with opposite orientation)";
    return fail(Code::NonManifoldEdge, message);
  }
  return Status::success();
}

// Signed volume of one component, each boundary loop closed by a cone to the
// loop's centroid. Positions are taken relative to `ref` (a point of the
// component): the volume of a closed surface does not depend on the origin, but
// far from the origin the per-face terms are huge and cancel catastrophically.
std::vector<double> coneVolumes(const PreparedMesh& out, const ComponentTopology& topo, const VertexFans& fans,
                                const Halfedges& he) {
  const Mesh& m = out.mesh;
  const size_t nc = out.components.size();
  std::vector<Vec3> ref(nc, Vec3{0, 0, 0});
  std::vector<int32_t> refSet(nc, 0);
  for (size_t t = 0; t < m.numTriangles(); ++t) {
    const int32_t c = out.componentOf[t];
    if (!refSet[c]) {
      ref[c] = m.position(m.corner(t, 0));
      refSet[c] = 1;
    }
  }
  std::vector<Vec3> apex(topo.numLoops, Vec3{0, 0, 0});
  std::vector<int32_t> loopSize(topo.numLoops, 0);
  for (int32_t v = 0; v < fans.numVertices(); ++v) {
    const int32_t l = topo.loopOf[v];
    if (l < 0) continue;
    apex[l] = apex[l] + m.position(v);
    ++loopSize[l];
  }
  for (int32_t l = 0; l < topo.numLoops; ++l) apex[l] = (1.0 / loopSize[l]) * apex[l];

  std::vector<double> volume(nc, 0.0);
  for (int32_t h = 0; h < he.numHalfedges(); ++h) {
    const int32_t t = faceOf(h);
    const int32_t c = out.componentOf[t];
    const Vec3& r = ref[c];
    if (h % 3 == 0) {
      const Vec3 a = m.position(m.corner(t, 0)) - r, b = m.position(m.corner(t, 1)) - r,
                 cc = m.position(m.corner(t, 2)) - r;
      volume[c] += dot(a, cross(b, cc));
    }
    if (he.twin[h] >= 0) continue;
    // Boundary halfedge a->b: the cone face (b, a, apex) closes the hole with the same orientation.
    const int32_t va = tailVertex(m, h), vb = headVertex(m, h);
    const Vec3 a = m.position(va) - r, b = m.position(vb) - r, p = apex[topo.loopOf[va]] - r;
    volume[c] += dot(b, cross(a, p));
  }
  for (double& v : volume) v /= 6.0;
  return volume;
}

// The kept faces with their vertices split per fan and oriented consistently,
// and each component's counts.
void buildPrepared(const Mesh& welded, const FaceFilter& filter, const VertexFans& fans,
                   const FaceOrientation& orientation, const ComponentTopology& topo, int32_t kept, PreparedMesh& out) {
  const int32_t nt = static_cast<int32_t>(welded.numTriangles());
  Mesh& m = out.mesh;
  m.positions.resize(3 * size_t(fans.numVertices()));
  for (int32_t v = 0; v < fans.numVertices(); ++v)
    for (int k = 0; k < 3; ++k) m.positions[3 * size_t(v) + k] = welded.positions[3 * size_t(fans.origin[v]) + k];
  out.vertexOrigin = fans.origin;
  m.triangles.reserve(3 * size_t(kept));
  out.inputTriangle.reserve(kept);
  out.componentOf.reserve(kept);
  for (int32_t t = 0; t < nt; ++t) {
    if (!filter.keep[t]) continue;
    const int32_t a = fans.cornerVertex[3 * t], b = fans.cornerVertex[3 * t + 1], c = fans.cornerVertex[3 * t + 2];
    if (orientation.flip[t]) {
      m.triangles.insert(m.triangles.end(), {a, c, b});
    } else {
      m.triangles.insert(m.triangles.end(), {a, b, c});
    }
    out.inputTriangle.push_back(t);
    out.componentOf.push_back(orientation.component[t]);
  }
  out.components.resize(orientation.numComponents);
  for (int32_t c = 0; c < orientation.numComponents; ++c) {
    const ComponentCounts& k = topo.components[c];
    ComponentInfo& info = out.components[c];
    info.numVertices = k.numVertices;
    info.numEdges = k.numEdges;
    info.numFaces = k.numFaces;
    info.boundaryLoops = k.boundaryLoops;
    info.euler = static_cast<int32_t>(k.euler());
    info.genus = static_cast<int32_t>(k.twiceGenus() / 2);
  }
}

// Outward: the consistent orientation is now a valid halfedge structure; a
// component whose coned volume is negative is flipped.
Status orientOutward(const ComponentTopology& topo, const VertexFans& fans, const FaceOrientation& orientation,
                     PreparedMesh& out) {
  Mesh& m = out.mesh;
  Halfedges he;
  const Status status = buildHalfedges(m, he);
  if (!status.ok()) return status;
  const std::vector<double> volume = coneVolumes(out, topo, fans, he);
  std::vector<char> inward(volume.size(), 0);
  for (size_t c = 0; c < volume.size(); ++c) inward[c] = volume[c] < 0 ? 1 : 0;
  for (size_t i = 0; i < out.inputTriangle.size(); ++i) {
    const int32_t t = out.inputTriangle[i];
    if (inward[out.componentOf[i]]) std::swap(m.triangles[3 * i + 1], m.triangles[3 * i + 2]);
    if (orientation.flip[t] != inward[out.componentOf[i]]) ++out.flippedFaces;
  }
  return Status::success();
}

// What was repaired, counted and said.
void recordRepairs(const Mesh& welded, const FaceFilter& filter, const VertexFans& fans,
                   const FaceOrientation& orientation, PreparedMesh& out) {
  const int32_t twoSided = 2 * static_cast<int32_t>(filter.oppositePairs.size());
  out.droppedDegenerate = filter.degenerate;
  out.droppedDuplicate = filter.duplicate;
  out.droppedTwoSided = twoSided;
  if (!filter.oppositePairs.empty()) out.firstTwoSidedPair = filter.oppositePairs.front();
  out.splitVertices = fans.extraCopies;
  const std::vector<ComponentRepairs> repairs =
      countComponentRepairs(welded, filter, fans, orientation, out.droppedDetached);
  for (size_t c = 0; c < repairs.size() && c < out.components.size(); ++c) out.components[c].repaired = repairs[c];

  if (out.droppedDegenerate > 0)
    out.warnings.push_back(plural(out.droppedDegenerate, "face repeats a vertex", "faces repeat a vertex") +
                           " (dropped)");
  if (out.droppedDuplicate > 0)
    out.warnings.push_back(plural(out.droppedDuplicate, "face is a duplicate", "faces are duplicates") + " (dropped)");
  if (twoSided > 0)
    out.warnings.push_back(plural(twoSided / 2, "two-sided face pair", "two-sided face pairs") +
                           " (the same triangle twice with opposite orientation; first: " + pairName(filter) +
                           ") dropped; what remains is a manifold");
  if (out.splitVertices > 0)
    out.warnings.push_back(
        plural(int64_t(fans.multiFan.size()), "non-manifold vertex is", "non-manifold vertices are") +
        " split into one copy per fan (" + plural(out.splitVertices, "extra vertex", "extra vertices") + ")");
  if (out.flippedFaces > 0)
    out.warnings.push_back(plural(out.flippedFaces, "face was", "faces were") +
                           " re-oriented (consistent and outward)");
}

Status prepareImpl(const Mesh& welded, PreparedMesh& out) {
  out = PreparedMesh{};
  const FaceFilter filter = filterFaces(welded);
  if (filter.invalid > 0)
    return fail(Code::IndexOutOfRange, "face " + std::to_string(filter.firstInvalid) +
                                           " refers to a vertex that does not exist (" +
                                           std::to_string(welded.numVertices()) + " vertices)");
  const EdgeTable edges = buildEdgeTable(welded, filter.keep);
  Status status = checkManifoldEdges(edges, filter);
  if (!status.ok()) return status;

  const FaceOrientation orientation = orientFaces(welded, filter.keep, edges);
  for (int32_t c = 0; c < orientation.numComponents; ++c)
    if (orientation.conflictFace[c] >= 0)
      return fail(Code::NonOrientable,
                  "the surface is not orientable (like a Moebius strip or Klein bottle): "
                  "orientation cannot be made consistent at face " +
                      std::to_string(orientation.conflictFace[c]) + " across edge " +
                      edgeName(edges, orientation.conflictEdge[c]));

  const int32_t nt = static_cast<int32_t>(welded.numTriangles());
  const int32_t twoSided = 2 * static_cast<int32_t>(filter.oppositePairs.size());
  const int32_t kept = nt - filter.degenerate - filter.duplicate - twoSided;
  if (nt == 0) return fail(Code::EmptyInput, "the mesh has no faces");
  if (kept == 0)
    return fail(
        Code::EmptyInput,
        "no faces left after dropping " + plural(filter.degenerate, "degenerate face", "degenerate faces") + ", " +
            plural(filter.duplicate, "duplicate face", "duplicate faces") + " and " +
            plural(twoSided, "two-sided face", "two-sided faces") +
            (twoSided ? " (" + pairName(filter) + " are the same triangle with opposite orientation)" : std::string()));

  const VertexFans fans = splitVertexFans(welded, filter.keep, edges);
  const ComponentTopology topo = countComponents(welded, edges, fans, orientation);
  buildPrepared(welded, filter, fans, orientation, topo, kept, out);
  status = orientOutward(topo, fans, orientation, out);
  if (!status.ok()) return status;
  recordRepairs(welded, filter, fans, orientation, out);
  return Status::success();
}

}  // namespace

Status prepareForDecomposition(const Mesh& welded, PreparedMesh& out) {
  const Status status = prepare(welded, out);
  if (!status.ok()) return status;
  int64_t genus = 0;
  for (const ComponentInfo& c : out.components) genus += std::max(0, c.genus);
  if (genus == 0)
    return fail(Code::GenusZero, out.components.size() == 1 ? "genus 0: nothing to decompose"
                                                            : "every component has genus 0: nothing to decompose");
  return Status::success();
}

Status prepare(const Mesh& welded, PreparedMesh& out) {
  try {
    const Status status = prepareImpl(welded, out);
    if (!status.ok()) out = PreparedMesh{};
    return status;
  } catch (const std::bad_alloc&) {
    out = PreparedMesh{};
    return fail(Code::OutOfMemory, "out of memory while preparing the mesh");
  }
}

void keepReportOnly(PreparedMesh& p) {
  p.mesh = Mesh();  // move-assigned from empty ones: `= {}` would keep the capacity
  p.inputTriangle = std::vector<int32_t>();
  p.vertexOrigin = std::vector<int32_t>();
  p.componentOf = std::vector<int32_t>();
}

}  // namespace toricut

#include "topology/face_topology.h"

#include <algorithm>

namespace toricut {

void buildFaceTopologyContext(const Mesh& mesh, const Halfedges& he, FaceTopologyContext& ctx) {
  ctx.mesh = &mesh;
  ctx.he = &he;
  const size_t nv = mesh.numVertices();
  ctx.valence.assign(nv, 0);
  ctx.meshBoundary.assign(nv, 0);
  for (int32_t h = 0; h < static_cast<int32_t>(mesh.triangles.size()); ++h) {
    ++ctx.valence[mesh.triangles[h]];
    if (he.twin[h] < 0) {
      ctx.meshBoundary[tailVertex(mesh, h)] = 1;
      ctx.meshBoundary[headVertex(mesh, h)] = 1;
    }
  }
}

FaceSetAnalyzer::FaceSetAnalyzer(const FaceTopologyContext& ctx)
    : ctx_(ctx),
      componentOf_(ctx.mesh->numTriangles(), -1),
      cornerCount_(ctx.mesh->numVertices(), 0),
      heStamp_(ctx.mesh->triangles.size(), 0u) {}

PartTopology partTopology(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& inPart) {
  FaceTopologyContext ctx;
  buildFaceTopologyContext(mesh, he, ctx);
  FaceSetAnalyzer analyzer(ctx);
  std::vector<int32_t> faces;
  const int32_t nf = static_cast<int32_t>(std::min(inPart.size(), mesh.numTriangles()));
  for (int32_t f = 0; f < nf; ++f)
    if (inPart[f]) faces.push_back(f);
  const FaceSetComponents comps = analyzer.analyze(faces, [&](int32_t f) { return f < nf && inPart[f] != 0; });
  PartTopology total;
  for (const PartTopology& c : comps.components) {
    total.vertices += c.vertices;
    total.edges += c.edges;
    total.faces += c.faces;
    total.boundaryLoops += c.boundaryLoops;
    total.components += c.components;
  }
  return total;
}

bool isEmbeddedOneHoledTorus(FaceSetAnalyzer& analyzer, const Mesh& mesh, const std::vector<int32_t>& faces,
                             std::vector<uint8_t>& mark) {
  for (int32_t f : faces) mark[f] = 1;
  const FaceSetComponents comps = analyzer.analyze(faces, [&](int32_t f) { return mark[f] == 1; });
  for (int32_t f : faces) mark[f] = 0;
  if (comps.components.size() != 1) return false;
  const PartTopology& p = comps.components[0];
  if (p.genus() != 1 || p.boundaryLoops != 1) return false;
  std::vector<int32_t> vertices;
  for (int32_t f : faces)
    for (int c = 0; c < 3; ++c) vertices.push_back(mesh.corner(f, c));
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  return static_cast<int32_t>(vertices.size()) == p.vertices;
}

}  // namespace toricut

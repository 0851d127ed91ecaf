#include "topology/surface.h"

#include "mesh/cone.h"

namespace toricut {

Status buildSurface(const PreparedMesh& prepared, int32_t component, Surface& out) {
  out = Surface{};
  const Mesh& m = prepared.mesh;
  std::vector<int32_t> local(m.numVertices(), -1);
  for (int32_t f = 0; f < static_cast<int32_t>(m.numTriangles()); ++f) {
    if (prepared.componentOf[f] != component) continue;
    out.faceOrigin.push_back(f);
    for (int k = 0; k < 3; ++k) {
      const int32_t v = m.corner(f, k);
      if (local[v] < 0) {
        local[v] = static_cast<int32_t>(out.vertexOrigin.size());
        out.vertexOrigin.push_back(v);
        const Vec3 p = m.position(v);
        out.mesh.positions.insert(out.mesh.positions.end(), p.begin(), p.end());
      }
      out.mesh.triangles.push_back(local[v]);
    }
  }
  out.realFaces = static_cast<int32_t>(out.faceOrigin.size());
  out.isVirtual.assign(out.vertexOrigin.size(), 0);
  Status s = buildHalfedges(out.mesh, out.he);
  if (!s.ok()) return s;
  s = coneBoundaries(out.mesh, out.he, out.isVirtual, &out.boundaryLoops);
  if (!s.ok()) return s;
  out.vertexOrigin.resize(out.mesh.numVertices(), -1);
  out.faceOrigin.resize(out.mesh.numTriangles(), -1);
  // Grown one element at a time: their spare capacity (up to half) goes back
  // before the stages that need the most memory.
  out.mesh.positions.shrink_to_fit();
  out.mesh.triangles.shrink_to_fit();
  out.vertexOrigin.shrink_to_fit();
  out.faceOrigin.shrink_to_fit();
  return Status::success();
}

}  // namespace toricut

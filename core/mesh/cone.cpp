#include "mesh/cone.h"

#include <string>

namespace toricut {

Status coneBoundaries(Mesh& mesh, Halfedges& he, std::vector<uint8_t>& isVirtual, int32_t* loopsFilled) {
  const int32_t nh = he.numHalfedges();
  isVirtual.resize(mesh.numVertices(), 0);
  std::vector<uint8_t> outgoing(mesh.numVertices(), 0);
  for (int32_t h = 0; h < nh; ++h)
    if (he.twin[h] < 0 && outgoing[tailVertex(mesh, h)]++)
      return fail(Code::NonManifoldVertex,
                  "vertex " + std::to_string(tailVertex(mesh, h)) + " lies on two boundary loops (pinched boundary)");
  std::vector<uint8_t> seen(nh, 0);
  int32_t loops = 0;
  for (int32_t h0 = 0; h0 < nh; ++h0) {
    if (he.twin[h0] >= 0 || seen[h0]) continue;
    std::vector<int32_t> loop;
    Vec3 centroid{0, 0, 0};
    int32_t h = h0;
    do {  // the next boundary halfedge starts at this one's head
      seen[h] = 1;
      loop.push_back(h);
      centroid = centroid + mesh.position(tailVertex(mesh, h));
      h = he.vertexHalfedge[headVertex(mesh, h)];
    } while (h != h0);
    const int32_t apex = static_cast<int32_t>(mesh.numVertices());
    centroid = (1.0 / static_cast<double>(loop.size())) * centroid;
    mesh.positions.insert(mesh.positions.end(), centroid.begin(), centroid.end());
    isVirtual.push_back(1);
    for (int32_t b : loop) {
      mesh.triangles.push_back(headVertex(mesh, b));
      mesh.triangles.push_back(tailVertex(mesh, b));
      mesh.triangles.push_back(apex);
    }
    ++loops;
  }
  if (loopsFilled) *loopsFilled = loops;
  if (loops == 0) return Status::success();
  return buildHalfedges(mesh, he);
}

}  // namespace toricut

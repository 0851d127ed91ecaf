#include "topology/edge_table.h"

#include <algorithm>

#include "mesh/halfedges.h"

namespace toricut {

EdgeTable buildEdgeTable(const Mesh& mesh, const std::vector<char>& keep) {
  EdgeTable table;
  const int32_t nh = static_cast<int32_t>(mesh.triangles.size());
  table.edgeOf.assign(nh, -1);

  const std::vector<HalfedgeKey> keys = sortedHalfedgeKeys(mesh, &keep);
  table.halfedges.reserve(keys.size());
  for (size_t i = 0; i < keys.size(); ++i) {
    if (i == 0 || keys[i].lo != keys[i - 1].lo || keys[i].hi != keys[i - 1].hi) {
      table.lo.push_back(keys[i].lo);
      table.hi.push_back(keys[i].hi);
      table.offset.push_back(static_cast<int32_t>(i));
    }
    table.halfedges.push_back(keys[i].h);
    table.edgeOf[keys[i].h] = table.numEdges() - 1;
  }
  table.offset.push_back(static_cast<int32_t>(keys.size()));
  return table;
}

}  // namespace toricut

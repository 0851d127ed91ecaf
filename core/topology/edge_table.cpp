#include "topology/edge_table.h"

#include <algorithm>

#include "mesh/halfedges.h"

namespace toricut {

EdgeTable buildEdgeTable(const Mesh& mesh, const std::vector<char>& keep) {
  EdgeTable table;
  const int32_t nh = static_cast<int32_t>(mesh.triangles.size());
  table.edgeOf.assign(nh, -1);

  struct Key { int32_t lo, hi, h; };
  std::vector<Key> keys;
  keys.reserve(nh);
  for (int32_t h = 0; h < nh; ++h) {
    if (!keep[faceOf(h)]) continue;
    const int32_t a = tailVertex(mesh, h), b = headVertex(mesh, h);
    keys.push_back({std::min(a, b), std::max(a, b), h});
  }
  std::sort(keys.begin(), keys.end(), [](const Key& x, const Key& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.h < y.h;
  });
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

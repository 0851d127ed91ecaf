#include "support/part_count.h"

#include <functional>
#include <map>
#include <set>
#include <utility>

namespace toricut::testing {

PartCount countPart(const Mesh& m, const std::vector<int32_t>& labels, int32_t label) {
  std::map<std::pair<int, int>, std::vector<int>> edgeFaces;
  std::vector<int> faces;
  for (size_t f = 0; f < m.numTriangles(); ++f)
    if (labels[f] == label) {
      faces.push_back(static_cast<int>(f));
      for (int k = 0; k < 3; ++k) {
        int a = m.corner(f, k), b = m.corner(f, (k + 1) % 3);
        edgeFaces[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(f));
      }
    }
  // union-find over face corners (f,k) merged across interior edges -> wedges
  std::map<std::pair<int, int>, std::pair<int, int>> parent;
  std::function<std::pair<int, int>(std::pair<int, int>)> find = [&](std::pair<int, int> x) {
    auto it = parent.find(x);
    if (it == parent.end() || it->second == x) return x;
    return it->second = find(it->second);
  };
  auto unite = [&](std::pair<int, int> a, std::pair<int, int> b) { parent[find(a)] = find(b); };
  std::map<int, int> faceComp;
  std::function<int(int)> findF = [&](int x) { return faceComp[x] == x ? x : faceComp[x] = findF(faceComp[x]); };
  for (int f : faces) faceComp[f] = f;
  auto cornerOf = [&](int f, int v) {
    for (int k = 0; k < 3; ++k)
      if (m.corner(f, k) == v) return std::make_pair(f, k);
    return std::make_pair(-1, -1);
  };
  int boundaryEdges = 0;
  for (auto& [e, fs] : edgeFaces) {
    if (fs.size() == 2) {
      unite(cornerOf(fs[0], e.first), cornerOf(fs[1], e.first));
      unite(cornerOf(fs[0], e.second), cornerOf(fs[1], e.second));
      faceComp[findF(fs[0])] = findF(fs[1]);
    } else {
      ++boundaryEdges;
    }
  }
  std::set<std::pair<int, int>> wedges;
  for (int f : faces)
    for (int k = 0; k < 3; ++k) wedges.insert(find({f, k}));
  std::set<int> comps;
  for (int f : faces) comps.insert(findF(f));
  // boundary loops: boundary halfedges chained wedge -> wedge
  std::map<std::pair<int, int>, std::pair<int, int>> nextW;
  for (int f : faces)
    for (int k = 0; k < 3; ++k) {
      int a = m.corner(f, k), b = m.corner(f, (k + 1) % 3);
      if (edgeFaces[{std::min(a, b), std::max(a, b)}].size() == 1) nextW[find({f, k})] = find({f, (k + 1) % 3});
    }
  std::set<std::pair<int, int>> seen;
  int loops = 0;
  for (auto& [w, n] : nextW) {
    if (seen.count(w)) continue;
    ++loops;
    for (auto x = w; !seen.count(x); x = nextW[x]) seen.insert(x);
  }
  PartCount c;
  c.components = static_cast<int>(comps.size());
  c.boundary = loops;
  const int chi = static_cast<int>(wedges.size()) - static_cast<int>(edgeFaces.size()) + static_cast<int>(faces.size());
  c.genus = (2 * c.components - chi - loops) / 2;
  return c;
}

}  // namespace toricut::testing

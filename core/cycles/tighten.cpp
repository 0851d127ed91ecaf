#include "cycles/tighten.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>

namespace toricut {

CycleTightener::CycleTightener(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& forbidden)
    : mesh_(mesh),
      he_(he),
      forbidden_(forbidden),
      ctx_([&] {
        FaceTopologyContext c;
        buildFaceTopologyContext(mesh, he, c);
        return c;
      }()),
      analyzer_(ctx_),
      onCycle_(mesh.numVertices(), 0),
      inDisk_(mesh.numVertices(), 0),
      faceMark_(mesh.numTriangles(), 0),
      seen_(mesh.numVertices(), 0),
      dist_(mesh.numVertices(), 0),
      prev_(mesh.numVertices(), -1) {}

// Finds a path from c[start] to c[start+window] (indices mod |c|) inside the
// star of the window's interior vertices that is shorter than the window and
// avoids the rest of the loop. Returns false if the star is not a disk or no
// shorter path exists.
bool CycleTightener::shorterPath(const Cycle& c, size_t start, int window, std::vector<int32_t>& path) {
  const size_t n = c.size();
  ++stamp_;
  const uint32_t s = stamp_;
  std::vector<int32_t> faces, diskVerts;
  double oldLen = 0;
  for (int k = 0; k < window; ++k) {
    const int32_t a = c[(start + k) % n], b = c[(start + k + 1) % n];
    oldLen += norm(mesh_.position(b) - mesh_.position(a));
    if (k == 0) continue;
    forEachOutgoing(he_, a, [&](int32_t h) {
      const int32_t f = faceOf(h);
      if (faceMark_[f] != s) {
        faceMark_[f] = s;
        faces.push_back(f);
      }
    });
  }
  for (int32_t f : faces)
    for (int k = 0; k < 3; ++k) {
      const int32_t v = mesh_.corner(f, k);
      if (inDisk_[v] != s) {
        inDisk_[v] = s;
        diskVerts.push_back(v);
      }
    }
  // Embedded disk: one component, chi = 1, one boundary loop, no pinch (wedges = vertices).
  const FaceSetComponents comps = analyzer_.analyze(faces, [&](int32_t f) { return faceMark_[f] == s; });
  if (comps.components.size() != 1) return false;
  const PartTopology& t = comps.components[0];
  if (t.euler() != 1 || t.boundaryLoops != 1 || t.vertices != static_cast<int32_t>(diskVerts.size())) return false;

  // Dijkstra inside the disk; other loop vertices and forbidden vertices are walls.
  const int32_t src = c[start % n], dst = c[(start + window) % n];
  std::vector<int32_t> windowVerts;
  for (int k = 0; k <= window; ++k) windowVerts.push_back(c[(start + k) % n]);
  auto allowed = [&](int32_t v) {
    if (inDisk_[v] != s || forbidden_[v]) return false;
    if (onCycle_[v] == cycleStamp_) return std::find(windowVerts.begin(), windowVerts.end(), v) != windowVerts.end();
    return true;
  };
  for (int32_t v : diskVerts) dist_[v] = std::numeric_limits<double>::infinity(), prev_[v] = -1;
  using Item = std::pair<double, int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  dist_[src] = 0;
  heap.push({0, src});
  while (!heap.empty()) {
    const double d = heap.top().first;  // not a structured binding: clang 14 cannot capture those
    const int32_t v = heap.top().second;
    heap.pop();
    if (d > dist_[v] || seen_[v] == s) continue;
    seen_[v] = s;
    if (v == dst) break;
    forEachOutgoing(he_, v, [&](int32_t h) {
      // Only edges of disk faces (both the halfedge's face or its twin's face in D).
      const int32_t t = he_.twin[h];
      if (faceMark_[faceOf(h)] != s && (t < 0 || faceMark_[faceOf(t)] != s)) return;
      const int32_t w = headVertex(mesh_, h);
      if (!allowed(w)) return;
      const double nd = d + norm(mesh_.position(w) - mesh_.position(v));
      if (nd < dist_[w]) {
        dist_[w] = nd;
        prev_[w] = v;
        heap.push({nd, w});
      }
    });
  }
  if (seen_[dst] != s || !(dist_[dst] < oldLen * (1 - 1e-9))) return false;
  path.clear();
  for (int32_t v = dst; v != src; v = prev_[v]) path.push_back(v);
  path.push_back(src);
  std::reverse(path.begin(), path.end());
  return true;
}

void CycleTightener::stampCycle(const Cycle& c) {
  ++cycleStamp_;
  for (int32_t v : c) onCycle_[v] = cycleStamp_;
}

Cycle CycleTightener::tighten(const Cycle& input, int window, int passes) {
  Cycle c = input;
  stampCycle(c);
  for (int pass = 0; pass < passes; ++pass) {
    bool improved = false;
    for (size_t start = 0; c.size() > static_cast<size_t>(window) + 2 && start < c.size(); start += window / 2) {
      std::vector<int32_t> path;
      if (!shorterPath(c, start, window, path)) continue;
      // Splice: rotate so the window starts at 0, replace c[0..window] by the path.
      const size_t n = c.size();
      Cycle next(path.begin(), path.end());
      for (size_t k = window + 1; k < n; ++k) next.push_back(c[(start + k) % n]);
      c.swap(next);
      stampCycle(c);
      improved = true;
      start = 0;  // indices changed; continue sweeping from the spliced window
    }
    if (!improved) break;
  }
  return c;
}

}  // namespace toricut

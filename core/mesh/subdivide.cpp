#include "mesh/subdivide.h"

#include <algorithm>
#include <array>

#include "mesh/position_set.h"

namespace toricut {

namespace {

// The undirected edges of a triangle list: per corner slot 3t+i its edge, per
// edge its two ends (lo < hi, or lo == hi for a face that repeats a vertex)
// and the faces on it; edges numbered in (lo, hi) order.
struct EdgeList {
  std::vector<int32_t> edgeOf;
  std::vector<std::array<int32_t, 2>> ends;
  std::vector<std::vector<int32_t>> facesOf;
};

EdgeList edgeList(const Mesh& mesh) {
  const size_t nt = mesh.numTriangles();
  // Sort the 3F corner keys, number the unique edges.
  struct Key {
    int32_t lo, hi;
    size_t slot;
  };
  std::vector<Key> keys;
  keys.reserve(3 * nt);
  for (size_t t = 0; t < nt; ++t)
    for (int i = 0; i < 3; ++i) {
      const int32_t a = mesh.corner(t, i), b = mesh.corner(t, (i + 1) % 3);
      keys.push_back({std::min(a, b), std::max(a, b), 3 * t + i});
    }
  std::sort(keys.begin(), keys.end(), [](const Key& x, const Key& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.slot < y.slot;
  });
  EdgeList el;
  el.edgeOf.resize(3 * nt);
  for (size_t i = 0; i < keys.size(); ++i) {
    if (i == 0 || keys[i].lo != keys[i - 1].lo || keys[i].hi != keys[i - 1].hi)
      el.ends.push_back({keys[i].lo, keys[i].hi});
    el.edgeOf[keys[i].slot] = static_cast<int32_t>(el.ends.size() - 1);
  }
  el.facesOf.resize(el.ends.size());
  for (size_t i = 0; i < keys.size(); ++i)
    el.facesOf[el.edgeOf[keys[i].slot]].push_back(static_cast<int32_t>(keys[i].slot / 3));
  return el;
}

// Red triangles and their closure: two split edges make a triangle red.
// Returns per edge whether it is split; `red` per triangle.
std::vector<uint8_t> closeRed(const EdgeList& el, size_t nt, const std::vector<uint8_t>& redIn,
                              std::vector<uint8_t>& red) {
  red.assign(nt, 0);
  std::vector<uint8_t> split(el.ends.size(), 0);
  std::vector<int32_t> work;
  for (size_t t = 0; t < nt; ++t)
    if (t < redIn.size() && redIn[t]) work.push_back(static_cast<int32_t>(t));
  auto splitCount = [&](size_t t) {
    return split[el.edgeOf[3 * t]] + split[el.edgeOf[3 * t + 1]] + split[el.edgeOf[3 * t + 2]];
  };
  while (!work.empty()) {
    const int32_t t = work.back();
    work.pop_back();
    if (red[t]) continue;
    red[t] = 1;
    for (int i = 0; i < 3; ++i) {
      const int32_t e = el.edgeOf[3 * t + i];
      if (split[e]) continue;
      split[e] = 1;
      for (int32_t u : el.facesOf[e])
        if (!red[u] && splitCount(u) >= 2) work.push_back(u);
    }
  }
  return split;
}

// Midpoints of the split edges, in edge order, appended to out's positions;
// per edge its midpoint vertex (-1: not split).
std::vector<int32_t> appendMidpoints(const Mesh& mesh, const EdgeList& el, const std::vector<uint8_t>& split,
                                     Mesh& out) {
  PositionSet taken;
  taken.reserve(mesh.numVertices() + 3 * mesh.numTriangles() / 2);
  for (size_t v = 0; v < mesh.numVertices(); ++v) taken.insert(mesh.position(static_cast<int32_t>(v)));
  std::vector<int32_t> midpoint(el.ends.size(), -1);
  int32_t next = static_cast<int32_t>(mesh.numVertices());
  for (size_t e = 0; e < el.ends.size(); ++e) {
    if (!split[e]) continue;
    const int32_t lo = el.ends[e][0], hi = el.ends[e][1];
    if (lo == hi) {
      // A face that repeats a vertex has a zero-length edge a-a: its "midpoint"
      // is a itself, so its children repeat a vertex too and prepare() drops
      // them as it dropped their parent. (A new vertex there would turn each
      // such face into a pair of opposite faces: a two-sided sheet that the
      // input did not have.)
      midpoint[e] = lo;
      continue;
    }
    const Vec3 a = mesh.position(lo), b = mesh.position(hi);
    Vec3 p = 0.5 * (a + b);
    // Slide a colliding midpoint to 1/2 + k/4096 of its edge (k = 1, -1, 2, -2, ...).
    for (int j = 1; !taken.insert(p) && j <= 4000; ++j) {
      const double s = 0.5 + (j % 2 ? 1 : -1) * ((j + 1) / 2) / 4096.0;
      p = a + s * (b - a);
    }
    out.positions.insert(out.positions.end(), p.begin(), p.end());
    midpoint[e] = next++;
  }
  return midpoint;
}

}  // namespace

RefinedMesh refineLocally(const Mesh& mesh, const std::vector<uint8_t>& redIn) {
  RefinedMesh out;
  out.mesh.positions = mesh.positions;
  const size_t nt = mesh.numTriangles();
  const EdgeList el = edgeList(mesh);
  std::vector<uint8_t> red;
  const std::vector<uint8_t> split = closeRed(el, nt, redIn, red);
  const std::vector<int32_t> midpoint = appendMidpoints(mesh, el, split, out.mesh);
  out.mesh.triangles.reserve(3 * nt);
  auto emit = [&](size_t t, std::initializer_list<int32_t> corners) {
    out.mesh.triangles.insert(out.mesh.triangles.end(), corners);
    for (size_t k = 0; k < corners.size() / 3; ++k) out.parent.push_back(static_cast<int32_t>(t));
  };
  for (size_t t = 0; t < nt; ++t) {
    const int32_t c[3] = {mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)};
    const int32_t m[3] = {midpoint[el.edgeOf[3 * t]], midpoint[el.edgeOf[3 * t + 1]], midpoint[el.edgeOf[3 * t + 2]]};
    if (red[t]) {
      ++out.red;
      emit(t, {c[0], m[0], m[2], m[0], c[1], m[1], m[2], m[1], c[2], m[0], m[1], m[2]});
      continue;
    }
    int i = 0;
    while (i < 3 && m[i] < 0) ++i;
    if (i == 3) {
      emit(t, {c[0], c[1], c[2]});
      continue;
    }
    ++out.green;  // edge i (corners i, i+1) split: two halves from its midpoint to corner i+2
    emit(t, {c[i], m[i], c[(i + 2) % 3], m[i], c[(i + 1) % 3], c[(i + 2) % 3]});
  }
  return out;
}

Mesh subdivide(const Mesh& mesh) { return refineLocally(mesh, std::vector<uint8_t>(mesh.numTriangles(), 1)).mesh; }

}  // namespace toricut

#include "topology/face_filter.h"

#include <algorithm>
#include <array>

namespace toricut {

FaceFilter filterFaces(const Mesh& mesh) {
  FaceFilter out;
  const int32_t nt = static_cast<int32_t>(mesh.numTriangles());
  const int64_t nv = static_cast<int64_t>(mesh.numVertices());
  out.keep.assign(nt, 1);
  out.drop.assign(nt, FaceDrop::Kept);

  struct Key {
    std::array<int32_t, 3> sorted;
    bool even;  // (a,b,c) is an even permutation of `sorted`: the orientation class
    int32_t t;
  };
  std::vector<Key> keys;
  keys.reserve(nt);
  for (int32_t t = 0; t < nt; ++t) {
    const int32_t a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
    if (a < 0 || b < 0 || c < 0 || a >= nv || b >= nv || c >= nv) {
      out.keep[t] = 0;
      out.drop[t] = FaceDrop::Invalid;
      if (out.invalid++ == 0) out.firstInvalid = t;
      continue;
    }
    if (a == b || b == c || a == c) {
      out.keep[t] = 0;
      out.drop[t] = FaceDrop::Degenerate;
      ++out.degenerate;
      continue;
    }
    // Rotate the smallest index to the front; the rest is then ascending iff the
    // cyclic order is the sorted one.
    std::array<int32_t, 3> r{a, b, c};
    std::rotate(r.begin(), std::min_element(r.begin(), r.end()), r.end());
    const bool even = r[1] < r[2];
    std::array<int32_t, 3> s = r;
    if (!even) std::swap(s[1], s[2]);
    keys.push_back({s, even, t});
  }
  std::sort(keys.begin(), keys.end(),
            [](const Key& x, const Key& y) { return x.sorted != y.sorted ? x.sorted < y.sorted : x.t < y.t; });
  for (size_t i = 0; i < keys.size();) {
    size_t j = i + 1;
    while (j < keys.size() && keys[j].sorted == keys[i].sorted) ++j;
    int32_t firstOfClass[2] = {-1, -1};  // [odd, even]: earliest kept face of each orientation
    for (size_t k = i; k < j; ++k) {
      const int cls = keys[k].even ? 1 : 0;
      if (firstOfClass[cls] >= 0) {
        out.keep[keys[k].t] = 0;
        out.drop[keys[k].t] = FaceDrop::Duplicate;
        ++out.duplicate;
        continue;
      }
      firstOfClass[cls] = keys[k].t;
      if (firstOfClass[1 - cls] >= 0) out.oppositePairs.push_back({firstOfClass[1 - cls], keys[k].t});
    }
    i = j;
  }
  std::sort(out.oppositePairs.begin(), out.oppositePairs.end());
  for (const auto& [a, b] : out.oppositePairs) {
    out.keep[a] = out.keep[b] = 0;
    out.drop[a] = out.drop[b] = FaceDrop::TwoSided;
  }
  return out;
}

}  // namespace toricut

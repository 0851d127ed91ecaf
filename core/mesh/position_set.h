// The positions a mesh already has, bit for bit (-0 and +0 as one, as the
// certificate welds: core/verify/oracle_mesh.cpp). A refinement slides each new
// vertex off every taken position, so no new vertex welds onto an old one.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <unordered_set>

#include "mesh/mesh.h"

namespace toricut {

class PositionSet {
 public:
  void reserve(size_t n) { keys_.reserve(n); }
  // Adds p; false when p was taken already.
  bool insert(const Vec3& p) { return keys_.insert(keyOf(p)).second; }
  bool contains(const Vec3& p) const { return keys_.count(keyOf(p)) != 0; }

 private:
  using Key = std::array<uint64_t, 3>;
  struct Hash {
    size_t operator()(const Key& k) const {
      uint64_t h = 1469598103934665603ull;  // FNV-1a over the three words
      for (uint64_t w : k) h = (h ^ w) * 1099511628211ull;
      return static_cast<size_t>(h ^ (h >> 29));
    }
  };
  static Key keyOf(const Vec3& p) {
    Key k;
    for (int i = 0; i < 3; ++i) {
      const double x = p[i] == 0 ? 0.0 : p[i];
      std::memcpy(&k[i], &x, sizeof x);
    }
    return k;
  }
  std::unordered_set<Key, Hash> keys_;
};

}  // namespace toricut

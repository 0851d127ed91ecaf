#include "cycles/homology.h"

#include <algorithm>
#include <deque>
#include <memory>

namespace toricut {

HomologyCoords::HomologyCoords(const Mesh& mesh, const Halfedges& he, const std::vector<uint8_t>& virtualVertex,
                               TreeCotree* shared)
    : mesh_(mesh), he_(he) {
  const int32_t ne = he.numEdges();
  const int32_t nf = static_cast<int32_t>(mesh.numTriangles());
  int32_t root = 0;
  while (root < static_cast<int32_t>(mesh.numVertices()) &&
         ((root < static_cast<int32_t>(virtualVertex.size()) && virtualVertex[root]) || he.vertexHalfedge[root] < 0))
    ++root;
  std::unique_ptr<TreeCotree> own;
  if (!shared) own = std::make_unique<TreeCotree>(mesh, he, virtualVertex);
  TreeCotree& tc = shared ? *shared : *own;
  const std::vector<int32_t> gens = tc.run(std::vector<double>(ne, 1.0), root);
  rank_ = static_cast<int32_t>(gens.size());
  words_ = (rank_ + 63) / 64;
  bits_.assign(static_cast<size_t>(ne) * words_, 0);
  std::vector<uint8_t> fixed(ne, 0);  // tree edges (0) and generators (unit) are known
  for (int32_t p : tc.parentEdge())
    if (p >= 0) fixed[p] = 1;
  for (int32_t k = 0; k < rank_; ++k) {
    bits_[static_cast<size_t>(gens[k]) * words_ + k / 64] |= uint64_t(1) << (k % 64);
    fixed[gens[k]] = 1;
  }
  // Cotree: BFS over faces through the remaining edges; then, leaves first,
  // each face's parent edge takes the XOR of its two other edges (the face
  // boundary is null-homologous).
  std::vector<int32_t> parentEdge(nf, -2), order;
  order.reserve(nf);
  for (int32_t start = 0; start < nf; ++start) {
    if (parentEdge[start] != -2) continue;
    parentEdge[start] = -1;
    order.push_back(start);
    for (size_t i = order.size() - 1; i < order.size(); ++i) {
      const int32_t f = order[i];
      for (int k = 0; k < 3; ++k) {
        const int32_t h = 3 * f + k, t = he.twin[h];
        if (t < 0 || fixed[he.edge[h]]) continue;
        const int32_t g = faceOf(t);
        if (parentEdge[g] != -2) continue;
        parentEdge[g] = he.edge[h];
        order.push_back(g);
      }
    }
  }
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int32_t f = *it, p = parentEdge[f];
    if (p < 0) continue;
    uint64_t* dst = &bits_[static_cast<size_t>(p) * words_];
    for (int k = 0; k < 3; ++k) {
      const int32_t e = he.edge[3 * f + k];
      if (e == p) continue;
      const uint64_t* src = &bits_[static_cast<size_t>(e) * words_];
      for (int32_t w = 0; w < words_; ++w) dst[w] ^= src[w];
    }
  }
  zero_.assign(ne, 1);
  for (int32_t e = 0; e < ne; ++e)
    for (int32_t w = 0; w < words_; ++w)
      if (bits_[static_cast<size_t>(e) * words_ + w]) zero_[e] = 0;
}

Bits HomologyCoords::edgeCoords(int32_t e) const {
  return Bits(bits_.begin() + static_cast<size_t>(e) * words_, bits_.begin() + static_cast<size_t>(e + 1) * words_);
}

Bits HomologyCoords::coords(const Cycle& c) const {
  Bits b(words_, 0);
  for (int32_t e : cycleEdges(mesh_, he_, c)) {
    if (e < 0) continue;
    const uint64_t* src = &bits_[static_cast<size_t>(e) * words_];
    for (int32_t w = 0; w < words_; ++w) b[w] ^= src[w];
  }
  return b;
}

static int32_t lowestBit(const Bits& v) {
  for (size_t w = 0; w < v.size(); ++w)
    if (v[w]) return static_cast<int32_t>(w * 64 + __builtin_ctzll(v[w]));
  return -1;
}

Bits Gf2Span::reduce(Bits v) const {
  for (size_t i = 0; i < rows_.size(); ++i) {
    const int32_t p = pivots_[i];
    if ((v[p / 64] >> (p % 64)) & 1)
      for (size_t w = 0; w < v.size(); ++w) v[w] ^= rows_[i][w];
  }
  return v;
}

bool Gf2Span::independent(const Bits& v) const {
  // reduce() without its copy of v on the heap (called per candidate loop by
  // the shortest-loop searches): a few words on the stack.
  uint64_t small[4];
  std::vector<uint64_t> large;
  uint64_t* r = small;
  if (v.size() > 4) {
    large.assign(v.begin(), v.end());
    r = large.data();
  } else {
    std::copy(v.begin(), v.end(), small);
  }
  for (size_t i = 0; i < rows_.size(); ++i) {
    const int32_t p = pivots_[i];
    if ((r[p / 64] >> (p % 64)) & 1)
      for (size_t w = 0; w < v.size(); ++w) r[w] ^= rows_[i][w];
  }
  for (size_t w = 0; w < v.size(); ++w)
    if (r[w]) return true;
  return false;
}

bool Gf2Span::add(const Bits& v) {
  Bits r = reduce(v);
  const int32_t p = lowestBit(r);
  if (p < 0) return false;
  // Keep rows fully reduced at their pivots so reduce() is one pass.
  for (size_t i = 0; i < rows_.size(); ++i)
    if ((rows_[i][p / 64] >> (p % 64)) & 1)
      for (size_t w = 0; w < r.size(); ++w) rows_[i][w] ^= r[w];
  rows_.push_back(std::move(r));
  pivots_.push_back(p);
  return true;
}

}  // namespace toricut

// Making room for a seed by taking up the seeds that squeeze it (docs/algorithm.md §6.2).
#include <algorithm>
#include <vector>

#include "seeds/seed_builder.h"

namespace toricut {
namespace seeds_detail {

// The seeds holding a face at one of the seed's vertices, in increasing order.
std::vector<int32_t> SeedBuilder::seedsTouching(const std::vector<int32_t>& seed) const {
  std::vector<int32_t> k;
  for (int32_t f : seed)
    for (int c = 0; c < 3; ++c) {
      const int32_t v = mesh_.corner(f, c);
      if (!blocked_[v]) continue;
      forEachOutgoing(he_, v, [&](int32_t h) {
        if (owner_[faceOf(h)] >= 0) k.push_back(owner_[faceOf(h)]);
      });
    }
  std::sort(k.begin(), k.end());
  k.erase(std::unique(k.begin(), k.end()), k.end());
  return k;
}

// Rip-up and re-place (as in VLSI routing): a clean seed that costs the rest
// more than one handle is squeezed between the seeds it touches. They are
// taken out, the seed goes in (apart from every seed now, it costs one
// handle; else it is built again round its loop, with the faces set free),
// and the caller places the seeds taken out again, after it. No later loop
// passes its loop's vertices (takeLoop), whose faces may now be free. False,
// and nothing changed, when the seed touches no seed or still costs more.
bool SeedBuilder::ripUpFor(const std::vector<int32_t>& squeezed, const Cycle& loop) {
  const std::vector<int32_t> out = seedsTouching(squeezed);
  if (out.empty()) return false;
  const std::vector<int32_t> ownerBefore = owner_;
  std::vector<int32_t> index(out_.count(), 0);  // old seed -> new index, -1 taken out
  for (int32_t k : out) index[k] = -1;
  int32_t kept = 0;
  for (int32_t k = 0; k < out_.count(); ++k)
    if (index[k] == 0) index[k] = kept++;
  for (int32_t f = 0; f < numFaces_; ++f)
    if (owner_[f] >= 0) owner_[f] = index[owner_[f]];
  restChanged();
  // Every vertex flag again, from the seeds' faces and the loops kept.
  auto reblock = [&](bool all) {
    ++loopsVersion_;
    forbidden_ = baseForbidden_;
    forbiddenNear_ = baseForbiddenNear_;
    for (int32_t k = 0; k < out_.count(); ++k)
      if (all || index[k] >= 0) takeLoop(out_.loops[k]);
    const int32_t nv = static_cast<int32_t>(mesh_.numVertices());
    for (int32_t v = 0; v < nv; ++v) {
      blocked_[v] = 0;
      allowed_[v] = apart_[v] = !forbidden_[v] && he_.vertexHalfedge[v] >= 0;
    }
    crowded_ = baseCrowded_;
    std::vector<int32_t> held;
    for (int32_t f = 0; f < numFaces_; ++f)
      if (owner_[f] >= 0) held.push_back(f);
    block(held);
  };
  reblock(false);
  // The seed as it was built (clean; its loop's edges inside it), else built
  // again round its loop with the faces set free.
  auto costsOne = [&](const std::vector<int32_t>& s) {
    return apartFromSeeds(s) || restGenusAfterIs(s, in_.genus - kept - 1);
  };
  std::vector<int32_t> seed;
  if (!(cleanSeedOf(loop, seed) && costsOne(seed)) && !costsOne(seed = squeezed)) {
    owner_ = ownerBefore;
    restChanged();
    reblock(true);
    return false;
  }
  std::vector<std::vector<int32_t>> loops;
  std::vector<SeedSource> source;
  for (int32_t k = 0; k < out_.count(); ++k)
    if (index[k] >= 0) {
      loops.push_back(std::move(out_.loops[k]));
      source.push_back(out_.source[k]);
    }
  out_.loops = std::move(loops);
  out_.source = std::move(source);
  place(kept, seed);
  takeLoop(loop);
  out_.loops.push_back(loop);
  out_.source.push_back(SeedSource::Loop);
  ++out_.rippedUp;
  return true;
}

}  // namespace seeds_detail
}  // namespace toricut

#include "decompose/smooth_result.h"

#include <chrono>
#include <string>

#include "decompose/recertify.h"
#include "smooth/smooth_borders.h"

namespace toricut {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

void keepUnsmoothed(DecomposeResult& r, const std::string& why) {
  r.warnings.push_back("smooth borders: " + why + "; the borders are left along mesh edges");
}

}  // namespace

namespace {

// One attempt: the smoothed claims for r with the borders of `frozen` parts
// kept, in `s`, and its certificate. False (with `why`) when nothing changed or
// the smoothed mesh cannot be prepared.
bool smoothOnce(const DecomposeResult& r, const std::vector<int32_t>& frozen, DecomposeResult& s,
                SmoothBordersOutput& out, std::string& why) {
  std::vector<int32_t> protectedVertices;
  for (const auto& loop : r.terminals) protectedVertices.insert(protectedVertices.end(), loop.begin(), loop.end());
  SmoothBordersInput in;
  in.mesh = &r.mesh;
  in.labels = &r.labels;
  in.protectedVertices = &protectedVertices;
  in.frozenLabels = &frozen;
  Status st = smoothBorders(in, out);
  if (!st.ok()) {
    why = st.message;
    return false;
  }
  if (out.bordersSmoothed == 0) {
    why = "no border has room to be straightened (" + std::to_string(out.borders) + " borders, " +
          std::to_string(out.bordersRejected) + " rejected locally, " + std::to_string(frozen.size()) +
          " parts kept as they were)";
    return false;
  }
  s = DecomposeResult{};
  s.mesh = std::move(out.mesh);
  s.labels = std::move(out.labels);
  s.inputTriangle.resize(out.parent.size());
  for (size_t t = 0; t < out.parent.size(); ++t) s.inputTriangle[t] = r.inputTriangle[out.parent[t]];
  auto remapAll = [&](const std::vector<std::vector<int32_t>>& loops) {
    std::vector<std::vector<int32_t>> res;
    for (const auto& loop : loops) res.push_back(remapEdgeLoop(out, loop, true));
    return res;
  };
  s.tunnels = remapAll(r.tunnels);
  s.handles = remapAll(r.handles);
  s.otherCycles = remapAll(r.otherCycles);
  s.terminals = remapAll(r.terminals);
  // The cuts, read off the labels on the prepared (manifold) smoothed mesh, as decompose() does.
  return readCuts(s, why);
}

}  // namespace

void smoothDecomposition(DecomposeResult& r) {
  // A part the certificate rejects (not connected, genus != 1) keeps its borders
  // in the next attempt; any other failure keeps the whole unsmoothed result.
  constexpr int kAttempts = 4;
  std::vector<int32_t> frozen;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const auto tStart = Clock::now();
    DecomposeResult s;
    SmoothBordersOutput out;
    std::string why;
    const bool made = smoothOnce(r, frozen, s, out, why);
    r.timings.decomp += msSince(tStart);
    if (!made) return keepUnsmoothed(r, why);
    const auto tVerify = Clock::now();
    const Certificate cert = certifyResult(s);
    r.timings.verify += msSince(tVerify);
    if (!cert.ok) {
      std::vector<int32_t> bad;
      for (const CertificatePart& p : cert.partList)
        if (p.genus != 1 || !p.connected) bad.push_back(p.label);
      bool partFailuresOnly = !bad.empty();
      for (const std::string& f : cert.failures)
        partFailuresOnly &= f.rfind("O-2", 0) == 0 || f.rfind("O-3", 0) == 0 || f.rfind("O-4", 0) == 0;
      if (!partFailuresOnly || attempt + 1 == kAttempts)
        return keepUnsmoothed(r, "the certificate rejected the smoothed result (" +
                                     (cert.failures.empty() ? std::string("?") : cert.failures[0]) + ")");
      frozen.insert(frozen.end(), bad.begin(), bad.end());
      continue;
    }
    adoptResult(r, std::move(s), cert);
    r.smoothedBorders = out.bordersSmoothed;
    if (!frozen.empty()) {
      std::string list;
      for (int32_t l : frozen) list += (list.empty() ? "" : ", ") + std::to_string(l);
      r.warnings.push_back("smooth borders: the borders of part(s) " + list +
                           " are left along mesh edges (their smoothed borders changed the part's topology)");
    }
    if (out.bordersRejected > 0)
      r.warnings.push_back("smooth borders: " + std::to_string(out.bordersRejected) + " of " +
                           std::to_string(out.borders) +
                           " borders left along mesh edges (no level set in their band keeps the parts' topology and "
                           "shortens the border)");
    return;
  }
}

}  // namespace toricut

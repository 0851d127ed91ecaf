#include "decompose/decompose.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <new>
#include <string>

#include "classify/linking.h"
#include "curvature/curvature.h"
#include "cut/split.h"
#include "cycles/fundamental_cycles.h"
#include "cycles/homology.h"
#include "cycles/terminals.h"
#include "decompose/cut_pieces.h"
#include "decompose/seed_system.h"
#include "decompose/surface.h"
#include "geodesics/heat.h"
#include "mesh/subdivide.h"
#include "topology/prepare.h"

namespace toricut {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// Eq. (1) of the paper (§5.4), corrected (spec algorithm.md §6.1): a cost
// density times length, w = (l/lbar)(1 + alpha(1 - dhat) + beta khat). The
// paper's "+alpha*dist" would attract cuts to the tunnels; we want them in the
// middle between tunnels and along concave creases (small khat).
std::vector<double> capacities(const Surface& s, const Curvature& k, const std::vector<double>& dist,
                               const DecomposeOptions& o) {
  const int32_t ne = s.he.numEdges();
  std::vector<double> len(ne), cap(ne);
  double meanLen = 0, maxDist = 0;
  for (int32_t e = 0; e < ne; ++e)
    meanLen += (len[e] = norm(s.mesh.position(edgeHead(s.mesh, s.he, e)) - s.mesh.position(edgeTail(s.mesh, s.he, e))));
  meanLen = ne ? meanLen / ne : 1;
  if (!(meanLen > 0)) meanLen = 1;
  for (size_t v = 0; v < dist.size(); ++v)
    if (!s.isVirtual[v] && std::isfinite(dist[v])) maxDist = std::max(maxDist, dist[v]);
  // Percentiles of k_min over real vertices: robust to noise, unlike min/max.
  std::vector<double> km;
  for (size_t v = 0; v < k.kMin.size(); ++v)
    if (!s.isVirtual[v] && std::isfinite(k.kMin[v])) km.push_back(k.kMin[v]);
  std::sort(km.begin(), km.end());
  const double p5 = km.empty() ? 0 : km[km.size() * 5 / 100];
  const double p95 = km.empty() ? 0 : km[std::min(km.size() - 1, km.size() * 95 / 100)];
  auto khat = [&](int32_t v) {
    if (s.isVirtual[v] || !(p95 > p5) || !std::isfinite(k.kMin[v])) return 0.5;
    return std::clamp((k.kMin[v] - p5) / (p95 - p5), 0.0, 1.0);
  };
  auto dhat = [&](int32_t v) {
    if (!(maxDist > 0) || !std::isfinite(dist[v])) return 0.5;
    return std::clamp(dist[v] / maxDist, 0.0, 1.0);
  };
  for (int32_t e = 0; e < ne; ++e) {
    const int32_t a = edgeTail(s.mesh, s.he, e), b = edgeHead(s.mesh, s.he, e);
    const double d = 0.5 * (dhat(a) + dhat(b)), kk = 0.5 * (khat(a) + khat(b));
    cap[e] = std::max(len[e] / meanLen, 1e-6) * (1 + o.alpha * (1 - d) + o.beta * kk);
  }
  return cap;
}

// Input boundaries stay inside parts (§6): no edge at a boundary vertex is
// cut (nor a spoke), so each cone lies in one part with the whole fan of
// every vertex of its loop, and the part's real faces have the genus and
// connectivity the split counted with the cone (a cut into a boundary
// vertex's fan would leave the real faces pinched there).
std::vector<uint8_t> uncuttableEdges(const Surface& s) {
  std::vector<uint8_t> onCone(s.mesh.numVertices(), 0);
  for (int32_t f = s.realFaces; f < static_cast<int32_t>(s.mesh.numTriangles()); ++f)
    for (int j = 0; j < 3; ++j) onCone[s.mesh.corner(f, j)] = 1;
  std::vector<uint8_t> uncuttable(s.he.numEdges(), 0);
  for (int32_t e = 0; e < s.he.numEdges(); ++e)
    if (onCone[edgeTail(s.mesh, s.he, e)] || onCone[edgeHead(s.mesh, s.he, e)]) uncuttable[e] = 1;
  return uncuttable;
}

struct LevelOutcome {
  bool needRefine = false;
  std::string refineReason;
};

Status decomposeLevel(const Mesh& mesh, const DecomposeOptions& options, DecomposeResult& r,
                      const StageProgress& progress, LevelOutcome& outcome, bool seedCutFallback,
                      bool seedSystemFallback, bool seedSystemStrict, std::vector<int32_t>& carried) {
  auto report = [&](const char* stage, double f) {
    if (progress) progress(stage, f);
  };
  const auto tStart = Clock::now();
  report("prepare", 0);
  PreparedMesh prep;
  // The same preparation and decision as `info` (topology/prepare.h).
  Status st = prepareForDecomposition(mesh, prep);
  if (!st.ok()) return st;
  r.labels.assign(mesh.numTriangles(), -2);
  r.genus = 0;
  for (const ComponentInfo& c : prep.components) r.genus += std::max(0, c.genus);
  r.timings.pre += msSince(tStart);

  auto toWelded = [&](const Surface& s, const Cycle& c) {
    std::vector<int32_t> out;
    for (int32_t v : c) out.push_back(prep.vertexOrigin[s.vertexOrigin[v]]);
    return out;
  };
  int32_t nextLabel = 0;
  // Seeds carried from the level before (per triangle of `mesh`), if any.
  auto carriedOwner = [&](const Surface& s) {
    std::vector<int32_t> owner;
    if (carried.empty()) return owner;
    owner.assign(s.mesh.numTriangles(), -1);
    bool any = false;
    for (int32_t f = 0; f < s.realFaces; ++f) {
      owner[f] = carried[prep.inputTriangle[s.faceOrigin[f]]];
      any = any || owner[f] >= 0;
    }
    if (!any) owner.clear();
    return owner;
  };
  // The fallback when the min-cut route fails on component ci (core/decompose/seed_system.h).
  // 0: failed; 1: done (its parts labelled); 2: stalled for room (strict mode, below the
  // last level), the seeds so far written to `carried` for the next, refined level.
  auto seedSystem = [&](int32_t ci, const Surface& s, const HomologyCoords& coords, DecomposedComponent& dc,
                        const std::string& reason) {
    if (!seedSystemFallback) return 0;
    const auto t0 = Clock::now();
    SeedSystemInput in;
    in.mesh = &s.mesh;
    in.halfedges = &s.he;
    in.coords = &coords;
    in.uncuttable = uncuttableEdges(s);
    in.genus = dc.genus;
    in.initialOwner = carriedOwner(s);
    in.strict = seedSystemStrict;
    SeedSystemResult seeds;
    const Status st = splitBySeedSystem(in, seeds);
    r.timings.decomp += msSince(t0);
    const std::string name = "component " + std::to_string(ci) + ": ";
    if (options.trace) r.trace.push_back(name + "seed system: " + (st.ok() ? "done" : st.message));
    if (!st.ok() && seeds.stalled) {
      if (carried.empty()) carried.assign(mesh.numTriangles(), -1);
      for (int32_t f = 0; f < s.realFaces; ++f) carried[prep.inputTriangle[s.faceOrigin[f]]] = seeds.owner[f];
      return 2;
    }
    if (!st.ok()) return 0;
    dc.seedSystem = seeds.seeds;
    r.warnings.push_back(name + "the min-cut route failed (" + reason + "); its " + std::to_string(dc.genus) +
                         " tori are the geodesic-Voronoi cells of disjoint one-holed tori placed one at a time "
                         "(valid by topology, not min-cuts)");
    for (const Cycle& t : seeds.terminals) r.terminals.push_back(toWelded(s, t));
    for (int32_t f = 0; f < s.realFaces; ++f)
      r.labels[prep.inputTriangle[s.faceOrigin[f]]] = nextLabel + seeds.faceLabel[f];
    nextLabel += dc.genus;
    r.components.push_back(dc);
    return 1;
  };
  const int32_t numComp = static_cast<int32_t>(prep.components.size());
  for (int32_t ci = 0; ci < numComp; ++ci) {
    const ComponentInfo& info = prep.components[ci];
    DecomposedComponent dc;
    dc.genus = info.genus;
    dc.faces = info.numFaces;
    dc.boundaryLoops = info.boundaryLoops;
    auto frac = [&](double within) { return (ci + within) / numComp; };
    if (info.genus <= 0) {
      for (size_t f = 0; f < prep.mesh.numTriangles(); ++f)
        if (prep.componentOf[f] == ci) r.labels[prep.inputTriangle[f]] = -1;
      r.components.push_back(dc);
      continue;
    }
    auto t0 = Clock::now();
    Surface s;
    if (!(st = buildSurface(prep, ci, s)).ok()) return st;
    report("curvature", frac(0));
    const Curvature k = computeCurvature(s.mesh, s.he, 1);
    r.timings.pre += msSince(t0);

    t0 = Clock::now();
    report("cycles", frac(0.1));
    const HomologyCoords coords(s.mesh, s.he, s.isVirtual);
    if (coords.rank() != 2 * info.genus)
      return fail(Code::SplitFailed, "component " + std::to_string(ci) + ": tree-cotree found " +
                                         std::to_string(coords.rank()) + " generators for genus " +
                                         std::to_string(info.genus));
    CycleOptions co;
    co.maxIterations = options.maxIterations;
    const SurfaceIndex index(s.mesh);  // validates every push-off against the surface
    const FundamentalCycles fc = computeFundamentalCycles(s.mesh, s.he, s.isVirtual, k, coords, index, co);
    dc.iterations = fc.iterations;
    dc.goodCycles = fc.goodCycles;
    for (size_t i = 0; i < fc.cycles.size(); ++i) {
      auto loop = toWelded(s, fc.cycles[i]);
      switch (fc.kinds[i]) {
        case CycleKind::Tunnel: ++dc.pureTunnels; r.tunnels.push_back(std::move(loop)); break;
        case CycleKind::Handle: ++dc.pureHandles; r.handles.push_back(std::move(loop)); break;
        case CycleKind::Neither: ++dc.neither; r.otherCycles.push_back(std::move(loop)); break;
      }
    }
    report("classify", frac(0.3));
    dc.firstLabel = nextLabel;
    if (info.genus == 1) {
      // The whole component is the torus; its terminal is Algorithm 1's tunnel
      // (or its first loop when neither is a pure tunnel).
      size_t t = 0;
      while (t + 1 < fc.cycles.size() && fc.kinds[t] != CycleKind::Tunnel) ++t;
      if (!fc.cycles.empty()) r.terminals.push_back(toWelded(s, fc.cycles[t]));
      for (int32_t f = 0; f < s.realFaces; ++f) r.labels[prep.inputTriangle[s.faceOrigin[f]]] = nextLabel;
      nextLabel += 1;
      r.timings.cycles += msSince(t0);
      r.components.push_back(dc);
      continue;
    }
    report("terminals", frac(0.35));
    if (!carriedOwner(s).empty()) {
      const int ss = seedSystem(ci, s, coords, dc, "carried over from the coarser level");
      if (ss == 1) continue;
      if (ss == 2) {
        outcome = {true, "component " + std::to_string(ci) + ": the seed system needs room"};
        return fail(Code::SplitFailed, "component " + std::to_string(ci) + ": seed system stalled");
      }
    }
    std::vector<Cycle> terminals;
    TerminalStats ts;
    st = selectTerminals(s.mesh, s.he, s.isVirtual, k, coords, fc, index, info.genus, terminals, ts);
    dc.terminalsFromBasis = ts.fromBasis;
    dc.terminalsExtracted = ts.extracted;
    r.timings.cycles += msSince(t0);
    if (!st.ok()) {
      const int ss = seedSystem(ci, s, coords, dc, st.message);
      if (ss == 1) continue;
      outcome = {true, "component " + std::to_string(ci) + ": " + st.message};
      return st;
    }

    if (options.trace) r.trace.push_back("component " + std::to_string(ci) + ": terminals: " +
                                         std::to_string(ts.fromBasis) + " from the basis, " +
                                         std::to_string(ts.extracted) + " from the complement in " +
                                         std::to_string(ts.batches) + " batches, separation " +
                                         std::to_string(ts.separation) + " hops");
    if (options.trace)
      for (size_t t = 0; t < terminals.size(); ++t) {
        Vec3 c{0, 0, 0};
        double length = 0;
        for (size_t j = 0; j < terminals[t].size(); ++j) {
          const Vec3 p = s.mesh.position(terminals[t][j]);
          c = c + (1.0 / terminals[t].size()) * p;
          length += norm(s.mesh.position(terminals[t][(j + 1) % terminals[t].size()]) - p);
        }
        r.trace.push_back("component " + std::to_string(ci) + ": terminal " + std::to_string(t) + ": " +
                          std::to_string(terminals[t].size()) + " vertices, length " + std::to_string(length) +
                          ", centroid (" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " +
                          std::to_string(c[2]) + ")");
      }
    t0 = Clock::now();
    report("geodesics", frac(0.5));
    HeatGeodesics heat;
    if (!(st = heat.build(s.mesh, s.he)).ok()) return st;
    std::vector<int32_t> sources;
    for (const Cycle& t : terminals) sources.insert(sources.end(), t.begin(), t.end());
    const std::vector<double> dist = heat.distance(sources);

    report("cuts", frac(0.6));
    SplitInput in;
    in.mesh = &s.mesh;
    in.halfedges = &s.he;
    in.capacity = capacities(s, k, dist, options);
    in.uncuttable = uncuttableEdges(s);
    in.terminals = terminals;
    in.disjoint = options.disjoint;
    in.trace = options.trace;
    in.seedCutFallback = seedCutFallback;
    in.seedFillFallback = seedCutFallback;  // the same last resorts, in this order
    SplitResult split;
    st = splitIntoTori(in, split);
    dc.maxFlows = split.stats.maxFlows;
    dc.growthRounds = split.stats.growthRounds;
    dc.retries = split.stats.retries;
    dc.seedCuts = split.stats.seedCuts;
    dc.jointHandles = split.stats.jointHandles;
    dc.seedFills = split.stats.seedFills;
    if (split.stats.seedFills > 0)
      r.warnings.push_back("component " + std::to_string(ci) + ": " + std::to_string(split.stats.seedFills) +
                           " tori are the geodesic-Voronoi cells of their seeds (valid by topology, not min-cuts) "
                           "because no min-cut split of their region was accepted");
    if (split.stats.seedCuts > 0)
      r.warnings.push_back("component " + std::to_string(ci) + ": " + std::to_string(split.stats.seedCuts) +
                           " tori were cut off as their seed (band plus one handle strip: thin, but valid) because "
                           "no min-cut was accepted for them");
    for (std::string& line : split.trace) r.trace.push_back("component " + std::to_string(ci) + ": " + line);
    r.timings.decomp += msSince(t0);
    if (!st.ok()) {
      const int ss = seedSystem(ci, s, coords, dc, st.message);
      if (ss == 1) continue;
      outcome = {true, "component " + std::to_string(ci) + ": " + st.message};
      return st;
    }
    for (const Cycle& t : terminals) r.terminals.push_back(toWelded(s, t));
    for (int32_t f = 0; f < s.realFaces; ++f)
      r.labels[prep.inputTriangle[s.faceOrigin[f]]] = nextLabel + split.faceLabel[f];
    nextLabel += info.genus;
    r.components.push_back(dc);
  }
  r.numParts = nextLabel;

  // Cut pieces, read off the labels on the prepared (manifold) mesh.
  Halfedges phe;
  if ((st = buildHalfedges(prep.mesh, phe)).ok()) {
    std::vector<int32_t> prepLabels(prep.mesh.numTriangles());
    for (size_t f = 0; f < prepLabels.size(); ++f) prepLabels[f] = r.labels[prep.inputTriangle[f]];
    for (CutPiece& p : cutPieces(prep.mesh, phe, prepLabels)) {
      for (int32_t& v : p.vertices) v = prep.vertexOrigin[v];
      r.cuts.push_back(std::move(p.vertices));
      r.cutClosed.push_back(p.closed);
    }
  }
  return Status::success();
}

}  // namespace

Status decompose(const Mesh& welded, const DecomposeOptions& options, DecomposeResult& r,
                 const StageProgress& progress) {
  try {
    const auto tStart = Clock::now();
    r = DecomposeResult{};
    r.options = options;
    Mesh current = welded;
    std::vector<int32_t> carried;  // seed-system seeds per triangle of `current`, kept across refinement
    Status st;
    for (int level = 0;; ++level) {
      DecomposeResult attempt;
      attempt.options = options;
      attempt.timings = r.timings;
      LevelOutcome outcome;
      // Thin seed-cut tori rather than fail: on the last level, and from the second
      // refinement on (a third one multiplies the mesh by 64 and rarely avoids them).
      const bool seedCuts = level >= std::min(2, options.maxRefinements);
      // The seed system once the mesh has been refined (or cannot be): by then the
      // min-cut route has failed on the input, and refining again costs 4x. Below
      // the last level it stops when out of room and its seeds carry over; on the
      // last level its seeds may also touch earlier ones.
      const bool seedSystem = level >= std::min(1, options.maxRefinements);
      st = decomposeLevel(current, options, attempt, progress, outcome, seedCuts, seedSystem,
                          level < options.maxRefinements, carried);
      if (st.ok() || !outcome.needRefine || level >= options.maxRefinements) {
        auto warnings = r.warnings;  // earlier levels' refinement notes first, then this level's
        warnings.insert(warnings.end(), attempt.warnings.begin(), attempt.warnings.end());
        auto trace = std::move(r.trace);
        trace.insert(trace.end(), attempt.trace.begin(), attempt.trace.end());
        r = std::move(attempt);
        r.warnings = std::move(warnings);
        r.trace = std::move(trace);
        r.refinementLevels = level;
        break;
      }
      r.timings = attempt.timings;
      r.trace.insert(r.trace.end(), attempt.trace.begin(), attempt.trace.end());
      r.warnings.push_back("refined the mesh 1->4 (level " + std::to_string(level + 1) + "): " + outcome.refineReason);
      current = subdivide(current);
      if (!carried.empty()) {
        std::vector<int32_t> finer(current.numTriangles());
        for (size_t t = 0; t < finer.size(); ++t) finer[t] = carried[t / 4];
        carried = std::move(finer);
      }
    }
    r.mesh = std::move(current);
    if (!st.ok()) {
      r.timings.total = msSince(tStart);
      return st;
    }

    const auto tVerify = Clock::now();
    if (progress) progress("verify", 0);
    std::vector<std::vector<int32_t>> cycles = r.tunnels;
    cycles.insert(cycles.end(), r.handles.begin(), r.handles.end());
    cycles.insert(cycles.end(), r.otherCycles.begin(), r.otherCycles.end());
    CertificateInput ci;
    ci.mesh = &r.mesh;
    ci.labels = &r.labels;
    ci.cuts = &r.cuts;
    ci.cutsMayBeArcs = true;
    ci.cutClosed = &r.cutClosed;
    ci.cycles = &cycles;
    ci.terminals = &r.terminals;
    r.certificate = verifyDecomposition(ci);
    for (const CertificatePart& p : r.certificate.partList)
      r.parts.push_back({p.label, p.component, p.faces, p.genus, p.boundaryLoops, p.area});
    r.timings.verify = msSince(tVerify);
    r.timings.total = msSince(tStart);
    if (progress) progress("verify", 1);
    if (!r.certificate.ok)
      return fail(Code::VerifyFailed, "the certificate rejected the result: " +
                                          (r.certificate.failures.empty() ? std::string("?") : r.certificate.failures[0]));
    return Status::success();
  } catch (const std::bad_alloc&) {
    return fail(Code::OutOfMemory, "out of memory while decomposing");
  }
}

}  // namespace toricut

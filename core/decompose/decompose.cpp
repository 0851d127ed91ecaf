#include "decompose/decompose.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <new>
#include <string>
#include <utility>

#include "classify/linking.h"
#include "curvature/curvature.h"
#include "cycles/fundamental_cycles.h"
#include "cycles/homology.h"
#include "cycles/terminals.h"
#include "decompose/coarsen_result.h"
#include "decompose/cut_pieces.h"
#include "decompose/loop_distance.h"
#include "decompose/recertify.h"
#include "decompose/smooth_result.h"
#include "mesh/subdivide.h"
#include "partition/partition.h"
#include "seeds/seeds.h"
#include "topology/prepare.h"
#include "topology/surface.h"

namespace toricut {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// Eq. (1) of the paper (§5.4), corrected (docs/algorithm.md §6.4): a cost
// density times length, w = (l/lbar)(1 + alpha(1 - r) + beta khat). The
// paper's "+alpha*dist" would attract cuts to the tunnels; we want them midway
// between tunnels (paper §5.4, "Symmetry", Fig. 11) and along concave creases
// (small khat). r = d1/d2 (decompose/loop_distance.h) is 1 on the bisector
// between the two nearest seed loops and 0 on a loop, so the term is scaled by
// the local spacing of the tunnels, not by the largest distance on the mesh.
std::vector<double> capacities(const Surface& s, const std::vector<double>& kMin, const LoopDistances& ld,
                               const DecomposeOptions& o) {
  const int32_t ne = s.he.numEdges();
  std::vector<double> len(ne), cap(ne);
  double meanLen = 0;
  for (int32_t e = 0; e < ne; ++e)
    meanLen += (len[e] = norm(s.mesh.position(edgeHead(s.mesh, s.he, e)) - s.mesh.position(edgeTail(s.mesh, s.he, e))));
  meanLen = ne ? meanLen / ne : 1;
  if (!(meanLen > 0)) meanLen = 1;
  // Percentiles of k_min over real vertices: robust to noise, unlike min/max.
  std::vector<double> km;
  for (size_t v = 0; v < kMin.size(); ++v)
    if (!s.isVirtual[v] && std::isfinite(kMin[v])) km.push_back(kMin[v]);
  std::sort(km.begin(), km.end());
  const double p5 = km.empty() ? 0 : km[km.size() * 5 / 100];
  const double p95 = km.empty() ? 0 : km[std::min(km.size() - 1, km.size() * 95 / 100)];
  auto khat = [&](int32_t v) {
    if (s.isVirtual[v] || !(p95 > p5) || !std::isfinite(kMin[v])) return 0.5;
    return std::clamp((kMin[v] - p5) / (p95 - p5), 0.0, 1.0);
  };
  // Balance of a vertex between its two nearest seed loops: 1 midway.
  auto balance = [&](int32_t v) {
    if (s.isVirtual[v] || !std::isfinite(ld.d1[v])) return 0.5;
    if (!std::isfinite(ld.d2[v])) return 0.0;  // only one loop reachable
    return ld.d2[v] > 0 ? std::clamp(ld.d1[v] / ld.d2[v], 0.0, 1.0) : 1.0;
  };
  for (int32_t e = 0; e < ne; ++e) {
    const int32_t a = edgeTail(s.mesh, s.he, e), b = edgeHead(s.mesh, s.he, e);
    const double r = 0.5 * (balance(a) + balance(b)), kk = 0.5 * (khat(a) + khat(b));
    cap[e] = std::max(len[e] / meanLen, 1e-6) * (1 + o.alpha * (1 - r) + o.beta * kk);
  }
  return cap;
}

// The partition runs on the real faces alone (docs/algorithm.md §6.5): the seed
// lemma holds on the surface with its boundaries (§6.0), so a cut may pass an
// input boundary's vertices, and cells are connected across real edges only.
// Per edge of `real`, the capacity of the same edge of s (real faces come
// first in s, with the same corners, so halfedge 3f+c is the same in both).
// A component without boundaries is its own real surface: s itself is used.
Status realFacePartitionInput(const Surface& s, std::vector<double> cap, Mesh& real, Halfedges& rhe,
                              PartitionInput& pi) {
  if (s.realFaces == static_cast<int32_t>(s.mesh.numTriangles())) {
    pi.mesh = &s.mesh;
    pi.halfedges = &s.he;
    pi.capacity = std::move(cap);
    return Status::success();
  }
  real.positions = s.mesh.positions;
  real.triangles.assign(s.mesh.triangles.begin(), s.mesh.triangles.begin() + 3 * s.realFaces);
  const Status st = buildHalfedges(real, rhe);
  if (!st.ok()) return st;
  pi.mesh = &real;
  pi.halfedges = &rhe;
  pi.capacity.assign(rhe.numEdges(), 0.0);
  for (int32_t h = 0; h < 3 * s.realFaces; ++h) pi.capacity[rhe.edge[h]] = cap[s.he.edge[h]];
  return Status::success();
}

// Seeds kept across a refinement: per triangle of the current mesh, the seed
// that holds it (-1 none), and how each seed was made.
struct Carried {
  std::vector<int32_t> owner;                   // seed index within the triangle's component, -1 none
  std::vector<std::vector<SeedSource>> source;  // per component
};

// What one refinement level did, and what the next one needs: the triangles to
// split where the seeds collide in each component where g seeds did not fit
// (docs/algorithm.md §6.6). Each seed is then rebuilt inside its own split
// faces, about half as wide, and the rest gains the room it gave up.
struct LevelOutcome {
  bool needRefine = false;
  std::string refineReason;
  std::vector<uint8_t> red;
  std::vector<int32_t> refinedComponents;
};

std::string componentName(int32_t ci) { return "component " + std::to_string(ci) + ": "; }

// The trace lines of the terminals: length and centroid of each loop.
void traceLoops(const Mesh& mesh, const std::string& name, const char* what,
                const std::vector<std::vector<int32_t>>& loops, std::vector<std::string>& trace) {
  for (size_t t = 0; t < loops.size(); ++t) {
    Vec3 c{0, 0, 0};
    double length = 0;
    for (size_t j = 0; j < loops[t].size(); ++j) {
      const Vec3 p = mesh.position(loops[t][j]);
      c = c + (1.0 / loops[t].size()) * p;
      length += norm(mesh.position(loops[t][(j + 1) % loops[t].size()]) - p);
    }
    trace.push_back(name + what + " " + std::to_string(t) + ": " + std::to_string(loops[t].size()) +
                    " vertices, length " + std::to_string(length) + ", centroid (" + std::to_string(c[0]) + ", " +
                    std::to_string(c[1]) + ", " + std::to_string(c[2]) + ")");
  }
}

// One component of genus >= 1: Algorithm 1's basis, the seeds, the cuts. On
// success `faceLabel` (per face of s) holds parts 0..g-1 and `loops` one seed
// loop per part; on a failure for lack of room `carryOwner` (per face of s)
// and `carrySource` hold the seeds so far, which a refinement keeps.
struct ComponentRun {
  std::vector<int32_t> faceLabel;
  std::vector<std::vector<int32_t>> loops;
  std::vector<int32_t> seedOwner;  // per face of s: the seed (= part) holding it, -1 none
  std::vector<int32_t> carryOwner;
  std::vector<SeedSource> carrySource;
};

// Seeds given to a component (per face of s, and how each was made).
struct ComponentSeeds {
  std::vector<int32_t> owner;
  std::vector<SeedSource> source;
};

// What Algorithm 1 leaves for the seeds and the cuts of one component.
struct ComponentBasis {
  std::unique_ptr<HomologyCoords> coords;  // Z2 classes of loops (the seeds')
  std::vector<double> kMin;                // per vertex: eq. (1)'s concavity term
  std::vector<Cycle> terminals;            // the terminal tunnels (paper §5.1), unless seeds are carried
  Cycle torusLoop;                         // genus 1: the component's one loop
};

// Curvature, Algorithm 1's basis and its classification (paper §4), and the
// terminals (§5.1). Only what the seeds and cuts need comes out: the
// tree-cotree, the push-offs' R-tree, the principal directions and the basis
// are freed on return (they make the peak memory of a run, docs/benchmark.md).
Status componentBasis(const Surface& s, const std::string& name, bool carried, const std::vector<uint8_t>& copyTaken,
                      const DecomposeOptions& options, DecomposedComponent& dc, DecomposeResult& r,
                      const std::function<void(const char*, double)>& report,
                      const std::function<std::vector<int32_t>(const Cycle&)>& toWelded, ComponentBasis& out) {
  auto t0 = Clock::now();
  report("curvature", 0);
  Curvature k = computeCurvature(s.mesh, s.he, 1);
  r.timings.pre += msSince(t0);

  t0 = Clock::now();
  report("cycles", 0.1);
  auto tree = std::make_unique<TreeCotree>(s.mesh, s.he, s.isVirtual);  // one graph for both
  out.coords = std::make_unique<HomologyCoords>(s.mesh, s.he, s.isVirtual, tree.get());
  if (out.coords->rank() != 2 * dc.genus)
    return fail(Code::SplitFailed, name + "tree-cotree found " + std::to_string(out.coords->rank()) +
                                       " generators for genus " + std::to_string(dc.genus));
  CycleOptions co;
  co.maxIterations = options.maxIterations;
  const SurfaceIndex index(s.mesh);  // validates every push-off against the surface
  const FundamentalCycles fc =
      computeFundamentalCycles(s.mesh, s.he, s.isVirtual, k, *out.coords, index, co, std::move(tree));
  dc.iterations = fc.iterations;
  dc.goodCycles = fc.goodCycles;
  for (size_t i = 0; i < fc.cycles.size(); ++i) {
    auto loop = toWelded(fc.cycles[i]);
    switch (fc.kinds[i]) {
      case CycleKind::Tunnel:
        ++dc.pureTunnels;
        r.tunnels.push_back(std::move(loop));
        break;
      case CycleKind::Handle:
        ++dc.pureHandles;
        r.handles.push_back(std::move(loop));
        break;
      case CycleKind::Neither:
        ++dc.neither;
        r.otherCycles.push_back(std::move(loop));
        break;
    }
  }
  report("classify", 0.3);
  if (dc.genus == 1) {
    // The whole component is the torus; its loop is Algorithm 1's tunnel (or
    // its first cycle when neither is a pure tunnel), one that passes no copy
    // of an input vertex on an earlier loop where there is one (seeds/seeds.h).
    auto rank = [&](size_t i) {
      const bool off =
          std::none_of(fc.cycles[i].begin(), fc.cycles[i].end(), [&](int32_t v) { return copyTaken[v] != 0; });
      return 2 * !off + (fc.kinds[i] != CycleKind::Tunnel);
    };
    size_t t = 0;
    for (size_t i = 1; i < fc.cycles.size(); ++i)
      if (rank(i) < rank(t)) t = i;
    if (!fc.cycles.empty()) out.torusLoop = fc.cycles[t];
  } else if (!carried) {
    TerminalStats ts;
    const Status tst =
        selectTerminals(s.mesh, s.he, s.isVirtual, k, *out.coords, fc, index, dc.genus, out.terminals, ts);
    dc.terminalsFromBasis = ts.fromBasis;
    dc.terminalsExtracted = ts.extracted;
    if (options.trace) {
      r.trace.push_back(name + "terminals: " + std::to_string(out.terminals.size()) + " of " +
                        std::to_string(dc.genus) + " (" + std::to_string(ts.fromBasis) + " from the basis, " +
                        std::to_string(ts.extracted) + " from the complement" +
                        (tst.ok() ? std::string(")") : "; " + tst.message + ")"));
      traceLoops(s.mesh, name, "terminal", out.terminals, r.trace);
    }
  }
  out.kMin = std::move(k.kMin);
  r.timings.cycles += msSince(t0);
  return Status::success();
}

// One component of genus >= 1: Algorithm 1's basis, the seeds, the cuts. On
// success `faceLabel` (per face of s) holds parts 0..g-1 and `loops` one seed
// loop per part; on a failure for lack of room `carryOwner` (per face of s)
// and `carrySource` hold the seeds so far, which a refinement keeps.
Status decomposeComponent(const Surface& s, int32_t ci, const DecomposeOptions& options, const ComponentSeeds& carried,
                          const std::vector<int32_t>& copyOf, const std::vector<uint8_t>& copyTaken, bool lastLevel,
                          DecomposedComponent& dc, DecomposeResult& r, ComponentRun& run,
                          const std::function<void(const char*, double)>& report,
                          const std::function<std::vector<int32_t>(const Cycle&)>& toWelded) {
  const std::string name = componentName(ci);
  ComponentBasis basis;
  Status st = componentBasis(s, name, !carried.owner.empty(), copyTaken, options, dc, r, report, toWelded, basis);
  if (!st.ok()) return st;
  if (dc.genus == 1) {
    if (!basis.torusLoop.empty()) run.loops.push_back(std::move(basis.torusLoop));
    run.faceLabel.assign(s.mesh.numTriangles(), 0);
    return Status::success();
  }

  // Seeds: round the terminal tunnels first (unless carried from the coarser level).
  auto t0 = Clock::now();
  report("seeds", 0.35);
  SeedSet seeds;
  {  // the seed input's copies of the per-vertex arrays end with this block
    SeedInput si;
    si.mesh = &s.mesh;
    si.halfedges = &s.he;
    si.coords = basis.coords.get();
    si.realFaces = s.realFaces;
    si.genus = dc.genus;
    si.copyOf = copyOf;
    si.copyTaken = copyTaken;
    si.initialOwner = carried.owner;
    si.initialSource = carried.source;
    si.terminals = std::move(basis.terminals);
    st = placeSeeds(si, seeds);
  }
  basis.coords.reset();
  dc.seedsFromTerminals = seeds.fromTerminals();
  dc.seedsFromLoops = seeds.count() - seeds.fromTerminals();
  dc.seedsAfterRipUp = seeds.rippedUp;
  r.timings.cycles += msSince(t0);
  if (options.trace)
    r.trace.push_back(name + "seeds: " + std::to_string(seeds.count()) + " of " + std::to_string(dc.genus) + " (" +
                      std::to_string(dc.seedsFromTerminals) + " round terminals, " + std::to_string(seeds.rejected) +
                      " candidates rejected, " + std::to_string(seeds.tookMore) +
                      " of them clean but costing the rest more than one handle; " + std::to_string(seeds.rippedUp) +
                      " placed after a rip-up)" + (st.ok() ? "" : ": " + st.message));
  if (!st.ok()) {
    if (!lastLevel) {
      run.carryOwner = std::move(seeds.owner);
      run.carrySource = std::move(seeds.source);
    }
    return st;
  }

  // Capacities from the distances to the two nearest seed loops and curvature.
  t0 = Clock::now();
  report("geodesics", 0.5);
  const LoopDistances dist = twoNearestLoopDistances(s.mesh, s.he, s.isVirtual, seeds.loops);

  report("cuts", 0.6);
  PartitionInput pi;
  Mesh real;
  Halfedges rhe;
  st = realFacePartitionInput(s, capacities(s, basis.kMin, dist, options), real, rhe, pi);
  if (!st.ok()) return fail(st.code, name + st.message);
  pi.owner.assign(seeds.owner.begin(), seeds.owner.begin() + s.realFaces);
  pi.seeds = dc.genus;
  pi.disjoint = options.disjoint;
  PartitionResult part;
  st = partitionBySeeds(pi, part);
  dc.maxFlows = part.stats.maxFlows;
  r.timings.decomp += msSince(t0);
  if (!st.ok()) return fail(st.code, name + st.message);
  run.faceLabel = std::move(part.faceLabel);
  run.loops = std::move(seeds.loops);
  run.seedOwner = std::move(seeds.owner);
  return Status::success();
}

// Where g seeds did not fit in component s: refine the seeds placed (they are
// rebuilt thinner inside their faces) and the faces that touch them; the whole
// component when its last refinement placed no more seeds (docs/algorithm.md §6.6).
void markRefinement(const Surface& s, const PreparedMesh& prep, const ComponentRun& run, bool placedMore,
                    std::vector<uint8_t>& red, std::vector<int32_t>& carryOwner) {
  const bool seeds = !run.carryOwner.empty();
  for (int32_t f = 0; f < s.realFaces; ++f) {
    const int32_t t = prep.inputTriangle[s.faceOrigin[f]];
    const int32_t seed = seeds ? run.carryOwner[f] : -1;
    carryOwner[t] = seed;
    bool near = false;  // at a seed's vertex: where the next seeds collide
    for (int c = 0; c < 3 && seeds; ++c)
      forEachOutgoing(s.he, s.mesh.corner(f, c), [&](int32_t h) { near = near || run.carryOwner[faceOf(h)] >= 0; });
    red[t] = !placedMore || !seeds || seed >= 0 || near;
  }
}

// Per vertex of s: the welded vertex of which it is one of several copies
// (-1: the only one), and whether an earlier loop passes a copy (seeds/seeds.h).
// `copies` and `onLoop` are per welded vertex.
void vertexCopies(const PreparedMesh& prep, const Surface& s, const std::vector<int32_t>& copies,
                  const std::vector<uint8_t>& onLoop, std::vector<int32_t>& copyOf, std::vector<uint8_t>& copyTaken) {
  copyOf.assign(s.mesh.numVertices(), -1);
  copyTaken.assign(s.mesh.numVertices(), 0);
  for (size_t v = 0; v < copyOf.size(); ++v) {
    const int32_t w = s.vertexOrigin[v] >= 0 ? prep.vertexOrigin[s.vertexOrigin[v]] : -1;
    if (w < 0 || copies[w] < 2) continue;
    copyOf[v] = w;
    copyTaken[v] = onLoop[w];
  }
}

// The seeds carried from the coarser level into component ci, per face of s
// (empty for none).
ComponentSeeds carriedSeeds(const PreparedMesh& prep, const Surface& s, int32_t ci, const Carried& carried) {
  ComponentSeeds given;
  if (ci >= static_cast<int32_t>(carried.source.size()) || carried.source[ci].empty()) return given;
  given.owner.assign(s.mesh.numTriangles(), -1);
  for (int32_t f = 0; f < s.realFaces; ++f) given.owner[f] = carried.owner[prep.inputTriangle[s.faceOrigin[f]]];
  given.source = carried.source[ci];
  return given;
}

// A decomposed component's parts (from `firstLabel` on) and seeds, into r's
// per-triangle labels and seedOf.
void recordLabels(const PreparedMesh& prep, const Surface& s, const ComponentRun& run, int32_t firstLabel,
                  DecomposeResult& r) {
  for (int32_t f = 0; f < s.realFaces; ++f) {
    r.labels[prep.inputTriangle[s.faceOrigin[f]]] = firstLabel + run.faceLabel[f];
    if (f < static_cast<int32_t>(run.seedOwner.size()) && run.seedOwner[f] >= 0)
      r.seedOf[prep.inputTriangle[s.faceOrigin[f]]] = firstLabel + run.seedOwner[f];
  }
}

// The cut pieces, read off the labels on the prepared (manifold) mesh.
void readCutPieces(const PreparedMesh& prep, DecomposeResult& r) {
  Halfedges phe;
  if (!buildHalfedges(prep.mesh, phe).ok()) return;
  std::vector<int32_t> prepLabels(prep.mesh.numTriangles());
  for (size_t f = 0; f < prepLabels.size(); ++f) prepLabels[f] = r.labels[prep.inputTriangle[f]];
  for (CutPiece& p : cutPieces(prep.mesh, phe, prepLabels)) {
    for (int32_t& v : p.vertices) v = prep.vertexOrigin[v];
    r.cuts.push_back(std::move(p.vertices));
    r.cutClosed.push_back(p.closed);
  }
}

// One pass over the components of `mesh`. A component whose seeds do not fit,
// and which may still be refined (rounds[ci] < maxRefinements), is marked in
// `outcome` with the seeds it keeps in `carried`; the others are decomposed.
Status decomposeLevel(const Mesh& mesh, const DecomposeOptions& options, DecomposeResult& r,
                      const StageProgress& progress, std::vector<int>& rounds, Carried& carried,
                      LevelOutcome& outcome) {
  const auto tStart = Clock::now();
  if (progress) progress("prepare", 0);
  PreparedMesh prep;
  // The same preparation and decision as `info` (topology/prepare.h).
  Status st = prepareForDecomposition(mesh, prep);
  if (!st.ok()) return st;
  r.labels.assign(mesh.numTriangles(), -2);
  r.seedOf.assign(mesh.numTriangles(), -1);
  r.genus = 0;
  for (const ComponentInfo& c : prep.components) r.genus += std::max(0, c.genus);
  r.timings.pre += msSince(tStart);

  std::vector<int32_t> copies(mesh.numVertices(), 0);  // per welded vertex: its prepared vertices
  for (int32_t w : prep.vertexOrigin) ++copies[w];
  std::vector<uint8_t> onLoop(mesh.numVertices(), 0);  // per welded vertex: a terminal passes it
  int32_t nextLabel = 0;
  const int32_t numComp = static_cast<int32_t>(prep.components.size());
  rounds.resize(numComp, 0);  // components keep their numbers across refinement (smallest input triangle)
  Carried next;               // what the next level keeps
  next.owner.assign(mesh.numTriangles(), -1);
  next.source.resize(numComp);
  for (int32_t ci = 0; ci < numComp; ++ci) {
    const ComponentInfo& info = prep.components[ci];
    DecomposedComponent dc;
    dc.genus = info.genus;
    dc.faces = info.numFaces;
    dc.boundaryLoops = info.boundaryLoops;
    if (info.genus <= 0) {
      for (size_t f = 0; f < prep.mesh.numTriangles(); ++f)
        if (prep.componentOf[f] == ci) r.labels[prep.inputTriangle[f]] = -1;
      r.components.push_back(dc);
      continue;
    }
    Surface s;
    if (!(st = buildSurface(prep, ci, s)).ok()) return st;
    std::vector<int32_t> copyOf;
    std::vector<uint8_t> copyTaken;
    vertexCopies(prep, s, copies, onLoop, copyOf, copyTaken);
    auto toWelded = [&](const Cycle& c) {
      std::vector<int32_t> out;
      for (int32_t v : c) out.push_back(prep.vertexOrigin[s.vertexOrigin[v]]);
      return out;
    };
    const ComponentSeeds given = carriedSeeds(prep, s, ci, carried);
    auto report = [&](const char* stage, double within) {
      if (progress) progress(stage, (ci + within) / numComp);
    };
    dc.firstLabel = nextLabel;
    ComponentRun run;
    const bool lastLevel = rounds[ci] >= options.maxRefinements;
    st = decomposeComponent(s, ci, options, given, copyOf, copyTaken, lastLevel, dc, r, run, report, toWelded);
    if (!st.ok()) {
      if (st.code != Code::SplitFailed || lastLevel) return st;
      if (!outcome.needRefine) outcome.refineReason = st.message;
      outcome.needRefine = true;
      outcome.refinedComponents.push_back(ci);
      outcome.red.resize(mesh.numTriangles(), 0);
      markRefinement(s, prep, run, run.carrySource.size() > given.source.size(), outcome.red, next.owner);
      next.source[ci] = std::move(run.carrySource);
      continue;
    }
    if (!given.source.empty()) {  // done with the seeds it was given: it keeps them, for the same result next time
      for (int32_t f = 0; f < s.realFaces; ++f) next.owner[prep.inputTriangle[s.faceOrigin[f]]] = given.owner[f];
      next.source[ci] = given.source;
    }
    for (const Cycle& loop : run.loops) {
      r.terminals.push_back(toWelded(loop));
      for (int32_t w : r.terminals.back()) onLoop[w] = 1;
    }
    recordLabels(prep, s, run, nextLabel, r);
    nextLabel += info.genus;
    r.components.push_back(dc);
  }
  if (outcome.needRefine) {
    carried = std::move(next);
    return fail(Code::SplitFailed, outcome.refineReason);
  }
  r.numParts = nextLabel;
  readCutPieces(prep, r);
  return Status::success();
}

}  // namespace

Status decompose(const Mesh& welded, const DecomposeOptions& options, DecomposeResult& r,
                 const StageProgress& progress) {
  try {
    const auto tStart = Clock::now();
    r = DecomposeResult{};
    r.options = options;
    // The mesh of the current level: the input itself until a level refines it
    // (a copy would be held through the whole run; the result copies it at the end).
    const Mesh* current = &welded;
    Mesh refinedMesh;
    Carried carried;                                     // seeds per triangle of `current`, kept across refinement
    std::vector<int> rounds;                             // per component: refinements so far
    std::vector<CoarserLevel> levels;                    // the meshes refined, coarsest first (taken back at the end)
    std::vector<int32_t> origin(welded.numTriangles());  // per triangle of `current`: its input triangle
    for (size_t t = 0; t < origin.size(); ++t) origin[t] = static_cast<int32_t>(t);
    Status st;
    // Each level refines at least one component that may still be refined, so
    // this ends after at most maxRefinements levels per component.
    for (int level = 0;; ++level) {
      DecomposeResult attempt;
      attempt.options = options;
      attempt.timings = r.timings;
      LevelOutcome outcome;
      st = decomposeLevel(*current, options, attempt, progress, rounds, carried, outcome);
      if (st.ok() || !outcome.needRefine) {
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
      std::string which;
      for (int32_t ci : outcome.refinedComponents) {
        ++rounds[ci];
        which += (which.empty() ? "" : ", ") + std::to_string(ci);
      }
      RefinedMesh refined = refineLocally(*current, outcome.red);
      levels.push_back({current->triangles, static_cast<int32_t>(current->numVertices()), origin, refined.parent});
      r.warnings.push_back("refined " + std::to_string(refined.red) + " triangles 1->4 and bisected " +
                           std::to_string(refined.green) + " (level " + std::to_string(level + 1) + ", component " +
                           which + "), where the seeds need room: " + outcome.refineReason);
      refinedMesh = std::move(refined.mesh);
      current = &refinedMesh;
      std::vector<int32_t> finerOrigin(current->numTriangles()), finerOwner(current->numTriangles());
      for (size_t t = 0; t < finerOrigin.size(); ++t) {
        finerOrigin[t] = origin[refined.parent[t]];
        finerOwner[t] = carried.owner[refined.parent[t]];
      }
      origin = std::move(finerOrigin);
      carried.owner = std::move(finerOwner);
    }
    r.mesh = current == &welded ? welded : std::move(refinedMesh);
    r.inputTriangle = std::move(origin);
    if (!st.ok()) {
      r.timings.total = msSince(tStart);
      return st;
    }

    const auto tVerify = Clock::now();
    if (progress) progress("verify", 0);
    r.certificate = certifyResult(r);
    for (const CertificatePart& p : r.certificate.partList)
      r.parts.push_back({p.label, p.component, p.faces, p.genus, p.boundaryLoops, p.area});
    r.timings.verify = msSince(tVerify);
    if (r.certificate.ok && r.refinementLevels > 0 && !options.keepRefinement)
      coarsenDecomposition(levels, r);                                      // certified again, or left as it is
    if (r.certificate.ok && options.smoothBorders) smoothDecomposition(r);  // certified again, or left as it is
    r.timings.total = msSince(tStart);
    if (progress) progress("verify", 1);
    if (!r.certificate.ok)
      return fail(Code::VerifyFailed,
                  "the certificate rejected the result: " +
                      (r.certificate.failures.empty() ? std::string("?") : r.certificate.failures[0]));
    return Status::success();
  } catch (const std::bad_alloc&) {
    return fail(Code::OutOfMemory, "out of memory while decomposing");
  }
}

}  // namespace toricut

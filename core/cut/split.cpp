// Splitting a genus-g surface into g tori by min-cuts on the dual graph:
// the paper's Algorithm 2 (§5.2) and the recursion over all g-1 cuts (§5.3),
// as corrected in shared/design/algorithm.md §6:
//   * source seed = star(t_i) plus a genus-1 "strip" (a shortest dual path
//     joining the two sides of t_i's band), so P_s has genus 1 from the start;
//   * exact acceptance test by genus bookkeeping (§6.4) with the cut-open
//     ("wedge") topology of every side component;
//   * on rejection, growth of T (or of S when P_s has genus 0) by the whole side
//     components next to the non-separating cut pieces plus a ring (§6.5);
//   * each max-flow runs on a geodesic-Voronoi window around t_i (§6.5, §9.3 S3),
//     everything outside collapsed into the sink; margins grow on retry;
//   * touching mode restricts the graph to the region (the paper's weight 0 at
//     old cut boundaries), disjoint mode makes edges at old cuts expensive (§6.6);
//   * int64 capacities, so cuts are exact and identical native and in WASM (§14);
//   * the region invariant, checked on every accepted cut: in what stays, the
//     two sides of every remaining band are still joined once all bands are
//     removed (the terminals stay independent and each keeps a handle), so
//     the rest can always be split again; a cut that breaks it gives T a
//     strip for the terminal it robbed and is solved again;
//   * when reserved handles wall the source's band in, T keeps only the other
//     bands (a torus that then cuts into a reservation voids it);
//   * a cut joined to P_t through several non-separating loops gives T the
//     shortest path through P_s between two of them (the core of the sink's
//     tube through P_s) instead of growing T by a whole side component;
//   * last resort, when decompose allows it (from refinement level 2 on): the seed cut, P_s = the
//     band plus a strip apart from the other bands and the region's border
//     (a thin torus, but always a valid one where such a strip exists);
//   * after that, the seed fill: when every terminal of the region has a seed
//     that is a one-holed torus, pairwise face-disjoint, the region becomes the
//     seeds' geodesic-Voronoi cells, each of genus 1 by topology alone.
#include "cut/split.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <new>
#include <numeric>
#include <string>

#include "cut/dual_dijkstra.h"
#include "cut/face_topology.h"
#include "cut/min_cut.h"
#include "cut/strip_routing.h"

namespace toricut {

namespace {

// Capacities are quantised to this many steps of the largest capacity. With
// <= 2^21 edges and the disjoint penalty (<= 2^10), sums stay far below 2^63.
constexpr double kCapacityScale = 16777216.0;  // 2^24
constexpr int kUnboundedMargin = -1;
// Extra cost factor of handle strips right next to another terminal's band.
constexpr double kNearOtherBand = 4.0;

// Sources of a multi-source search: every face of lists[k], labelled k.
void labelledSources(const std::vector<std::vector<int32_t>>& lists, std::vector<int32_t>& sources,
                     std::vector<int32_t>& labels) {
  sources.clear();
  labels.clear();
  for (size_t k = 0; k < lists.size(); ++k)
    for (int32_t f : lists[k]) {
      sources.push_back(f);
      labels.push_back(static_cast<int32_t>(k));
    }
}

struct Region {
  int32_t id = 0;
  std::vector<int32_t> faces;      // ascending
  std::vector<int32_t> terminals;  // ascending
};

// One accepted split of a region: one or more tori (P_s) and the rest (P_t components).
struct SplitOutcome {
  std::vector<int32_t> sources;                    // terminal of each torus
  std::vector<std::vector<int32_t>> sourceFaces;   // per torus: its faces (ascending)
  std::vector<std::vector<int32_t>> cutEdges;      // per torus: its cut edges (ascending)
  std::vector<std::vector<int32_t>> sinkParts;     // components of P_t (face lists, ascending)
  std::vector<std::vector<int32_t>> sinkTerminals;
};

class Splitter {
 public:
  Splitter(const SplitInput& in, SplitResult& out)
      : in_(in),
        mesh_(*in.mesh),
        he_(*in.halfedges),
        numFaces_(static_cast<int32_t>(mesh_.numTriangles())),
        out_(out),
        dijkstra_(he_),
        minCut_(mesh_, he_),
        pathSearch_(he_) {}

  Status run();

 private:
  Status validate();
  Status prepare();
  Status splitRegion(const Region& region, SplitOutcome& outcome);
  bool trySplit(const Region& region, int32_t i, int margin, bool seedCut, SplitOutcome& outcome, std::string& why);
  bool trySplitBatch(const Region& region, SplitOutcome& outcome);
  bool fillFromSeeds(const Region& region, SplitOutcome& outcome, std::string& why);
  bool cleanSeed(const std::vector<int32_t>& seed);
  FaceSetComponents analyzeSeed(const std::vector<int32_t>& seed);  // components of a face set (scratch marks cleared)
  void solveWindow(const Region& region, int32_t i, int margin, const std::vector<int32_t>& sFaces,
                   MinCutResult& cut);
  void computeSides(int32_t i);
  template <class Allowed>
  bool shortestStrip(int32_t i, Allowed&& allowed, std::vector<int32_t>& strip, double* length);
  bool seedHasGenusOne(int32_t i, const std::vector<int32_t>& strip);
  void reserveHandles();
  bool findStrip(const Region& region, int32_t i, bool insideCell, bool touchT, const std::vector<int32_t>& owner,
                 std::vector<int32_t>& strip);
  bool independent(const std::vector<int32_t>& faces, const std::vector<int32_t>& terminals, int32_t parts,
                   std::vector<int32_t>& broken);
  void dropReservation(int32_t k);
  bool cleanFace(int32_t f, int32_t k, int32_t rid) const;
  void lostCleanHandles(const std::vector<int32_t>& terminals, int32_t rid, std::vector<int32_t>& lost);
  void buildWindow(const Region& region, int32_t i, int margin, const std::vector<int32_t>& sFaces);
  void starOfVertices(const std::vector<int32_t>& vertices, int32_t regionId, std::vector<int32_t>& faces);
  void appendCutChains(const std::vector<int32_t>& cutEdges);

  const SplitInput& in_;
  const Mesh& mesh_;
  const Halfedges& he_;
  const int32_t numFaces_;
  SplitResult& out_;

  FaceTopologyContext topoCtx_;
  std::unique_ptr<FaceSetAnalyzer> analyzer_;
  DualDijkstra dijkstra_;
  DualMinCut minCut_;
  DualPathSearch pathSearch_;

  std::vector<int64_t> quantCap_;                 // per edge, -1 = uncuttable
  std::vector<std::vector<int32_t>> starFaces_;   // per terminal, ascending
  std::vector<std::vector<int32_t>> cellFaces_;   // per terminal: faces of its Voronoi cell, ascending
  std::vector<Vec3> centroid_;                    // per face (the Voronoi cells' and the seed fill's metric)
  std::vector<int32_t> voronoi_;                  // per face: nearest terminal
  std::vector<double> voronoiDist_;               // per face: distance to that terminal's star
  double halfSeparation_ = 1.0;                   // mean voronoiDist_ on cell borders
  std::vector<double> nearOtherBand_;             // per face: handle cost factor when f is in another cell
  std::vector<int32_t> regionOf_;                 // per face: current region id, -1 once emitted
  std::vector<uint8_t> onOldCut_;                 // per vertex: lies on an accepted cut (region borders)
  std::vector<std::vector<std::vector<int32_t>>> sides_;  // per terminal: faces across each star boundary loop
  std::vector<std::vector<int32_t>> reserved_;    // per terminal: its reserved handle strip (may be empty)
  std::vector<std::vector<int32_t>> firstReserved_;  // reserved_ as reserveHandles left it (for the seed fill)
  std::vector<std::vector<int32_t>> clean_;       // per terminal: a strip apart from other stars and region borders
  std::vector<uint8_t> vClean_;                   // per vertex: interior to the rest of the region (lostCleanHandles)
  std::vector<int32_t> faceSeed_;                 // per face: terminal whose star or strip holds it, -1
  std::vector<int32_t> starOf_;                   // per face: terminal whose star holds it, -1
  std::vector<int32_t> seedOwner_;                // per vertex: terminal whose seed touches it, -1, -2 = several
  std::vector<int32_t> starOwner_;                // the same for the stars alone (before any handle was reserved)
  std::vector<int32_t> terminalRegion_;           // per terminal: id of the region holding it

  // Per-face scratch, cleared through the lists that set them.
  std::vector<uint8_t> isS_, isT_, inPs_, inStrip_, inCheck_;
  std::vector<int32_t> windowLevel_;              // -1 outside the current window
  std::vector<int32_t> windowFaces_;              // window plus its outer ring (the flow nodes)
  std::vector<FlowRole> role_;                    // per window face
  std::vector<uint8_t> batchClaim_;               // per face: inside a window already used in this batch
  std::vector<int32_t> psOwner_;                  // per face: index of the batch torus holding it
  int32_t nextRegionId_ = 1;
  int32_t i_ = -1;  // terminal whose handle is being routed (reserveHandles)
  bool checkIndependence_ = true;  // the initial terminal system passes the test (it always should)
  int regionFlowStart_ = 0;  // stats.maxFlows when the current region's attempts began
};

Status Splitter::validate() {
  if (he_.twin.size() != mesh_.triangles.size())
    return fail(Code::InvalidArgument, "splitIntoTori: halfedges do not belong to the mesh");
  const size_t ne = static_cast<size_t>(he_.numEdges());
  if (in_.capacity.size() != ne)
    return fail(Code::InvalidArgument, "splitIntoTori: " + std::to_string(in_.capacity.size()) +
                                           " capacities for " + std::to_string(ne) + " edges");
  if (!in_.uncuttable.empty() && in_.uncuttable.size() != ne)
    return fail(Code::InvalidArgument, "splitIntoTori: uncuttable flags do not match the edge count");
  for (size_t e = 0; e < ne; ++e)
    if (!(in_.capacity[e] > 0.0) || !std::isfinite(in_.capacity[e]))
      return fail(Code::InvalidArgument, "splitIntoTori: capacity of edge " + std::to_string(e) +
                                             " is not positive and finite");
  if (in_.terminals.empty()) return fail(Code::InvalidArgument, "splitIntoTori: no terminal cycles");
  if (in_.windowMargin < 0 || in_.maxRounds < 1 || !(in_.disjointPenalty >= 1.0) || in_.disjointPenalty > 1024.0)
    return fail(Code::InvalidArgument, "splitIntoTori: windowMargin >= 0, maxRounds >= 1 and "
                                       "1 <= disjointPenalty <= 1024 required");
  const int32_t nv = static_cast<int32_t>(mesh_.numVertices());
  for (size_t k = 0; k < in_.terminals.size(); ++k) {
    const auto& cycle = in_.terminals[k];
    if (cycle.size() < 3)
      return fail(Code::InvalidArgument, "terminal " + std::to_string(k) + " has fewer than 3 vertices");
    for (size_t j = 0; j < cycle.size(); ++j) {
      const int32_t a = cycle[j], b = cycle[(j + 1) % cycle.size()];
      if (a < 0 || a >= nv)
        return fail(Code::InvalidArgument, "terminal " + std::to_string(k) + " has vertex " + std::to_string(a) +
                                               " out of range");
      bool joined = false;
      forEachOutgoing(he_, a, [&](int32_t h) { joined = joined || headVertex(mesh_, h) == b; });
      if (!joined && b >= 0 && b < nv)
        forEachOutgoing(he_, b, [&](int32_t h) { joined = joined || headVertex(mesh_, h) == a; });
      if (!joined)
        return fail(Code::InvalidArgument, "terminal " + std::to_string(k) + ": vertices " + std::to_string(a) +
                                               " and " + std::to_string(b) + " are not joined by an edge");
    }
  }
  return Status::success();
}

Status Splitter::prepare() {
  buildFaceTopologyContext(mesh_, he_, topoCtx_);
  analyzer_ = std::make_unique<FaceSetAnalyzer>(topoCtx_);
  const int32_t ne = he_.numEdges();
  const int32_t nv = static_cast<int32_t>(mesh_.numVertices());
  const int32_t g = static_cast<int32_t>(in_.terminals.size());

  double maxCap = 0.0;
  for (int32_t e = 0; e < ne; ++e)
    if (in_.uncuttable.empty() || !in_.uncuttable[e]) maxCap = std::max(maxCap, in_.capacity[e]);
  quantCap_.assign(ne, -1);
  for (int32_t e = 0; e < ne; ++e) {
    if (!in_.uncuttable.empty() && in_.uncuttable[e]) continue;
    quantCap_[e] = std::max<int64_t>(1, std::llround(in_.capacity[e] / maxCap * kCapacityScale));
  }

  regionOf_.assign(numFaces_, 0);
  onOldCut_.assign(nv, 0);
  isS_.assign(numFaces_, 0);
  isT_.assign(numFaces_, 0);
  inPs_.assign(numFaces_, 0);
  inStrip_.assign(numFaces_, 0);
  inCheck_.assign(numFaces_, 0);
  windowLevel_.assign(numFaces_, -1);
  batchClaim_.assign(numFaces_, 0);
  psOwner_.assign(numFaces_, -1);
  terminalRegion_.assign(g, 0);

  // Terminal stars (faces touching a terminal vertex); they must be pairwise
  // disjoint, or the flow would be infinite (§5).
  starFaces_.assign(g, {});
  for (int32_t k = 0; k < g; ++k) {
    std::vector<int32_t>& star = starFaces_[k];
    for (int32_t v : in_.terminals[k]) forEachOutgoing(he_, v, [&](int32_t h) { star.push_back(faceOf(h)); });
    std::sort(star.begin(), star.end());
    star.erase(std::unique(star.begin(), star.end()), star.end());
  }
  faceSeed_.assign(numFaces_, -1);
  seedOwner_.assign(nv, -1);
  for (int32_t k = 0; k < g; ++k)
    for (int32_t f : starFaces_[k]) {
      if (faceSeed_[f] >= 0)
        return fail(Code::InvalidArgument, "terminals " + std::to_string(faceSeed_[f]) + " and " + std::to_string(k) +
                                               " are too close: face " + std::to_string(f) +
                                               " touches both (stars must be disjoint)");
      faceSeed_[f] = k;
      for (int c = 0; c < 3; ++c) {
        int32_t& o = seedOwner_[mesh_.corner(f, c)];
        o = (o == -1 || o == k) ? k : -2;
      }
    }

  // Geodesic-Voronoi cells of the terminal bands: dual Dijkstra over centroid distances.
  centroid_.resize(numFaces_);
  for (int32_t f = 0; f < numFaces_; ++f)
    centroid_[f] = (1.0 / 3.0) * (mesh_.position(mesh_.corner(f, 0)) + mesh_.position(mesh_.corner(f, 1)) +
                                  mesh_.position(mesh_.corner(f, 2)));
  std::vector<int32_t> sources, labels;
  labelledSources(starFaces_, sources, labels);
  dijkstra_.run(
      sources, labels, [](int32_t) { return true; },
      [&](int32_t h) { return norm(centroid_[faceOf(he_.twin[h])] - centroid_[faceOf(h)]); },
      [](int32_t) { return false; });
  voronoi_.assign(numFaces_, -1);
  cellFaces_.assign(g, {});
  voronoiDist_.assign(numFaces_, 0.0);
  for (int32_t f = 0; f < numFaces_; ++f) {
    voronoi_[f] = dijkstra_.label(f);
    voronoiDist_[f] = dijkstra_.dist(f);
    if (voronoi_[f] >= 0) cellFaces_[voronoi_[f]].push_back(f);
  }

  // Half the typical distance between terminal bands: the mean distance of the
  // faces on Voronoi cell borders.
  {
    double sum = 0.0;
    long long count = 0;
    for (int32_t f = 0; f < numFaces_; ++f)
      for (int k = 0; k < 3; ++k) {
        const int32_t t = he_.twin[3 * f + k];
        if (t >= 0 && voronoi_[faceOf(t)] != voronoi_[f] && std::isfinite(voronoiDist_[f])) {
          sum += voronoiDist_[f];
          ++count;
          break;
        }
      }
    halfSeparation_ = count > 0 ? sum / static_cast<double>(count) : 1.0;
    if (!(halfSeparation_ > 0.0)) halfSeparation_ = 1.0;
  }
  nearOtherBand_.resize(numFaces_);
  for (int32_t f = 0; f < numFaces_; ++f)
    nearOtherBand_[f] = 1.0 + kNearOtherBand * std::max(0.0, 1.0 - voronoiDist_[f] / halfSeparation_);
  sides_.assign(g, {});
  for (int32_t k = 0; k < g; ++k) computeSides(k);
  reserved_.assign(g, {});
  starOwner_ = seedOwner_;
  starOf_ = faceSeed_;
  clean_.assign(g, {});
  if (in_.reserveHandles) reserveHandles();
  firstReserved_ = reserved_;
  return Status::success();
}

Status Splitter::run() {
  out_.faceLabel.assign(numFaces_, -1);
  out_.cuts.clear();
  out_.stats = SplitStats{};
  out_.trace.clear();
  Status st = validate();
  if (!st.ok()) return st;
  st = prepare();
  if (!st.ok()) return st;
  const int32_t g = static_cast<int32_t>(in_.terminals.size());

  Region whole;
  whole.id = 0;
  whole.faces.resize(numFaces_);
  std::iota(whole.faces.begin(), whole.faces.end(), 0);
  whole.terminals.resize(g);
  std::iota(whole.terminals.begin(), whole.terminals.end(), 0);
  {
    const FaceSetComponents comps = analyzer_->analyze(whole.faces, [](int32_t) { return true; });
    if (comps.components.size() != 1)
      return fail(Code::InvalidArgument, "splitIntoTori: the surface has " +
                                             std::to_string(comps.components.size()) + " components, not 1");
    if (comps.components[0].genus() != g)
      return fail(Code::InvalidArgument, "splitIntoTori: the surface has genus " +
                                             std::to_string(comps.components[0].genus()) + " but " +
                                             std::to_string(g) + " terminal cycles were given");
  }
  {
    std::vector<int32_t> broken;
    checkIndependence_ = independent(whole.faces, whole.terminals, 1, broken);
    if (!checkIndependence_ && in_.trace)
      out_.trace.push_back("the terminals' complement is not connected (" + std::to_string(broken.size()) +
                           " bands fall apart): independence test off");
  }

  std::deque<Region> work;
  work.push_back(std::move(whole));
  while (!work.empty()) {
    Region region = std::move(work.front());
    work.pop_front();
    if (region.terminals.size() == 1) {
      for (int32_t f : region.faces) {
        out_.faceLabel[f] = region.terminals[0];
        regionOf_[f] = -1;
      }
      continue;
    }
    SplitOutcome outcome;
    if (!in_.batch || !trySplitBatch(region, outcome)) {
      st = splitRegion(region, outcome);
      if (!st.ok()) return st;
    }
    // Each P_s is a finished torus; the P_t components are new regions.
    for (size_t k = 0; k < outcome.sources.size(); ++k) {
      for (int32_t f : outcome.sourceFaces[k]) {
        out_.faceLabel[f] = outcome.sources[k];
        regionOf_[f] = -1;
      }
      for (int32_t e : outcome.cutEdges[k]) {
        onOldCut_[edgeTail(mesh_, he_, e)] = 1;
        onOldCut_[edgeHead(mesh_, he_, e)] = 1;
      }
      appendCutChains(outcome.cutEdges[k]);
    }
    // Reservations the new tori cut into are void (possible only once T dropped them).
    for (const auto& terms : outcome.sinkTerminals)
      for (int32_t k : terms)
        for (int32_t f : reserved_[k])
          if (regionOf_[f] == -1) {
            dropReservation(k);
            break;
          }
    for (size_t c = 0; c < outcome.sinkParts.size(); ++c) {
      Region next;
      next.id = nextRegionId_++;
      next.faces = std::move(outcome.sinkParts[c]);
      next.terminals = std::move(outcome.sinkTerminals[c]);
      for (int32_t f : next.faces) regionOf_[f] = next.id;
      for (int32_t k : next.terminals) terminalRegion_[k] = next.id;
      work.push_back(std::move(next));
    }
  }
  return Status::success();
}

Status Splitter::splitRegion(const Region& region, SplitOutcome& outcome) {
  // Retry order of §6.5: margins m, 2m, unbounded; every source terminal per margin.
  const int margins[3] = {in_.windowMargin, 2 * in_.windowMargin, kUnboundedMargin};
  std::string lastWhy;
  bool first = true;
  regionFlowStart_ = out_.stats.maxFlows;
  for (int margin : margins) {
    int tried = 0;
    for (int32_t i : region.terminals) {
      // A region that fails for several sources almost always fails for all of
      // them (the mesh is too coarse); the cap keeps the failure cheap so the
      // caller can refine.
      if (tried++ == in_.maxSourcesPerMargin || out_.stats.maxFlows - regionFlowStart_ >= in_.maxFlowsPerRegion) break;
      if (!first) ++out_.stats.retries;
      first = false;
      std::string why;
      if (trySplit(region, i, margin, false, outcome, why)) {
        return Status::success();
      }
      lastWhy = "terminal " + std::to_string(i) + " (window margin " +
                (margin < 0 ? std::string("unbounded") : std::to_string(margin)) + "): " + why;
    }
  }
  if (in_.seedCutFallback)
    for (int32_t i : region.terminals) {
      std::string why;
      if (trySplit(region, i, kUnboundedMargin, true, outcome, why)) {
        ++out_.stats.seedCuts;
        return Status::success();
      }
      lastWhy = "terminal " + std::to_string(i) + " (seed cut): " + why;
    }
  if (in_.seedFillFallback) {
    std::string why;
    if (fillFromSeeds(region, outcome, why)) {
      out_.stats.seedFills += static_cast<int>(region.terminals.size());
      return Status::success();
    }
    lastWhy += "; seed fill: " + why;
  }
  return fail(Code::SplitFailed, "no valid split of the region with terminals {" + [&] {
    std::string s;
    for (size_t k = 0; k < region.terminals.size(); ++k) s += (k ? "," : "") + std::to_string(region.terminals[k]);
    return s;
  }() + "} after all retries; last attempt, " + lastWhy);
}

void Splitter::starOfVertices(const std::vector<int32_t>& vertices, int32_t regionId, std::vector<int32_t>& faces) {
  faces.clear();
  for (int32_t v : vertices)
    forEachOutgoing(he_, v, [&](int32_t h) {
      if (regionOf_[faceOf(h)] == regionId) faces.push_back(faceOf(h));
    });
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
}

void Splitter::computeSides(int32_t i) {
  // The two sides of t_i's band: faces across each boundary loop of star(t_i).
  const std::vector<int32_t>& star = starFaces_[i];
  for (int32_t f : star) isS_[f] = 1;
  std::vector<uint8_t> visited(star.size() * 3, 0);
  auto position = [&](int32_t h) {
    return static_cast<size_t>(std::lower_bound(star.begin(), star.end(), faceOf(h)) - star.begin()) * 3 + h % 3;
  };
  auto isBoundary = [&](int32_t h) { return he_.twin[h] < 0 || !isS_[faceOf(he_.twin[h])]; };
  sides_[i].clear();
  for (int32_t f : star)
    for (int k = 0; k < 3; ++k) {
      const int32_t h0 = 3 * f + k;
      if (!isBoundary(h0) || visited[position(h0)]) continue;
      std::vector<int32_t> across;
      int32_t h = h0;
      do {
        visited[position(h)] = 1;
        if (he_.twin[h] >= 0) across.push_back(faceOf(he_.twin[h]));
        int32_t n = nextHalfedge(h);
        while (!isBoundary(n)) n = nextHalfedge(he_.twin[n]);
        h = n;
      } while (h != h0);
      std::sort(across.begin(), across.end());
      across.erase(std::unique(across.begin(), across.end()), across.end());
      if (!across.empty()) sides_[i].push_back(std::move(across));
    }
  for (int32_t f : star) isS_[f] = 0;
}

template <class Allowed>
bool Splitter::shortestStrip(int32_t i, Allowed&& allowed, std::vector<int32_t>& strip, double* length) {
  strip.clear();
  const auto& sides = sides_[i];
  if (sides.size() < 2) return false;
  std::vector<int32_t> targets;
  for (size_t k = 1; k < sides.size(); ++k) targets.insert(targets.end(), sides[k].begin(), sides[k].end());
  // Crossing into another terminal's cell costs up to (1 + kNearOtherBand) times
  // more near that terminal's band: handles keep to the middle of the channels
  // between bands and leave the bands' own exits free for their handles.
  auto cost = [&](int32_t h) {
    const int32_t g = faceOf(he_.twin[h]);
    return in_.capacity[he_.edge[h]] * (voronoi_[g] != i ? nearOtherBand_[g] : 1.0);
  };
  return pathSearch_.shortestPath(sides[0], targets, allowed, cost, strip, length);
}

bool Splitter::seedHasGenusOne(int32_t i, const std::vector<int32_t>& strip) {
  std::vector<int32_t> seed = starFaces_[i];
  seed.insert(seed.end(), strip.begin(), strip.end());
  const FaceSetComponents comps = analyzeSeed(seed);
  return comps.components.size() == 1 && comps.components[0].genus() == 1;
}

FaceSetComponents Splitter::analyzeSeed(const std::vector<int32_t>& seed) {
  for (int32_t f : seed) inStrip_[f] = 1;
  FaceSetComponents comps = analyzer_->analyze(seed, [&](int32_t f) { return inStrip_[f] == 1; });
  for (int32_t f : seed) inStrip_[f] = 0;
  return comps;
}

void Splitter::reserveHandles() {
  // A handle (strip) per terminal, chosen up front and pairwise apart: faces
  // whose vertices belong to another terminal's star or strip are off limits.
  // Each later min-cut then has every other terminal's whole one-holed-torus
  // seed on the sink side, so every sink component has genus >= #terminals and
  // genus bookkeeping forces acceptance at the first round: an early torus can
  // no longer take a handle that a later terminal needs (spec §6.5 "stealing").
  // Longest handles are routed first: they have the fewest alternatives.
  // When one at a time leaves terminals without a handle (the first handles
  // wall in later ones: hole fields), all are routed at once by negotiated
  // congestion (strip_routing.h), kept if that places more. Terminals still
  // without a handle are routed again allowing contact with other handles (not
  // with other stars); the rest get a strip at split time.
  const int32_t g = static_cast<int32_t>(in_.terminals.size());
  // access[f]: -1 any terminal's handle may use face f, k >= 0 only k's, -2 none.
  // Kept per face (updated around each new handle) so the searches test one value.
  auto accessOf = [&](int32_t f, const std::vector<int32_t>& owner) {
    if (faceSeed_[f] >= 0) return -2;
    int32_t a = -1;
    for (int c = 0; c < 3; ++c) {
      const int32_t o = owner[mesh_.corner(f, c)];
      if (o == -1) continue;
      if (o == -2 || (a >= 0 && a != o)) return -2;
      a = o;
    }
    return a;
  };
  const std::vector<int32_t> starOwner = seedOwner_;
  std::vector<int32_t> access(numFaces_), accessStars(numFaces_);
  for (int32_t f = 0; f < numFaces_; ++f) access[f] = accessStars[f] = accessOf(f, starOwner);

  std::vector<std::pair<double, int32_t>> order;
  // Shortest handle with only the stars as obstacles (kept apart from them if
  // possible, else just outside them): its length orders the routing.
  std::vector<std::vector<int32_t>> freeStrip(g);
  for (int32_t i = 0; i < g; ++i) {
    double length = 0.0;
    if (shortestStrip(i, [&](int32_t f) { return access[f] == -1 || access[f] == i; }, freeStrip[i], &length) ||
        shortestStrip(i, [&](int32_t f) { return faceSeed_[f] < 0; }, freeStrip[i], &length))
      order.emplace_back(-length, i);
  }
  std::sort(order.begin(), order.end());
  auto reserve = [&](int32_t i, const std::vector<int32_t>& strip) {
    reserved_[i] = strip;
    if (in_.trace) {
      std::string line = "handle " + std::to_string(i) + ":";
      for (int32_t f : strip) line += " " + std::to_string(f);
      out_.trace.push_back(line);
    }
    for (int32_t f : strip) {
      faceSeed_[f] = i;
      for (int c = 0; c < 3; ++c) {
        int32_t& o = seedOwner_[mesh_.corner(f, c)];
        o = (o == -1 || o == i) ? i : -2;
      }
    }
    for (int32_t f : strip)
      for (int c = 0; c < 3; ++c)
        forEachOutgoing(he_, mesh_.corner(f, c), [&](int32_t h) { access[faceOf(h)] = accessOf(faceOf(h), seedOwner_); });
  };
  const std::vector<int32_t> starSeed = faceSeed_;
  std::vector<int32_t> strip;
  // Levels: apart from every other seed; touching other handles; touching anything
  // (only face-disjoint: seeds may then share an edge, which the cut separates).
  for (int level = 0; level < 3; ++level) {
    const std::vector<int32_t>& acc = level == 0 ? access : accessStars;
    auto allowed = [&](int32_t f) {
      return faceSeed_[f] < 0 && (level == 2 || acc[f] == -1 || acc[f] == i_);
    };
    int32_t routed = 0;
    for (const auto& [negLength, i] : order) {
      if (!reserved_[i].empty()) {
        ++routed;
        continue;
      }
      i_ = i;
      // More obstacles never shorten a path: if the free shortest handle is
      // still unobstructed it is the answer, and the search is skipped.
      bool reuse = true;
      for (int32_t f : freeStrip[i]) reuse = reuse && allowed(f);
      if (reuse) {
        strip = freeStrip[i];
      } else if (!shortestStrip(i, allowed, strip, nullptr)) {
        if (in_.trace)
          out_.trace.push_back("no handle for terminal " + std::to_string(i) + ": blocked" +
                               (level == 1 ? " even touching other handles" : level == 2 ? " even touching other seeds" : ""));
        continue;
      }
      if (!seedHasGenusOne(i, strip)) {
        if (in_.trace) out_.trace.push_back("no handle for terminal " + std::to_string(i) + ": seed genus is not 1");
        continue;
      }
      reserve(i, strip);
      ++routed;
    }
    if (level > 0 || routed == static_cast<int32_t>(order.size())) continue;
    // One after the other, the first handles walled in later ones: route all of
    // them at once (negotiated congestion) and keep that if it places more.
    std::vector<StripNet> nets(g);
    std::vector<int32_t> netOrder;
    for (const auto& [negLength, i] : order) {
      nets[i].from = sides_[i][0];
      for (size_t k = 1; k < sides_[i].size(); ++k)
        nets[i].to.insert(nets[i].to.end(), sides_[i][k].begin(), sides_[i][k].end());
      netOrder.push_back(i);
    }
    auto cost = [&](int32_t k, int32_t h) {
      const int32_t f = faceOf(he_.twin[h]);
      return in_.capacity[he_.edge[h]] * (voronoi_[f] != k ? nearOtherBand_[f] : 1.0);
    };
    std::vector<int32_t> placed;
    StripRouting joint;
    // Apart from the other strips and stars first; if that leaves some out,
    // strips that only keep off each other's faces (as level 2 below allows).
    for (const StripsApart apart : {StripsApart::ByVertex, StripsApart::ByFace}) {
      StripRouting r = routeStripsApart(
          mesh_, he_, nets, netOrder,
          [&](int32_t k, int32_t f) {
            return starSeed[f] < 0 &&
                   (apart == StripsApart::ByFace || accessStars[f] == -1 || accessStars[f] == k);
          },
          cost, 30, apart);
      std::vector<int32_t> ok;
      for (int32_t i : netOrder)
        if (!r.strips[i].empty() && seedHasGenusOne(i, r.strips[i])) ok.push_back(i);
      if (in_.trace)
        out_.trace.push_back(std::string("joint handle routing (") +
                             (apart == StripsApart::ByVertex ? "apart" : "face-disjoint") + "): " +
                             std::to_string(ok.size()) + " of " + std::to_string(netOrder.size()) + " after " +
                             std::to_string(r.rounds) + " rounds, " + std::to_string(r.contested) +
                             " still shared (one at a time: " + std::to_string(routed) + ")");
      if (ok.size() > placed.size()) {
        placed = std::move(ok);
        joint = std::move(r);
      }
      if (placed.size() == netOrder.size()) break;
    }
    if (static_cast<int32_t>(placed.size()) <= routed) continue;
    faceSeed_ = starSeed;
    seedOwner_ = starOwner;
    for (int32_t i = 0; i < g; ++i) reserved_[i].clear();
    for (int32_t f = 0; f < numFaces_; ++f) access[f] = accessStars[f];
    for (int32_t i : placed) reserve(i, joint.strips[i]);
    out_.stats.jointHandles = static_cast<int>(placed.size());
  }
}

bool Splitter::findStrip(const Region& region, int32_t i, bool insideCell, bool touchT, const std::vector<int32_t>& owner,
                         std::vector<int32_t>& strip) {
  // At split time (no reserved handle): faces of the region outside S and T that
  // touch no vertex of another terminal's seed in this region nor of an earlier
  // cut (unless touchT: a strip touching the region's border splits the seed's
  // contact with the rest into arcs, and the seed alone is then no valid cut);
  // `owner` is seedOwner_ (stars and reserved handles) or starOwner_ (stars only).
  const int32_t rid = region.id;
  auto allowed = [&](int32_t f) {
    if (regionOf_[f] != rid || isS_[f] || isT_[f]) return false;
    if (insideCell && voronoi_[f] != i) return false;
    if (touchT) return true;
    for (int c = 0; c < 3; ++c) {
      const int32_t v = mesh_.corner(f, c);
      const int32_t o = owner[v];
      if (onOldCut_[v] || o == -2 || (o >= 0 && o != i && terminalRegion_[o] == rid)) return false;
    }
    return true;
  };
  return shortestStrip(i, allowed, strip, nullptr);
}

bool Splitter::independent(const std::vector<int32_t>& faces, const std::vector<int32_t>& terminals, int32_t parts,
                           std::vector<int32_t>& broken) {
  // The invariant each region keeps (spec §6.4, made exact): in a region of
  // genus k holding k terminals, the two sides of every band stay joined once
  // all the stars are removed. Then the terminals are independent and each
  // still has a handle (a strip between the sides of its band) inside the
  // region, so the region can be split again. Genus bookkeeping alone misses a
  // cut whose P_s took the only handle of a terminal left in P_t (that band
  // then bounds together with the cut).
  // `faces` are the `parts` components of P_t that hold `terminals`; true when
  // every band's sides meet and there is one side-carrying piece per part.
  // `broken` gets the terminals whose sides fall apart. Pockets that touch no
  // band side (faces enclosed by stars) do not count.
  broken.clear();
  std::vector<int32_t> rest;
  rest.reserve(faces.size());
  for (int32_t f : faces) inCheck_[f] = 1;
  for (int32_t k : terminals)
    for (int32_t f : starFaces_[k]) inCheck_[f] = 0;
  for (int32_t f : faces)
    if (inCheck_[f]) rest.push_back(f);
  analyzer_->analyze(rest, [&](int32_t f) { return inCheck_[f] != 0; });
  const std::vector<int32_t>& compOf = analyzer_->componentOf();
  std::vector<int32_t> pieces;
  for (int32_t k : terminals) {
    int32_t first = -1;
    bool ok = !sides_[k].empty();
    for (const std::vector<int32_t>& side : sides_[k]) {
      int32_t c = -1;
      for (int32_t f : side)
        if (inCheck_[f]) {
          c = compOf[f];
          break;
        }
      if (c < 0 || (first >= 0 && c != first)) ok = false;
      if (first < 0) first = c;
      if (c >= 0) pieces.push_back(c);
    }
    if (!ok) broken.push_back(k);
  }
  for (int32_t f : faces) inCheck_[f] = 0;
  std::sort(pieces.begin(), pieces.end());
  pieces.erase(std::unique(pieces.begin(), pieces.end()), pieces.end());
  return broken.empty() && static_cast<int32_t>(pieces.size()) == parts;
}

void Splitter::dropReservation(int32_t k) {
  // A torus cut off earlier took part of k's reserved handle: k gets a strip at
  // split time instead. Owners of the handle's vertices are recomputed from
  // the seeds still standing.
  std::vector<int32_t> handle = std::move(reserved_[k]);
  reserved_[k].clear();
  for (int32_t f : handle)
    if (faceSeed_[f] == k) faceSeed_[f] = -1;
  for (int32_t f : handle)
    for (int c = 0; c < 3; ++c) {
      const int32_t v = mesh_.corner(f, c);
      int32_t o = -1;
      forEachOutgoing(he_, v, [&](int32_t h) {
        const int32_t s = faceSeed_[faceOf(h)];
        if (s >= 0) o = (o == -1 || o == s) ? s : -2;
      });
      seedOwner_[v] = o;
    }
}

bool Splitter::cleanFace(int32_t f, int32_t k, int32_t rid) const {
  // Face f may carry a clean handle of terminal k in what stays of region rid
  // (faces of rid outside P_s, marked by inPs_): every corner is an interior
  // vertex of that rest (vClean_, set by lostCleanHandles) and touches no other star.
  if (regionOf_[f] != rid || inPs_[f] || starOf_[f] >= 0) return false;
  for (int c = 0; c < 3; ++c) {
    const int32_t v = mesh_.corner(f, c);
    if (!vClean_[v] || (starOwner_[v] != -1 && starOwner_[v] != k)) return false;
  }
  return true;
}

void Splitter::lostCleanHandles(const std::vector<int32_t>& terminals, int32_t rid, std::vector<int32_t>& lost) {
  // The seed cut's strip: apart from the other stars and from the region's
  // border. Then the seed (band + strip) alone is a valid torus to cut off: the
  // rest is the region minus an arc between two of its holes, so it stays
  // connected and keeps every other band's sides joined. Strips are cached per
  // terminal and re-routed only when a cut broke them.
  lost.clear();
  const int32_t nv = static_cast<int32_t>(mesh_.numVertices());
  vClean_.assign(nv, 1);
  for (int32_t v = 0; v < nv; ++v)
    if (he_.vertexHalfedge[v] < 0 || he_.twin[he_.vertexHalfedge[v]] < 0) vClean_[v] = 0;
  for (int32_t f = 0; f < numFaces_; ++f)
    if (regionOf_[f] != rid || inPs_[f])
      for (int c = 0; c < 3; ++c) vClean_[mesh_.corner(f, c)] = 0;
  for (int32_t k : terminals) {
    bool valid = !clean_[k].empty();
    for (int32_t f : clean_[k]) valid = valid && cleanFace(f, k, rid);
    if (valid) continue;
    if (!shortestStrip(k, [&](int32_t f) { return cleanFace(f, k, rid); }, clean_[k], nullptr)) lost.push_back(k);
  }
}

void Splitter::buildWindow(const Region& region, int32_t i, int margin, const std::vector<int32_t>& sFaces) {
  for (int32_t f : windowFaces_) windowLevel_[f] = -1;
  windowFaces_.clear();
  const int32_t rid = region.id;
  if (margin == kUnboundedMargin) {
    windowFaces_ = region.faces;
    for (int32_t f : windowFaces_) windowLevel_[f] = 0;
    return;
  }
  auto seed = [&](int32_t f) {
    if (regionOf_[f] == rid && windowLevel_[f] < 0) {
      windowLevel_[f] = 0;
      windowFaces_.push_back(f);
    }
  };
  for (int32_t f : cellFaces_[i]) seed(f);
  for (int32_t f : sFaces) seed(f);
  // Grow by `margin` face rings; ring margin+1 (just outside) becomes sink.
  for (size_t q = 0; q < windowFaces_.size(); ++q) {
    const int32_t f = windowFaces_[q];
    const int32_t level = windowLevel_[f];
    if (level > margin) continue;
    for (int k = 0; k < 3; ++k) {
      const int32_t t = he_.twin[3 * f + k];
      if (t < 0) continue;
      const int32_t g = faceOf(t);
      if (regionOf_[g] == rid && windowLevel_[g] < 0) {
        windowLevel_[g] = level + 1;
        windowFaces_.push_back(g);
      }
    }
  }
}

void Splitter::solveWindow(const Region& region, int32_t i, int margin, const std::vector<int32_t>& sFaces,
                           MinCutResult& cut) {
  buildWindow(region, i, margin, sFaces);
  role_.assign(windowFaces_.size(), FlowRole::Free);
  for (size_t k = 0; k < windowFaces_.size(); ++k) {
    const int32_t f = windowFaces_[k];
    if (isS_[f]) role_[k] = FlowRole::Source;
    else if (isT_[f] || (margin != kUnboundedMargin && windowLevel_[f] > margin)) role_[k] = FlowRole::Sink;
  }
  const int64_t penalty = std::llround(in_.disjointPenalty);
  minCut_.solve(
      windowFaces_, role_,
      [&](int32_t e) -> int64_t {
        const int64_t c = quantCap_[e];
        if (c < 0 || !in_.disjoint) return c;
        const bool touchesOldCut = onOldCut_[edgeTail(mesh_, he_, e)] || onOldCut_[edgeHead(mesh_, he_, e)];
        return touchesOldCut ? c * penalty : c;
      },
      cut);
  ++out_.stats.maxFlows;
  out_.stats.flowNodes += static_cast<long long>(windowFaces_.size());
}

bool Splitter::trySplitBatch(const Region& region, SplitOutcome& outcome) {
  // Several terminals at once (§9.3 S4, sequentially): terminals whose windows
  // (with their sink rings) are pairwise disjoint get independent min-cuts, so
  // their P_s are disjoint and never adjacent; the rest of the region is then
  // analysed once for all of them. The acceptance test is the same as for a
  // single cut, applied jointly; if it fails the caller splits one at a time.
  const int32_t rid = region.id;
  const int32_t genusR = static_cast<int32_t>(region.terminals.size());
  std::vector<int32_t> tFaces;
  for (int32_t k : region.terminals) {
    tFaces.insert(tFaces.end(), starFaces_[k].begin(), starFaces_[k].end());
    tFaces.insert(tFaces.end(), reserved_[k].begin(), reserved_[k].end());
  }
  for (int32_t f : tFaces) isT_[f] = 1;
  std::vector<int32_t> claimed, allPs;  // faces of accepted windows; P_s faces of all picked terminals
  std::vector<int32_t> picked;
  std::vector<std::vector<int32_t>> pickedPs;
  MinCutResult cut;
  for (int32_t i : region.terminals) {
    if (reserved_[i].empty()) continue;
    std::vector<int32_t> sFaces = starFaces_[i];
    sFaces.insert(sFaces.end(), reserved_[i].begin(), reserved_[i].end());
    buildWindow(region, i, in_.windowMargin, sFaces);
    bool overlaps = false;
    for (int32_t f : windowFaces_) overlaps = overlaps || batchClaim_[f];
    if (overlaps) continue;
    for (int32_t f : sFaces) {
      isT_[f] = 0;
      isS_[f] = 1;
    }
    solveWindow(region, i, in_.windowMargin, sFaces, cut);
    for (int32_t f : sFaces) {
      isS_[f] = 0;
      isT_[f] = 1;
    }
    if (!cut.finite) continue;
    std::vector<int32_t> ps = cut.sourceSide;
    std::sort(ps.begin(), ps.end());
    for (int32_t f : ps) inPs_[f] = 1;
    const FaceSetComponents comps = analyzer_->analyze(ps, [&](int32_t f) { return inPs_[f] != 0; });
    for (int32_t f : ps) inPs_[f] = 0;
    if (comps.components.size() != 1 || comps.components[0].genus() != 1) continue;
    for (int32_t f : windowFaces_) {
      batchClaim_[f] = 1;
      claimed.push_back(f);
    }
    picked.push_back(i);
    allPs.insert(allPs.end(), ps.begin(), ps.end());
    pickedPs.push_back(std::move(ps));
  }
  for (int32_t f : tFaces) isT_[f] = 0;
  for (int32_t f : claimed) batchClaim_[f] = 0;
  if (picked.size() < 2) return false;  // the single-cut path with its growth rounds does the rest

  for (int32_t f : allPs) inPs_[f] = 1;
  std::vector<int32_t> ptFaces;
  for (int32_t f : region.faces)
    if (!inPs_[f]) ptFaces.push_back(f);
  const FaceSetComponents tComps =
      analyzer_->analyze(ptFaces, [&](int32_t f) { return regionOf_[f] == rid && !inPs_[f]; });
  const std::vector<int32_t>& tCompOf = analyzer_->componentOf();
  const int32_t numT = static_cast<int32_t>(tComps.components.size());
  std::vector<int32_t> terminalsIn(numT, 0);
  for (int32_t k : region.terminals)
    if (!inPs_[starFaces_[k][0]]) ++terminalsIn[tCompOf[starFaces_[k][0]]];
  std::vector<int32_t> ptComp(ptFaces.size());
  for (size_t k = 0; k < ptFaces.size(); ++k) ptComp[k] = tCompOf[ptFaces[k]];
  std::vector<int32_t> tCompOfTerminal(in_.terminals.size(), -1);
  for (int32_t k : region.terminals)
    if (!inPs_[starFaces_[k][0]]) tCompOfTerminal[k] = tCompOf[starFaces_[k][0]];
  // Dead ends (sink components without a terminal, pockets between nearby
  // tori) join the adjacent torus with the smallest terminal index.
  std::vector<int32_t> deadEndOwner(numT, -1);
  for (int32_t f : allPs) psOwner_[f] = -1;
  for (size_t k = 0; k < pickedPs.size(); ++k)
    for (int32_t f : pickedPs[k]) psOwner_[f] = static_cast<int32_t>(k);
  for (int32_t f : ptFaces) {
    const int32_t c = tCompOf[f];
    if (terminalsIn[c] != 0) continue;
    for (int j = 0; j < 3; ++j) {
      const int32_t t = he_.twin[3 * f + j];
      if (t < 0 || !inPs_[faceOf(t)]) continue;
      const int32_t owner = psOwner_[faceOf(t)];
      if (deadEndOwner[c] < 0 || picked[owner] < picked[deadEndOwner[c]]) deadEndOwner[c] = owner;
    }
  }
  int32_t genusSum = static_cast<int32_t>(picked.size());
  bool ok = true;
  for (int32_t c = 0; c < numT; ++c) {
    genusSum += tComps.components[c].genus();
    if (terminalsIn[c] == 0) ok = ok && deadEndOwner[c] >= 0 && tComps.components[c].genus() == 0;
    else ok = ok && tComps.components[c].genus() == terminalsIn[c];
  }
  ok = ok && genusSum == genusR;
  std::vector<std::vector<int32_t>> mergedPs;
  if (ok) {
    std::vector<uint8_t> grew(picked.size(), 0);
    for (int32_t f : ptFaces)
      if (terminalsIn[tCompOf[f]] == 0) {
        const int32_t owner = deadEndOwner[tCompOf[f]];
        pickedPs[owner].push_back(f);
        grew[owner] = 1;
      }
    // Re-check each torus that took a dead end (it must still be one genus-1 piece).
    for (size_t k = 0; k < picked.size() && ok; ++k) {
      if (!grew[k]) continue;
      std::sort(pickedPs[k].begin(), pickedPs[k].end());
      for (int32_t f : pickedPs[k]) inStrip_[f] = 1;
      const FaceSetComponents comps = analyzer_->analyze(pickedPs[k], [&](int32_t f) { return inStrip_[f] == 1; });
      for (int32_t f : pickedPs[k]) inStrip_[f] = 0;
      ok = comps.components.size() == 1 && comps.components[0].genus() == 1;
    }
  }
  int32_t brokenCount = 0;
  if (ok && checkIndependence_) {
    // The region invariant for what stays (see independent()).
    std::vector<int32_t> keptFaces, keptTerminals, broken;
    int32_t keptParts = 0;
    for (int32_t c = 0; c < numT; ++c) keptParts += terminalsIn[c] > 0;
    for (size_t k = 0; k < ptFaces.size(); ++k)
      if (terminalsIn[ptComp[k]] > 0) keptFaces.push_back(ptFaces[k]);
    for (int32_t k : region.terminals)
      if (tCompOfTerminal[k] >= 0) keptTerminals.push_back(k);
    ok = independent(keptFaces, keptTerminals, keptParts, broken);
    brokenCount = static_cast<int32_t>(broken.size());
  }
  if (in_.trace)
    out_.trace.push_back("region " + std::to_string(rid) + " (" + std::to_string(region.faces.size()) +
                         " faces, genus " + std::to_string(genusR) + "): batch of " + std::to_string(picked.size()) +
                         " cuts, " + std::to_string(numT) + " sink components" + (ok ? "; accepted" : "; rejected") +
                         [&] {
                           std::string d;
                           for (int32_t c = 0; c < numT; ++c)
                             d += " [" + std::to_string(tComps.components[c].faces) + "f g" +
                                  std::to_string(tComps.components[c].genus()) + " t" + std::to_string(terminalsIn[c]) + "]";
                           return d;
                         }() + (brokenCount ? " (" + std::to_string(brokenCount) + " terminals left without a handle)" : ""));
  if (!ok) {
    for (int32_t f : allPs) inPs_[f] = 0;
    return false;
  }
  outcome = SplitOutcome{};
  outcome.sources = picked;
  outcome.sourceFaces = std::move(pickedPs);
  // Sink components with terminals become regions (renumbered densely).
  std::vector<int32_t> partOf(numT, -1);
  int32_t numParts = 0;
  for (int32_t c = 0; c < numT; ++c)
    if (terminalsIn[c] > 0) partOf[c] = numParts++;
  outcome.sinkParts.assign(numParts, {});
  outcome.sinkTerminals.assign(numParts, {});
  for (size_t k = 0; k < ptFaces.size(); ++k)
    if (partOf[ptComp[k]] >= 0) outcome.sinkParts[partOf[ptComp[k]]].push_back(ptFaces[k]);
  for (int32_t k : region.terminals)
    if (!inPs_[starFaces_[k][0]]) outcome.sinkTerminals[partOf[tCompOfTerminal[k]]].push_back(k);
  // Cut edges of torus k: to the sink side, or to a later torus of the batch
  // (possible through a shared dead end), so every cut edge is listed once.
  for (size_t k = 0; k < outcome.sourceFaces.size(); ++k)
    for (int32_t f : outcome.sourceFaces[k]) {
      inPs_[f] = 1;
      psOwner_[f] = static_cast<int32_t>(k);
    }
  for (size_t k = 0; k < outcome.sourceFaces.size(); ++k) {
    std::vector<int32_t> cutEdges;
    for (int32_t f : outcome.sourceFaces[k])
      for (int j = 0; j < 3; ++j) {
        const int32_t t = he_.twin[3 * f + j];
        if (t < 0 || regionOf_[faceOf(t)] != rid) continue;
        if (!inPs_[faceOf(t)] || psOwner_[faceOf(t)] > static_cast<int32_t>(k)) cutEdges.push_back(he_.edge[3 * f + j]);
      }
    std::sort(cutEdges.begin(), cutEdges.end());
    outcome.cutEdges.push_back(std::move(cutEdges));
  }
  for (const auto& ps : outcome.sourceFaces)
    for (int32_t f : ps) inPs_[f] = 0;
  return true;
}

bool Splitter::trySplit(const Region& region, int32_t i, int margin, bool seedCut, SplitOutcome& outcome,
                        std::string& why) {
  const int32_t rid = region.id;
  const int32_t genusR = static_cast<int32_t>(region.terminals.size());
  // S = star(t_i) (+ its handle), T = the other terminals' stars (+ their handles).
  std::vector<int32_t> sFaces = starFaces_[i], tFaces;
  sFaces.insert(sFaces.end(), reserved_[i].begin(), reserved_[i].end());
  for (int32_t f : sFaces) isS_[f] = 1;
  for (int32_t k : region.terminals)
    if (k != i) {
      for (int32_t f : starFaces_[k]) tFaces.push_back(f);
      for (int32_t f : reserved_[k]) tFaces.push_back(f);
    }
  for (int32_t f : tFaces) isT_[f] = 1;
  std::vector<int32_t> psFaces;
  auto cleanup = [&] {
    for (int32_t f : sFaces) isS_[f] = 0;
    for (int32_t f : tFaces) isT_[f] = 0;
    for (int32_t f : psFaces) inPs_[f] = 0;
  };

  FaceSetAnalyzer& analyzer = *analyzer_;
  // 1. Strip seed: a shortest dual path joining the two sides of t_i's band,
  //    first inside t_i's Voronoi cell, then anywhere in the region.
  std::string stripNote = reserved_[i].empty() ? "none" : std::to_string(reserved_[i].size()) + " faces reserved";
  // Strip search order: inside the cell, anywhere apart from T, anywhere outside T.
  const std::pair<bool, bool> searches[3] = {{true, false}, {false, false}, {false, true}};
  auto searchStrip = [&](const std::vector<int32_t>& owner, const char* note) {
    for (const auto& [insideCell, touchT] : searches) {
      std::vector<int32_t> strip;
      if (!findStrip(region, i, insideCell, touchT, owner, strip)) continue;
      if (seedHasGenusOne(i, strip)) {
        for (int32_t f : strip) isS_[f] = 1;
        sFaces.insert(sFaces.end(), strip.begin(), strip.end());
        stripNote = std::to_string(strip.size()) +
                    (insideCell ? " faces in cell" : touchT ? " faces touching T" : " faces anywhere") + note;
        return true;
      }
    }
    return false;
  };
  // T = the other terminals' stars alone (their reserved handles dropped).
  auto tStarsOnly = [&] {
    for (int32_t f : tFaces) isT_[f] = 0;
    tFaces.clear();
    for (int32_t k : region.terminals)
      if (k != i) tFaces.insert(tFaces.end(), starFaces_[k].begin(), starFaces_[k].end());
    for (int32_t f : tFaces) isT_[f] = 1;
  };
  if (seedCut) {
    // A seed cut takes the clean strip (apart from the border), not the reservation.
    for (int32_t f : reserved_[i]) isS_[f] = 0;
    sFaces = starFaces_[i];
    for (int32_t f : sFaces) isS_[f] = 1;
    std::vector<int32_t> lost;
    lostCleanHandles({i}, rid, lost);
    if (lost.empty()) {
      for (int32_t f : clean_[i]) isS_[f] = 1;
      sFaces.insert(sFaces.end(), clean_[i].begin(), clean_[i].end());
      stripNote = std::to_string(clean_[i].size()) + " faces, apart from the border";
    } else {
      // No clean strip: one that touches the border may still leave a valid
      // rest; the acceptance test below decides.
      tStarsOnly();
      stripNote = "none";
      std::vector<int32_t> strip;
      for (int pass = 0; pass < 2 && stripNote == "none"; ++pass)
        if (findStrip(region, i, false, pass == 1, starOwner_, strip) && seedHasGenusOne(i, strip)) {
          for (int32_t f : strip) isS_[f] = 1;
          sFaces.insert(sFaces.end(), strip.begin(), strip.end());
          stripNote = std::to_string(strip.size()) + (pass == 0 ? " faces apart from T" : " faces touching T");
        }
      if (stripNote == "none") {
        why = "no strip for the seed";
        cleanup();
        return false;
      }
    }
  }
  if (reserved_[i].empty() && !seedCut && !searchStrip(seedOwner_, "")) {
    // The other terminals' reserved handles wall t_i's band in. By the region
    // invariant a strip exists once only their stars are obstacles: T drops the
    // handles (a torus that then takes part of one voids that reservation, and
    // the independence test below keeps every remaining terminal splittable).
    tStarsOnly();
    searchStrip(starOwner_, " (other handles ignored)");
  }
  auto trace = [&](const std::string& line) {
    if (in_.trace) out_.trace.push_back(line);
  };
  trace("region " + std::to_string(rid) + " (" + std::to_string(region.faces.size()) + " faces, genus " +
        std::to_string(genusR) + "), terminal " + std::to_string(i) +
        (seedCut ? std::string(", seed cut") : ", margin " + std::to_string(margin)) + ": strip " + stripNote);
  MinCutResult cut;
  std::vector<int32_t> ptFaces, grow, vertices;
  for (int round = 0; round < in_.maxRounds; ++round) {
    if (!seedCut && out_.stats.maxFlows - regionFlowStart_ >= in_.maxFlowsPerRegion) {
      why = "max-flow budget of the region (" + std::to_string(in_.maxFlowsPerRegion) + ") used up";
      cleanup();
      return false;
    }
    // 2. Max-flow on the window; its outer ring is sink. A seed cut takes S itself.
    if (seedCut) {
      cut.finite = true;
      cut.sourceSide = sFaces;
    } else {
      solveWindow(region, i, margin, sFaces, cut);
    }
    if (!cut.finite) {
      why = "source and sink are joined by uncuttable edges";
      cleanup();
      return false;
    }

    // 3. Read the cut: P_s, the components of P_t = R \ P_s, their genera.
    for (int32_t f : psFaces) inPs_[f] = 0;
    psFaces = cut.sourceSide;
    std::sort(psFaces.begin(), psFaces.end());
    for (int32_t f : psFaces) inPs_[f] = 1;
    const FaceSetComponents sComps = analyzer.analyze(psFaces, [&](int32_t f) { return inPs_[f] != 0; });
    std::vector<int32_t> psComp(psFaces.size());
    for (size_t k = 0; k < psFaces.size(); ++k) psComp[k] = analyzer.componentOf()[psFaces[k]];
    int32_t genusPs = 0;
    for (const PartTopology& c : sComps.components) genusPs += c.genus();

    ptFaces.clear();
    for (int32_t f : region.faces)
      if (!inPs_[f]) ptFaces.push_back(f);
    const FaceSetComponents tComps =
        analyzer.analyze(ptFaces, [&](int32_t f) { return regionOf_[f] == rid && !inPs_[f]; });
    const std::vector<int32_t>& tCompOf = analyzer.componentOf();
    const int32_t numT = static_cast<int32_t>(tComps.components.size());
    std::vector<int32_t> terminalsIn(numT, 0);
    for (int32_t k : region.terminals)
      if (k != i) ++terminalsIn[tCompOf[starFaces_[k][0]]];
    int32_t genusPt = 0;
    bool sinkOk = true;
    for (int32_t c = 0; c < numT; ++c) {
      genusPt += tComps.components[c].genus();
      sinkOk = sinkOk && terminalsIn[c] >= 1 && tComps.components[c].genus() == terminalsIn[c];
    }
    // 4. Acceptance (§6.4).
    const bool accepted = sComps.components.size() == 1 && genusPs == 1 && inPs_[starFaces_[i][0]] && sinkOk &&
                          genusPs + genusPt == genusR;

    // Cut edges (between P_s and P_t inside R) and their pieces (components through shared vertices).
    std::vector<int32_t> cutEdges;
    std::vector<int32_t> cutPs, cutPt, cutFace;  // per cut edge: adjacent side components, its P_s face
    for (size_t k = 0; k < psFaces.size(); ++k) {
      const int32_t f = psFaces[k];
      for (int j = 0; j < 3; ++j) {
        const int32_t t = he_.twin[3 * f + j];
        if (t < 0 || regionOf_[faceOf(t)] != rid || inPs_[faceOf(t)]) continue;
        cutEdges.push_back(he_.edge[3 * f + j]);
        cutPs.push_back(psComp[k]);
        cutFace.push_back(f);
        cutPt.push_back(tCompOf[faceOf(t)]);
      }
    }
    trace("  round " + std::to_string(round) + ": window " + std::to_string(windowFaces_.size()) + ", |P_s| " +
          std::to_string(psFaces.size()) + " in " + std::to_string(sComps.components.size()) + " comps, genus " +
          std::to_string(genusPs) + "; P_t " + std::to_string(numT) + " comps, genus " + std::to_string(genusPt) +
          (accepted ? "; accepted" : ""));
    if (accepted) {
      outcome = SplitOutcome{};
      outcome.sources = {i};
      outcome.sourceFaces = {psFaces};
      outcome.sinkParts.assign(numT, {});
      outcome.sinkTerminals.assign(numT, {});
      for (int32_t f : ptFaces) outcome.sinkParts[tCompOf[f]].push_back(f);
      for (int32_t k : region.terminals)
        if (k != i) outcome.sinkTerminals[tCompOf[starFaces_[k][0]]].push_back(k);
      std::sort(cutEdges.begin(), cutEdges.end());
      outcome.cutEdges = {cutEdges};
      // 4b. Independence (the region invariant) of what stays; this analysis
      //     overwrites tCompOf, which is not read after it.
      std::vector<int32_t> sinkTerms, broken;
      for (int32_t k : region.terminals)
        if (k != i) sinkTerms.push_back(k);
      if (!checkIndependence_ || independent(ptFaces, sinkTerms, numT, broken)) {
        cleanup();
        return true;
      }
      if (seedCut) {
        why = broken.empty() ? std::string("the bands split what stays into more pieces than parts")
                             : "the seed takes the only handle of terminal " + std::to_string(broken[0]);
        cleanup();
        return false;
      }
      // 6'. P_s took the only handle of the broken terminals: give each a strip
      //     outside S to T, so the next cut leaves it in P_t.
      size_t grown = 0;
      // A few per round: each search may cross the whole region, and one strip
      // often restores the others' handles too.
      if (broken.size() > 3) broken.resize(3);
      for (int32_t k : broken) {
        std::vector<int32_t> strip;
        auto allowedFor = [&](int32_t f) { return regionOf_[f] == rid && !isS_[f] && !isT_[f]; };
        if (!findStrip(region, k, false, false, starOwner_, strip) && !shortestStrip(k, allowedFor, strip, nullptr))
          continue;
        for (int32_t f : strip) {
          isT_[f] = 1;
          tFaces.push_back(f);
        }
        ++grown;
      }
      ++out_.stats.growthRounds;
      trace("    P_t keeps " + std::to_string(broken.size()) + " terminal(s) without a (clean) handle; gave T " +
            std::to_string(grown) + " strip(s), T now " + std::to_string(tFaces.size()));
      if (grown == 0) {
        why = broken.empty() ? std::string("the bands split what stays into more pieces than parts")
                             : "the cut takes the only handle of terminal " + std::to_string(broken[0]) +
                                   " and no other is free";
        cleanup();
        return false;
      }
      continue;
    }
    // 5a. Sink components without a terminal are dead ends the window's outer
    //     ring cut off (they cannot occur in an unrestricted min-cut): give them to S.
    bool deadEnds = false;
    for (int32_t c = 0; c < numT; ++c) deadEnds = deadEnds || terminalsIn[c] == 0;
    if (deadEnds) {
      const size_t before = sFaces.size();
      bool tShrank = false;
      for (int32_t f : ptFaces)
        if (terminalsIn[tCompOf[f]] == 0 && !isS_[f]) {
          // Faces T grew over that no longer reach a terminal go to S as well.
          if (isT_[f]) {
            if (starOf_[f] >= 0) continue;
            isT_[f] = 0;
            tShrank = true;
          }
          isS_[f] = 1;
          sFaces.push_back(f);
        }
      if (tShrank) tFaces.erase(std::remove_if(tFaces.begin(), tFaces.end(), [&](int32_t f) { return !isT_[f]; }),
                                tFaces.end());
      ++out_.stats.growthRounds;
      trace("    sink components without a terminal; grew S to " + std::to_string(sFaces.size()));
      if (sFaces.size() == before) {
        // The dead ends are all seed faces (T grown over them earlier): the same cut would come back.
        why = "stalled: a sink component without a terminal holds only seed faces (round " +
              std::to_string(round + 1) + ")";
        cleanup();
        return false;
      }
      continue;
    }

    if (seedCut) {
      why = "the seed itself is no torus with a valid rest (genus(P_s)=" + std::to_string(genusPs) +
            ", genus(P_t)=" + std::to_string(genusPt) + ")";
      cleanup();
      return false;
    }
    // 5b. Non-separating pieces: bridges of the hypergraph (side components, pieces).
    const int32_t numS = static_cast<int32_t>(sComps.components.size());
    std::vector<int32_t> pieceOfCut(cutEdges.size());
    int32_t numPieces = 0;
    {
      // Union-find over the cut edges through shared vertices (sorted vertex-edge pairs).
      std::vector<std::pair<int32_t, int32_t>> ve;
      for (size_t c = 0; c < cutEdges.size(); ++c) {
        ve.emplace_back(edgeTail(mesh_, he_, cutEdges[c]), static_cast<int32_t>(c));
        ve.emplace_back(edgeHead(mesh_, he_, cutEdges[c]), static_cast<int32_t>(c));
      }
      std::sort(ve.begin(), ve.end());
      std::vector<int32_t> parent(cutEdges.size());
      std::iota(parent.begin(), parent.end(), 0);
      auto find = [&](int32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
      };
      for (size_t k = 1; k < ve.size(); ++k)
        if (ve[k].first == ve[k - 1].first) {
          const int32_t a = find(ve[k].second), b = find(ve[k - 1].second);
          if (a != b) parent[std::max(a, b)] = std::min(a, b);
        }
      std::vector<int32_t> pieceId(cutEdges.size(), -1);
      for (size_t c = 0; c < cutEdges.size(); ++c) {
        const int32_t r = find(static_cast<int32_t>(c));
        if (pieceId[r] < 0) pieceId[r] = numPieces++;
        pieceOfCut[c] = pieceId[r];
      }
    }
    std::vector<std::vector<int32_t>> pieceNodes(numPieces);  // side components next to each piece
    for (size_t c = 0; c < cutEdges.size(); ++c) {
      pieceNodes[pieceOfCut[c]].push_back(cutPs[c]);
      pieceNodes[pieceOfCut[c]].push_back(numS + cutPt[c]);
    }
    for (auto& nodes : pieceNodes) {
      std::sort(nodes.begin(), nodes.end());
      nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    }
    std::vector<int32_t> nonSeparating;
    for (int32_t p = 0; p < numPieces; ++p) {
      std::vector<int32_t> parent(numS + numT);
      std::iota(parent.begin(), parent.end(), 0);
      auto find = [&](int32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
      };
      int32_t groups = numS + numT;
      for (int32_t q = 0; q < numPieces; ++q) {
        if (q == p) continue;
        for (size_t k = 1; k < pieceNodes[q].size(); ++k) {
          const int32_t a = find(pieceNodes[q][0]), b = find(pieceNodes[q][k]);
          if (a != b) {
            parent[a] = b;
            --groups;
          }
        }
      }
      if (groups == 1) nonSeparating.push_back(p);
    }
    if (nonSeparating.empty()) {
      why = "genus lost without a non-separating cut piece (genus(P_s)=" + std::to_string(genusPs) +
            ", genus(P_t)=" + std::to_string(genusPt) + ", region genus " + std::to_string(genusR) + ")";
      cleanup();
      return false;
    }

    // 6. Growth (§6.5): genus(P_s) = 0 grows S, otherwise T, by the whole side
    //    components next to each non-separating piece plus the star of its vertices.
    const bool growSource = genusPs == 0;
    std::vector<uint8_t> takeS(numS, 0), takeT(numT, 0);
    vertices.clear();
    for (int32_t p : nonSeparating)
      for (int32_t node : pieceNodes[p]) {
        if (node < numS) takeS[node] = 1;
        else takeT[node - numS] = 1;
      }
    for (size_t c = 0; c < cutEdges.size(); ++c)
      if (std::binary_search(nonSeparating.begin(), nonSeparating.end(), pieceOfCut[c])) {
        vertices.push_back(edgeTail(mesh_, he_, cutEdges[c]));
        vertices.push_back(edgeHead(mesh_, he_, cutEdges[c]));
      }
    if (!growSource) {
      // 6a. P_s has its genus and joins P_t through several loops: a tube of the
      //     sink side runs through P_s. A shortest path inside P_s (outside S)
      //     from one non-separating piece to another is that tube's core; giving
      //     it to T closes the tube on the sink side in one step, where growing
      //     T by the whole side component shrinks P_s only by a ring per round.
      std::vector<int32_t> from, to, path;
      const int32_t p0 = nonSeparating[0];
      for (size_t c = 0; c < cutEdges.size(); ++c) {
        const int32_t p = pieceOfCut[c];
        if (!std::binary_search(nonSeparating.begin(), nonSeparating.end(), p)) continue;
        (p == p0 ? from : to).push_back(cutFace[c]);
      }
      auto inside = [&](int32_t f) { return inPs_[f] && !isS_[f] && !isT_[f]; };
      if (!to.empty() && pathSearch_.shortestPath(from, to, inside, [&](int32_t h) { return in_.capacity[he_.edge[h]]; },
                                                  path, nullptr)) {
        for (int32_t f : path) {
          isT_[f] = 1;
          tFaces.push_back(f);
        }
        ++out_.stats.growthRounds;
        trace("    " + std::to_string(numPieces) + " pieces, " + std::to_string(nonSeparating.size()) +
              " non-separating; gave T a path of " + std::to_string(path.size()) + " faces through P_s");
        continue;
      }
    }
    starOfVertices(vertices, rid, grow);
    if (growSource) {
      for (size_t k = 0; k < psFaces.size(); ++k)
        if (takeS[psComp[k]]) grow.push_back(psFaces[k]);
    } else {
      for (int32_t f : ptFaces)
        if (takeT[tCompOf[f]]) grow.push_back(f);
    }
    bool added = false;
    for (int32_t f : grow) {
      if (isS_[f] || isT_[f]) continue;
      added = true;
      if (growSource) {
        isS_[f] = 1;
        sFaces.push_back(f);
      } else {
        isT_[f] = 1;
        tFaces.push_back(f);
      }
    }
    ++out_.stats.growthRounds;
    trace("    " + std::to_string(numPieces) + " pieces, " + std::to_string(nonSeparating.size()) +
          " non-separating; grew " + (growSource ? "S" : "T") + " to " +
          std::to_string(growSource ? sFaces.size() : tFaces.size()));
    if (!added) {
      why = std::string("stalled: growing ") + (growSource ? "S" : "T") + " added no face (round " +
            std::to_string(round + 1) + ")";
      cleanup();
      return false;
    }
  }
  why = "no acceptable cut after " + std::to_string(in_.maxRounds) + " rounds";
  cleanup();
  return false;
}

bool Splitter::cleanSeed(const std::vector<int32_t>& seed) {
  return isEmbeddedOneHoledTorus(*analyzer_, mesh_, seed, inStrip_);
}

bool Splitter::fillFromSeeds(const Region& region, SplitOutcome& outcome, std::string& why) {
  // The fallback that needs no min-cut (not in the paper; README "Seed fill"): when
  // each of the region's k terminals has a seed (band plus handle strip) that
  // is a one-holed torus, the seeds pairwise face-disjoint, the region minus
  // the seeds is planar (replacing a one-holed torus by a disk lowers the genus
  // by exactly one, k times, from k to 0). So any split of the region into k
  // connected parts holding one seed each gives k parts of genus 1: a planar
  // piece glued to one one-holed torus along its boundary loop. The parts are
  // the seeds' geodesic-Voronoi cells; each is still checked below.
  const int32_t rid = region.id;
  const int32_t k = static_cast<int32_t>(region.terminals.size());
  std::vector<int32_t> label(numFaces_, -1);  // region-local scratch: faces claimed by a seed
  std::vector<std::vector<int32_t>> seeds(k);
  std::vector<int32_t> missing;
  for (int32_t j = 0; j < k; ++j) {
    const int32_t t = region.terminals[j];
    seeds[j] = starFaces_[t];
    const auto& strip = !reserved_[t].empty() ? reserved_[t] : firstReserved_[t];
    seeds[j].insert(seeds[j].end(), strip.begin(), strip.end());
    std::sort(seeds[j].begin(), seeds[j].end());
    seeds[j].erase(std::unique(seeds[j].begin(), seeds[j].end()), seeds[j].end());
    bool ok = !strip.empty() && cleanSeed(seeds[j]);
    for (int32_t f : seeds[j]) ok = ok && regionOf_[f] == rid;
    if (!ok) {
      seeds[j] = starFaces_[t];
      missing.push_back(j);
    }
  }
  auto claim = [&](int32_t j) {
    for (int32_t f : seeds[j]) {
      if (label[f] >= 0 && label[f] != j) return false;
      label[f] = j;
    }
    return true;
  };
  for (int32_t j = 0; j < k; ++j)
    if (!claim(j)) {
      why = "seeds of terminals " + std::to_string(region.terminals[label[seeds[j][0]]]) + " and " +
            std::to_string(region.terminals[j]) + " overlap";
      return false;
    }
  // Terminals without a usable seed get a strip now, face-disjoint from every seed.
  for (int32_t j : missing) {
    const int32_t t = region.terminals[j];
    std::vector<int32_t> strip;
    const bool found = shortestStrip(
        t, [&](int32_t f) { return regionOf_[f] == rid && label[f] < 0; }, strip, nullptr);
    std::vector<int32_t> seed = seeds[j];
    seed.insert(seed.end(), strip.begin(), strip.end());
    std::sort(seed.begin(), seed.end());
    if (!found || !cleanSeed(seed)) {
      why = "terminal " + std::to_string(t) + " has no handle strip apart from the other seeds";
      return false;
    }
    seeds[j] = std::move(seed);
    claim(j);
  }
  // Voronoi cells: edges that may not be cut (cone spokes, input boundaries)
  // cost nothing, so a cone lands in one cell (checked below).
  std::vector<int32_t> sources, sourceLabels;
  labelledSources(seeds, sources, sourceLabels);
  dijkstra_.run(
      sources, sourceLabels,
      [&](int32_t f) { return regionOf_[f] == rid && label[f] < 0; },
      [&](int32_t h) {
        return quantCap_[he_.edge[h]] < 0 ? 0.0 : norm(centroid_[faceOf(he_.twin[h])] - centroid_[faceOf(h)]);
      },
      [](int32_t) { return false; });
  std::vector<std::vector<int32_t>> parts(k);
  for (int32_t f : region.faces) {
    const int32_t j = label[f] >= 0 ? label[f] : dijkstra_.label(f);
    if (j < 0) {
      why = "face " + std::to_string(f) + " is not reached from any seed";
      return false;
    }
    label[f] = j;
    parts[j].push_back(f);
  }
  std::vector<int32_t> cutEdges;
  for (int32_t f : region.faces)
    for (int c = 0; c < 3; ++c) {
      const int32_t h = 3 * f + c, t = he_.twin[h];
      if (t < 0 || regionOf_[faceOf(t)] != rid || label[faceOf(t)] == label[f] || h > t) continue;
      if (quantCap_[he_.edge[h]] < 0) {
        why = "an uncuttable edge (input boundary) lies between two cells";
        return false;
      }
      cutEdges.push_back(he_.edge[h]);
    }
  for (int32_t j = 0; j < k; ++j) {
    const FaceSetComponents comps = analyzer_->analyze(parts[j], [&](int32_t f) {
      return regionOf_[f] == rid && label[f] == j;
    });
    if (comps.components.size() != 1 || comps.components[0].genus() != 1) {
      why = "the cell of terminal " + std::to_string(region.terminals[j]) + " has " +
            std::to_string(comps.components.size()) + " component(s) of genus " +
            std::to_string(comps.components.empty() ? 0 : comps.components[0].genus());
      return false;
    }
  }
  std::sort(cutEdges.begin(), cutEdges.end());
  outcome = SplitOutcome{};
  for (int32_t j = 0; j < k; ++j) {
    outcome.sources.push_back(region.terminals[j]);
    outcome.sourceFaces.push_back(std::move(parts[j]));
    outcome.cutEdges.push_back(j == 0 ? cutEdges : std::vector<int32_t>{});
  }
  if (in_.trace)
    out_.trace.push_back("region " + std::to_string(rid) + " (" + std::to_string(region.faces.size()) +
                         " faces, genus " + std::to_string(k) + "): filled from its seeds (" +
                         std::to_string(missing.size()) + " strips found now)");
  return true;
}

void Splitter::appendCutChains(const std::vector<int32_t>& cutEdges) {
  // Group the cut edges into chains: arcs between vertices of degree != 2, then closed loops.
  std::vector<std::pair<int32_t, int32_t>> ve;  // (vertex, cut edge index)
  for (size_t c = 0; c < cutEdges.size(); ++c) {
    ve.emplace_back(edgeTail(mesh_, he_, cutEdges[c]), static_cast<int32_t>(c));
    ve.emplace_back(edgeHead(mesh_, he_, cutEdges[c]), static_cast<int32_t>(c));
  }
  std::sort(ve.begin(), ve.end());
  auto incident = [&](int32_t v) {
    const auto lo = std::lower_bound(ve.begin(), ve.end(), std::make_pair(v, std::numeric_limits<int32_t>::min()));
    auto hi = lo;
    while (hi != ve.end() && hi->first == v) ++hi;
    return std::make_pair(lo, hi);
  };
  auto degree = [&](int32_t v) {
    const auto [lo, hi] = incident(v);
    return static_cast<int32_t>(hi - lo);
  };
  std::vector<uint8_t> used(cutEdges.size(), 0);
  auto walk = [&](int32_t start, int32_t firstEdge) {
    std::vector<int32_t> chain{start};
    int32_t v = start, c = firstEdge;
    while (c >= 0 && !used[c]) {
      used[c] = 1;
      const int32_t a = edgeTail(mesh_, he_, cutEdges[c]), b = edgeHead(mesh_, he_, cutEdges[c]);
      v = a == v ? b : a;
      chain.push_back(v);
      if (degree(v) != 2) break;
      c = -1;
      const auto [lo, hi] = incident(v);
      for (auto it = lo; it != hi; ++it)
        if (!used[it->second]) c = it->second;
    }
    if (chain.size() > 1 && chain.front() == chain.back()) chain.pop_back();  // closed loop
    out_.cuts.push_back(std::move(chain));
  };
  for (size_t k = 0; k < ve.size(); ++k)
    if (degree(ve[k].first) != 2 && !used[ve[k].second]) walk(ve[k].first, ve[k].second);
  for (size_t k = 0; k < ve.size(); ++k)
    if (!used[ve[k].second]) walk(ve[k].first, ve[k].second);
}

}  // namespace

Status splitIntoTori(const SplitInput& input, SplitResult& out) {
  if (!input.mesh || !input.halfedges) return fail(Code::InvalidArgument, "splitIntoTori: mesh or halfedges missing");
  try {
    Splitter splitter(input, out);
    return splitter.run();
  } catch (const std::bad_alloc&) {
    return fail(Code::OutOfMemory, "splitIntoTori: out of memory");
  } catch (const std::exception& e) {
    return fail(Code::SplitFailed, std::string("splitIntoTori: ") + e.what());
  }
}

}  // namespace toricut

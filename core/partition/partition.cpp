// Algorithm 2 of the paper (§5.1-5.3) between seeds; see partition.h.
#include "partition/partition.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <new>
#include <string>

#include "cut/dual_dijkstra.h"
#include "cut/min_cut.h"
#include "topology/face_topology.h"

namespace toricut {

namespace {

// Capacities are quantised to this many steps of the largest capacity, so the
// cut is exact and the same native and in WASM. With <= 2^21 edges and the
// disjoint penalty (<= 2^10), sums stay far below 2^63.
constexpr double kCapacityScale = 16777216.0;  // 2^24

struct Region {
  std::vector<int32_t> faces;  // connected across edges
  std::vector<int32_t> seeds;  // seeds whose faces lie in it (>= 1)
};

std::vector<int64_t> quantisedCapacities(const PartitionInput& in) {
  const size_t ne = in.capacity.size();
  double maxCap = 0.0;
  for (size_t e = 0; e < ne; ++e) maxCap = std::max(maxCap, in.capacity[e]);
  std::vector<int64_t> q(ne);
  for (size_t e = 0; e < ne; ++e) q[e] = std::max<int64_t>(1, std::llround(in.capacity[e] / maxCap * kCapacityScale));
  return q;
}

// Per face: the nearest seed by dual (centroid) distance, the geodesic-Voronoi cells.
std::vector<int32_t> voronoiCells(const Mesh& mesh, const Halfedges& he, const std::vector<int32_t>& owner) {
  const int32_t nf = static_cast<int32_t>(mesh.numTriangles());
  std::vector<Vec3> centroid(nf);
  for (int32_t f = 0; f < nf; ++f)
    centroid[f] = (1.0 / 3.0) * (mesh.position(mesh.corner(f, 0)) + mesh.position(mesh.corner(f, 1)) +
                                 mesh.position(mesh.corner(f, 2)));
  std::vector<int32_t> sources, labels;
  for (int32_t f = 0; f < nf; ++f)
    if (owner[f] >= 0) {
      sources.push_back(f);
      labels.push_back(owner[f]);
    }
  DualDijkstra dijkstra(he);
  dijkstra.run(
      sources, labels, [](int32_t) { return true; },
      [&](int32_t h) { return norm(centroid[faceOf(he.twin[h])] - centroid[faceOf(h)]); },
      [](int32_t) { return false; });
  std::vector<int32_t> cell(nf);
  for (int32_t f = 0; f < nf; ++f) cell[f] = dijkstra.label(f);
  return cell;
}

// Components across edges of the faces in `faces` with member(f); each a list.
template <class Member>
std::vector<std::vector<int32_t>> edgeComponents(const Halfedges& he, const std::vector<int32_t>& faces,
                                                 Member&& member, std::vector<int32_t>& mark) {
  std::vector<std::vector<int32_t>> out;
  for (int32_t f0 : faces) {
    if (mark[f0] || !member(f0)) continue;
    out.emplace_back(1, f0);
    mark[f0] = 1;
    std::vector<int32_t>& comp = out.back();
    for (size_t q = 0; q < comp.size(); ++q)
      for (int k = 0; k < 3; ++k) {
        const int32_t t = he.twin[3 * comp[q] + k];
        if (t < 0) continue;
        const int32_t g = faceOf(t);
        if (!mark[g] && member(g)) {
          mark[g] = 1;
          comp.push_back(g);
        }
      }
  }
  for (const auto& comp : out)
    for (int32_t f : comp) mark[f] = 0;
  return out;
}

struct Partitioner {
  const PartitionInput& in;
  const Mesh& mesh;
  const Halfedges& he;
  PartitionResult& out;
  std::vector<int64_t> cap;
  std::vector<int32_t> cell;      // per face: Voronoi cell (nearest seed)
  std::vector<int32_t> regionOf;  // per face: index of its region in `regions`, -1 once in a cell
  std::vector<uint8_t> onBorder;  // per vertex: on an accepted border (disjoint mode)
  std::vector<int32_t> level;     // per face: window ring, -1 outside (scratch)
  std::vector<uint8_t> inCell;    // per face (scratch)
  std::vector<int32_t> mark;      // per face (scratch for edgeComponents)
  DualMinCut minCut;
  FaceTopologyContext topo;
  std::unique_ptr<FaceSetAnalyzer> analyzer;
  std::vector<Region> regions;

  Partitioner(const PartitionInput& input, PartitionResult& result)
      : in(input), mesh(*input.mesh), he(*input.halfedges), out(result), minCut(mesh, he) {}

  // The window of seed i in region r: its Voronoi cell there (and its own
  // faces), grown by `margin` face rings inside the region; the ring beyond is the sink.
  std::vector<int32_t> window(int32_t r, int32_t i, int margin) {
    std::vector<int32_t> faces;
    for (int32_t f : regions[r].faces)
      if (cell[f] == i || in.owner[f] == i) {
        level[f] = 0;
        faces.push_back(f);
      }
    for (size_t q = 0; q < faces.size(); ++q) {
      const int32_t f = faces[q];
      if (level[f] > margin) continue;
      for (int k = 0; k < 3; ++k) {
        const int32_t t = he.twin[3 * f + k];
        if (t < 0) continue;
        const int32_t g = faceOf(t);
        if (regionOf[g] == r && level[g] < 0) {
          level[g] = level[f] + 1;
          faces.push_back(g);
        }
      }
    }
    return faces;
  }

  // One cut: seed i against the other seeds of region r. Returns the cell's faces.
  std::vector<int32_t> cutCell(int32_t r, int32_t i) {
    const int margin = in.windowMargin;
    const std::vector<int32_t> nodes = window(r, i, margin);
    std::vector<FlowRole> role(nodes.size(), FlowRole::Free);
    for (size_t k = 0; k < nodes.size(); ++k) {
      const int32_t f = nodes[k];
      if (in.owner[f] == i) role[k] = FlowRole::Source;
      else if (in.owner[f] >= 0 || level[f] > margin) role[k] = FlowRole::Sink;
    }
    const int64_t penalty = std::llround(in.disjointPenalty);
    MinCutResult cut;
    minCut.solve(
        nodes, role,
        [&](int32_t e) -> int64_t {
          const int64_t c = cap[e];
          if (!in.disjoint) return c;
          return onBorder[edgeTail(mesh, he, e)] || onBorder[edgeHead(mesh, he, e)] ? c * penalty : c;
        },
        cut);
    for (int32_t f : nodes) level[f] = -1;
    ++out.stats.maxFlows;
    out.stats.flowNodes += static_cast<long long>(nodes.size());
    // The source side's component that holds the seed (seeds are connected).
    for (int32_t f : cut.sourceSide) inCell[f] = 1;
    std::vector<int32_t> seedFaces;
    for (int32_t f : nodes)
      if (in.owner[f] == i) seedFaces.push_back(f);
    std::vector<int32_t> cellFaces =
        std::move(edgeComponents(
                      he, {seedFaces.front()}, [&](int32_t f) { return inCell[f] != 0; }, mark)
                      .front());
    for (int32_t f : cut.sourceSide) inCell[f] = 0;
    return cellFaces;
  }

  // Seed i takes `cellFaces` out of region r; the rest's pieces without a seed
  // join the cell, those with seeds become regions.
  void accept(int32_t r, int32_t i, std::vector<int32_t> cellFaces) {
    for (int32_t f : cellFaces) inCell[f] = 1;
    const std::vector<int32_t> faces = std::move(regions[r].faces);
    auto rest = edgeComponents(
        he, faces, [&](int32_t f) { return regionOf[f] == r && !inCell[f]; }, mark);
    for (auto& piece : rest) {
      std::vector<int32_t> seeds;
      for (int32_t f : piece)
        if (in.owner[f] >= 0 && std::find(seeds.begin(), seeds.end(), in.owner[f]) == seeds.end())
          seeds.push_back(in.owner[f]);
      if (seeds.empty()) {
        ++out.stats.mergedPieces;
        for (int32_t f : piece) inCell[f] = 1;
        cellFaces.insert(cellFaces.end(), piece.begin(), piece.end());
        continue;
      }
      const int32_t id = static_cast<int32_t>(regions.size());
      for (int32_t f : piece) regionOf[f] = id;
      std::sort(seeds.begin(), seeds.end());
      regions.push_back(Region{std::move(piece), std::move(seeds)});
    }
    for (int32_t f : cellFaces) {
      out.faceLabel[f] = i;
      regionOf[f] = -1;
      for (int k = 0; k < 3; ++k) {
        const int32_t t = he.twin[3 * f + k];
        if (t >= 0 && !inCell[faceOf(t)])
          onBorder[mesh.triangles[3 * f + k]] = onBorder[mesh.triangles[3 * f + (k + 1) % 3]] = 1;
      }
    }
    for (int32_t f : cellFaces) inCell[f] = 0;
  }

  Status run() {
    const int32_t nf = static_cast<int32_t>(mesh.numTriangles());
    cap = quantisedCapacities(in);
    cell = voronoiCells(mesh, he, in.owner);
    regionOf.assign(nf, 0);
    onBorder.assign(mesh.numVertices(), 0);
    level.assign(nf, -1);
    inCell.assign(nf, 0);
    mark.assign(nf, 0);
    out.faceLabel.assign(nf, -1);
    Region whole;
    whole.faces.resize(nf);
    for (int32_t f = 0; f < nf; ++f) whole.faces[f] = f;
    for (int32_t k = 0; k < in.seeds; ++k) whole.seeds.push_back(k);
    regions.push_back(std::move(whole));
    // Regions in the order they are made; each is independent of the others once split off.
    for (size_t r = 0; r < regions.size(); ++r) {
      const int32_t id = static_cast<int32_t>(r);
      if (regions[r].seeds.size() > 1) {
        const int32_t i = regions[r].seeds.front();
        accept(id, i, cutCell(id, i));  // what is left of region r becomes new regions
      } else {
        for (int32_t f : regions[r].faces) {
          out.faceLabel[f] = regions[r].seeds[0];
          regionOf[f] = -1;
        }
        regions[r].faces.clear();
      }
    }
    return checkCells();
  }

  // The seed lemma's promise, counted: every cell is one component of genus 1.
  Status checkCells() {
    buildFaceTopologyContext(mesh, he, topo);
    analyzer = std::make_unique<FaceSetAnalyzer>(topo);
    std::vector<std::vector<int32_t>> cells(in.seeds);
    for (int32_t f = 0; f < static_cast<int32_t>(out.faceLabel.size()); ++f) {
      if (out.faceLabel[f] < 0)
        return fail(Code::SplitFailed, "partition: face " + std::to_string(f) + " is in no cell");
      cells[out.faceLabel[f]].push_back(f);
    }
    for (int32_t k = 0; k < in.seeds; ++k) {
      const FaceSetComponents c = analyzer->analyze(cells[k], [&](int32_t f) { return out.faceLabel[f] == k; });
      if (c.components.size() != 1 || c.components[0].genus() != 1)
        return fail(Code::SplitFailed, "partition: the cell of seed " + std::to_string(k) + " has " +
                                           std::to_string(c.components.size()) + " component(s), genus " +
                                           std::to_string(c.components.empty() ? 0 : c.components[0].genus()) +
                                           " (its seeds were not disjoint one-holed tori)");
    }
    return Status::success();
  }
};

Status validate(const PartitionInput& in) {
  if (!in.mesh || !in.halfedges) return fail(Code::InvalidArgument, "partitionBySeeds: mesh or halfedges missing");
  const size_t ne = static_cast<size_t>(in.halfedges->numEdges());
  const size_t nf = in.mesh->numTriangles();
  if (in.capacity.size() != ne)
    return fail(Code::InvalidArgument,
                "partitionBySeeds: capacities do not match the " + std::to_string(ne) + " edges");
  for (size_t e = 0; e < ne; ++e)
    if (!(in.capacity[e] > 0.0) || !std::isfinite(in.capacity[e]))
      return fail(Code::InvalidArgument,
                  "partitionBySeeds: capacity of edge " + std::to_string(e) + " is not positive and finite");
  if (in.owner.size() != nf) return fail(Code::InvalidArgument, "partitionBySeeds: owner does not match the faces");
  if (in.seeds < 1) return fail(Code::InvalidArgument, "partitionBySeeds: no seeds");
  if (in.windowMargin < 0 || !(in.disjointPenalty >= 1.0) || in.disjointPenalty > 1024.0)
    return fail(Code::InvalidArgument, "partitionBySeeds: windowMargin >= 0 and 1 <= disjointPenalty <= 1024 required");
  std::vector<uint8_t> present(in.seeds, 0);
  for (size_t f = 0; f < nf; ++f) {
    if (in.owner[f] >= in.seeds || in.owner[f] < -1)
      return fail(Code::InvalidArgument,
                  "partitionBySeeds: face " + std::to_string(f) + " names seed " + std::to_string(in.owner[f]));
    if (in.owner[f] >= 0) present[in.owner[f]] = 1;
  }
  for (int32_t k = 0; k < in.seeds; ++k)
    if (!present[k]) return fail(Code::InvalidArgument, "partitionBySeeds: seed " + std::to_string(k) + " has no face");
  return Status::success();
}

}  // namespace

Status partitionBySeeds(const PartitionInput& in, PartitionResult& out) {
  out = PartitionResult{};
  Status st = validate(in);
  if (!st.ok()) return st;
  try {
    Partitioner p(in, out);
    return p.run();
  } catch (const std::bad_alloc&) {
    return fail(Code::OutOfMemory, "partitionBySeeds: out of memory");
  }
}

}  // namespace toricut

#include "cut/min_cut.h"

#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <limits>
#include <utility>

namespace toricut {

namespace {
using FlowGraph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, boost::no_property,
                                                     boost::no_property, uint32_t, uint32_t>;
using FlowVertex = boost::graph_traits<FlowGraph>::vertex_descriptor;
using FlowArc = boost::graph_traits<FlowGraph>::edge_descriptor;
}  // namespace

DualMinCut::DualMinCut(const Mesh& mesh, const Halfedges& he)
    : he_(he), localOf_(mesh.numTriangles(), -1), heArc_(mesh.triangles.size(), -1) {}

namespace {

// The flow network as an arc list sorted by source: per node its face arcs,
// then its terminal arc; then s's arcs, then t's arcs; each arc's reverse.
// Terminal arcs get reverse arcs of capacity 0.
struct FlowArcs {
  std::vector<std::pair<FlowVertex, FlowVertex>> arcs;
  std::vector<int64_t> cap;
  std::vector<int32_t> rev;  // arc -> reverse arc index
};

// `arcHalfedge` / `edgeCap`: the face arcs (halfedges between two nodes, in
// node order) and their capacities (<= 0: infinite); `heArc`: per halfedge its
// face arc; `localOf`: per face its node.
FlowArcs flowArcs(const Halfedges& he, const std::vector<int32_t>& nodes, const std::vector<FlowRole>& role,
                  const std::vector<int32_t>& arcHalfedge, const std::vector<int64_t>& edgeCap,
                  const std::vector<int32_t>& heArc, const std::vector<int32_t>& localOf, int64_t inf) {
  const int32_t n = static_cast<int32_t>(nodes.size());
  const FlowVertex s = static_cast<FlowVertex>(n), t = static_cast<FlowVertex>(n + 1);
  FlowArcs f;
  const size_t numFaceArcs = arcHalfedge.size();
  f.arcs.reserve(numFaceArcs + 4 * nodes.size());
  f.cap.reserve(f.arcs.capacity());
  f.rev.reserve(f.arcs.capacity());
  std::vector<int32_t> terminalArc(n, -1);  // node -> its k->s or k->t arc
  size_t faceArc = 0;
  for (int32_t k = 0; k < n; ++k) {
    while (faceArc < numFaceArcs && faceOf(arcHalfedge[faceArc]) == nodes[k]) {
      const int32_t h = arcHalfedge[faceArc];
      f.arcs.emplace_back(k, localOf[faceOf(he.twin[h])]);
      f.cap.push_back(edgeCap[faceArc] > 0 ? edgeCap[faceArc] : inf);
      f.rev.push_back(-1);  // fixed below via heArc
      ++faceArc;
    }
    if (role[k] == FlowRole::Source) {
      terminalArc[k] = static_cast<int32_t>(f.arcs.size());
      f.arcs.emplace_back(k, s);
      f.cap.push_back(0);
      f.rev.push_back(-1);
    } else if (role[k] == FlowRole::Sink) {
      terminalArc[k] = static_cast<int32_t>(f.arcs.size());
      f.arcs.emplace_back(k, t);
      f.cap.push_back(inf);
      f.rev.push_back(-1);
    }
  }
  // Face arcs: the reverse of the arc along h is the arc along twin(h). The
  // face-arc positions shifted by interleaved terminal arcs, so remap.
  std::vector<int32_t> arcPos(numFaceArcs);
  {
    size_t fa = 0;
    for (size_t a = 0; a < f.arcs.size(); ++a)
      if (f.arcs[a].second != s && f.arcs[a].second != t) arcPos[fa++] = static_cast<int32_t>(a);
  }
  for (size_t fa = 0; fa < numFaceArcs; ++fa) f.rev[arcPos[fa]] = arcPos[heArc[he.twin[arcHalfedge[fa]]]];
  for (int32_t k = 0; k < n; ++k)
    if (role[k] == FlowRole::Source) {
      const int32_t a = static_cast<int32_t>(f.arcs.size());
      f.arcs.emplace_back(s, k);
      f.cap.push_back(inf);
      f.rev.push_back(terminalArc[k]);
      f.rev[terminalArc[k]] = a;
    }
  for (int32_t k = 0; k < n; ++k)
    if (role[k] == FlowRole::Sink) {
      const int32_t a = static_cast<int32_t>(f.arcs.size());
      f.arcs.emplace_back(t, k);
      f.cap.push_back(0);
      f.rev.push_back(terminalArc[k]);
      f.rev[terminalArc[k]] = a;
    }
  return f;
}

// The nodes reachable from s in the residual graph (integer residuals, so
// "> 0" is exact): the canonical source side.
std::vector<int32_t> residualSourceSide(const FlowGraph& g, const std::vector<int64_t>& residual,
                                        const std::vector<int32_t>& nodes, FlowVertex s) {
  std::vector<int32_t> side;
  std::vector<uint8_t> seen(nodes.size() + 2, 0);
  std::vector<FlowVertex> queue{s};
  seen[s] = 1;
  for (size_t q = 0; q < queue.size(); ++q) {
    auto [a, aEnd] = boost::out_edges(queue[q], g);
    for (; a != aEnd; ++a) {
      const FlowVertex w = boost::target(*a, g);
      if (seen[w] || residual[(*a).idx] <= 0) continue;
      seen[w] = 1;
      queue.push_back(w);
      if (w < s) side.push_back(nodes[w]);
    }
  }
  return side;
}

}  // namespace

void DualMinCut::run(const std::vector<int32_t>& nodes, const std::vector<FlowRole>& role, MinCutResult& out) {
  const int32_t n = static_cast<int32_t>(nodes.size());
  const FlowVertex s = static_cast<FlowVertex>(n), t = static_cast<FlowVertex>(n + 1);
  // "Infinite" = more than every finite capacity together, so no finite cut can
  // cost as much; finite (not the int64 maximum) so BK's sums cannot overflow.
  int64_t finiteSum = 0;
  for (int64_t c : edgeCap_)
    if (c > 0) finiteSum += c;
  const int64_t inf = finiteSum + 1;
  FlowArcs f = flowArcs(he_, nodes, role, arcHalfedge_, edgeCap_, heArc_, localOf_, inf);

  FlowGraph g(boost::edges_are_sorted, f.arcs.begin(), f.arcs.end(), static_cast<size_t>(n + 2));
  std::vector<FlowArc> revArc(f.arcs.size());
  for (size_t a = 0; a < f.arcs.size(); ++a) revArc[a] = FlowArc(f.arcs[f.rev[a]].first, f.rev[a]);
  std::vector<int64_t> residual(f.arcs.size(), 0);
  std::vector<FlowArc> pred(n + 2);
  std::vector<boost::default_color_type> color(n + 2);
  std::vector<int64_t> dist(n + 2);
  const auto arcIndex = boost::get(boost::edge_index, g);
  const auto vertexIndex = boost::get(boost::vertex_index, g);
  out.flow = boost::boykov_kolmogorov_max_flow(g, boost::make_iterator_property_map(f.cap.begin(), arcIndex),
                                               boost::make_iterator_property_map(residual.begin(), arcIndex),
                                               boost::make_iterator_property_map(revArc.begin(), arcIndex),
                                               boost::make_iterator_property_map(pred.begin(), vertexIndex),
                                               boost::make_iterator_property_map(color.begin(), vertexIndex),
                                               boost::make_iterator_property_map(dist.begin(), vertexIndex),
                                               vertexIndex, s, t);
  out.finite = out.flow < inf;
  out.sourceSide = residualSourceSide(g, residual, nodes, s);
}

}  // namespace toricut

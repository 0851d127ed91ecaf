#include "verify/vertex_loops.h"

namespace toricut {
namespace oracle {
namespace {

// The vertex copy (wedge) of welded vertex v as seen from edge e.
int32_t wedgeAt(const OracleMesh& m, const GroupTopology& comp, int32_t e, int32_t v) {
  const int32_t h = m.edgeHalfedge[e], f = h / 3;
  for (int i = 0; i < 3; ++i)
    if (m.faces[f][i] == v) return comp.cornerWedge[3 * f + i];
  return -1;
}

}  // namespace

std::string loopEdges(const OracleMesh& m, const GroupTopology& comp, const std::vector<int32_t>& input,
                      size_t numInputVertices, LoopEdges& out, int declaredClosed) {
  out = LoopEdges();
  for (size_t i = 0; i < input.size(); ++i) {
    const int32_t v = input[i];
    if (v < 0 || static_cast<size_t>(v) >= numInputVertices)
      return "vertex id " + std::to_string(v) + " at position " + std::to_string(i) + " is out of range";
    out.welded.push_back(m.weld[v]);
  }
  if (out.welded.size() >= 2 && out.welded.front() == out.welded.back()) {
    out.welded.pop_back();  // written with the closing vertex repeated
    out.closed = true;
  }
  if (out.welded.size() < 2) return "has " + std::to_string(out.welded.size()) + " distinct vertices";
  const size_t n = out.welded.size();
  for (size_t i = 0; i + 1 < n; ++i) {
    const int32_t e = m.findEdge(out.welded[i], out.welded[i + 1]);
    if (e < 0)
      return "consecutive vertices " + std::to_string(input[i]) + " and " + std::to_string(input[i + 1]) +
             " (position " + std::to_string(i) + ") are not joined by a mesh edge";
    out.edges.push_back(e);
  }
  if (declaredClosed >= 0) out.closed = out.closed || declaredClosed == 1;
  else if (!out.closed && n >= 3) out.closed = m.findEdge(out.welded[n - 1], out.welded[0]) >= 0;
  if (out.closed) {
    const int32_t e = m.findEdge(out.welded[n - 1], out.welded[0]);
    if (e < 0) return "the closing vertices are not joined by a mesh edge";
    out.edges.push_back(e);
  }
  // At a vertex split into several copies the walk must stay in one copy.
  const size_t turns = out.closed ? out.edges.size() : out.edges.size() - 1;
  for (size_t i = 0; i < turns; ++i) {
    const int32_t v = out.welded[(i + 1) % n];
    const int32_t e0 = out.edges[i], e1 = out.edges[(i + 1) % out.edges.size()];
    if (wedgeAt(m, comp, e0, v) != wedgeAt(m, comp, e1, v))
      return "passes through pinched vertex " + std::to_string(v) + " (welded) from one fan to another";
  }
  return "";
}

}  // namespace oracle
}  // namespace toricut

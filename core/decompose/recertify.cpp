#include "decompose/recertify.h"

#include <utility>

#include "decompose/cut_pieces.h"
#include "mesh/halfedges.h"
#include "topology/prepare.h"

namespace toricut {

bool readCuts(DecomposeResult& s, std::string& why) {
  PreparedMesh prep;
  Halfedges phe;
  Status st = prepareForDecomposition(s.mesh, prep);
  if (st.ok()) st = buildHalfedges(prep.mesh, phe);
  if (!st.ok()) {
    why = "the new mesh cannot be prepared again (" + st.message + ")";
    return false;
  }
  std::vector<int32_t> prepLabels(prep.mesh.numTriangles());
  for (size_t f = 0; f < prepLabels.size(); ++f) prepLabels[f] = s.labels[prep.inputTriangle[f]];
  s.cuts.clear();
  s.cutClosed.clear();
  for (CutPiece& p : cutPieces(prep.mesh, phe, prepLabels)) {
    for (int32_t& v : p.vertices) v = prep.vertexOrigin[v];
    s.cuts.push_back(std::move(p.vertices));
    s.cutClosed.push_back(p.closed);
  }
  return true;
}

Certificate certifyResult(const DecomposeResult& s) {
  std::vector<std::vector<int32_t>> cycles = s.tunnels;
  cycles.insert(cycles.end(), s.handles.begin(), s.handles.end());
  cycles.insert(cycles.end(), s.otherCycles.begin(), s.otherCycles.end());
  CertificateInput ci;
  ci.mesh = &s.mesh;
  ci.labels = &s.labels;
  ci.cuts = &s.cuts;
  ci.cutsMayBeArcs = true;
  ci.cutClosed = &s.cutClosed;
  ci.cycles = &cycles;
  ci.terminals = &s.terminals;
  return verifyDecomposition(ci);
}

void takeMesh(DecomposeResult& r, DecomposeResult&& s) {
  r.mesh = std::move(s.mesh);
  r.labels = std::move(s.labels);
  r.seedOf = std::move(s.seedOf);
  r.inputTriangle = std::move(s.inputTriangle);
  r.tunnels = std::move(s.tunnels);
  r.handles = std::move(s.handles);
  r.otherCycles = std::move(s.otherCycles);
  r.terminals = std::move(s.terminals);
}

void adoptResult(DecomposeResult& r, DecomposeResult&& s, const Certificate& cert) {
  takeMesh(r, std::move(s));
  r.cuts = std::move(s.cuts);
  r.cutClosed = std::move(s.cutClosed);
  r.certificate = cert;
  r.parts.clear();
  for (const CertificatePart& p : r.certificate.partList)
    r.parts.push_back({p.label, p.component, p.faces, p.genus, p.boundaryLoops, p.area});
}

}  // namespace toricut

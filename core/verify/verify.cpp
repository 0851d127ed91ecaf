// The certificate of docs/algorithm.md §7, its checks in this order:
// O-0 re-derive the input (oracle_mesh), O-1 label coverage and counts, O-2
// part connectivity, O-3 part genus as its own cut-open surface
// (wedge_topology), O-4 genus bookkeeping and the Euler identity, O-5 reported
// cuts are chains of cut edges that close (or end on other cuts), and O-7 a/b
// the reported 2g cycles are closed edge loops of GF(2) rank 2g in the
// oracle's own homology coordinates (z2_homology). Written independently of
// every decomposition stage: it includes nothing from core/ but the Mesh.
#include "verify/verify.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <new>
#include <set>
#include <string>

#include "verify/oracle_mesh.h"
#include "verify/vertex_loops.h"
#include "verify/wedge_topology.h"
#include "verify/z2_homology.h"

namespace toricut {
namespace {

using namespace oracle;

std::string str(int64_t v) { return std::to_string(v); }

void checkCuts(const CertificateInput& in, const OracleMesh& m, const GroupTopology& comp,
               const std::vector<int32_t>& faceLabel, Certificate& cert) {
  const auto& cuts = *in.cuts;
  const size_t nInput = in.mesh->numVertices();
  std::vector<LoopEdges> walked(cuts.size());
  std::vector<char> valid(cuts.size(), 0);
  // Which welded vertices lie on which reported cuts (for arcs ending on other cuts).
  std::vector<int32_t> firstCutAt(m.numVertices, -1), secondCutAt(m.numVertices, -1);
  auto fail = [&](size_t k, const std::string& what) {
    cert.cutsClosed = false;
    cert.failures.push_back("O-5 cuts: cut " + str(static_cast<int64_t>(k)) + " (" +
                            str(static_cast<int64_t>(cuts[k].size())) + " vertices) " + what);
  };
  for (size_t k = 0; k < cuts.size(); ++k) {
    const int declared = in.cutClosed && k < in.cutClosed->size() ? (*in.cutClosed)[k] : -1;
    const std::string err = loopEdges(m, comp, cuts[k], nInput, walked[k], declared);
    if (!err.empty()) {
      fail(k, err);
      continue;
    }
    valid[k] = 1;
    for (int32_t v : walked[k].welded) {
      if (firstCutAt[v] < 0) firstCutAt[v] = static_cast<int32_t>(k);
      else if (firstCutAt[v] != static_cast<int32_t>(k) && secondCutAt[v] < 0) secondCutAt[v] = static_cast<int32_t>(k);
    }
  }
  auto isCutEdge = [&](int32_t e) {
    const int32_t h = m.edgeHalfedge[e], t = m.twin[h];
    return t >= 0 && faceLabel[h / 3] != faceLabel[t / 3];
  };
  std::vector<char> boundaryVertex(m.numVertices, 0);
  for (int32_t h = 0; h < 3 * m.numFaces(); ++h)
    if (m.twin[h] < 0) boundaryVertex[m.tail(h)] = boundaryVertex[m.head(h)] = 1;
  std::vector<int32_t> covered(m.numEdges, 0);
  for (size_t k = 0; k < cuts.size(); ++k) {
    if (!valid[k]) continue;
    const LoopEdges& w = walked[k];
    bool ok = true;
    for (size_t i = 0; i < w.edges.size() && ok; ++i)
      if (!isCutEdge(w.edges[i])) {
        const int32_t h = m.edgeHalfedge[w.edges[i]];
        fail(k, "uses edge (" + str(m.tail(h)) + ", " + str(m.head(h)) + ") (welded ids) whose faces " +
                    (m.twin[h] < 0 ? std::string("are a single boundary face")
                                   : "both carry label " + str(faceLabel[h / 3])) +
                    ": not a cut edge");
        ok = false;
      }
    if (!ok) continue;
    for (int32_t e : w.edges) ++covered[e];
    if (w.closed) continue;
    if (!in.cutsMayBeArcs) {
      fail(k, "is not closed (its last vertex is not joined to its first)");
      continue;
    }
    for (int32_t v : {w.welded.front(), w.welded.back()}) {
      const bool onOther = (firstCutAt[v] >= 0 && firstCutAt[v] != static_cast<int32_t>(k)) || secondCutAt[v] >= 0;
      if (!onOther && !boundaryVertex[v])
        fail(k, "is an open arc whose end vertex " + str(v) +
                    " (welded) lies on no other cut and not on the mesh boundary: not closed");
    }
  }
  int64_t uncovered = 0, twice = 0;
  int32_t example = -1;
  for (int32_t e = 0; e < m.numEdges; ++e) {
    if (!isCutEdge(e)) continue;
    if (covered[e] == 0) {
      ++uncovered;
      if (example < 0) example = e;
    }
    if (covered[e] > 1) ++twice;
  }
  if (uncovered > 0 || twice > 0) {
    cert.cutsClosed = false;
    const int32_t h = example >= 0 ? m.edgeHalfedge[example] : -1;
    cert.failures.push_back(
        "O-5 cuts: the reported cuts cover the label boundary wrongly: " + str(uncovered) + " cut edges in no cut" +
        (h >= 0 ? " (e.g. (" + str(m.tail(h)) + ", " + str(m.head(h)) + ") welded)" : std::string()) + ", " +
        str(twice) + " in more than one");
  }
}

void checkCycles(const CertificateInput& in, const OracleMesh& m, const GroupTopology& comp, Certificate& cert) {
  const auto& cycles = *in.cycles;
  std::vector<std::vector<int32_t>> loops;
  bool wellFormed = true;
  for (size_t k = 0; k < cycles.size(); ++k) {
    LoopEdges w;
    std::string err = loopEdges(m, comp, cycles[k], in.mesh->numVertices(), w);
    if (err.empty() && !w.closed) err = "is not closed (its last vertex is not joined to its first)";
    if (err.empty() && w.welded.size() < 3) err = "has fewer than 3 vertices";
    if (!err.empty()) {
      cert.failures.push_back("O-7a cycles: cycle " + str(static_cast<int64_t>(k)) + " (" +
                              str(static_cast<int64_t>(cycles[k].size())) + " vertices) " + err);
      wellFormed = false;
      continue;
    }
    loops.push_back(w.edges);
  }
  cert.cyclesIndependent = false;
  if (static_cast<int64_t>(cycles.size()) != 2 * static_cast<int64_t>(cert.inputGenus))
    cert.failures.push_back("O-7b cycles: " + str(static_cast<int64_t>(cycles.size())) + " cycles reported for genus " +
                            str(cert.inputGenus) + " (expected 2g = " + str(2 * cert.inputGenus) + ")");
  if (!comp.surface) return;  // already reported by O-0
  const Z2Coordinates z = z2Coordinates(m, comp, loops);
  for (const std::string& s : z.selfTestFailures) cert.failures.push_back(s);
  if (z.numGenerators != 2 * cert.inputGenus)
    cert.failures.push_back("O-7b self-test: reference tree-cotree has " + str(z.numGenerators) +
                            " generators for genus " + str(cert.inputGenus));
  cert.cycleRank = rankGF2(z.coords);
  if (cert.cycleRank != 2 * cert.inputGenus)
    cert.failures.push_back("O-7b cycles: GF(2) rank " + str(cert.cycleRank) + " < 2g = " + str(2 * cert.inputGenus) +
                            " (" + str(static_cast<int64_t>(loops.size())) + " well-formed cycles): dependent cycles");
  cert.cyclesIndependent = wellFormed && cert.cycleRank == 2 * cert.inputGenus &&
                           static_cast<int64_t>(cycles.size()) == 2 * static_cast<int64_t>(cert.inputGenus);
}

// O-7e (docs/algorithm.md §7.7 e): each terminal is a closed edge loop lying
// inside one part (both faces of each of its edges carry that part's label),
// the parts of different terminals differ and every part has one, the loops
// share no vertex, and they are independent in H1(M; Z2).
void checkTerminals(const CertificateInput& in, const OracleMesh& m, const GroupTopology& comp,
                    const std::vector<int32_t>& faceLabel, Certificate& cert) {
  const auto& terminals = *in.terminals;
  cert.terminalsOk = false;
  const size_t before = cert.failures.size();
  std::vector<std::vector<int32_t>> loops;
  std::map<int32_t, int64_t> partOfTerminal;  // label -> terminal
  std::vector<int64_t> vertexOwner(m.numVertices, -1);
  for (size_t k = 0; k < terminals.size(); ++k) {
    const std::string which = "O-7e terminals: terminal " + str(static_cast<int64_t>(k));
    LoopEdges w;
    std::string err = loopEdges(m, comp, terminals[k], in.mesh->numVertices(), w);
    if (err.empty() && !w.closed) err = "is not closed";
    if (err.empty() && w.welded.size() < 3) err = "has fewer than 3 vertices";
    if (!err.empty()) {
      cert.failures.push_back(which + " " + err);
      continue;
    }
    int32_t label = -3;
    for (int32_t e : w.edges) {
      const int32_t h = m.edgeHalfedge[e], t = m.twin[h];
      for (int32_t l : {faceLabel[h / 3], t >= 0 ? faceLabel[t / 3] : faceLabel[h / 3]}) {
        if (label == -3) label = l;
        else if (label != l) label = -4;
      }
    }
    if (label < 0) {
      cert.failures.push_back(which + " does not lie inside one part (it runs along a cut or a genus-0 component)");
      continue;
    }
    const auto ins = partOfTerminal.emplace(label, static_cast<int64_t>(k));
    if (!ins.second)
      cert.failures.push_back(which + " lies in part " + str(label) + " with terminal " + str(ins.first->second));
    for (int32_t v : w.welded) {
      if (vertexOwner[v] >= 0 && vertexOwner[v] != static_cast<int64_t>(k))
        cert.failures.push_back(which + " shares welded vertex " + str(v) + " with terminal " + str(vertexOwner[v]));
      vertexOwner[v] = static_cast<int64_t>(k);
    }
    loops.push_back(w.edges);
  }
  if (static_cast<int64_t>(partOfTerminal.size()) != cert.parts)
    cert.failures.push_back("O-7e terminals: " + str(static_cast<int64_t>(partOfTerminal.size())) +
                            " parts hold a terminal, of " + str(cert.parts));
  if (comp.surface && !loops.empty()) {
    const Z2Coordinates z = z2Coordinates(m, comp, loops);
    const int32_t rank = rankGF2(z.coords);
    if (rank != static_cast<int32_t>(terminals.size()))
      cert.failures.push_back("O-7e terminals: GF(2) rank " + str(rank) + " of " +
                              str(static_cast<int64_t>(terminals.size())) + " terminals: dependent");
  }
  cert.terminalsOk = cert.failures.size() == before;
}

// O-1 (count): one label per triangle, each >= -2.
bool checkLabelCount(const Mesh& mesh, const std::vector<int32_t>& labels, Certificate& cert) {
  if (labels.size() != mesh.numTriangles()) {
    cert.failures.push_back("O-1 labels: " + str(static_cast<int64_t>(labels.size())) + " labels for " +
                            str(static_cast<int64_t>(mesh.numTriangles())) + " triangles");
    return false;
  }
  for (size_t f = 0; f < labels.size(); ++f)
    if (labels[f] < -2) {
      cert.failures.push_back("O-1 labels: triangle " + str(static_cast<int64_t>(f)) + " has label " + str(labels[f]) +
                              " (valid: >= 0, -1 genus-0 component, -2 dropped)");
      return false;
    }
  return true;
}

// O-0: the genus of every component of the oracle's own surface.
std::vector<int64_t> componentGenera(const OracleMesh& m, const GroupTopology& comp, Certificate& cert) {
  if (!comp.surface) cert.failures.push_back("O-0 surface: " + comp.defect);
  std::vector<int64_t> genus(m.numComponents, 0);
  for (int32_t c = 0; c < m.numComponents; ++c) {
    const int64_t twiceGenus = 2 - comp.euler(c) - comp.boundaryLoops[c];
    if (twiceGenus < 0 || twiceGenus % 2 != 0)
      cert.failures.push_back("O-0 genus: component " + str(c) + " has chi = " + str(comp.euler(c)) + ", b = " +
                              str(comp.boundaryLoops[c]) + ": (2 - chi - b)/2 is not a non-negative integer");
    genus[c] = std::max<int64_t>(0, twiceGenus / 2);
    cert.inputGenus += static_cast<int32_t>(genus[c]);
  }
  return genus;
}

// O-1: per component, genus 0 -> all -1; genus g -> g distinct labels >= 0,
// not shared with another component. Returns each label's (first) component;
// wrongSign[c]: the faces of component c labelled against its genus.
std::map<int32_t, int32_t> checkComponentLabels(const OracleMesh& m, const GroupTopology& comp,
                                                const std::vector<int32_t>& labels,
                                                const std::vector<int32_t>& faceLabel,
                                                const std::vector<int64_t>& componentGenus,
                                                std::vector<int64_t>& wrongSign, Certificate& cert) {
  const int32_t nf = m.numFaces(), nc = m.numComponents;
  std::vector<std::set<int32_t>> componentLabels(nc);
  wrongSign.assign(nc, 0);
  std::vector<int32_t> wrongExample(nc, -1);
  for (int32_t f = 0; f < nf; ++f) {
    const int32_t c = m.componentOf[f], l = faceLabel[f];
    const bool expectNegative = componentGenus[c] == 0;
    if ((expectNegative && l != -1) || (!expectNegative && l < 0)) {
      ++wrongSign[c];
      if (wrongExample[c] < 0) wrongExample[c] = m.inputFace[f];
    }
    if (l >= 0) componentLabels[c].insert(l);
  }
  std::map<int32_t, int32_t> labelComponent;  // label -> first component using it
  for (int32_t c = 0; c < nc; ++c) {
    const std::string where =
        "component " + str(c) + " (genus " + str(componentGenus[c]) + ", " + str(comp.faces[c]) + " faces)";
    if (wrongSign[c] > 0)
      cert.failures.push_back("O-1 labels: " + where + ": " + str(wrongSign[c]) + " faces labelled " +
                              (componentGenus[c] == 0 ? "other than -1" : "-1") + " (e.g. triangle " +
                              str(wrongExample[c]) + " has label " + str(labels[wrongExample[c]]) + ")");
    if (componentGenus[c] > 0 && static_cast<int64_t>(componentLabels[c].size()) != componentGenus[c])
      cert.failures.push_back("O-1 labels: " + where + " has " + str(static_cast<int64_t>(componentLabels[c].size())) +
                              " parts, expected " + str(componentGenus[c]));
    for (int32_t l : componentLabels[c]) {
      const auto ins = labelComponent.emplace(l, c);
      if (!ins.second)
        cert.failures.push_back("O-1 labels: label " + str(l) + " is used in component " + str(ins.first->second) +
                                " and in component " + str(c));
    }
  }
  return labelComponent;
}

// O-2/O-3: every part as its own cut-open surface, connected and of genus 1.
// Fills cert.partList (in label order) and returns the parts' topology;
// faceGroup: per oracle face, its part index (-1 none).
GroupTopology checkParts(const Mesh& mesh, const OracleMesh& m, const std::vector<int32_t>& faceLabel,
                         const std::map<int32_t, int32_t>& labelComponent, std::vector<int32_t>& faceGroup,
                         Certificate& cert) {
  const int32_t nf = m.numFaces();
  std::vector<int32_t> partOfLabel;  // dense part index per label, in label order
  std::map<int32_t, int32_t> partIndex;
  for (const auto& lc : labelComponent) {
    partIndex[lc.first] = static_cast<int32_t>(partOfLabel.size());
    partOfLabel.push_back(lc.first);
  }
  const int32_t np = static_cast<int32_t>(partOfLabel.size());
  cert.parts = np;
  faceGroup.assign(nf, -1);
  for (int32_t f = 0; f < nf; ++f)
    if (faceLabel[f] >= 0) faceGroup[f] = partIndex[faceLabel[f]];
  GroupTopology parts = groupTopology(m, faceGroup, np);
  if (!parts.surface) cert.failures.push_back("O-3 parts: cut-open parts are not surfaces: " + parts.defect);
  std::vector<double> area(np, 0.0);
  for (int32_t f = 0; f < nf; ++f) {
    if (faceGroup[f] < 0) continue;
    const int32_t t = m.inputFace[f];
    const Vec3 a = mesh.position(mesh.corner(t, 0)), b = mesh.position(mesh.corner(t, 1)),
               c = mesh.position(mesh.corner(t, 2));
    area[faceGroup[f]] += 0.5 * norm(cross(b - a, c - a));
  }
  for (int32_t p = 0; p < np; ++p) {
    CertificatePart cp;
    cp.label = partOfLabel[p];
    cp.component = labelComponent.at(cp.label);
    cp.faces = static_cast<int32_t>(parts.faces[p]);
    cp.euler = static_cast<int32_t>(parts.euler(p));
    cp.boundaryLoops = static_cast<int32_t>(parts.boundaryLoops[p]);
    const int64_t twiceGenus = 2 - parts.euler(p) - parts.boundaryLoops[p];
    cp.genus = static_cast<int32_t>(twiceGenus / 2);
    cp.connected = parts.pieces[p] == 1;
    cp.area = area[p];
    const std::string where =
        "component " + str(cp.component) + ", part " + str(cp.label) + " (" + str(cp.faces) + " faces)";
    if (!cp.connected)
      cert.failures.push_back("O-2 connectivity: " + where + " falls into " + str(parts.pieces[p]) +
                              " edge-connected pieces, expected 1");
    if (twiceGenus % 2 != 0 || cp.genus != 1)
      cert.failures.push_back("O-3 part genus: " + where + " has genus " +
                              (twiceGenus % 2 != 0 ? "(2 - chi - b)/2 = " + str(twiceGenus) + "/2" : str(cp.genus)) +
                              " (chi = " + str(cp.euler) + ", b = " + str(cp.boundaryLoops) + "), expected 1");
    cert.partList.push_back(cp);
  }
  return parts;
}

// O-4: genus bookkeeping, and the Euler identity chi_c = sum chi_P + V(G) - V(G~) + E(G)
// over the cut graph G (cut edges, with vertices counted as component
// wedges) and its preimage G~ in the parts (part wedges on cut edges).
void checkBookkeeping(const OracleMesh& m, const GroupTopology& comp, const GroupTopology& parts,
                      const std::vector<int32_t>& faceLabel, const std::vector<int64_t>& componentGenus,
                      const std::vector<int64_t>& wrongSign, Certificate& cert) {
  const int32_t nf = m.numFaces(), nc = m.numComponents;
  std::vector<int64_t> genusSum(nc, 0), eulerSum(nc, 0);
  for (const CertificatePart& cp : cert.partList) {
    genusSum[cp.component] += cp.genus;
    eulerSum[cp.component] += cp.euler;
  }
  std::vector<int64_t> cutEdges(nc, 0), cutWedges(nc, 0), cutPartWedges(nc, 0);
  std::vector<char> compWedgeOnCut(comp.numWedges, 0), partWedgeOnCut(parts.numWedges, 0);
  for (int32_t h = 0; h < 3 * nf; ++h) {
    const int32_t t = m.twin[h];
    if (t < 0 || faceLabel[h / 3] == faceLabel[t / 3] || faceLabel[h / 3] < 0 || faceLabel[t / 3] < 0) continue;
    const int32_t c = m.componentOf[h / 3];
    if (h < t) ++cutEdges[c];
    const int32_t corners[2] = {h, 3 * (h / 3) + (h % 3 + 1) % 3};
    for (int32_t corner : corners) {
      if (!compWedgeOnCut[comp.cornerWedge[corner]]) {
        compWedgeOnCut[comp.cornerWedge[corner]] = 1;
        ++cutWedges[c];
      }
      if (parts.cornerWedge[corner] >= 0 && !partWedgeOnCut[parts.cornerWedge[corner]]) {
        partWedgeOnCut[parts.cornerWedge[corner]] = 1;
        ++cutPartWedges[c];
      }
    }
  }
  for (int32_t c = 0; c < nc; ++c) {
    if (componentGenus[c] == 0 || wrongSign[c] > 0) continue;
    if (genusSum[c] != componentGenus[c])
      cert.failures.push_back("O-4 genus sum: component " + str(c) + ": parts' genera sum to " + str(genusSum[c]) +
                              ", the component has genus " + str(componentGenus[c]));
    const int64_t rhs = eulerSum[c] + cutWedges[c] - cutPartWedges[c] + cutEdges[c];
    if (comp.euler(c) != rhs)
      cert.failures.push_back("O-4 Euler identity: component " + str(c) + ": chi = " + str(comp.euler(c)) +
                              " but sum chi_P + V(cut) - V(cut~) + E(cut) = " + str(rhs));
  }
}

// The checks in the order of the header comment.
Certificate verifyImpl(const CertificateInput& in) {
  Certificate cert;
  if (!in.mesh || !in.labels) {
    cert.failures.push_back(std::string("O-0 input: no ") + (in.mesh ? "labels" : "mesh") + " given");
    return cert;
  }
  const Mesh& mesh = *in.mesh;
  const std::vector<int32_t>& labels = *in.labels;
  if (!checkLabelCount(mesh, labels, cert)) return cert;
  OracleMesh m;
  if (!buildOracleMesh(mesh, labels, m, cert.failures)) return cert;
  const GroupTopology comp = groupTopology(m, m.componentOf, m.numComponents);
  const std::vector<int64_t> componentGenus = componentGenera(m, comp, cert);
  std::vector<int32_t> faceLabel(m.numFaces());
  for (int32_t f = 0; f < m.numFaces(); ++f) faceLabel[f] = labels[m.inputFace[f]];
  std::vector<int64_t> wrongSign;
  const std::map<int32_t, int32_t> labelComponent =
      checkComponentLabels(m, comp, labels, faceLabel, componentGenus, wrongSign, cert);
  std::vector<int32_t> faceGroup;
  const GroupTopology parts = checkParts(mesh, m, faceLabel, labelComponent, faceGroup, cert);
  checkBookkeeping(m, comp, parts, faceLabel, componentGenus, wrongSign, cert);
  if (in.cuts) checkCuts(in, m, comp, faceLabel, cert);
  if (in.cycles) checkCycles(in, m, comp, cert);
  if (in.terminals) checkTerminals(in, m, comp, faceLabel, cert);
  cert.ok = cert.failures.empty();
  return cert;
}

}  // namespace

Certificate verifyDecomposition(const CertificateInput& input) {
  try {
    return verifyImpl(input);
  } catch (const std::bad_alloc&) {
    Certificate cert;
    cert.failures.push_back("out of memory while verifying");
    return cert;
  } catch (const std::exception& e) {
    Certificate cert;
    cert.failures.push_back(std::string("internal error while verifying: ") + e.what());
    return cert;
  }
}

}  // namespace toricut

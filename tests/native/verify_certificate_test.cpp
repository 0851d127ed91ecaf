// The certificate accepts genuine tori decompositions and rejects the
// mutations of docs/algorithm.md §7.11, naming the failed check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "generate/generate.h"
#include "io/read.h"
#include "support/fixtures.h"
#include "verify/verify.h"

namespace toricut {
namespace {

using Loops = std::vector<std::vector<int32_t>>;

Vec3 centroid(const Mesh& m, size_t t) {
  return (1.0 / 3.0) * (m.position(m.corner(t, 0)) + m.position(m.corner(t, 1)) + m.position(m.corner(t, 2)));
}

std::vector<int32_t> labelBy(const Mesh& m, const std::function<int32_t(const Vec3&)>& f) {
  std::vector<int32_t> labels(m.numTriangles());
  for (size_t t = 0; t < m.numTriangles(); ++t) labels[t] = f(centroid(m, t));
  return labels;
}

Certificate check(const Mesh& m, const std::vector<int32_t>& labels, const Loops* cuts = nullptr,
                  const Loops* cycles = nullptr, bool arcs = true) {
  CertificateInput in;
  in.mesh = &m;
  in.labels = &labels;
  in.cuts = cuts;
  in.cycles = cycles;
  in.cutsMayBeArcs = arcs;
  return verifyDecomposition(in);
}

bool hasFailure(const Certificate& c, const std::string& needle) {
  for (const std::string& f : c.failures)
    if (f.find(needle) != std::string::npos) return true;
  return false;
}

std::string allFailures(const Certificate& c) {
  std::string s;
  for (const std::string& f : c.failures) s += f + "\n";
  return s;
}

// The label boundary chained into closed loops, by a walk written for the test
// (every cut vertex must have exactly two cut edges: disjoint simple cuts).
Loops cutLoops(const Mesh& m, const std::vector<int32_t>& labels) {
  std::map<std::pair<int32_t, int32_t>, std::vector<int32_t>> edgeFaces;
  for (size_t t = 0; t < m.numTriangles(); ++t)
    for (int i = 0; i < 3; ++i) {
      const int32_t a = m.corner(t, i), b = m.corner(t, (i + 1) % 3);
      edgeFaces[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int32_t>(t));
    }
  std::map<int32_t, std::vector<int32_t>> nbr;
  for (const auto& ef : edgeFaces)
    if (ef.second.size() == 2 && labels[ef.second[0]] != labels[ef.second[1]]) {
      nbr[ef.first.first].push_back(ef.first.second);
      nbr[ef.first.second].push_back(ef.first.first);
    }
  Loops loops;
  std::map<int32_t, bool> used;
  for (const auto& vn : nbr) {
    if (used[vn.first]) continue;
    std::vector<int32_t> loop = {vn.first};
    used[vn.first] = true;
    int32_t prev = -1, cur = vn.first;
    while (true) {
      const auto& n = nbr[cur];
      const int32_t next = n[0] != prev ? n[0] : n[1];
      if (next == vn.first || used[next]) break;
      loop.push_back(next);
      used[next] = true;
      prev = cur;
      cur = next;
    }
    loops.push_back(loop);
  }
  return loops;
}

// The label boundary split into pieces at junctions (cut vertices of degree
// != 2): arcs between junctions, then the remaining closed loops.
Loops cutPiecesForTest(const Mesh& m, const std::vector<int32_t>& labels) {
  std::map<std::pair<int32_t, int32_t>, std::vector<int32_t>> edgeFaces;
  for (size_t t = 0; t < m.numTriangles(); ++t)
    for (int i = 0; i < 3; ++i) {
      const int32_t a = m.corner(t, i), b = m.corner(t, (i + 1) % 3);
      edgeFaces[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int32_t>(t));
    }
  std::map<int32_t, std::vector<int32_t>> nbr;
  for (const auto& ef : edgeFaces)
    if (ef.second.size() == 2 && labels[ef.second[0]] != labels[ef.second[1]]) {
      nbr[ef.first.first].push_back(ef.first.second);
      nbr[ef.first.second].push_back(ef.first.first);
    }
  std::map<std::pair<int32_t, int32_t>, bool> used;
  auto key = [](int32_t a, int32_t b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  Loops pieces;
  auto walk = [&](int32_t from, int32_t to) {
    std::vector<int32_t> piece = {from};
    used[key(from, to)] = true;
    int32_t prev = from, cur = to;
    while (nbr[cur].size() == 2 && cur != from) {
      piece.push_back(cur);
      const int32_t next = nbr[cur][0] != prev ? nbr[cur][0] : nbr[cur][1];
      if (used[key(cur, next)]) break;
      used[key(cur, next)] = true;
      prev = cur;
      cur = next;
    }
    if (nbr[cur].size() != 2) piece.push_back(cur);  // ends on a junction
    pieces.push_back(piece);
  };
  for (const auto& vn : nbr)
    if (vn.second.size() != 2)
      for (int32_t w : vn.second)
        if (!used[key(vn.first, w)]) walk(vn.first, w);
  for (const auto& vn : nbr)
    for (int32_t w : vn.second)
      if (!used[key(vn.first, w)]) walk(vn.first, w);
  return pieces;
}

// Vertices selected by `keep`, ordered by angle around `axisPoint` in the plane
// spanned by coordinates (c0, c1): a closed lattice loop on the plate.
std::vector<int32_t> angularLoop(const Mesh& m, const std::function<bool(const Vec3&)>& keep, int c0, int c1, double a0,
                                 double a1) {
  std::vector<std::pair<double, int32_t>> v;
  for (size_t i = 0; i < m.numVertices(); ++i) {
    const Vec3 p = m.position(i);
    if (keep(p)) v.push_back({std::atan2(p[c1] - a1, p[c0] - a0), static_cast<int32_t>(i)});
  }
  std::sort(v.begin(), v.end());
  std::vector<int32_t> loop;
  for (const auto& x : v) loop.push_back(x.second);
  return loop;
}

// 2-hole plate (s = 4, h = 0.5): x in [-2.5, 2.5], y in [-1.5, 1.5]; holes are
// the cells [-1.5,-0.5] x [-0.5,0.5] and [0.5,1.5] x [-0.5,0.5].
Loops plateCycles(const Mesh& m, bool dependent) {
  const double h = 0.5;
  auto rim = [&](double cx) {  // top-skin loop around a hole: a tunnel-type cycle
    return angularLoop(
        m, [&](const Vec3& p) { return p[2] == h && std::max(std::fabs(p[0] - cx), std::fabs(p[1])) == 0.5; }, 0, 1, cx,
        0.0);
  };
  auto meridian = [&](double x, double yc) {  // around the rim bar y in [yc-0.5, yc+0.5] at x
    return angularLoop(
        m, [&](const Vec3& p) { return p[0] == x && std::max(std::fabs(p[1] - yc) / 0.5, std::fabs(p[2]) / h) == 1.0; },
        1, 2, yc, 0.0);
  };
  // With `dependent`, the second meridian goes around the other bar of the
  // first hole: homologous to the first meridian, so the rank drops to 3.
  return {rim(-1.0), rim(1.0), meridian(-1.0, 1.0), dependent ? meridian(-1.0, -1.0) : meridian(1.0, 1.0)};
}

// ---------------------------------------------------------------- accepted

TEST(Certificate, AcceptsATorusAsOnePartWithItsMeridianAndLongitude) {
  const Mesh m = makeTorus(2.0, 0.6, 24, 12);
  const std::vector<int32_t> labels(m.numTriangles(), 7);
  Loops cycles(2);
  for (int j = 0; j < 12; ++j) cycles[0].push_back(j);       // meridian i = 0 (vertex i*nv + j)
  for (int i = 0; i < 24; ++i) cycles[1].push_back(i * 12);  // longitude j = 0
  const Loops noCuts;
  const Certificate c = check(m, labels, &noCuts, &cycles);
  EXPECT_TRUE(c.ok) << allFailures(c);
  EXPECT_EQ(c.inputGenus, 1);
  EXPECT_EQ(c.parts, 1);
  ASSERT_EQ(c.partList.size(), 1u);
  EXPECT_EQ(c.partList[0].label, 7);
  EXPECT_EQ(c.partList[0].genus, 1);
  EXPECT_EQ(c.partList[0].boundaryLoops, 0);
  EXPECT_TRUE(c.partList[0].connected);
  EXPECT_EQ(c.cycleRank, 2);
  EXPECT_TRUE(c.cyclesIndependent);
  // Area of the torus: 4 pi^2 R r, approached from below by the inscribed mesh.
  EXPECT_NEAR(c.partList[0].area, 4 * M_PI * M_PI * 2.0 * 0.6, 0.05 * 4 * M_PI * M_PI * 1.2);
}

TEST(Certificate, AcceptsTheTwoHolePlateSplitInTheMiddleOfTheBar) {
  const Mesh m = makeHolePlate(2);
  const auto labels = labelBy(m, [](const Vec3& p) { return p[0] < 0 ? 0 : 1; });
  const Loops cuts = cutLoops(m, labels);
  ASSERT_EQ(cuts.size(), 1u);
  const Loops cycles = plateCycles(m, false);
  const Certificate c = check(m, labels, &cuts, &cycles);
  EXPECT_TRUE(c.ok) << allFailures(c);
  EXPECT_EQ(c.inputGenus, 2);
  ASSERT_EQ(c.partList.size(), 2u);
  for (const CertificatePart& p : c.partList) {
    EXPECT_EQ(p.genus, 1);
    EXPECT_EQ(p.boundaryLoops, 1);
    EXPECT_EQ(p.euler, -1);
    EXPECT_TRUE(p.connected);
  }
  EXPECT_EQ(c.cycleRank, 4);
  EXPECT_TRUE(c.cutsClosed);
}

// O-7e: the hole rims as terminals, one inside each half of the two-hole plate.
Certificate checkTerminals(const Mesh& m, const std::vector<int32_t>& labels, const Loops& terminals) {
  CertificateInput in;
  in.mesh = &m;
  in.labels = &labels;
  in.terminals = &terminals;
  return verifyDecomposition(in);
}

TEST(Certificate, AcceptsOneTerminalRimInsideEachPart) {
  const Mesh m = makeHolePlate(2);
  const auto labels = labelBy(m, [](const Vec3& p) { return p[0] < 0 ? 0 : 1; });
  const Loops cycles = plateCycles(m, false);
  const Certificate c = checkTerminals(m, labels, {cycles[0], cycles[1]});
  EXPECT_TRUE(c.ok) << allFailures(c);
  EXPECT_TRUE(c.terminalsOk);
}

TEST(Certificate, RejectsTwoTerminalsInOnePart) {
  const Mesh m = makeHolePlate(2);
  // Cut at x = 1.75, right of the second hole: both rims lie in part 0.
  const auto labels = labelBy(m, [](const Vec3& p) { return p[0] < 1.75 ? 0 : 1; });
  const Loops cycles = plateCycles(m, false);
  const Certificate c = checkTerminals(m, labels, {cycles[0], cycles[1]});
  EXPECT_FALSE(c.terminalsOk);
  EXPECT_TRUE(hasFailure(c, "O-7e terminals: terminal 1 lies in part 0 with terminal 0")) << allFailures(c);
}

TEST(Certificate, RejectsATerminalThatRunsAlongACut) {
  const Mesh m = makeHolePlate(2);
  // Cut through the first hole's rim (x = -1): that terminal has faces of both parts.
  const auto labels = labelBy(m, [](const Vec3& p) { return p[0] < -1.0 ? 0 : 1; });
  const Loops cycles = plateCycles(m, false);
  const Certificate c = checkTerminals(m, labels, {cycles[0], cycles[1]});
  EXPECT_FALSE(c.terminalsOk);
  EXPECT_TRUE(hasFailure(c, "terminal 0 does not lie inside one part")) << allFailures(c);
}

TEST(Certificate, AcceptsAChainOfThreeToriSplitOnTheTubes) {
  const Mesh m = makeTorusChain(3);
  const auto labels = labelBy(m, [](const Vec3& p) { return p[0] < -3 ? 0 : p[0] > 3 ? 2 : 1; });
  const Loops cuts = cutLoops(m, labels);
  EXPECT_EQ(cuts.size(), 2u);
  const Certificate c = check(m, labels, &cuts);
  EXPECT_TRUE(c.ok) << allFailures(c);
  EXPECT_EQ(c.inputGenus, 3);
  EXPECT_EQ(c.parts, 3);
}

TEST(Certificate, AcceptsTheDumbbellCutAtItsMirrorPlane) {
  const Mesh m = makeDumbbell();
  const auto labels = labelBy(m, [](const Vec3& p) { return p[0] < 0 ? 3 : 5; });
  const Loops cuts = cutLoops(m, labels);
  const Certificate c = check(m, labels, &cuts, nullptr, /*arcs=*/false);
  EXPECT_TRUE(c.ok) << allFailures(c);
}

TEST(Certificate, AcceptsAGenusZeroBoxLabelledMinusOne) {
  const Mesh m = makeHolePlate(0);
  const Certificate c = check(m, std::vector<int32_t>(m.numTriangles(), -1));
  EXPECT_TRUE(c.ok) << allFailures(c);
  EXPECT_EQ(c.inputGenus, 0);
  EXPECT_EQ(c.parts, 0);
}

TEST(Certificate, WeldsSeamDuplicatedVerticesItself) {
  // Torus whose faces on one side of the seam i = 0 use copies of the seam
  // vertices: unwelded it would be an annulus (genus 0, 2 boundary loops).
  Mesh m = makeTorus(2.0, 0.6, 16, 8);
  const int32_t nv = static_cast<int32_t>(m.numVertices());
  for (int j = 0; j < 8; ++j) {
    const Vec3 p = m.position(j);
    m.positions.insert(m.positions.end(), p.begin(), p.end());
  }
  for (size_t t = 0; t < m.numTriangles(); ++t) {
    bool lastColumn = false;
    for (int i = 0; i < 3; ++i) lastColumn = lastColumn || m.corner(t, i) >= 15 * 8;
    if (lastColumn)
      for (int i = 0; i < 3; ++i)
        if (m.triangles[3 * t + i] < 8) m.triangles[3 * t + i] += nv;
  }
  const Certificate c = check(m, std::vector<int32_t>(m.numTriangles(), 0));
  EXPECT_TRUE(c.ok) << allFailures(c);
  EXPECT_EQ(c.inputGenus, 1);
}

TEST(Certificate, AcceptsTwoDisjointToriWithOneLabelEach) {
  Mesh m = makeTorus(), b = makeTorus();
  const int32_t off = static_cast<int32_t>(m.numVertices());
  for (size_t v = 0; v < b.numVertices(); ++v) b.positions[3 * v] += 10.0;
  m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
  for (int32_t i : b.triangles) m.triangles.push_back(i + off);
  std::vector<int32_t> labels(m.numTriangles(), 0);
  std::fill(labels.begin() + labels.size() / 2, labels.end(), 1);
  const Certificate ok = check(m, labels);
  EXPECT_TRUE(ok.ok) << allFailures(ok);
  EXPECT_EQ(ok.inputGenus, 2);
  // One label for both components is shared across components and too few per component... rejected.
  const Certificate shared = check(m, std::vector<int32_t>(m.numTriangles(), 0));
  EXPECT_FALSE(shared.ok);
  EXPECT_TRUE(hasFailure(shared, "is used in component 0 and in component 1")) << allFailures(shared);
  EXPECT_TRUE(hasFailure(shared, "O-2")) << allFailures(shared);
}

TEST(Certificate, AcceptsDroppedDegenerateFacesLabelledMinusTwo) {
  Mesh m = makeTorus(2.0, 0.6, 12, 6);
  m.triangles.insert(m.triangles.end(), {0, 0, 1});
  std::vector<int32_t> labels(m.numTriangles(), 0);
  labels.back() = -2;
  EXPECT_TRUE(check(m, labels).ok);
  labels.back() = 0;
  const Certificate c = check(m, labels);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(hasFailure(c, "degenerate after welding")) << allFailures(c);
  labels.back() = -2;
  labels[0] = -2;  // a real face cannot be dropped
  EXPECT_TRUE(hasFailure(check(m, labels), "neither degenerate, nor a duplicate"));
}

TEST(Certificate, AcceptsADroppedTwoSidedPairButNotAFaceOfOneOrientationOnly) {
  Mesh m = makeTorus(2.0, 0.6, 12, 6);
  const int32_t n = int32_t(m.numVertices());
  m.positions.insert(m.positions.end(), {10, 0, 0, 11, 0, 0, 10, 1, 0});
  m.triangles.insert(m.triangles.end(), {n, n + 1, n + 2, n, n + 2, n + 1});  // a two-sided sheet
  std::vector<int32_t> labels(m.numTriangles(), 0);
  labels[labels.size() - 1] = labels[labels.size() - 2] = -2;
  EXPECT_TRUE(check(m, labels).ok) << allFailures(check(m, labels));
  m.triangles.resize(m.triangles.size() - 3);  // only one orientation left: it may not be dropped
  labels.pop_back();
  EXPECT_TRUE(hasFailure(check(m, labels), "nor in a two-sided pair")) << allFailures(check(m, labels));
}

TEST(Certificate, AcceptsTouchingCutsOfATwoByTwoPlateAsArcsBetweenJunctions) {
  const Mesh m = makeGridPlate(2, 2, 4, 2);
  const auto labels = labelBy(m, [](const Vec3& p) { return (p[0] < 0 ? 0 : 1) + (p[1] < 0 ? 0 : 2); });
  const Loops arcs = cutPiecesForTest(m, labels);
  EXPECT_EQ(arcs.size(), 4u);  // x = 0 and y = 0 loops meet at the top and bottom centres
  const Certificate c = check(m, labels, &arcs, nullptr, /*arcs=*/true);
  EXPECT_TRUE(c.ok) << allFailures(c);
  EXPECT_EQ(c.inputGenus, 4);
  ASSERT_EQ(c.partList.size(), 4u);
  for (const CertificatePart& p : c.partList) {
    EXPECT_EQ(p.genus, 1);
    EXPECT_EQ(p.boundaryLoops, 1);
  }
  // Closed loops only: arcs are rejected.
  const Certificate strict = check(m, labels, &arcs, nullptr, /*arcs=*/false);
  EXPECT_FALSE(strict.ok);
  EXPECT_TRUE(hasFailure(strict, "is not closed")) << allFailures(strict);
}

TEST(Certificate, ConesBoundaryLoopsOfAPlateWithAPunchedHole) {
  // Remove the top-skin faces over part of the rim bar y in [1, 1.5], x in [-2, -1.75]:
  // genus stays 2, one boundary loop, and the decomposition and cycles stay valid.
  const Mesh full = makeHolePlate(2);
  Mesh m = full;
  m.triangles.clear();
  for (size_t t = 0; t < full.numTriangles(); ++t) {
    const Vec3 c = centroid(full, t);
    if (c[2] > 0.49 && c[0] > -2.0 && c[0] < -1.75 && c[1] > 1.0) continue;
    m.triangles.insert(m.triangles.end(), full.triangles.begin() + 3 * t, full.triangles.begin() + 3 * t + 3);
  }
  ASSERT_LT(m.numTriangles(), full.numTriangles());
  const auto labels = labelBy(m, [](const Vec3& p) { return p[0] < 0 ? 0 : 1; });
  const Loops cuts = cutLoops(m, labels);
  const Loops cycles = plateCycles(m, false);
  const Certificate c = check(m, labels, &cuts, &cycles);
  EXPECT_TRUE(c.ok) << allFailures(c);
  EXPECT_EQ(c.inputGenus, 2);
  EXPECT_EQ(c.cycleRank, 4);
  ASSERT_EQ(c.partList.size(), 2u);
  EXPECT_EQ(c.partList[0].boundaryLoops, 2);  // the cut and the punched hole
  EXPECT_EQ(c.partList[0].genus, 1);
  // A loop around the punched hole is null-homologous on the coned surface.
  Loops withHoleLoop = cycles;
  withHoleLoop[3] = angularLoop(
      m,
      [](const Vec3& p) {
        return p[2] == 0.5 && p[0] >= -2.0 && p[0] <= -1.75 && p[1] >= 1.0 && p[1] <= 1.5 &&
               (p[0] == -2.0 || p[0] == -1.75 || p[1] == 1.0 || p[1] == 1.5);
      },
      0, 1, -1.875, 1.25);
  const Certificate d = check(m, labels, nullptr, &withHoleLoop);
  EXPECT_TRUE(hasFailure(d, "GF(2) rank 3 < 2g = 4")) << allFailures(d);
}

TEST(Certificate, SplitsAVertexSharedByTwoToriIntoTwoComponents) {
  // Two tori welded at one vertex (a bow-tie): two components of genus 1.
  Mesh m = makeTorus(2.0, 0.6, 16, 8), b = makeTorus(2.0, 0.6, 16, 8);
  const Vec3 p0 = m.position(0);  // (2.6, 0, 0); mirror b so its vertex 0 lands there too
  for (size_t v = 0; v < b.numVertices(); ++v) b.positions[3 * v] = 2 * p0[0] - b.positions[3 * v];
  for (size_t t = 0; t < b.numTriangles(); ++t) std::swap(b.triangles[3 * t + 1], b.triangles[3 * t + 2]);
  const int32_t off = static_cast<int32_t>(m.numVertices());
  m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
  for (int32_t i : b.triangles) m.triangles.push_back(i + off);  // vertex off+0 welds onto vertex 0
  std::vector<int32_t> labels(m.numTriangles(), 0);
  std::fill(labels.begin() + labels.size() / 2, labels.end(), 1);
  const Certificate c = check(m, labels);
  EXPECT_TRUE(c.ok) << allFailures(c);
  EXPECT_EQ(c.inputGenus, 2);
  EXPECT_EQ(c.parts, 2);
  // A cycle through the pinch vertex from one torus into the other is no closed loop of one surface.
  Loops cycles(4);
  for (int j = 0; j < 8; ++j) cycles[0].push_back(j);
  for (int i = 0; i < 16; ++i) cycles[1].push_back(i * 8);
  for (int j = 0; j < 8; ++j) cycles[2].push_back(j == 0 ? 0 : off + j);
  for (int i = 0; i < 16; ++i) cycles[3].push_back(i == 0 ? 0 : off + i * 8);
  EXPECT_TRUE(check(m, labels, nullptr, &cycles).ok) << allFailures(check(m, labels, nullptr, &cycles));
  Loops crossing = cycles;
  crossing[3] = {0, 1, 9, 8, 0, off + 1, off + 9, off + 8};  // a square on A, then one on B, through vertex 0
  EXPECT_TRUE(hasFailure(check(m, labels, nullptr, &crossing), "pinched vertex"));
}

// ------------------------------------------------ rejected (docs/algorithm.md §7.11)

TEST(Certificate, RejectsMergedLabelsAsAGenusTwoPart) {
  const Mesh m = makeTorusChain(3);
  const auto labels = labelBy(m, [](const Vec3& p) { return p[0] < -3 ? 0 : 1; });
  const Certificate c = check(m, labels);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(hasFailure(c, "has 2 parts, expected 3")) << allFailures(c);
  EXPECT_TRUE(hasFailure(c, "O-3 part genus: component 0, part 1")) << allFailures(c);
  EXPECT_TRUE(hasFailure(c, "has genus 2")) << allFailures(c);
}

TEST(Certificate, RejectsAPartSplitIntoGenusZeroPieces) {
  // Left part of the 2-hole plate cut again at x = -1 (through both bars
  // beside hole 1): two genus-0 pieces instead of one torus.
  const Mesh m = makeHolePlate(2);
  const auto labels = labelBy(m, [](const Vec3& p) { return p[0] < -1 ? 2 : p[0] < 0 ? 0 : 1; });
  const Certificate c = check(m, labels);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(hasFailure(c, "part 2 (")) << allFailures(c);
  EXPECT_TRUE(hasFailure(c, "has genus 0 (chi = 0, b = 2)")) << allFailures(c);  // the annulus x < -1
  EXPECT_TRUE(hasFailure(c, "has 3 parts, expected 2")) << allFailures(c);
}

TEST(Certificate, RejectsSwappedFarFacesAsDisconnectedParts) {
  const Mesh m = makeHolePlate(2);
  auto labels = labelBy(m, [](const Vec3& p) { return p[0] < 0 ? 0 : 1; });
  size_t left = 0, right = 0;
  for (size_t t = 0; t < m.numTriangles(); ++t) {
    if (centroid(m, t)[0] < centroid(m, left)[0]) left = t;
    if (centroid(m, t)[0] > centroid(m, right)[0]) right = t;
  }
  std::swap(labels[left], labels[right]);
  const Certificate c = check(m, labels);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(hasFailure(c, "O-2 connectivity: component 0, part 0")) << allFailures(c);
  EXPECT_TRUE(hasFailure(c, "falls into 2 edge-connected pieces")) << allFailures(c);
  EXPECT_FALSE(c.partList[0].connected);
}

TEST(Certificate, RejectsAPlaneThroughTheHolesAsGenusZeroParts) {
  const Mesh m = makeHolePlate(2);
  const auto labels = labelBy(m, [](const Vec3& p) { return p[1] < 0 ? 0 : 1; });
  const Certificate c = check(m, labels);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(hasFailure(c, "part 0 (")) << allFailures(c);
  EXPECT_TRUE(hasFailure(c, "has genus 0")) << allFailures(c);
  for (const CertificatePart& p : c.partList) EXPECT_EQ(p.genus, 0);
}

TEST(Certificate, RejectsTheTopSkinAsAPart) {
  const Mesh m = makeHolePlate(2);
  const auto labels = labelBy(m, [](const Vec3& p) { return p[2] > 0.49 ? 0 : 1; });
  const Certificate c = check(m, labels);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(hasFailure(c, "part 0 (")) << allFailures(c);
  EXPECT_TRUE(hasFailure(c, "has genus 0 (chi = -1, b = 3)")) << allFailures(c);
}

TEST(Certificate, RejectsAWrongNumberOfLabels) {
  const Mesh m = makeHolePlate(2);
  std::vector<int32_t> labels = labelBy(m, [](const Vec3& p) { return p[0] < 0 ? 0 : 1; });
  labels.pop_back();
  const Certificate c = check(m, labels);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(hasFailure(c, "O-1 labels: " + std::to_string(labels.size()) + " labels for")) << allFailures(c);
  const Certificate one = check(m, std::vector<int32_t>(m.numTriangles(), 0));
  EXPECT_TRUE(hasFailure(one, "has 1 parts, expected 2")) << allFailures(one);
}

TEST(Certificate, RejectsAGenusZeroComponentWithAPartLabel) {
  const Mesh m = makeHolePlate(0);
  const Certificate c = check(m, std::vector<int32_t>(m.numTriangles(), 0));
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(hasFailure(c, "faces labelled other than -1")) << allFailures(c);
  // And a genus >= 1 component must not carry -1.
  const Mesh t = makeTorus();
  EXPECT_TRUE(hasFailure(check(t, std::vector<int32_t>(t.numTriangles(), -1)), "faces labelled -1"));
}

TEST(Certificate, RejectsDependentCycles) {
  const Mesh m = makeHolePlate(2);
  const auto labels = labelBy(m, [](const Vec3& p) { return p[0] < 0 ? 0 : 1; });
  Loops cycles = plateCycles(m, false);
  cycles[1] = cycles[0];  // duplicate one tunnel in place of another
  Certificate c = check(m, labels, nullptr, &cycles);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.cycleRank, 3);
  EXPECT_FALSE(c.cyclesIndependent);
  EXPECT_TRUE(hasFailure(c, "GF(2) rank 3 < 2g = 4")) << allFailures(c);
  // Homologous but not identical: meridians around both bars beside hole 1.
  cycles = plateCycles(m, true);
  c = check(m, labels, nullptr, &cycles);
  EXPECT_TRUE(hasFailure(c, "GF(2) rank 3 < 2g = 4")) << allFailures(c);
  // Too few cycles.
  cycles.pop_back();
  EXPECT_TRUE(hasFailure(check(m, labels, nullptr, &cycles), "3 cycles reported for genus 2"));
}

TEST(Certificate, RejectsCyclesThatAreNotClosedEdgeLoops) {
  const Mesh m = makeTorus(2.0, 0.6, 24, 12);
  const std::vector<int32_t> labels(m.numTriangles(), 0);
  Loops cycles(2);
  for (int j = 0; j < 12; ++j) cycles[0].push_back(j);
  for (int i = 0; i < 24; ++i) cycles[1].push_back(i * 12);
  Loops open = cycles;
  open[0].pop_back();  // vertex 10 is not adjacent to vertex 0
  EXPECT_TRUE(hasFailure(check(m, labels, nullptr, &open), "O-7a cycles: cycle 0 (11 vertices) is not closed"));
  Loops jump = cycles;
  jump[1][5] = 100;  // not adjacent to its neighbours
  EXPECT_TRUE(hasFailure(check(m, labels, nullptr, &jump), "are not joined by a mesh edge"));
  Loops bad = cycles;
  bad[1][0] = 100000;
  EXPECT_TRUE(hasFailure(check(m, labels, nullptr, &bad), "out of range"));
}

TEST(Certificate, RejectsCutsThatAreNotChainsOfCutEdges) {
  const Mesh m = makeHolePlate(2);
  const auto labels = labelBy(m, [](const Vec3& p) { return p[0] < 0 ? 0 : 1; });
  const Loops good = cutLoops(m, labels);
  ASSERT_TRUE(check(m, labels, &good, nullptr, false).ok);
  // Not made of mesh edges: skip every other vertex.
  Loops sparse(1);
  for (size_t i = 0; i < good[0].size(); i += 2) sparse[0].push_back(good[0][i]);
  Certificate c = check(m, labels, &sparse);
  EXPECT_FALSE(c.ok);
  EXPECT_FALSE(c.cutsClosed);
  EXPECT_TRUE(hasFailure(c, "are not joined by a mesh edge")) << allFailures(c);
  // Not closed: half of the loop, in strict (closed-only) mode and in arc mode.
  Loops half(1, std::vector<int32_t>(good[0].begin(), good[0].begin() + good[0].size() / 2));
  EXPECT_TRUE(hasFailure(check(m, labels, &half, nullptr, false), "is not closed"))
      << allFailures(check(m, labels, &half, nullptr, false));
  c = check(m, labels, &half, nullptr, true);
  EXPECT_TRUE(hasFailure(c, "lies on no other cut")) << allFailures(c);
  EXPECT_TRUE(hasFailure(c, "cut edges in no cut")) << allFailures(c);
  // Mesh edges, closed, but not on the label boundary: a loop around a hole rim.
  Loops rim(1, plateCycles(m, false)[0]);
  c = check(m, labels, &rim);
  EXPECT_TRUE(hasFailure(c, "not a cut edge")) << allFailures(c);
  // The same cut reported twice.
  Loops twice = {good[0], good[0]};
  EXPECT_TRUE(hasFailure(check(m, labels, &twice), "in more than one"));
}

TEST(Certificate, RejectsNonManifoldAndNonOrientableInput) {
  Mesh m = makeTorus(2.0, 0.6, 12, 6);
  m.triangles.insert(m.triangles.end(), {0, 1, 50});  // third face on edge (0,1)
  Certificate c = check(m, std::vector<int32_t>(m.numTriangles(), 0));
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(hasFailure(c, "O-0 manifold")) << allFailures(c);
  // Moebius strip: a 5-quad band glued with a half twist.
  Mesh strip;
  const int n = 5;
  for (int i = 0; i < n; ++i)
    for (int s = -1; s <= 1; s += 2) {
      const double u = 2 * M_PI * i / n, w = 0.3 * s;
      const double r = 1 + w * std::cos(u / 2);
      strip.positions.insert(strip.positions.end(), {r * std::cos(u), r * std::sin(u), w * std::sin(u / 2)});
    }
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i, b = 2 * i + 1;
    const int c2 = i + 1 < n ? 2 * (i + 1) : 1, d = i + 1 < n ? 2 * (i + 1) + 1 : 0;  // twisted closure
    strip.triangles.insert(strip.triangles.end(), {a, c2, d, a, d, b});
  }
  c = check(strip, std::vector<int32_t>(strip.numTriangles(), -1));
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(hasFailure(c, "not orientable")) << allFailures(c);
}

TEST(Certificate, RejectsTheTrivialLabellingOfARealDoubleTorus) {
  const std::string path = testing::cgalMesh("eight.off");
  TORICUT_REQUIRE_CGAL(path);
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readMeshFile(path, {}, m, info).ok());
  const Certificate c = check(m, std::vector<int32_t>(m.numTriangles(), 0));
  EXPECT_EQ(c.inputGenus, 2);
  EXPECT_TRUE(hasFailure(c, "has 1 parts, expected 2")) << allFailures(c);
  EXPECT_TRUE(hasFailure(c, "has genus 2")) << allFailures(c);
}

}  // namespace
}  // namespace toricut

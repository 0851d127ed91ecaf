// The certificate (docs/algorithm.md §7), written independently of the
// decomposition stages: it re-derives the topology of the input from the
// triangles alone and checks the claimed labels and cycles.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace toricut {

struct CertificatePart {
  int32_t label = 0;
  int32_t component = 0;
  int32_t faces = 0;
  int32_t euler = 0;
  int32_t boundaryLoops = 0;
  int32_t genus = 0;
  bool connected = false;
  double area = 0;
};

struct Certificate {
  bool ok = false;
  int32_t inputGenus = 0;  // sum over components
  int32_t parts = 0;       // distinct labels >= 0
  std::vector<CertificatePart> partList;
  bool cutsClosed = true;         // every reported cut is a closed loop of mesh edges
  bool cyclesIndependent = true;  // the 2g reported cycles have GF(2) rank 2g (true if none given)
  int32_t cycleRank = 0;
  // O-7e, when terminals are given: one terminal loop inside each part (no
  // terminal on a cut, no two in one part), pairwise vertex-disjoint, GF(2)-independent.
  bool terminalsOk = true;
  std::vector<std::string> failures;  // each names the check, the part/cycle and the measured values
};

struct CertificateInput {
  // The mesh the labels refer to (the input, welded exactly by position; or the refined mesh).
  const Mesh* mesh = nullptr;
  // Per triangle: part label >= 0; -1 = face of a genus-0 component; -2 = dropped degenerate face.
  const std::vector<int32_t>* labels = nullptr;
  // Optional: closed vertex loops claimed to be cut cycles (pieces may be arcs
  // ending on another cut in touching mode: set cutsMayBeArcs).
  const std::vector<std::vector<int32_t>>* cuts = nullptr;
  bool cutsMayBeArcs = true;
  // Optional, per cut: 1 closed loop, 0 open arc. Without it a cut is closed when
  // its first vertex is repeated at the end or its end vertices are adjacent.
  const std::vector<uint8_t>* cutClosed = nullptr;
  // Optional: the 2g tunnel + handle cycles (vertex loops), checked for GF(2) independence.
  const std::vector<std::vector<int32_t>>* cycles = nullptr;
  // Optional: the g terminal loops the parts were cut around (O-7e).
  const std::vector<std::vector<int32_t>>* terminals = nullptr;
};

// Never throws; malformed claims (wrong label count, bad vertex ids) are failures.
Certificate verifyDecomposition(const CertificateInput& input);

}  // namespace toricut

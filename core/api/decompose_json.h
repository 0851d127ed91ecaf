// JSON for the decomposition (README "decompose JSON schema"), shared by the
// CLI and the WASM binding so both print the same document.
#pragma once

#include <string>

#include "decompose/decompose.h"
#include "io/read.h"
#include "mesh/status.h"
#include "topology/prepare.h"

namespace toricut {

struct DecomposeRequest {
  DecomposeOptions options;
  double weldTolerance = 0;
  bool includeMesh = false;  // write `mesh` even when not refined (for checkers: scripts/decompose-folder.py)
};

// Parses {"alpha","beta","disjoint","weldTolerance","maxIterations","maxRefinements",
// "includeMesh","trace"}; unknown keys are errors. With "trace", the document
// (also a failure's) carries "trace": the seed and min-cut stages' diagnostics.
Status parseDecomposeOptions(const std::string& json, DecomposeRequest& out);

// {"ok":true, ...}. `status` is the decompose() status: for VerifyFailed the
// document is {"ok":false, "code", "message", "certificate", ...} with the result.
// `prepared`: prepareForDecomposition() of the welded input (topology/prepare.h),
// run before decompose(); it gives "repaired" (the whole input and per
// component) and the repair warnings, after the reader's and before decompose()'s.
std::string resultToJson(const Status& status, const DecomposeResult& result, const ReadInfo& info,
                         const DecomposeRequest& request, const PreparedMesh* prepared = nullptr);

std::string errorJson(const Status& status);

}  // namespace toricut

// Shared helper for the native tests: an independent topology count of one
// labelled part, from its own faces only (no core code involved).
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace toricut::testing {

// Independent count: the faces of one label as their own surface, cut open at
// vertices where the part touches itself (one vertex copy per fan).
struct PartCount {
  int components = 0, genus = 0, boundary = 0;
};

PartCount countPart(const Mesh& m, const std::vector<int32_t>& labels, int32_t label);

}  // namespace toricut::testing

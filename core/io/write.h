// Mesh writers: OBJ, OFF (text), binary STL, binary little-endian PLY, and a
// GLB of the decomposition (one node + mesh per torus label), plus writeFile.
// Text writers print coordinates with 17 significant digits, so reading the
// output back gives bit-identical doubles; STL and GLB store float32.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/status.h"

namespace toricut {

std::string writeObj(const Mesh& mesh);
std::string writeOff(const Mesh& mesh);
std::vector<uint8_t> writeBinaryStl(const Mesh& mesh);  // facet normals from the winding
std::vector<uint8_t> writePly(const Mesh& mesh);        // binary_little_endian, double x y z, int indices

// GLB with one node + mesh per label >= 0, named "torus_<label>" (triangles with
// that label, vertices compacted in order of first use), a material whose
// baseColorFactor is colors[label] (a fixed golden-angle palette where colors is
// shorter), and a per-vertex float attribute _TORUS_ID = label. Triangles with a
// label < 0 (or beyond labels.size()) go to a grey node "rest" if there are any.
std::vector<uint8_t> writePartsGlb(const Mesh& mesh, const std::vector<int32_t>& labels,
                                   const std::vector<std::array<float, 3>>& colors);

Status writeFile(const std::string& path, const std::string& contents);
Status writeFile(const std::string& path, const std::vector<uint8_t>& contents);

}  // namespace toricut

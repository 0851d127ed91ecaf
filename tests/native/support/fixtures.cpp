#include "support/fixtures.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <fstream>
#include <iterator>

#include "io/read.h"

namespace toricut::testing {

static bool exists(const std::string& p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0;
}

std::string cgalMeshDir() { return exists(TORICUT_CGAL_MESHES) ? std::string(TORICUT_CGAL_MESHES) : std::string(); }

std::string cgalMesh(const std::string& name) {
  const std::string p = std::string(TORICUT_CGAL_MESHES) + "/" + name;
  return exists(p) ? p : std::string();
}

std::string fixture(const std::string& name) { return std::string(TORICUT_FIXTURES) + "/" + name; }

std::vector<uint8_t> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void expectByteFlipsAreSafe(const std::vector<uint8_t>& sample, const std::string& fileName, int trials, int flips,
                            uint32_t& state) {
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<uint8_t> mutated = sample;
    for (int k = 0; k < flips; ++k) {
      state = state * 1664525u + 1013904223u;
      mutated[(state >> 8) % mutated.size()] = uint8_t(state >> 24);
    }
    Mesh m;
    ReadInfo info;
    if (readMesh(mutated.data(), mutated.size(), fileName, {}, m, info).ok()) {
      for (int32_t v : m.triangles) EXPECT_LT(size_t(v), m.numVertices());
    }
  }
}

}  // namespace toricut::testing

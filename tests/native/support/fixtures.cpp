#include "support/fixtures.h"

#include <fstream>
#include <iterator>
#include <sys/stat.h>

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

}  // namespace toricut::testing

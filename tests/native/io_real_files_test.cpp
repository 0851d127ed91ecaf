// Real files: every libcgal-demo mesh (.off / .ply / .stl) reads, except the
// few that are genuinely malformed (listed with the reason); and, when present,
// the exploration meshes of /work/shared/meshes match their stats.json counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "io/read.h"
#include "support/fixtures.h"

namespace toricut {
namespace {

namespace fs = std::filesystem;

// Checks the invariants every successful read must satisfy.
void expectWellFormed(const Mesh& m, const ReadInfo& info, const std::string& name) {
  EXPECT_GT(m.numTriangles(), 0u) << name;
  EXPECT_EQ(int64_t(m.numTriangles()), info.triangles) << name;
  EXPECT_EQ(int64_t(m.numVertices()) + info.mergedVertices, info.fileVertices) << name;
  for (int32_t v : m.triangles) ASSERT_TRUE(v >= 0 && size_t(v) < m.numVertices()) << name;
  for (double c : m.positions) ASSERT_TRUE(std::isfinite(c)) << name;
}

// libcgal-demo files that are malformed on purpose or by accident, with the
// code the reader must give (found by reading every file; see the report).
const std::map<std::string, Code> kMalformedCgalFiles = {
    {"b9.ply", Code::NoTriangles},  // a point cloud: 22300 vertices, no face element
};

// Shared meshes that must be refused.
const std::map<std::string, Code> kRefusedSharedMeshes = {
    // Faces like "4 5331 4557 5033 1.000 0.000 0.000 0.75": a count of 4 with three
    // indices and an RGBA colour; the fourth "index" 1.000 is not an integer.
    {"broken/ra_kitten-broken_50k.off", Code::ParseError},
};

// Vertices and triangles of a GLB counted from its JSON with node instancing:
// every node of the default scene's tree that has a mesh adds that mesh's
// POSITION counts and index counts / 3 (TRIANGLES only). stats.json instead
// counts each mesh once, so instanced meshes differ.
std::pair<int64_t, int64_t> instancedGlbCounts(const std::string& path) {
  const std::vector<uint8_t> bytes = testing::readBytes(path);
  uint32_t length;
  std::memcpy(&length, bytes.data() + 12, 4);
  const nlohmann::json doc = nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + length);
  int64_t vertices = 0, triangles = 0;
  std::vector<int> stack = doc["scenes"][doc.value("scene", 0)]["nodes"].get<std::vector<int>>();
  while (!stack.empty()) {
    const nlohmann::json& node = doc["nodes"][size_t(stack.back())];
    stack.pop_back();
    if (node.contains("mesh"))
      for (const nlohmann::json& primitive : doc["meshes"][size_t(node["mesh"])]["primitives"]) {
        vertices += doc["accessors"][size_t(primitive["attributes"]["POSITION"])]["count"].get<int64_t>();
        triangles += doc["accessors"][size_t(primitive["indices"])]["count"].get<int64_t>() / 3;
      }
    for (int child : node.value("children", std::vector<int>())) stack.push_back(child);
  }
  return {vertices, triangles};
}

TEST(IoRealFiles, EveryCgalDemoMeshReadsExceptTheKnownMalformedOnes) {
  const std::string dir = testing::cgalMeshDir();
  TORICUT_REQUIRE_CGAL(dir);
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".off" || ext == ".ply" || ext == ".stl" || ext == ".obj")
      names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  ASSERT_GT(names.size(), 100u);
  std::map<std::string, Code> failures;
  for (const std::string& name : names) {
    Mesh m;
    ReadInfo info;
    const Status s = readMeshFile(dir + "/" + name, {}, m, info);
    if (!s.ok()) {
      failures[name] = s.code;
      std::printf("  %s: [%s] %s\n", name.c_str(), codeName(s.code), s.message.c_str());
      continue;
    }
    expectWellFormed(m, info, name);
  }
  EXPECT_EQ(failures, kMalformedCgalFiles);
}

std::string sharedMeshDir() {
  const char* env = std::getenv("TORICUT_SHARED_MESHES");
  const std::string dir = env ? env : "/work/shared/meshes";
  return fs::exists(dir + "/stats.json") ? dir : std::string();
}

TEST(IoRealFiles, SharedMeshesMatchTheirStatsCounts) {
  const std::string dir = sharedMeshDir();
  if (dir.empty()) GTEST_SKIP() << "/work/shared/meshes not present";
  std::ifstream in(dir + "/stats.json");
  const nlohmann::json stats = nlohmann::json::parse(in);
  ASSERT_TRUE(stats.is_array());
  for (const nlohmann::json& entry : stats) {
    const std::string name = entry["file"];
    Mesh m;
    ReadInfo info;
    const Status s = readMeshFile(dir + "/" + name, {}, m, info);
    if (kRefusedSharedMeshes.count(name)) {
      EXPECT_EQ(s.code, kRefusedSharedMeshes.at(name)) << name << ": " << s.message;
      EXPECT_NE(s.message.find("line"), std::string::npos) << s.message;
      continue;
    }
    ASSERT_TRUE(s.ok()) << name << ": " << s.message;
    expectWellFormed(m, info, name);
    if (info.format == "glb") {
      const auto [vertices, triangles] = instancedGlbCounts(dir + "/" + name);
      EXPECT_EQ(info.fileVertices, vertices) << name;
      EXPECT_EQ(info.triangles, triangles) << name;
      continue;
    }
    EXPECT_EQ(info.fileFaces, entry["raw_F"].get<int64_t>()) << name;
    // The newer entries (hole-fields/: no "T") count vertices after their own
    // weld and give F, the triangles kept, without a duplicate count.
    if (!entry.contains("T")) {
      EXPECT_EQ(info.triangles, entry["F"].get<int64_t>() + entry.value("degenerate_faces", int64_t{0})) << name;
      continue;
    }
    EXPECT_EQ(info.fileVertices, entry["raw_V"].get<int64_t>()) << name;
    // stats.json drops degenerate and duplicate faces and counts only referenced vertices.
    EXPECT_EQ(info.triangles, entry["T"].get<int64_t>() + entry["degenerate_faces"].get<int64_t>() +
                                  entry["duplicate_faces"].get<int64_t>())
        << name;
    std::set<int32_t> referenced(m.triangles.begin(), m.triangles.end());
    EXPECT_EQ(int64_t(referenced.size()), entry["V"].get<int64_t>()) << name;
  }
}

}  // namespace
}  // namespace toricut

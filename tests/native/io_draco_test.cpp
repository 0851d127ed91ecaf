// KHR_draco_mesh_compression in the native glTF reader (libdraco; CMake option
// TORICUT_NATIVE_COMPRESSED_GLTF, docs/robustness.md), on assimp-testmodels'
// Draco 2CylinderEngine.gltf: the decoded triangles are the ones its JSON
// promises (each primitive's "indices" accessor count / 3, per node instance),
// the same file packed as a GLB reads the same, and damaged Draco data is
// refused by name, never crashes. tests/node/native_draco.test.mjs checks the
// triangle order against the npm decoder.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/read.h"
#include "support/fixtures.h"

namespace toricut {
namespace {

namespace fs = std::filesystem;

const std::string kDir = "/usr/share/assimp/models/glTF2/draco";
const std::string kGltf = kDir + "/2CylinderEngine.gltf";

nlohmann::json readJson(const std::string& path) {
  const std::vector<uint8_t> bytes = testing::readBytes(path);
  return nlohmann::json::parse(bytes.begin(), bytes.end());
}

// Triangles the JSON promises: every node of the default scene's tree with a
// mesh adds its TRIANGLES primitives' index counts / 3.
int64_t promisedTriangles(const nlohmann::json& doc) {
  int64_t triangles = 0;
  std::vector<int> stack = doc["scenes"][doc.value("scene", 0)]["nodes"].get<std::vector<int>>();
  while (!stack.empty()) {
    const nlohmann::json& node = doc["nodes"][size_t(stack.back())];
    stack.pop_back();
    if (node.contains("mesh"))
      for (const nlohmann::json& primitive : doc["meshes"][size_t(node["mesh"])]["primitives"])
        if (primitive.value("mode", 4) == 4)
          triangles += doc["accessors"][size_t(primitive["indices"])]["count"].get<int64_t>() / 3;
    for (int child : node.value("children", std::vector<int>())) stack.push_back(child);
  }
  return triangles;
}

// The .gltf and its .bin as one GLB (JSON chunk padded with spaces, BIN chunk with zeros).
std::vector<uint8_t> packGlb(nlohmann::json doc, const std::vector<uint8_t>& bin) {
  doc["buffers"][0].erase("uri");
  std::string json = doc.dump();
  while (json.size() % 4) json.push_back(' ');
  std::vector<uint8_t> padded = bin;
  while (padded.size() % 4) padded.push_back(0);
  const uint32_t total = uint32_t(12 + 8 + json.size() + 8 + padded.size());
  std::vector<uint8_t> out(total);
  const uint32_t head[5] = {0x46546C67, 2, total, uint32_t(json.size()), 0x4E4F534A};
  std::memcpy(out.data(), head, sizeof head);
  std::memcpy(out.data() + 20, json.data(), json.size());
  const uint32_t binHead[2] = {uint32_t(padded.size()), 0x004E4942};
  std::memcpy(out.data() + 20 + json.size(), binHead, sizeof binHead);
  std::memcpy(out.data() + 28 + json.size(), padded.data(), padded.size());
  return out;
}

TEST(IoDraco, TwoCylinderEngineDecodesToTheTrianglesItsJsonPromises) {
  TORICUT_REQUIRE_ASSIMP(kGltf);
  Mesh mesh;
  ReadInfo info;
  const Status s = readMeshFile(kGltf, ReadOptions{}, mesh, info);
  ASSERT_TRUE(s.ok()) << s.message;
  const int64_t promised = promisedTriangles(readJson(kGltf));
  EXPECT_GT(promised, 100000);
  EXPECT_EQ(info.triangles, promised);
  EXPECT_EQ(int64_t(mesh.numTriangles()), promised);
  for (int32_t v : mesh.triangles) ASSERT_TRUE(v >= 0 && size_t(v) < mesh.numVertices());
  for (double c : mesh.positions) ASSERT_TRUE(std::isfinite(c));
  bool said = false;
  for (const std::string& w : info.warnings) said = said || w.find("KHR_draco_mesh_compression") != std::string::npos;
  EXPECT_TRUE(said) << "the decoding is reported";
}

TEST(IoDraco, TheSameFilePackedAsGlbReadsTheSameMesh) {
  TORICUT_REQUIRE_ASSIMP(kGltf);
  const nlohmann::json doc = readJson(kGltf);
  const std::vector<uint8_t> glb =
      packGlb(doc, testing::readBytes(kDir + "/" + doc["buffers"][0]["uri"].get<std::string>()));
  Mesh fromGltf, fromGlb;
  ReadInfo a, b;
  ASSERT_TRUE(readMeshFile(kGltf, ReadOptions{}, fromGltf, a).ok());
  const Status s = readMesh(glb.data(), glb.size(), "engine.glb", ReadOptions{}, fromGlb, b);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(fromGlb.triangles, fromGltf.triangles);
  EXPECT_EQ(fromGlb.positions, fromGltf.positions);
}

TEST(IoDraco, DamagedDracoDataIsRefusedByName) {
  TORICUT_REQUIRE_ASSIMP(kGltf);
  const nlohmann::json doc = readJson(kGltf);
  std::vector<uint8_t> bin = testing::readBytes(kDir + "/" + doc["buffers"][0]["uri"].get<std::string>());
  // Overwrite bytes of the first Draco bufferView (each mutant reads safely or is
  // refused with a message), then cut the view short (refused, naming it).
  const nlohmann::json& view = doc["bufferViews"][0];
  const size_t offset = view.value("byteOffset", 0), length = view["byteLength"].get<size_t>();
  uint32_t state = 12345;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<uint8_t> damaged = bin;
    for (size_t i = offset + 8; i < offset + length; i += 1 + (state % 7)) {
      state = state * 1664525u + 1013904223u;
      damaged[i] = uint8_t(state >> 24);
    }
    const std::vector<uint8_t> glb = packGlb(doc, damaged);
    Mesh mesh;
    ReadInfo info;
    const Status s = readMesh(glb.data(), glb.size(), "damaged.glb", ReadOptions{}, mesh, info);
    if (s.ok()) {
      for (int32_t v : mesh.triangles) ASSERT_TRUE(v >= 0 && size_t(v) < mesh.numVertices());
    } else {
      EXPECT_FALSE(s.message.empty());
    }
  }
  nlohmann::json shortView = doc;
  shortView["bufferViews"][0]["byteLength"] = 16;
  const std::vector<uint8_t> glb = packGlb(shortView, bin);
  Mesh mesh;
  ReadInfo info;
  const Status s = readMesh(glb.data(), glb.size(), "short.glb", ReadOptions{}, mesh, info);
  EXPECT_EQ(s.code, Code::ParseError) << s.message;
  EXPECT_NE(s.message.find("Draco"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("bufferView 0"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace toricut

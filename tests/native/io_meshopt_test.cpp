// EXT_meshopt_compression in the native glTF reader (libmeshoptimizer 0.18;
// CMake option TORICUT_NATIVE_COMPRESSED_GLTF, docs/robustness.md). The GLBs
// are built here: a generated torus stored plainly and stored compressed with
// the library's own encoder (a fallback buffer without data, as exporters
// write it). The compressed file must read as the plain one; damaged or
// unsupported compression is refused by name. tests/node/native_compressed_gltf.test.mjs
// checks files from glTF-Transform against the npm decoder.
#include <gtest/gtest.h>

#include <meshoptimizer.h>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "generate/generate.h"
#include "io/read.h"

namespace toricut {
namespace {

std::vector<uint8_t> glb(const nlohmann::json& doc, const std::vector<uint8_t>& bin) {
  std::string json = doc.dump();
  while (json.size() % 4) json.push_back(' ');
  std::vector<uint8_t> padded = bin;
  while (padded.size() % 4) padded.push_back(0);
  const uint32_t total = uint32_t(28 + json.size() + padded.size());
  std::vector<uint8_t> out(total);
  const uint32_t head[5] = {0x46546C67, 2, total, uint32_t(json.size()), 0x4E4F534A};
  std::memcpy(out.data(), head, sizeof head);
  std::memcpy(out.data() + 20, json.data(), json.size());
  const uint32_t binHead[2] = {uint32_t(padded.size()), 0x004E4942};
  std::memcpy(out.data() + 20 + json.size(), binHead, sizeof binHead);
  std::memcpy(out.data() + 28 + json.size(), padded.data(), padded.size());
  return out;
}

struct Files {
  std::vector<uint8_t> plain, compressed;
  nlohmann::json compressedDoc;
  std::vector<uint8_t> compressedBin;
};

// POSITION as float VEC3 (stride 12), indices as uint32.
Files torusFiles() {
  const Mesh torus = makeTorus(2.0, 0.6, 16, 8);
  std::vector<float> xyz(torus.positions.begin(), torus.positions.end());
  std::vector<uint32_t> idx(torus.triangles.begin(), torus.triangles.end());
  const size_t nv = torus.numVertices(), ni = idx.size();
  nlohmann::json base = {{"asset", {{"version", "2.0"}}},
                         {"scene", 0},
                         {"scenes", {{{"nodes", {0}}}}},
                         {"nodes", {{{"mesh", 0}}}},
                         {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
                         {"accessors",
                          {{{"bufferView", 0}, {"componentType", 5126}, {"count", nv}, {"type", "VEC3"}},
                           {{"bufferView", 1}, {"componentType", 5125}, {"count", ni}, {"type", "SCALAR"}}}}};
  Files f;
  {
    nlohmann::json doc = base;
    std::vector<uint8_t> bin(12 * nv + 4 * ni);
    std::memcpy(bin.data(), xyz.data(), 12 * nv);
    std::memcpy(bin.data() + 12 * nv, idx.data(), 4 * ni);
    doc["buffers"] = {{{"byteLength", bin.size()}}};
    doc["bufferViews"] = {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 12 * nv}, {"byteStride", 12}},
                          {{"buffer", 0}, {"byteOffset", 12 * nv}, {"byteLength", 4 * ni}}};
    f.plain = glb(doc, bin);
  }
  std::vector<uint8_t> vb(meshopt_encodeVertexBufferBound(nv, 12));
  vb.resize(meshopt_encodeVertexBuffer(vb.data(), vb.size(), xyz.data(), nv, 12));
  std::vector<uint8_t> ib(meshopt_encodeIndexBufferBound(ni, nv));
  ib.resize(meshopt_encodeIndexBuffer(ib.data(), ib.size(), idx.data(), ni));
  std::vector<uint8_t> bin = vb;
  while (bin.size() % 4) bin.push_back(0);
  const size_t ibOffset = bin.size();
  bin.insert(bin.end(), ib.begin(), ib.end());
  nlohmann::json doc = base;
  doc["extensionsUsed"] = {"EXT_meshopt_compression"};
  doc["extensionsRequired"] = {"EXT_meshopt_compression"};
  doc["buffers"] = {
      {{"byteLength", bin.size()}},
      {{"byteLength", 12 * nv + 4 * ni}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}};
  doc["bufferViews"] = {{{"buffer", 1},
                         {"byteOffset", 0},
                         {"byteLength", 12 * nv},
                         {"byteStride", 12},
                         {"extensions",
                          {{"EXT_meshopt_compression",
                            {{"buffer", 0},
                             {"byteOffset", 0},
                             {"byteLength", vb.size()},
                             {"byteStride", 12},
                             {"count", nv},
                             {"mode", "ATTRIBUTES"}}}}}},
                        {{"buffer", 1},
                         {"byteOffset", 12 * nv},
                         {"byteLength", 4 * ni},
                         {"extensions",
                          {{"EXT_meshopt_compression",
                            {{"buffer", 0},
                             {"byteOffset", ibOffset},
                             {"byteLength", ib.size()},
                             {"byteStride", 4},
                             {"count", ni},
                             {"mode", "TRIANGLES"}}}}}}};
  f.compressed = glb(doc, bin);
  f.compressedDoc = doc;
  f.compressedBin = bin;
  return f;
}

Status read(const std::vector<uint8_t>& bytes, Mesh& mesh, ReadInfo& info) {
  return readMesh(bytes.data(), bytes.size(), "torus.glb", ReadOptions{}, mesh, info);
}

TEST(IoMeshopt, CompressedGlbReadsAsThePlainOne) {
  const Files f = torusFiles();
  Mesh plain, compressed;
  ReadInfo a, b;
  ASSERT_TRUE(read(f.plain, plain, a).ok());
  const Status s = read(f.compressed, compressed, b);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_LT(f.compressed.size(), f.plain.size()) << "the test file really is compressed";
  EXPECT_EQ(compressed.triangles, plain.triangles);
  EXPECT_EQ(compressed.positions, plain.positions);
  bool said = false;
  for (const std::string& w : b.warnings) said = said || w.find("EXT_meshopt_compression") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(IoMeshopt, TruncatedCompressedDataIsRefusedNamingTheBufferView) {
  Files f = torusFiles();
  nlohmann::json doc = f.compressedDoc;
  auto& ext = doc["bufferViews"][1]["extensions"]["EXT_meshopt_compression"];
  ext["byteLength"] = ext["byteLength"].get<size_t>() / 2;
  Mesh mesh;
  ReadInfo info;
  const Status s = read(glb(doc, f.compressedBin), mesh, info);
  EXPECT_EQ(s.code, Code::ParseError) << s.message;
  EXPECT_NE(s.message.find("bufferView 1"), std::string::npos) << s.message;
}

TEST(IoMeshopt, ARangeOutsideItsBufferIsRefused) {
  Files f = torusFiles();
  nlohmann::json doc = f.compressedDoc;
  doc["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["byteOffset"] = 1u << 30;
  Mesh mesh;
  ReadInfo info;
  const Status s = read(glb(doc, f.compressedBin), mesh, info);
  EXPECT_EQ(s.code, Code::Truncated) << s.message;
  EXPECT_NE(s.message.find("bufferView 0"), std::string::npos) << s.message;
}

TEST(IoMeshopt, UnknownModeAndHugeCountsAreRefusedBeforeDecoding) {
  Files f = torusFiles();
  nlohmann::json doc = f.compressedDoc;
  doc["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["mode"] = "POINTS";
  Mesh mesh;
  ReadInfo info;
  const Status mode = read(glb(doc, f.compressedBin), mesh, info);
  EXPECT_EQ(mode.code, Code::BadHeader) << mode.message;
  doc = f.compressedDoc;
  doc["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["count"] = uint64_t(1) << 40;
  const Status s = read(glb(doc, f.compressedBin), mesh, info);
  EXPECT_EQ(s.code, Code::TooLarge) << s.message;
}

TEST(IoMeshopt, KhrMeshoptCompressionIsRefusedAsNotDecoded) {
  Files f = torusFiles();
  nlohmann::json doc = f.compressedDoc;
  doc["extensionsRequired"] = {"KHR_meshopt_compression"};
  Mesh mesh;
  ReadInfo info;
  const Status s = read(glb(doc, f.compressedBin), mesh, info);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message.find("KHR_meshopt_compression"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace toricut

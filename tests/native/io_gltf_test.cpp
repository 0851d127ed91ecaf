// glTF 2.0 reader: .glb and .gltf (data URI / side-car file) built in the test
// with nlohmann::json; node transforms, strips, fans, index types, mirroring.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/read.h"
#include "support/fixtures.h"

namespace toricut {
namespace {

using nlohmann::json;

std::vector<int32_t> tri(const Mesh& m, size_t t) { return {m.corner(t, 0), m.corner(t, 1), m.corner(t, 2)}; }

std::string base64(const std::vector<uint8_t>& in) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < in.size(); i += 3) {
    uint32_t n = uint32_t(in[i]) << 16;
    if (i + 1 < in.size()) n |= uint32_t(in[i + 1]) << 8;
    if (i + 2 < in.size()) n |= in[i + 2];
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < in.size() ? kAlphabet[(n >> 6) & 63] : '=';
    out += i + 2 < in.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
}

struct GltfBuilder {
  std::vector<uint8_t> bin;
  json doc = {{"asset", {{"version", "2.0"}}},
              {"bufferViews", json::array()},
              {"accessors", json::array()},
              {"meshes", json::array()},
              {"nodes", json::array()}};

  int addView(const void* data, size_t bytes) {
    while (bin.size() % 4) bin.push_back(0);
    const size_t offset = bin.size();
    const auto* p = static_cast<const uint8_t*>(data);
    bin.insert(bin.end(), p, p + bytes);
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
    return int(doc["bufferViews"].size() - 1);
  }
  int positions(const std::vector<float>& xyz) {
    const int view = addView(xyz.data(), xyz.size() * 4);
    doc["accessors"].push_back(
        {{"bufferView", view}, {"componentType", 5126}, {"count", xyz.size() / 3}, {"type", "VEC3"}});
    return int(doc["accessors"].size() - 1);
  }
  int indices(const std::vector<uint32_t>& idx, int componentType) {
    std::vector<uint8_t> raw;
    for (uint32_t i : idx) {
      const size_t n = componentType == 5121 ? 1 : componentType == 5123 ? 2 : 4;
      for (size_t b = 0; b < n; ++b) raw.push_back(uint8_t(i >> (8 * b)));
    }
    const int view = addView(raw.data(), raw.size());
    doc["accessors"].push_back(
        {{"bufferView", view}, {"componentType", componentType}, {"count", idx.size()}, {"type", "SCALAR"}});
    return int(doc["accessors"].size() - 1);
  }
  int mesh(int positionAccessor, int indexAccessor = -1, int mode = 4) {
    json primitive = {{"attributes", {{"POSITION", positionAccessor}}}, {"mode", mode}};
    if (indexAccessor >= 0) primitive["indices"] = indexAccessor;
    doc["meshes"].push_back({{"primitives", json::array({primitive})}});
    return int(doc["meshes"].size() - 1);
  }
  int node(json n) {
    doc["nodes"].push_back(std::move(n));
    return int(doc["nodes"].size() - 1);
  }
  void scene(std::vector<int> roots) { doc["scenes"].push_back({{"nodes", roots}}); }

  std::vector<uint8_t> glb() const {
    json d = doc;
    d["buffers"] = json::array({{{"byteLength", bin.size()}}});
    std::string text = d.dump();
    while (text.size() % 4) text += ' ';
    std::vector<uint8_t> padded = bin;
    while (padded.size() % 4) padded.push_back(0);
    std::vector<uint8_t> out;
    auto u32 = [&](uint32_t v) {
      for (int b = 0; b < 4; ++b) out.push_back(uint8_t(v >> (8 * b)));
    };
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    u32(2);
    u32(uint32_t(12 + 8 + text.size() + 8 + padded.size()));
    u32(uint32_t(text.size()));
    u32(0x4E4F534A);
    out.insert(out.end(), text.begin(), text.end());
    u32(uint32_t(padded.size()));
    u32(0x004E4942);
    out.insert(out.end(), padded.begin(), padded.end());
    return out;
  }
  std::string gltf(const std::string& uri = "") const {
    json d = doc;
    d["buffers"] = json::array({{{"byteLength", bin.size()},
                                 {"uri", uri.empty() ? "data:application/octet-stream;base64," + base64(bin) : uri}}});
    return d.dump(1);
  }
};

const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

Status readGlb(const std::vector<uint8_t>& glb, Mesh& m, ReadInfo& info) {
  return readMesh(glb.data(), glb.size(), "scene.glb", {}, m, info);
}

TEST(IoGltf, NodeTransformsComposeDownTheHierarchy) {
  GltfBuilder b;
  const int mesh = b.mesh(b.positions(kTriangle), b.indices({0, 1, 2}, 5123));
  const int child = b.node({{"mesh", mesh}, {"scale", {2, 2, 2}}});
  b.node({{"translation", {10, 0, 0}}, {"children", {child}}});
  b.scene({1});
  Mesh m;
  ReadInfo info;
  const Status s = readGlb(b.glb(), m, info);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(info.format, "glb");
  ASSERT_EQ(m.numVertices(), 3u);
  EXPECT_EQ(m.position(0), (Vec3{10, 0, 0}));
  EXPECT_EQ(m.position(1), (Vec3{12, 0, 0}));
  EXPECT_EQ(m.position(2), (Vec3{10, 2, 0}));
}

TEST(IoGltf, MatrixAndRotationTransformsAreApplied) {
  GltfBuilder b;
  const int mesh = b.mesh(b.positions(kTriangle));
  // Column-major matrix: translation (0, 0, 5) in the last column.
  b.node({{"mesh", mesh}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1}}});
  // 90 degrees about z: (x, y, z, w) = (0, 0, sin 45, cos 45); x axis -> y axis.
  const double h = std::sqrt(0.5);
  b.node({{"mesh", mesh}, {"rotation", {0, 0, h, h}}});
  b.scene({0, 1});
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readGlb(b.glb(), m, info).ok());
  ASSERT_EQ(m.numTriangles(), 2u);
  EXPECT_EQ(m.position(1), (Vec3{1, 0, 5}));
  const Vec3 rotated = m.position(size_t(m.corner(1, 1)));
  EXPECT_NEAR(rotated[0], 0, 1e-12);
  EXPECT_NEAR(rotated[1], 1, 1e-12);
}

TEST(IoGltf, TriangleStripAndFanFollowTheSpecWinding) {
  GltfBuilder b;
  const std::vector<float> five = {0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0};
  const int strip = b.mesh(b.positions(five), -1, 5);
  const int fan = b.mesh(b.positions({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}), b.indices({0, 1, 2, 3}, 5121), 6);
  b.node({{"mesh", strip}});
  b.node({{"mesh", fan}, {"translation", {0, 0, 3}}});
  b.scene({0, 1});
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readGlb(b.glb(), m, info).ok());
  ASSERT_EQ(m.numTriangles(), 5u);
  EXPECT_EQ(tri(m, 0), (std::vector<int32_t>{0, 1, 2}));
  EXPECT_EQ(tri(m, 1), (std::vector<int32_t>{1, 3, 2}));
  EXPECT_EQ(tri(m, 2), (std::vector<int32_t>{2, 3, 4}));
  EXPECT_EQ(tri(m, 3), (std::vector<int32_t>{5, 6, 7}));
  EXPECT_EQ(tri(m, 4), (std::vector<int32_t>{5, 7, 8}));
  // Every strip triangle has the same (-z) orientation.
  for (size_t t = 0; t < 3; ++t) {
    const Vec3 a = m.position(size_t(m.corner(t, 0))), c1 = m.position(size_t(m.corner(t, 1))),
               c2 = m.position(size_t(m.corner(t, 2)));
    EXPECT_LT(cross(c1 - a, c2 - a)[2], 0) << "strip triangle " << t;
  }
}

TEST(IoGltf, AllIndexComponentTypesReadTheSameTriangles) {
  for (int type : {5121, 5123, 5125}) {
    GltfBuilder b;
    b.node({{"mesh", b.mesh(b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}), b.indices({0, 2, 1, 0, 1, 3}, type))}});
    b.scene({0});
    Mesh m;
    ReadInfo info;
    ASSERT_TRUE(readGlb(b.glb(), m, info).ok()) << type;
    ASSERT_EQ(m.numTriangles(), 2u);
    EXPECT_EQ(tri(m, 0), (std::vector<int32_t>{0, 2, 1}));
    EXPECT_EQ(tri(m, 1), (std::vector<int32_t>{0, 1, 3}));
  }
}

TEST(IoGltf, MirroringTransformFlipsTheWinding) {
  GltfBuilder b;
  b.node({{"mesh", b.mesh(b.positions(kTriangle))}, {"scale", {-1, 1, 1}}});
  b.scene({0});
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readGlb(b.glb(), m, info).ok());
  EXPECT_EQ(tri(m, 0), (std::vector<int32_t>{0, 2, 1}));
  EXPECT_EQ(m.position(1), (Vec3{-1, 0, 0}));
}

TEST(IoGltf, OnlyTheDefaultSceneIsRead) {
  GltfBuilder b;
  const int mesh = b.mesh(b.positions(kTriangle));
  b.node({{"mesh", mesh}});
  b.node({{"mesh", mesh}, {"translation", {0, 0, 7}}});
  b.scene({0});
  b.scene({1});
  b.doc["scene"] = 1;
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readGlb(b.glb(), m, info).ok());
  ASSERT_EQ(m.numTriangles(), 1u);
  EXPECT_EQ(m.position(0), (Vec3{0, 0, 7}));
}

TEST(IoGltf, GltfWithEmbeddedDataUriReads) {
  GltfBuilder b;
  b.node({{"mesh", b.mesh(b.positions(kTriangle), b.indices({0, 1, 2}, 5125))}});
  b.scene({0});
  const std::string text = b.gltf();
  Mesh m;
  ReadInfo info;
  const Status s = readMesh(reinterpret_cast<const uint8_t*>(text.data()), text.size(), "a.gltf", {}, m, info);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(info.format, "gltf");
  EXPECT_EQ(m.numTriangles(), 1u);
}

TEST(IoGltf, ExternalBufferIsRefusedFromMemoryAndLoadedFromAFile) {
  GltfBuilder b;
  b.node({{"mesh", b.mesh(b.positions(kTriangle), b.indices({0, 1, 2}, 5125))}});
  b.scene({0});
  const std::string text = b.gltf("side car.bin");
  Mesh m;
  ReadInfo info;
  const Status refused = readMesh(reinterpret_cast<const uint8_t*>(text.data()), text.size(), "a.gltf", {}, m, info);
  EXPECT_EQ(refused.code, Code::ExternalResource);
  EXPECT_NE(refused.message.find("side car.bin"), std::string::npos) << refused.message;

  const std::string dir = ::testing::TempDir();
  const std::string gltfPath = dir + "/io_gltf_test_sidecar.gltf", binPath = dir + "/side car.bin";
  {
    FILE* f = std::fopen(gltfPath.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
    f = std::fopen(binPath.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fwrite(b.bin.data(), 1, b.bin.size(), f);
    std::fclose(f);
  }
  const Status loaded = readMeshFile(gltfPath, {}, m, info);
  EXPECT_TRUE(loaded.ok()) << loaded.message;
  EXPECT_EQ(m.numTriangles(), 1u);
  std::remove(gltfPath.c_str());
  std::remove(binPath.c_str());
}

TEST(IoGltf, InterleavedStrideIsHonoured) {
  GltfBuilder b;
  // x y z nx ny nz per vertex: stride 24 bytes.
  const std::vector<float> interleaved = {0, 0, 0, 9, 9, 9, 1, 0, 0, 9, 9, 9, 0, 1, 0, 9, 9, 9};
  const int view = b.addView(interleaved.data(), interleaved.size() * 4);
  b.doc["bufferViews"][size_t(view)]["byteStride"] = 24;
  b.doc["accessors"].push_back({{"bufferView", view}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
  b.node({{"mesh", b.mesh(0)}});
  b.scene({0});
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readGlb(b.glb(), m, info).ok());
  EXPECT_EQ(m.position(2), (Vec3{0, 1, 0}));
}

}  // namespace
}  // namespace toricut

namespace toricut {
namespace {

void expectFailure(const Status& s, Code code, const std::vector<std::string>& mentions) {
  EXPECT_EQ(s.code, code) << codeName(s.code) << ": " << s.message;
  for (const std::string& word : mentions) EXPECT_NE(s.message.find(word), std::string::npos) << s.message;
}

GltfBuilder oneTriangle() {
  GltfBuilder b;
  b.node({{"mesh", b.mesh(b.positions(kTriangle), b.indices({0, 1, 2}, 5125))}});
  b.scene({0});
  return b;
}

TEST(IoGltfBadInput, TruncatedGlbIsRejectedWithOffset) {
  const std::vector<uint8_t> glb = oneTriangle().glb();
  Mesh m;
  ReadInfo info;
  for (size_t cut : {size_t(8), glb.size() / 2, glb.size() - 4}) {
    const Status s = readMesh(glb.data(), cut, "t.glb", {}, m, info);
    expectFailure(s, Code::Truncated, {std::to_string(cut)});
  }
}

TEST(IoGltfBadInput, GlbVersionOneIsBadHeader) {
  std::vector<uint8_t> glb = oneTriangle().glb();
  glb[4] = 1;
  Mesh m;
  ReadInfo info;
  expectFailure(readMesh(glb.data(), glb.size(), "t.glb", {}, m, info), Code::BadHeader, {"version 1"});
}

TEST(IoGltfBadInput, PointsAndLinesOnlyGiveNoTriangles) {
  for (int mode : {0, 1, 3}) {
    GltfBuilder b;
    b.node({{"mesh", b.mesh(b.positions(kTriangle), -1, mode)}});
    b.scene({0});
    Mesh m;
    ReadInfo info;
    expectFailure(readGlb(b.glb(), m, info), Code::NoTriangles, {"no triangle"});
  }
}

TEST(IoGltfBadInput, IndexPastThePositionsIsOutOfRangeNamingThePrimitive) {
  GltfBuilder b;
  b.node({{"mesh", b.mesh(b.positions(kTriangle), b.indices({0, 1, 3}, 5123))}});
  b.scene({0});
  Mesh m;
  ReadInfo info;
  expectFailure(readGlb(b.glb(), m, info), Code::IndexOutOfRange, {"mesh 0 primitive 0", "index 2", "3"});
}

TEST(IoGltfBadInput, AccessorBeyondItsBufferViewIsRefusedWithoutReadingOutOfRange) {
  GltfBuilder b = oneTriangle();
  b.doc["accessors"][0]["count"] = 1000;  // 12000 bytes claimed from a 36-byte view
  Mesh m;
  ReadInfo info;
  expectFailure(readGlb(b.glb(), m, info), Code::Truncated, {"accessor 0", "1000"});
  GltfBuilder c = oneTriangle();
  c.doc["bufferViews"][0]["byteLength"] = 100000;  // view larger than the buffer
  const Status s = readGlb(c.glb(), m, info);
  EXPECT_FALSE(s.ok());
  GltfBuilder d = oneTriangle();
  d.doc["accessors"][0]["byteOffset"] = 30;  // last element runs past the view
  expectFailure(readGlb(d.glb(), m, info), Code::Truncated, {"accessor 0"});
}

TEST(IoGltfBadInput, NanPositionIsNonFinite) {
  GltfBuilder b;
  b.node({{"mesh", b.mesh(b.positions({0, 0, 0, 1, NAN, 0, 0, 1, 0}))}});
  b.scene({0});
  Mesh m;
  ReadInfo info;
  expectFailure(readGlb(b.glb(), m, info), Code::NonFinite, {"vertex 1", "nan"});
}

TEST(IoGltfBadInput, NodeCycleIsRefused) {
  GltfBuilder b;
  const int mesh = b.mesh(b.positions(kTriangle));
  b.node({{"mesh", mesh}, {"children", {1}}});
  b.node({{"children", {0}}});
  b.scene({0});
  Mesh m;
  ReadInfo info;
  const Status s = readGlb(b.glb(), m, info);
  EXPECT_FALSE(s.ok());
  EXPECT_FALSE(s.message.empty());
}

TEST(IoGltfBadInput, MalformedJsonIsParseError) {
  const std::string text = "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [";
  Mesh m;
  ReadInfo info;
  expectFailure(readMesh(reinterpret_cast<const uint8_t*>(text.data()), text.size(), "a.gltf", {}, m, info),
                Code::ParseError, {"JSON"});
}

TEST(IoGltfBadInput, EveryPrefixOfAGlbIsRefusedCleanly) {
  const std::vector<uint8_t> glb = oneTriangle().glb();
  for (size_t n = 0; n < glb.size(); ++n) {
    Mesh m;
    ReadInfo info;
    const Status s = readMesh(glb.data(), n, "t.glb", {}, m, info);
    EXPECT_FALSE(s.ok()) << n;
  }
}

TEST(IoGltfBadInput, RandomByteFlipsInAGlbNeverCrash) {
  const std::vector<uint8_t> glb = oneTriangle().glb();
  uint32_t state = 777;
  testing::expectByteFlipsAreSafe(glb, "t.glb", 400, 3, state);
}

}  // namespace
}  // namespace toricut

// Writers: OBJ / OFF / PLY round-trip bit-exactly, STL to float precision, and
// the parts GLB has one node per label with _TORUS_ID and a material colour.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "generate/generate.h"
#include "io/read.h"
#include "io/write.h"

namespace toricut {
namespace {

Mesh readBack(const std::vector<uint8_t>& bytes, const std::string& name, ReadInfo& info) {
  Mesh m;
  const Status s = readMesh(bytes.data(), bytes.size(), name, {}, m, info);
  EXPECT_TRUE(s.ok()) << s.message;
  return m;
}
std::vector<uint8_t> asBytes(const std::string& s) { return std::vector<uint8_t>(s.begin(), s.end()); }

// A torus with awkward coordinates (not representable in short decimals).
Mesh sample() {
  Mesh m = makeTorus(2.0, 0.6, 12, 8);
  for (double& c : m.positions) c = c * (1.0 / 3.0) + 1e-7;
  return m;
}

TEST(IoWrite, ObjOffAndPlyRoundTripBitExactly) {
  const Mesh original = sample();
  ReadInfo info;
  const Mesh obj = readBack(asBytes(writeObj(original)), "r.obj", info);
  EXPECT_EQ(info.format, "obj");
  EXPECT_EQ(obj.positions, original.positions);
  EXPECT_EQ(obj.triangles, original.triangles);
  const Mesh off = readBack(asBytes(writeOff(original)), "r.off", info);
  EXPECT_EQ(info.format, "off");
  EXPECT_EQ(off.positions, original.positions);
  EXPECT_EQ(off.triangles, original.triangles);
  const Mesh ply = readBack(writePly(original), "r.ply", info);
  EXPECT_EQ(info.format, "ply");
  EXPECT_EQ(ply.positions, original.positions);
  EXPECT_EQ(ply.triangles, original.triangles);
}

TEST(IoWrite, BinaryStlRoundTripsToFloatPrecisionAndWeldsBack) {
  const Mesh original = sample();
  const std::vector<uint8_t> stl = writeBinaryStl(original);
  ASSERT_EQ(stl.size(), 84 + 50 * original.numTriangles());
  ReadInfo info;
  const Mesh back = readBack(stl, "r.stl", info);
  EXPECT_EQ(info.format, "stl");
  // Welding renumbers vertices by first use in the triangles: compare corner positions.
  ASSERT_EQ(back.numVertices(), original.numVertices());
  ASSERT_EQ(back.numTriangles(), original.numTriangles());
  for (size_t t = 0; t < original.numTriangles(); ++t)
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(back.positions[3 * size_t(back.corner(t, k)) + size_t(c)],
                  double(float(original.positions[3 * size_t(original.corner(t, k)) + size_t(c)])));
  // The stored facet normal agrees with the winding.
  float n[3];
  std::memcpy(n, stl.data() + 84, 12);
  const Vec3 a = original.position(size_t(original.corner(0, 0))), b = original.position(size_t(original.corner(0, 1))),
             c = original.position(size_t(original.corner(0, 2)));
  EXPECT_GT(dot(Vec3{n[0], n[1], n[2]}, cross(b - a, c - a)), 0);
}

// The JSON chunk of a GLB.
nlohmann::json glbJson(const std::vector<uint8_t>& glb) {
  uint32_t length;
  std::memcpy(&length, glb.data() + 12, 4);
  return nlohmann::json::parse(glb.begin() + 20, glb.begin() + 20 + length);
}

TEST(IoWrite, PartsGlbHasOneNodePerLabelPlusRestAndReadsBackAsTheSameMesh) {
  const Mesh original = makeTorus(2.0, 0.6, 12, 8);
  std::vector<int32_t> labels(original.numTriangles());
  for (size_t t = 0; t < labels.size(); ++t) labels[t] = t % 5 == 4 ? -1 : int32_t(t % 2) * 3;  // labels 0, 3, rest
  const std::vector<std::array<float, 3>> colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}};
  const std::vector<uint8_t> glb = writePartsGlb(original, labels, colors);
  ASSERT_GT(glb.size(), 20u);
  EXPECT_EQ(std::string(glb.begin(), glb.begin() + 4), "glTF");

  const nlohmann::json doc = glbJson(glb);
  ASSERT_EQ(doc["nodes"].size(), 3u);
  EXPECT_EQ(doc["nodes"][0]["name"], "torus_0");
  EXPECT_EQ(doc["nodes"][1]["name"], "torus_3");
  EXPECT_EQ(doc["nodes"][2]["name"], "rest");
  for (size_t n = 0; n < 3; ++n) {
    const nlohmann::json& primitive = doc["meshes"][size_t(doc["nodes"][n]["mesh"])]["primitives"][0];
    EXPECT_TRUE(primitive["attributes"].contains("_TORUS_ID"));
    EXPECT_TRUE(primitive["attributes"].contains("POSITION"));
    EXPECT_TRUE(doc["accessors"][size_t(primitive["attributes"]["POSITION"])].contains("min"));
  }
  const auto& color3 = doc["materials"][1]["pbrMetallicRoughness"]["baseColorFactor"];
  EXPECT_EQ(color3[0], 1.0);
  EXPECT_EQ(color3[1], 1.0);
  EXPECT_EQ(color3[2], 0.0);

  ReadInfo info;
  const Mesh back = readBack(glb, "parts.glb", info);
  EXPECT_EQ(info.format, "glb");
  EXPECT_EQ(back.numTriangles(), original.numTriangles());
  EXPECT_EQ(back.numVertices(), original.numVertices());  // the parts weld back together exactly

  // _TORUS_ID of part "torus_3" is 3 for every vertex.
  const nlohmann::json& primitive = doc["meshes"][size_t(doc["nodes"][1]["mesh"])]["primitives"][0];
  const nlohmann::json& accessor = doc["accessors"][size_t(primitive["attributes"]["_TORUS_ID"])];
  const nlohmann::json& view = doc["bufferViews"][size_t(accessor["bufferView"])];
  uint32_t jsonLength;
  std::memcpy(&jsonLength, glb.data() + 12, 4);
  const size_t binStart = 20 + jsonLength + 8;
  for (size_t i = 0; i < size_t(accessor["count"]); ++i) {
    float id;
    std::memcpy(&id, glb.data() + binStart + size_t(view["byteOffset"]) + 4 * i, 4);
    EXPECT_EQ(id, 3.0f);
  }
}

TEST(IoWrite, PartsGlbWithoutNegativeLabelsHasNoRestNode) {
  const Mesh original = makeTorus(2.0, 0.6, 8, 6);
  const std::vector<int32_t> labels(original.numTriangles(), 7);
  const nlohmann::json doc = glbJson(writePartsGlb(original, labels, {}));
  ASSERT_EQ(doc["nodes"].size(), 1u);
  EXPECT_EQ(doc["nodes"][0]["name"], "torus_7");
}

TEST(IoWrite, WriteFileWritesBytesAndReportsUnwritablePaths) {
  const std::string path = ::testing::TempDir() + "/io_write_test.obj";
  const Mesh original = sample();
  ASSERT_TRUE(writeFile(path, writeObj(original)).ok());
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readMeshFile(path, {}, m, info).ok());
  EXPECT_EQ(m.positions, original.positions);
  std::remove(path.c_str());
  EXPECT_EQ(writeFile("/nonexistent-dir/x.stl", writeBinaryStl(original)).code, Code::IoError);
  EXPECT_EQ(readMeshFile("/nonexistent-dir/x.stl", {}, m, info).code, Code::IoError);
}

}  // namespace
}  // namespace toricut

// Binary STL and binary PLY (both byte orders, assorted scalar types), built in the test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "io/read.h"
#include "support/fixtures.h"

namespace toricut {
namespace {

std::vector<int32_t> tri(const Mesh& m, size_t t) { return {m.corner(t, 0), m.corner(t, 1), m.corner(t, 2)}; }

struct Bytes {
  std::vector<uint8_t> data;
  bool bigEndian = false;
  template <typename T>
  Bytes& put(T v) {
    uint8_t b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (bigEndian)
      for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    data.insert(data.end(), b, b + sizeof(T));
    return *this;
  }
  Bytes& text(const std::string& s) {
    data.insert(data.end(), s.begin(), s.end());
    return *this;
  }
};

const float kTetra[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const int kTetraFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

std::vector<uint8_t> tetraStl(const std::string& header80) {
  Bytes b;
  std::string header = header80;
  header.resize(80, ' ');
  b.text(header).put(uint32_t(4));
  for (const auto& f : kTetraFaces) {
    b.put(0.f).put(0.f).put(0.f);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) b.put(kTetra[f[k]][c]);
    b.put(uint16_t(0));
  }
  return b.data;
}

TEST(IoStl, BinaryTetrahedronWeldsToFourVertices) {
  const std::vector<uint8_t> stl = tetraStl("binary tetra");
  ASSERT_EQ(stl.size(), 84u + 4 * 50);
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readMesh(stl.data(), stl.size(), "t.stl", {}, m, info).ok());
  EXPECT_EQ(info.format, "stl");
  EXPECT_EQ(info.fileVertices, 12);
  EXPECT_EQ(m.numVertices(), 4u);
  ASSERT_EQ(m.numTriangles(), 4u);
  EXPECT_EQ(tri(m, 0), (std::vector<int32_t>{0, 1, 2}));  // first appearance: (0,0,0) (0,1,0) (1,0,0)
  EXPECT_EQ(m.position(1), (Vec3{0, 1, 0}));
  EXPECT_EQ(tri(m, 3), (std::vector<int32_t>{2, 1, 3}));
}

TEST(IoStl, BinaryStlWhoseHeaderStartsWithSolidIsStillBinary) {
  const std::vector<uint8_t> stl = tetraStl("solid exported by some CAD tool");
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readMesh(stl.data(), stl.size(), "", {}, m, info).ok());
  EXPECT_EQ(m.numTriangles(), 4u);
  EXPECT_EQ(m.numVertices(), 4u);
}

// The same tetrahedron as PLY with unusual types; big or little endian.
std::vector<uint8_t> tetraPly(bool bigEndian) {
  Bytes b;
  b.bigEndian = bigEndian;
  b.text(std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
         " 1.0\ncomment types galore\n"
         "element vertex 4\nproperty double x\nproperty float32 y\nproperty short z\nproperty uchar alpha\n"
         "element face 4\nproperty int8 tag\nproperty list ushort uint vertex_indices\nproperty list uchar float uv\n"
         "element material 2\nproperty list int char name\n"
         "end_header\n");
  for (const auto& v : kTetra) b.put(double(v[0])).put(float(v[1])).put(int16_t(v[2])).put(uint8_t(200));
  for (const auto& f : kTetraFaces) {
    b.put(int8_t(-1)).put(uint16_t(3)).put(uint32_t(f[0])).put(uint32_t(f[1])).put(uint32_t(f[2]));
    b.put(uint8_t(2)).put(0.5f).put(0.25f);
  }
  b.put(int32_t(3)).text("abc").put(int32_t(0));
  return b.data;
}

TEST(IoPly, BinaryLittleAndBigEndianGiveTheSameTetrahedron) {
  for (bool bigEndian : {false, true}) {
    const std::vector<uint8_t> ply = tetraPly(bigEndian);
    Mesh m;
    ReadInfo info;
    const Status s = readMesh(ply.data(), ply.size(), "t.ply", {}, m, info);
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_EQ(info.format, "ply");
    ASSERT_EQ(m.numVertices(), 4u);
    ASSERT_EQ(m.numTriangles(), 4u);
    for (size_t v = 0; v < 4; ++v)
      EXPECT_EQ(m.position(v), (Vec3{kTetra[v][0], kTetra[v][1], kTetra[v][2]})) << "vertex " << v;
    for (size_t t = 0; t < 4; ++t)
      EXPECT_EQ(tri(m, t), (std::vector<int32_t>{kTetraFaces[t][0], kTetraFaces[t][1], kTetraFaces[t][2]}));
  }
}

TEST(IoPly, BinaryQuadFacesAreFanTriangulated) {
  Bytes b;
  b.text(
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n");
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f}) b.put(v);
  b.put(uint8_t(4)).put(int32_t(0)).put(int32_t(1)).put(int32_t(2)).put(int32_t(3));
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readMesh(b.data.data(), b.data.size(), "q.ply", {}, m, info).ok());
  ASSERT_EQ(m.numTriangles(), 2u);
  EXPECT_EQ(tri(m, 1), (std::vector<int32_t>{0, 2, 3}));
}

}  // namespace
}  // namespace toricut

namespace toricut {
namespace {

void expectFailure(const Status& s, Code code, const std::vector<std::string>& mentions) {
  EXPECT_EQ(s.code, code) << codeName(s.code) << ": " << s.message;
  std::printf("  [%s] %s\n", codeName(s.code), s.message.c_str());
  for (const std::string& word : mentions) EXPECT_NE(s.message.find(word), std::string::npos) << s.message;
}

Status readBytes(const std::vector<uint8_t>& data, const std::string& name) {
  Mesh m;
  ReadInfo info;
  return readMesh(data.data(), data.size(), name, {}, m, info);
}

TEST(IoStlBadInput, TruncatedBinaryStlIsRejectedWithOffset) {
  std::vector<uint8_t> stl = tetraStl("t");
  stl.resize(150);
  expectFailure(readBytes(stl, "t.stl"), Code::Truncated, {"4 triangles", "byte 150", "triangle 1"});
  stl.resize(60);
  expectFailure(readBytes(stl, "t.stl"), Code::Truncated, {"84-byte header"});
}

TEST(IoStlBadInput, HeaderClaimingTwoToThe31TrianglesIsTooLarge) {
  std::vector<uint8_t> stl = tetraStl("t");
  const uint32_t huge = 1u << 31;
  std::memcpy(stl.data() + 80, &huge, 4);
  expectFailure(readBytes(stl, "t.stl"), Code::TooLarge, {"2147483648"});
}

TEST(IoStlBadInput, NanCoordinateIsNonFiniteNamingTriangleAndOffset) {
  std::vector<uint8_t> stl = tetraStl("t");
  const float nan = std::nanf("");
  std::memcpy(stl.data() + 84 + 50 * 2 + 12 + 4 * 4, &nan, 4);  // triangle 2, vertex 1, y
  expectFailure(readBytes(stl, "t.stl"), Code::NonFinite, {"triangle 2", "vertex 1", "byte 212"});
}

TEST(IoStlBadInput, TrailingBytesAfterTheLastTriangleOnlyWarn) {
  std::vector<uint8_t> stl = tetraStl("t");
  stl.resize(stl.size() + 7, 0);
  Mesh m;
  ReadInfo info;
  ASSERT_TRUE(readMesh(stl.data(), stl.size(), "t.stl", {}, m, info).ok());
  EXPECT_EQ(m.numTriangles(), 4u);
  ASSERT_EQ(info.warnings.size(), 1u);
  EXPECT_NE(info.warnings[0].find("7 bytes"), std::string::npos);
}

TEST(IoPlyBadInput, TruncatedBinaryPlyIsRejectedWithOffset) {
  for (bool bigEndian : {false, true}) {
    std::vector<uint8_t> ply = tetraPly(bigEndian);
    const size_t full = ply.size();
    ply.resize(full - 10);  // inside the material element
    expectFailure(readBytes(ply, "t.ply"), Code::Truncated, {"byte " + std::to_string(full - 10)});
    const std::string text(ply.begin(), ply.end());
    ply.resize(text.find("end_header\n") + 11 + 20);  // fewer bytes than the fixed-size parts need
    expectFailure(readBytes(ply, "t.ply"), Code::Truncated, {"bytes of data"});
  }
}

TEST(IoPlyBadInput, BinaryDefectsNameTheElementItem) {
  std::vector<uint8_t> ply = tetraPly(false);
  const std::string text(ply.begin(), ply.end());
  const size_t data = text.find("end_header\n") + 11;
  const size_t vertexBytes = 8 + 4 + 2 + 1, faceBytes = 1 + 2 + 12 + 1 + 8;
  std::vector<uint8_t> badIndex = ply;
  const uint32_t nine = 9;
  std::memcpy(badIndex.data() + data + 4 * vertexBytes + faceBytes + 3 + 4, &nine, 4);  // face 1, corner 1
  expectFailure(readBytes(badIndex, "i.ply"), Code::IndexOutOfRange, {"face 1", "vertex 9"});
  std::vector<uint8_t> badCount = ply;
  const uint16_t two = 2;
  std::memcpy(badCount.data() + data + 4 * vertexBytes + 2 * faceBytes + 1, &two, 2);  // face 2 has 2 corners
  expectFailure(readBytes(badCount, "b.ply"), Code::BadFace, {"face 2"});
  std::vector<uint8_t> badCoordinate = ply;
  const double inf = INFINITY;
  std::memcpy(badCoordinate.data() + data + 3 * vertexBytes, &inf, 8);  // vertex 3 x
  expectFailure(readBytes(badCoordinate, "n.ply"), Code::NonFinite, {"vertex 3", "inf"});
}

TEST(IoPlyBadInput, BinaryHeaderClaimingHugeCountsIsRefusedBeforeAllocating) {
  Bytes b;
  b.text(
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2147483648\nproperty list uchar int vertex_indices\nend_header\n");
  for (int i = 0; i < 9; ++i) b.put(0.f);
  expectFailure(readBytes(b.data, "h.ply"), Code::TooLarge, {"2147483648"});
  Bytes c;
  c.text(
      "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n");
  expectFailure(readBytes(c.data, "h.ply"), Code::Truncated, {"2000000000"});
}

TEST(IoDetectBinary, EveryPrefixOfBinarySamplesIsReadOrRefusedCleanly) {
  for (const std::vector<uint8_t>& sample : {tetraStl("t"), tetraPly(false), tetraPly(true)}) {
    for (size_t n = 0; n <= sample.size(); ++n) {
      Mesh m;
      ReadInfo info;
      const Status s = readMesh(sample.data(), n, n % 2 ? "x.stl" : "x.ply", {}, m, info);
      if (s.ok()) {
        for (int32_t v : m.triangles) EXPECT_LT(size_t(v), m.numVertices());
      } else {
        EXPECT_FALSE(s.message.empty());
      }
    }
  }
}

TEST(IoDetectBinary, RandomByteFlipsNeverCrash) {
  uint32_t state = 12345;  // fixed-seed LCG: deterministic
  for (const std::vector<uint8_t>& sample : {tetraStl("t"), tetraPly(false), tetraPly(true)}) {
    testing::expectByteFlipsAreSafe(sample, "x.ply", 300, 4, state);
  }
}

}  // namespace
}  // namespace toricut

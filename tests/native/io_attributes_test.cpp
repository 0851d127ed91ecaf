// The file's own normals and UVs (core/io/read.h MeshAttributes): per triangle
// corner in triangle order, from OBJ vn / vt, PLY vertex properties, glTF NORMAL /
// TEXCOORD_0 and STL facet normals, each file written here; the welded mesh and the
// read report are the same whether or not the attributes are asked for.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/read.h"

namespace toricut {
namespace {

using nlohmann::json;

struct Read {
  Status status;
  Mesh mesh;
  ReadInfo info;
  MeshAttributes attributes;
};

// Reads `bytes` twice, with and without attributes, and checks that the mesh and
// the report do not depend on asking for them.
Read readBoth(const std::vector<uint8_t>& bytes, const std::string& name) {
  Read with, without;
  with.status = readMesh(bytes.data(), bytes.size(), name, {}, with.mesh, with.info, &with.attributes);
  without.status = readMesh(bytes.data(), bytes.size(), name, {}, without.mesh, without.info);
  EXPECT_EQ(with.status.ok(), without.status.ok()) << name;
  EXPECT_EQ(with.mesh.positions, without.mesh.positions) << name;
  EXPECT_EQ(with.mesh.triangles, without.mesh.triangles) << name;
  EXPECT_EQ(with.info.fileVertices, without.info.fileVertices) << name;
  EXPECT_EQ(with.info.fileFaces, without.info.fileFaces) << name;
  EXPECT_EQ(with.info.mergedVertices, without.info.mergedVertices) << name;
  EXPECT_EQ(with.info.warnings, without.info.warnings) << name;
  return with;
}

Read readText(const std::string& text, const std::string& name) {
  return readBoth(std::vector<uint8_t>(text.begin(), text.end()), name);
}

std::vector<float> slice(const std::vector<float>& v, size_t begin, size_t n) {
  return std::vector<float>(v.begin() + ptrdiff_t(begin), v.begin() + ptrdiff_t(begin + n));
}

// A unit square as a quad, corner i of triangle t at 3t+i after the fan (v0,v1,v2), (v0,v2,v3).
TEST(IoAttributes, ObjNormalsAndUvsFollowTheFaceCornersThroughTheFan) {
  const Read r = readText(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
      "vn 0 0 1\nvn 0 0.6 0.8\n"
      "f 1/1/1 2/2/1 3/3/2 4/4/2\n",
      "square.obj");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_EQ(r.mesh.numTriangles(), 2u);
  EXPECT_EQ(r.mesh.triangles, (std::vector<int32_t>{0, 1, 2, 0, 2, 3}));
  ASSERT_EQ(r.attributes.uvs.size(), 6 * r.mesh.numTriangles());
  ASSERT_EQ(r.attributes.normals.size(), 9 * r.mesh.numTriangles());
  EXPECT_EQ(r.attributes.uvs, (std::vector<float>{0, 0, 1, 0, 1, 1, /**/ 0, 0, 1, 1, 0, 1}));
  EXPECT_EQ(slice(r.attributes.normals, 0, 9), (std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0.6f, 0.8f}));
  EXPECT_EQ(slice(r.attributes.normals, 9, 9), (std::vector<float>{0, 0, 1, 0, 0.6f, 0.8f, 0, 0.6f, 0.8f}));
}

TEST(IoAttributes, ObjUvSeamIsWeldedInTheMeshButKeepsEachCornersUv) {
  // Two triangles sharing the edge (1,0,0)-(0,1,0), each written with its own copy of
  // those vertices and different UVs there (a seam): the weld joins them, the UVs stay.
  const Read r = readText(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
      "vt 0 0\nvt 0.5 0\nvt 0 0.5\nvt 0.75 0.25\nvt 1 1\nvt 0.25 0.75\n"
      "f 1/1 2/2 3/3\nf 4/4 5/5 6/6\n",
      "seam.obj");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.mesh.numVertices(), 4u);
  EXPECT_EQ(r.mesh.triangles, (std::vector<int32_t>{0, 1, 2, 1, 3, 2}));
  EXPECT_EQ(r.attributes.uvs, (std::vector<float>{0, 0, 0.5f, 0, 0, 0.5f, 0.75f, 0.25f, 1, 1, 0.25f, 0.75f}));
  EXPECT_TRUE(r.attributes.normals.empty()) << "no vn in the file";
}

TEST(IoAttributes, ObjRelativeAttributeIndicesCountBackFromTheLatest) {
  const Read r = readText(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 -1\nf -3/-3/-1 -2/-2/-1 -1/-1/-1\n", "relative.obj");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.attributes.uvs, (std::vector<float>{0, 0, 1, 0, 0, 1}));
  EXPECT_EQ(r.attributes.normals, (std::vector<float>{0, 0, -1, 0, 0, -1, 0, 0, -1}));
}

TEST(IoAttributes, ObjAttributeMissingOnOneCornerIsLeftOutAndTheReadStillSucceeds) {
  // vt on the first face only; vn index 7 out of range on the second face.
  const Read r = readText(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\n"
      "f 1/1/1 2/1/1 3/1/1\nf 2//7 4//1 3//1\n",
      "partial.obj");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.mesh.numTriangles(), 2u);
  EXPECT_TRUE(r.attributes.uvs.empty());
  EXPECT_TRUE(r.attributes.normals.empty());
}

TEST(IoAttributes, PlyVertexNormalsAndUvsAreCopiedToTheCornersOfEachVertex) {
  for (const std::string uvNames : {"u v", "s t", "texture_u texture_v"}) {
    const std::string u = uvNames.substr(0, uvNames.find(' ')), v = uvNames.substr(uvNames.find(' ') + 1);
    const std::string ply =
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
        "property float nx\nproperty float ny\nproperty float nz\nproperty float " +
        u + "\nproperty float " + v +
        "\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0 0 0 1 0 0\n1 0 0 0 0.6 0.8 1 0\n1 1 0 1 0 0 1 1\n0 1 0 0 1 0 0 1\n4 0 1 2 3\n";
    const Read r = readText(ply, "quad.ply");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ASSERT_EQ(r.mesh.numTriangles(), 2u) << uvNames;
    ASSERT_EQ(r.attributes.uvs.size(), 12u) << uvNames;
    ASSERT_EQ(r.attributes.normals.size(), 18u) << uvNames;
    EXPECT_EQ(r.attributes.uvs, (std::vector<float>{0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1})) << uvNames;
    EXPECT_EQ(slice(r.attributes.normals, 0, 9), (std::vector<float>{0, 0, 1, 0, 0.6f, 0.8f, 1, 0, 0})) << uvNames;
    EXPECT_EQ(slice(r.attributes.normals, 9, 9), (std::vector<float>{0, 0, 1, 1, 0, 0, 0, 1, 0})) << uvNames;
  }
}

TEST(IoAttributes, BinaryPlyNormalsAreRead) {
  std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double "
      "z\n"
      "property float nx\nproperty float ny\nproperty float nz\nelement face 1\nproperty list uchar uint "
      "vertex_indices\n"
      "end_header\n";
  std::vector<uint8_t> bytes(header.begin(), header.end());
  auto put = [&](const void* p, size_t n) { bytes.insert(bytes.end(), (const uint8_t*)p, (const uint8_t*)p + n); };
  const double xyz[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const float n[3][3] = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
  for (int v = 0; v < 3; ++v) {
    put(xyz[v], 24);
    put(n[v], 12);
  }
  const uint8_t count = 3;
  const uint32_t idx[3] = {0, 1, 2};
  put(&count, 1);
  put(idx, 12);
  const Read r = readBoth(bytes, "tri.ply");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.attributes.normals, (std::vector<float>{0, 0, 1, 0, 1, 0, 1, 0, 0}));
  EXPECT_TRUE(r.attributes.uvs.empty());
}

// A GLB with one primitive (NORMAL, TEXCOORD_0 optional) under a node.
std::vector<uint8_t> glb(bool withNormals, bool withUvs, const json& node, bool secondPrimitiveWithout = false) {
  const float positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const float normals[] = {0, 0, 1, 1, 0, 0, 0, 1, 0};
  const float uvs[] = {0, 0, 1, 0, 0.25f, 0.75f};
  const uint16_t indices[] = {0, 1, 2, 0};  // padded to 4 bytes
  std::vector<uint8_t> bin;
  json views = json::array(), accessors = json::array();
  auto add = [&](const void* data, size_t bytes, int componentType, size_t count, const char* type) {
    const size_t offset = bin.size();
    bin.insert(bin.end(), (const uint8_t*)data, (const uint8_t*)data + bytes);
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
    accessors.push_back(
        {{"bufferView", views.size() - 1}, {"componentType", componentType}, {"count", count}, {"type", type}});
    return int(accessors.size() - 1);
  };
  json attributes = {{"POSITION", add(positions, sizeof positions, 5126, 3, "VEC3")}};
  const int index = add(indices, sizeof indices, 5123, 3, "SCALAR");
  if (withNormals) attributes["NORMAL"] = add(normals, sizeof normals, 5126, 3, "VEC3");
  if (withUvs) attributes["TEXCOORD_0"] = add(uvs, sizeof uvs, 5126, 3, "VEC2");
  json primitives = json::array({{{"attributes", attributes}, {"indices", index}}});
  if (secondPrimitiveWithout)
    primitives.push_back({{"attributes", {{"POSITION", attributes["POSITION"]}}}, {"indices", index}});
  json n = node;
  n["mesh"] = 0;
  json doc = {{"asset", {{"version", "2.0"}}},
              {"buffers", json::array({{{"byteLength", bin.size()}}})},
              {"bufferViews", views},
              {"accessors", accessors},
              {"meshes", json::array({{{"primitives", primitives}}})},
              {"nodes", json::array({n})},
              {"scenes", json::array({{{"nodes", {0}}}})}};
  std::string text = doc.dump();
  while (text.size() % 4) text += ' ';
  while (bin.size() % 4) bin.push_back(0);
  std::vector<uint8_t> out;
  auto u32 = [&](uint32_t v) {
    for (int b = 0; b < 4; ++b) out.push_back(uint8_t(v >> (8 * b)));
  };
  out.insert(out.end(), {'g', 'l', 'T', 'F'});
  u32(2);
  u32(uint32_t(28 + text.size() + bin.size()));
  u32(uint32_t(text.size()));
  u32(0x4E4F534A);
  out.insert(out.end(), text.begin(), text.end());
  u32(uint32_t(bin.size()));
  u32(0x004E4942);
  out.insert(out.end(), bin.begin(), bin.end());
  return out;
}

TEST(IoAttributes, GltfNormalAndTexcoordArePerCornerWithVUp) {
  const Read r = readBoth(glb(true, true, json::object()), "tri.glb");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_EQ(r.mesh.numTriangles(), 1u);
  EXPECT_EQ(r.attributes.normals, (std::vector<float>{0, 0, 1, 1, 0, 0, 0, 1, 0}));
  EXPECT_EQ(r.attributes.uvs, (std::vector<float>{0, 1, 1, 1, 0.25f, 0.25f})) << "glTF v down becomes 1 - v";
}

TEST(IoAttributes, GltfNormalsTurnWithTheNodeAndStayUnitUnderScaling) {
  // 90° about z (quaternion x y z w), then a non-uniform scale: a normal n becomes
  // R S^-1 n, renormalised. (0,0,1) stays (0,0,1); (1,0,0) → S^-1: (0.5,0,0) → R: (0,1,0).
  const double h = std::sqrt(0.5);
  const Read r = readBoth(glb(true, false, {{"rotation", {0, 0, h, h}}, {"scale", {2, 1, 1}}}), "turned.glb");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_EQ(r.attributes.normals.size(), 9u);
  const float expected[9] = {0, 0, 1, 0, 1, 0, -1, 0, 0};
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(r.attributes.normals[size_t(k)], expected[k], 1e-6) << k;
  EXPECT_TRUE(r.attributes.uvs.empty());
}

TEST(IoAttributes, GltfPrimitiveWithoutNormalsLeavesThemOutForTheFile) {
  const Read r = readBoth(glb(true, true, json::object(), /*secondPrimitiveWithout=*/true), "two.glb");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.mesh.numTriangles(), 2u);
  EXPECT_TRUE(r.attributes.normals.empty());
  EXPECT_TRUE(r.attributes.uvs.empty());
}

std::vector<uint8_t> binaryStl(const std::vector<std::array<float, 12>>& facets) {
  std::vector<uint8_t> out(80, 0);
  const uint32_t n = uint32_t(facets.size());
  out.insert(out.end(), (const uint8_t*)&n, (const uint8_t*)&n + 4);
  for (const auto& f : facets) {
    out.insert(out.end(), (const uint8_t*)f.data(), (const uint8_t*)f.data() + 48);
    out.push_back(0);
    out.push_back(0);
  }
  return out;
}

TEST(IoAttributes, StlFacetNormalIsOnEachOfItsCorners) {
  const Read r =
      readBoth(binaryStl({{0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 0}}), "two.stl");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.mesh.numVertices(), 4u);
  EXPECT_EQ(r.attributes.normals, (std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}));
  const Read ascii = readText(
      "solid s\nfacet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid "
      "s\n",
      "down.stl");
  ASSERT_TRUE(ascii.status.ok()) << ascii.status.message;
  EXPECT_EQ(ascii.attributes.normals, (std::vector<float>{0, 0, -1, 0, 0, -1, 0, 0, -1}));
}

TEST(IoAttributes, StlWithZeroFacetNormalsHasNoNormals) {
  const Read r =
      readBoth(binaryStl({{0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}}), "zero.stl");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_TRUE(r.attributes.normals.empty());
}

TEST(IoAttributes, OffAndObjWithoutAttributesHaveNone) {
  const Read off = readText("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "t.off");
  ASSERT_TRUE(off.status.ok());
  EXPECT_TRUE(off.attributes.empty());
  const Read obj = readText("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj");
  ASSERT_TRUE(obj.status.ok());
  EXPECT_TRUE(obj.attributes.empty());
}

}  // namespace
}  // namespace toricut

namespace toricut {
namespace {

// Real files (Debian's assimp-testmodels, when installed): every OBJ, PLY, STL and
// glTF 2.0 file that reads gives the same mesh and report with attributes as without,
// and the attributes have one value per corner; files known to carry vn / vt / NORMAL /
// TEXCOORD_0 on every corner return them.
TEST(IoAttributes, RealFilesReadTheSameMeshWithAttributesAndOneValuePerCorner) {
  namespace fs = std::filesystem;
  const fs::path root = "/usr/share/assimp/models";
  if (!fs::exists(root)) GTEST_SKIP() << "assimp-testmodels not installed";
  int read = 0, withNormals = 0, withUvs = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() ||
        (ext != ".obj" && ext != ".ply" && ext != ".stl" && ext != ".glb" && ext != ".gltf"))
      continue;
    if (entry.file_size() > (size_t(8) << 20)) continue;  // keep the test quick
    Mesh a, b;
    ReadInfo ia, ib;
    MeshAttributes attributes;
    const Status sa = readMeshFile(entry.path().string(), {}, a, ia, &attributes);
    const Status sb = readMeshFile(entry.path().string(), {}, b, ib);
    const std::string name = entry.path().string();
    ASSERT_EQ(sa.ok(), sb.ok()) << name;
    EXPECT_EQ(sa.code, sb.code) << name;
    if (!sa.ok()) {
      EXPECT_TRUE(attributes.empty()) << name;
      continue;
    }
    ++read;
    EXPECT_EQ(a.positions, b.positions) << name;
    EXPECT_EQ(a.triangles, b.triangles) << name;
    EXPECT_EQ(ia.warnings, ib.warnings) << name;
    if (!attributes.normals.empty()) {
      ++withNormals;
      EXPECT_EQ(attributes.normals.size(), 9 * a.numTriangles()) << name;
    }
    if (!attributes.uvs.empty()) {
      ++withUvs;
      EXPECT_EQ(attributes.uvs.size(), 6 * a.numTriangles()) << name;
    }
  }
  EXPECT_GT(read, 20);
  EXPECT_GT(withNormals, 5);
  EXPECT_GT(withUvs, 3);
  for (const char* file : {"OBJ/spider.obj", "PLY/cube_uv.ply", "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb"}) {
    Mesh m;
    ReadInfo info;
    MeshAttributes attributes;
    ASSERT_TRUE(readMeshFile((root / file).string(), {}, m, info, &attributes).ok()) << file;
    EXPECT_EQ(attributes.uvs.size(), 6 * m.numTriangles()) << file;
  }
}

}  // namespace
}  // namespace toricut

// Real-world variants the readers accept or refuse by name (docs/robustness.md):
// glTF 1.0 files are refused with "glTF 1.0 is not supported; convert to 2.0",
// PLY header lines with an unknown first word are skipped with a warning.
// Small literal files here, plus the real files of Debian's assimp-testmodels
// (installed by scripts/setup.sh) when that package is present.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "io/read.h"
#include "support/fixtures.h"

namespace toricut {
namespace {

namespace fs = std::filesystem;

const std::string kAssimp = "/usr/share/assimp/models";

Status readText(const std::string& text, const std::string& name, Mesh& mesh, ReadInfo& info) {
  return readMesh(reinterpret_cast<const uint8_t*>(text.data()), text.size(), name, ReadOptions{}, mesh, info);
}

bool anyWarningContains(const ReadInfo& info, const std::string& needle) {
  for (const std::string& w : info.warnings)
    if (w.find(needle) != std::string::npos) return true;
  return false;
}

const char* kTetraBody =
    "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";

TEST(IoLenientPly, UnmarkedHeaderLineIsSkippedWithAWarningNamingTheLine) {
  const std::string text = std::string("ply\nformat ascii 1.0\nCreated by Some Exporter 2.47\n") + kTetraBody;
  Mesh mesh;
  ReadInfo info;
  const Status s = readText(text, "created_by.ply", mesh, info);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(mesh.numTriangles(), 4u);
  EXPECT_EQ(mesh.numVertices(), 4u);
  EXPECT_TRUE(anyWarningContains(info, "line 3")) << "the warning names the header line";
  EXPECT_TRUE(anyWarningContains(info, "Created by Some Exporter")) << "the warning shows the line";
}

TEST(IoLenientPly, ManyJunkHeaderLinesGiveABoundedNumberOfWarnings) {
  std::string text = "ply\nformat ascii 1.0\n";
  for (int i = 0; i < 1000; ++i) text += "junk line " + std::to_string(i) + "\n";
  text += kTetraBody;
  Mesh mesh;
  ReadInfo info;
  ASSERT_TRUE(readText(text, "junk.ply", mesh, info).ok());
  EXPECT_EQ(mesh.numTriangles(), 4u);
  EXPECT_LT(info.warnings.size(), 20u);
  EXPECT_TRUE(anyWarningContains(info, "995")) << "the lines not shown are counted";
}

TEST(IoLenientPly, MalformedKeywordLinesAreStillErrors) {
  // A line that starts with a PLY keyword but is malformed is not skipped.
  const std::string text = std::string("ply\nformat ascii 1.0\nelement vertex\n") + kTetraBody;
  Mesh mesh;
  ReadInfo info;
  const Status s = readText(text, "bad_element.ply", mesh, info);
  EXPECT_EQ(s.code, Code::BadHeader) << s.message;
  EXPECT_NE(s.message.find("line 3"), std::string::npos) << s.message;
}

TEST(IoLenientPly, WusonFromAssimpTestmodelsReadsWithTheWarning) {
  const std::string path = kAssimp + "/PLY/Wuson.ply";
  TORICUT_REQUIRE_ASSIMP(path);
  Mesh mesh;
  ReadInfo info;
  const Status s = readMeshFile(path, ReadOptions{}, mesh, info);
  ASSERT_TRUE(s.ok()) << s.message;
  // The header declares 3732 faces; all are triangles or quads, so at least that many triangles.
  EXPECT_GE(info.fileFaces, 3732);
  EXPECT_GE(mesh.numTriangles(), 3732u);
  EXPECT_TRUE(anyWarningContains(info, "Created by")) << "the skipped line reaches the user";
}

const char* kGltf2Minimal = R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[]}],"scene":0})";

TEST(IoGltf1, AssetVersionOneIsRefusedByName) {
  for (const std::string& version : {std::string("\"1.0\""), std::string("\"1.0.2\""), std::string("1")}) {
    const std::string text = R"({"asset":{"version":)" + version + R"(},"meshes":[],"accessors":[]})";
    Mesh mesh;
    ReadInfo info;
    const Status s = readText(text, "old.gltf", mesh, info);
    EXPECT_EQ(s.code, Code::BadHeader) << version;
    EXPECT_NE(s.message.find("glTF 1.0 is not supported; convert to 2.0"), std::string::npos) << s.message;
  }
}

TEST(IoGltf1, OneZeroStructureWithoutVersionIsRefusedByName) {
  // glTF 1.0 keyed its objects by id: dictionaries instead of arrays.
  const std::string text = R"({"meshes":{"mesh_0":{"primitives":[]}},"scene":"defaultScene"})";
  Mesh mesh;
  ReadInfo info;
  const Status s = readText(text, "old.gltf", mesh, info);
  EXPECT_EQ(s.code, Code::BadHeader);
  EXPECT_NE(s.message.find("glTF 1.0 is not supported"), std::string::npos) << s.message;
}

TEST(IoGltf1, VersionTwoIsNotMistakenForOne) {
  Mesh mesh;
  ReadInfo info;
  const Status s = readText(kGltf2Minimal, "new.gltf", mesh, info);
  EXPECT_EQ(s.code, Code::NoTriangles) << s.message;  // valid 2.0, just empty
  EXPECT_EQ(s.message.find("1.0"), std::string::npos) << s.message;
}

TEST(IoGltf1, EveryGltf1FileOfAssimpTestmodelsIsRefusedByName) {
  const std::string dir = kAssimp + "/glTF";
  TORICUT_REQUIRE_ASSIMP(dir);
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".gltf" && ext != ".glb") continue;
    ++files;
    Mesh mesh;
    ReadInfo info;
    const Status s = readMeshFile(entry.path().string(), ReadOptions{}, mesh, info);
    EXPECT_EQ(s.code, Code::BadHeader) << entry.path() << ": " << s.message;
    EXPECT_NE(s.message.find("glTF 1.0 is not supported; convert to 2.0"), std::string::npos)
        << entry.path() << ": " << s.message;
  }
  EXPECT_GE(files, 5) << "the package's glTF/ directory holds the 1.0 samples";
}

}  // namespace
}  // namespace toricut

// `info` and `decompose` decide alike (docs/robustness.md): over
// every file of the malformed corpus (tests/corpus) and every OBJ / STL / PLY /
// OFF / glTF / GLB file of Debian's assimp-testmodels (installed by
// scripts/setup.sh), the code `info` gives (the reader's, or its reasonCode)
// is the code decompose's preparation gives -- on the input and on the input
// refined 1->4, which decompose() prepares again when it refines. Refused
// files are also run through decomposeJson(), which must refuse them with that
// code before doing any work.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "api/api.h"
#include "generate/generate.h"
#include "io/read.h"
#include "io/write.h"
#include "mesh/subdivide.h"
#include "support/fixtures.h"
#include "topology/prepare.h"

namespace toricut {
namespace {

namespace fs = std::filesystem;

std::string corpusDir() {
  const std::string self = __FILE__;
  return self.substr(0, self.find_last_of('/')) + "/../corpus";
}

const char* kAssimp = "/usr/share/assimp/models";

std::vector<std::string> meshFiles(const std::string& dir, bool recursive) {
  std::vector<std::string> out;
  if (!fs::exists(dir)) return out;
  auto consider = [&](const fs::directory_entry& entry) {
    if (!entry.is_regular_file()) return;
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".obj" || ext == ".stl" || ext == ".ply" || ext == ".off" || ext == ".gltf" || ext == ".glb")
      out.push_back(entry.path().string());
  };
  if (recursive)
    for (const auto& e : fs::recursive_directory_iterator(dir)) consider(e);
  else
    for (const auto& e : fs::directory_iterator(dir)) consider(e);
  std::sort(out.begin(), out.end());
  return out;
}

struct Counts {
  int files = 0, accepted = 0, refused = 0, unreadable = 0;
};

// The decision for one file, checked three ways; returns the agreed code name.
std::string checkAgreement(const std::string& path, Counts& counts) {
  const nlohmann::json info = nlohmann::json::parse(infoJsonFromFile(path, "{}"));
  ReadOptions ro;
  Mesh mesh;
  ReadInfo readInfo;
  const Status read = readMeshFile(path, ro, mesh, readInfo);
  ++counts.files;
  if (!read.ok()) {
    ++counts.unreadable;
    EXPECT_FALSE(info.value("ok", true)) << path;
    EXPECT_EQ(info.value("code", ""), codeName(read.code)) << path;
    return codeName(read.code);
  }
  EXPECT_TRUE(info.value("ok", false)) << path << ": " << info.dump().substr(0, 300);
  const std::string infoCode = info.value("reasonCode", "?");
  PreparedMesh prepared;
  const Status decision = prepareForDecomposition(mesh, prepared);
  EXPECT_EQ(infoCode, codeName(decision.code))
      << path << ": info says " << info.value("reason", "") << "; decompose's preparation says " << decision.message;
  if (!decision.ok()) {
    EXPECT_EQ(info.value("reason", ""), decision.message) << path;
  }
  EXPECT_EQ(info.value("decomposable", false), decision.ok()) << path;
  // decompose() prepares every refined level again: the refinement must not
  // change the decision (a refined face that repeats a vertex once became a
  // two-sided pair, and decompose refused what info accepted).
  if (mesh.numTriangles() <= 200000) {
    PreparedMesh refined;
    const Status again = prepareForDecomposition(subdivide(mesh), refined);
    EXPECT_EQ(codeName(again.code), codeName(decision.code)) << path << " refined: " << again.message;
    if (decision.ok() && again.ok()) {
      EXPECT_EQ(refined.components.size(), prepared.components.size()) << path;
      for (size_t c = 0; c < prepared.components.size() && c < refined.components.size(); ++c)
        EXPECT_EQ(refined.components[c].genus, prepared.components[c].genus) << path << " component " << c;
    }
  }
  if (decision.ok()) {
    ++counts.accepted;
  } else {
    ++counts.refused;
    const std::vector<uint8_t> bytes = testing::readBytes(path);
    const nlohmann::json d = nlohmann::json::parse(decomposeJson(bytes.data(), bytes.size(), path, "{}", {}, false));
    // Without side-car files a .gltf may not even read; when it reads, the refusal matches.
    if (d.value("code", "") != "external_resource") {
      EXPECT_FALSE(d.value("ok", true)) << path;
      EXPECT_EQ(d.value("code", ""), infoCode) << path << ": " << d.value("message", "");
    }
  }
  return codeName(decision.code);
}

TEST(ApiAgreement, InfoAndDecomposeDecideAlikeOnTheMalformedCorpus) {
  Counts counts;
  for (const std::string& path : meshFiles(corpusDir(), false)) checkAgreement(path, counts);
  EXPECT_GE(counts.files, 80);
  EXPECT_GT(counts.accepted, 0);
  EXPECT_GT(counts.refused, 0);
  EXPECT_GT(counts.unreadable, 0);
}

TEST(ApiAgreement, InfoAndDecomposeDecideAlikeOnAssimpTestmodels) {
  if (!fs::exists(kAssimp)) {
    if (std::getenv("CI")) FAIL() << "assimp-testmodels missing on CI";
    GTEST_SKIP() << "assimp-testmodels not installed (scripts/setup.sh)";
  }
  Counts counts;
  std::vector<std::string> files;
  for (const char* sub : {"OBJ", "STL", "PLY", "OFF", "glTF", "glTF2"})
    for (const std::string& f : meshFiles(std::string(kAssimp) + "/" + sub, true)) files.push_back(f);
  for (const std::string& path : files) checkAgreement(path, counts);
  RecordProperty("files", counts.files);
  std::printf("assimp-testmodels: %d files, %d decomposable, %d refused by preparation, %d unreadable\n", counts.files,
              counts.accepted, counts.refused, counts.unreadable);
  EXPECT_GE(counts.files, 90);
  EXPECT_GT(counts.accepted, 0);
}

TEST(ApiAgreement, InfoAndDecomposeReportTheSameRepairsPerComponent) {
  // A torus with a face that repeats one of its vertices, and apart from it a
  // square whose first triangle is there twice, with opposite orientations.
  Mesh m = makeTorus(2.0, 0.6, 16, 8);
  const int32_t a = m.triangles[0], b = m.triangles[1];
  m.triangles.insert(m.triangles.end(), {a, a, b});
  std::string obj = writeObj(m);
  obj += "v 10 0 0\nv 11 0 0\nv 10 1 0\nv 11 1 0\n";
  const int32_t n = int32_t(m.numVertices());
  obj += "f " + std::to_string(n + 1) + " " + std::to_string(n + 2) + " " + std::to_string(n + 3) + "\n";
  obj += "f " + std::to_string(n + 1) + " " + std::to_string(n + 3) + " " + std::to_string(n + 2) + "\n";
  obj += "f " + std::to_string(n + 2) + " " + std::to_string(n + 4) + " " + std::to_string(n + 3) + "\n";
  const auto* bytes = reinterpret_cast<const uint8_t*>(obj.data());
  const nlohmann::json info = nlohmann::json::parse(infoJson(bytes, obj.size(), "repaired.obj", "{}"));
  const nlohmann::json dec = nlohmann::json::parse(decomposeJson(bytes, obj.size(), "repaired.obj", "{}"));
  ASSERT_TRUE(info.value("decomposable", false)) << info.dump().substr(0, 400);
  ASSERT_TRUE(dec.value("ok", false)) << dec.dump().substr(0, 400);
  ASSERT_EQ(info["components"].size(), dec["components"].size());
  ASSERT_EQ(info["components"].size(), 2u);  // the torus and the remaining triangle of the sheet
  for (size_t i = 0; i < info["components"].size(); ++i)
    EXPECT_EQ(info["components"][i]["repaired"], dec["components"][i]["repaired"]) << "component " << i;
  EXPECT_EQ(dec["components"][0]["repaired"]["degenerateFaces"], 1);
  EXPECT_EQ(dec["components"][1]["repaired"]["twoSidedFaces"], 2);
  EXPECT_EQ(dec["repaired"]["twoSidedFaces"], 2);
  EXPECT_EQ(dec["repaired"]["degenerateFaces"], 1);
  // The dropped faces are labelled -2, the genus-0 sheet -1, the torus's faces a part.
  const std::vector<int> labels = dec["labels"].get<std::vector<int>>();
  const size_t torusFaces = m.numTriangles() - 1;
  EXPECT_EQ(labels[torusFaces], -2);
  EXPECT_EQ(labels[torusFaces + 1], -2);
  EXPECT_EQ(labels[torusFaces + 2], -2);
  EXPECT_EQ(labels[torusFaces + 3], -1);
  auto mentions = [](const nlohmann::json& warnings, const char* text) {
    for (const auto& w : warnings)
      if (w.get<std::string>().find(text) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(mentions(info["warnings"], "two-sided")) << info["warnings"].dump();
  EXPECT_TRUE(mentions(dec["warnings"], "two-sided")) << dec["warnings"].dump();
}

}  // namespace
}  // namespace toricut

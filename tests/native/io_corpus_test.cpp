// The malformed-input corpus (tests/corpus, docs/robustness.md): every file
// gives the error code its manifest line names (expected.txt written by
// make_corpus.py, expected-fuzz.txt for inputs found by fuzzing), and no reader
// allocates beyond what the input can hold: header counts are checked against
// ReadOptions::maxTriangles and the remaining bytes before any reserve.
#include <gtest/gtest.h>

#include <atomic>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include "io/read.h"
#include "support/fixtures.h"
#include "topology/prepare.h"

// Largest single allocation since the last reset: replacing the global
// operator new is the only way to see what a reader reserves from a header.
static std::atomic<size_t> gLargestAllocation{0};

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"  // malloc/free pair of the replacement below
#endif

void* operator new(size_t size) {
  size_t seen = gLargestAllocation.load(std::memory_order_relaxed);
  while (size > seen && !gLargestAllocation.compare_exchange_weak(seen, size)) {
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }

namespace toricut {
namespace {

struct CorpusEntry {
  std::string file, stage, expect;  // expect: a code name, or "ok k=v ..."
};

// tests/corpus, next to this file's folder (CMake compiles with absolute paths).
std::string corpusDir() {
  const std::string self = __FILE__;
  return self.substr(0, self.find_last_of('/')) + "/../corpus";
}

std::vector<CorpusEntry> loadManifest() {
  std::vector<CorpusEntry> entries;
  for (const char* manifest : {"expected.txt", "expected-fuzz.txt"}) {
    std::ifstream in(corpusDir() + "/" + manifest);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream fields(line);
      CorpusEntry entry;
      fields >> entry.file >> entry.stage;
      std::getline(fields >> std::ws, entry.expect);
      entries.push_back(entry);
    }
  }
  return entries;
}

std::map<std::string, std::string> keyValues(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string word;
  in >> word;  // "ok"
  while (in >> word) {
    const size_t eq = word.find('=');
    if (eq != std::string::npos) out[word.substr(0, eq)] = word.substr(eq + 1);
  }
  return out;
}

std::string joined(const std::vector<ComponentInfo>& components, int32_t ComponentInfo::*field) {
  std::string out;
  for (const ComponentInfo& c : components) out += (out.empty() ? "" : ",") + std::to_string(c.*field);
  return out;
}

TEST(IoCorpus, ManifestListsEveryCorpusFileAndBothManifestsExist) {
  const std::vector<CorpusEntry> entries = loadManifest();
  ASSERT_GE(entries.size(), 60u) << "tests/corpus/expected.txt missing or short";
  std::ifstream fuzz(corpusDir() + "/expected-fuzz.txt");
  EXPECT_TRUE(fuzz.good()) << "tests/corpus/expected-fuzz.txt missing";
  for (const CorpusEntry& e : entries) {
    EXPECT_TRUE(e.stage == "read" || e.stage == "prepare" || e.stage == "decompose") << e.file << ": " << e.stage;
    EXPECT_FALSE(e.expect.empty()) << e.file;
    EXPECT_TRUE(std::ifstream(corpusDir() + "/" + e.file).good()) << e.file << " listed but missing";
  }
}

class CorpusFile : public ::testing::TestWithParam<CorpusEntry> {};

TEST_P(CorpusFile, GivesItsExpectedCodeWithoutAllocatingBeyondTheInput) {
  const CorpusEntry& entry = GetParam();
  const std::vector<uint8_t> bytes = testing::readBytes(corpusDir() + "/" + entry.file);
  Mesh mesh;
  ReadInfo info;
  gLargestAllocation = 0;
  const Status read = readMesh(bytes.data(), bytes.size(), entry.file, ReadOptions{}, mesh, info);
  // The biggest structure a reader may build is the soup (positions as doubles
  // from 4-byte floats: 2x) plus the welding map: 64 bytes per input byte is
  // generous; a header-sized reserve (2^31 faces) is far beyond it.
  EXPECT_LE(gLargestAllocation.load(), 64 * bytes.size() + (size_t(1) << 16)) << entry.file;
  if (entry.stage == "read") {
    EXPECT_EQ(codeName(read.code), entry.expect) << entry.file << ": " << read.message;
    EXPECT_FALSE(read.message.empty()) << entry.file << ": a failure says what is wrong";
    EXPECT_EQ(mesh.numTriangles(), 0u) << entry.file;
    return;
  }
  ASSERT_TRUE(read.ok()) << entry.file << ": " << read.message;
  if (entry.stage != "prepare") return;  // decompose entries: decompose_degenerate_test
  PreparedMesh prepared;
  const Status status = prepare(mesh, prepared);
  if (entry.expect.rfind("ok", 0) != 0) {
    EXPECT_EQ(codeName(status.code), entry.expect) << entry.file << ": " << status.message;
    return;
  }
  ASSERT_TRUE(status.ok()) << entry.file << ": " << status.message;
  for (const auto& [key, value] : keyValues(entry.expect)) {
    if (key == "components") EXPECT_EQ(std::to_string(prepared.components.size()), value) << entry.file;
    else if (key == "genus") EXPECT_EQ(joined(prepared.components, &ComponentInfo::genus), value) << entry.file;
    else if (key == "boundaries")
      EXPECT_EQ(joined(prepared.components, &ComponentInfo::boundaryLoops), value) << entry.file;
    else if (key == "split") EXPECT_EQ(std::to_string(prepared.splitVertices), value) << entry.file;
    else if (key == "duplicate") EXPECT_EQ(std::to_string(prepared.droppedDuplicate), value) << entry.file;
    else if (key == "degenerate") EXPECT_EQ(std::to_string(prepared.droppedDegenerate), value) << entry.file;
    else if (key == "twosided") EXPECT_EQ(std::to_string(prepared.droppedTwoSided), value) << entry.file;
    else ADD_FAILURE() << entry.file << ": unknown manifest key " << key;
  }
}

std::string entryName(const ::testing::TestParamInfo<CorpusEntry>& info) {
  std::string name = info.param.file;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, CorpusFile, ::testing::ValuesIn(loadManifest()), entryName);

// --- limits (ReadOptions::maxBytes / maxTriangles, core/io/read.h)

TEST(IoLimits, InputOverMaxBytesIsRefusedBeforeParsing) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  ReadOptions options;
  options.maxBytes = obj.size() - 1;
  Mesh mesh;
  ReadInfo info;
  const Status status =
      readMesh(reinterpret_cast<const uint8_t*>(obj.data()), obj.size(), "a.obj", options, mesh, info);
  EXPECT_EQ(status.code, Code::TooLarge) << status.message;
  options.maxBytes = obj.size();
  EXPECT_TRUE(readMesh(reinterpret_cast<const uint8_t*>(obj.data()), obj.size(), "a.obj", options, mesh, info).ok());
}

// One small file per format with 4 triangles, read with maxTriangles 3: refused, and
// with 4: accepted.
TEST(IoLimits, MaxTrianglesIsEnforcedByEveryReader) {
  const std::vector<std::pair<std::string, std::string>> files = {
      {"tetra.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"},
      {"tetra.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"},
      {"tetra.ply",
       "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
       "element face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
       "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"},
      {"tetra.stl",
       "solid t\n"
       "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
       "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
       "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
       "facet normal 0 0 0\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
       "endsolid t\n"}};
  std::vector<std::pair<std::string, std::vector<uint8_t>>> inputs;
  for (const auto& [name, text] : files) inputs.push_back({name, std::vector<uint8_t>(text.begin(), text.end())});
  // a valid glTF tetrahedron (with 120 nested arrays in "extras", under the depth limit)
  inputs.push_back({"tetra.gltf", testing::readBytes(corpusDir() + "/gltf_nesting_at_limit.gltf")});
  // a binary STL with 4 triangles
  std::vector<uint8_t> stl(84 + 4 * 50, 0);
  stl[80] = 4;
  const float corners[4][9] = {{0, 0, 0, 0, 1, 0, 1, 0, 0},
                               {0, 0, 0, 1, 0, 0, 0, 0, 1},
                               {0, 0, 0, 0, 0, 1, 0, 1, 0},
                               {1, 0, 0, 0, 1, 0, 0, 0, 1}};
  for (int t = 0; t < 4; ++t) std::memcpy(stl.data() + 84 + 50 * t + 12, corners[t], sizeof corners[t]);
  inputs.push_back({"tetra_binary.stl", stl});
  for (const auto& [name, bytes] : inputs) {
    ReadOptions options;
    options.maxTriangles = 3;
    Mesh mesh;
    ReadInfo info;
    Status status = readMesh(bytes.data(), bytes.size(), name, options, mesh, info);
    EXPECT_EQ(status.code, Code::TooLarge) << name << ": " << status.message;
    options.maxTriangles = 4;
    status = readMesh(bytes.data(), bytes.size(), name, options, mesh, info);
    EXPECT_TRUE(status.ok()) << name << ": " << status.message;
    EXPECT_EQ(mesh.numTriangles(), 4u) << name;
  }
}

}  // namespace
}  // namespace toricut

// Shared helpers for the native tests: where the real meshes are, reading files.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace toricut::testing {

// Folder of libcgal-demo's data/meshes (empty string if not fetched).
std::string cgalMeshDir();
// Full path of a libcgal-demo mesh, or "" if the package data is not present.
std::string cgalMesh(const std::string& name);
// Full path of a committed fixture under tests/fixtures.
std::string fixture(const std::string& name);
std::vector<uint8_t> readBytes(const std::string& path);

// Overwrites `flips` random bytes of `sample` (fixed-seed LCG in `state`,
// deterministic) `trials` times; each mutant must read without crashing, and
// when it reads, every triangle index must be in range.
void expectByteFlipsAreSafe(const std::vector<uint8_t>& sample, const std::string& fileName, int trials, int flips,
                            uint32_t& state);

}  // namespace toricut::testing

// Skips the test (with the reason) when a libcgal-demo mesh is missing; on CI
// (CI=true) a missing mesh is a failure instead, so a broken fetch cannot hide tests.
#define TORICUT_REQUIRE_CGAL(path)                                                      \
  do {                                                                                  \
    if ((path).empty()) {                                                               \
      if (std::getenv("CI")) FAIL() << "libcgal-demo meshes missing on CI";             \
      GTEST_SKIP() << "libcgal-demo meshes not fetched (scripts/fetch-test-meshes.sh)"; \
    }                                                                                   \
  } while (0)

// Files of Debian's assimp-testmodels (installed by scripts/setup.sh): a
// missing one fails the test on CI and skips it elsewhere.
#define TORICUT_REQUIRE_ASSIMP(path)                                                    \
  do {                                                                                  \
    if (!std::filesystem::exists(path)) {                                               \
      if (std::getenv("CI")) FAIL() << "assimp-testmodels missing on CI: " << (path);   \
      GTEST_SKIP() << "assimp-testmodels not installed (scripts/setup.sh): " << (path); \
    }                                                                                   \
  } while (0)

// libFuzzer harness for one mesh reader: toricut::readMesh on the fuzzer's
// bytes under a fixed file name (TORICUT_FUZZ_FILE_NAME, e.g. "input.ply"), so
// the extension fallback of format detection is exercised too. Default
// ReadOptions (the limits users get). Checks the reader's contract: any input
// gives a Status; on success the mesh is consistent (indices in range, finite
// coordinates) and the file's attributes, when there are any, have one finite
// value per triangle corner; on failure both are empty.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "io/read.h"

#ifndef TORICUT_FUZZ_FILE_NAME
#error "define TORICUT_FUZZ_FILE_NAME"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  toricut::Mesh mesh;
  toricut::ReadInfo info;
  toricut::MeshAttributes attributes;
  const toricut::Status status =
      toricut::readMesh(data, size, TORICUT_FUZZ_FILE_NAME, toricut::ReadOptions{}, mesh, info, &attributes);
  if (!status.ok()) {
    if (mesh.numTriangles() != 0 || mesh.numVertices() != 0) std::abort();  // failure leaves no half-read mesh
    if (!attributes.empty()) std::abort();
    return 0;
  }
  if (!attributes.normals.empty() && attributes.normals.size() != 9 * mesh.numTriangles()) std::abort();
  if (!attributes.uvs.empty() && attributes.uvs.size() != 6 * mesh.numTriangles()) std::abort();
  for (float x : attributes.normals)
    if (!std::isfinite(x)) std::abort();
  for (float x : attributes.uvs)
    if (!std::isfinite(x)) std::abort();
  const int64_t n = int64_t(mesh.numVertices());
  if (mesh.numTriangles() == 0) std::abort();
  for (int32_t v : mesh.triangles)
    if (v < 0 || v >= n) std::abort();
  for (double x : mesh.positions)
    if (!std::isfinite(x)) std::abort();
  return 0;
}

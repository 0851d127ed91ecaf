// Compressed glTF buffers, internal to core/io (the reader is gltf.cpp):
// KHR_draco_mesh_compression primitives (libdraco, TORICUT_HAVE_DRACO) and
// EXT_meshopt_compression buffer views (libmeshoptimizer 0.18,
// TORICUT_HAVE_MESHOPT), both native only (CMake option
// TORICUT_NATIVE_COMPRESSED_GLTF). The WASM build compiles neither and leaves
// compressed glTF to the page's three.js decoders.
// References: the Khronos extension specifications KHR_draco_mesh_compression
// and EXT_meshopt_compression.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/status.h"

namespace tinygltf {
class Model;
class Value;
}  // namespace tinygltf

namespace toricut::io {

// Byte range [begin, begin + length) and byteStride of buffer view `viewIndex`,
// validated against its buffer; `what` names the referrer in the message.
// Defined in gltf.cpp (the accessor reader uses it too).
Status bufferViewRange(const tinygltf::Model& model, int viewIndex, const std::string& what, const uint8_t*& begin,
                       size_t& length, size_t& stride);

#ifdef TORICUT_HAVE_DRACO
// Decodes the Draco mesh that a primitive's KHR_draco_mesh_compression
// extension `ext` names: `numPositions` points as xyz (dequantised), and the
// faces in Draco's order as indices into them (3 per triangle, as doubles like
// the accessor reader's). Fails over `maxTriangles`.
Status decodeDraco(const tinygltf::Model& model, const tinygltf::Value& ext, const std::string& what,
                   size_t maxTriangles, std::vector<double>& xyz, size_t& numPositions, std::vector<double>& indices);
#endif

#ifdef TORICUT_HAVE_MESHOPT
// Decodes every EXT_meshopt_compression buffer view of `model` into a new
// buffer the view then points at (so the accessor reader sees plain data);
// `decodedViews` counts them. Fails when the decoded bytes exceed `maxBytes`.
Status decodeMeshoptViews(tinygltf::Model& model, size_t maxBytes, int64_t& decodedViews);
#endif

}  // namespace toricut::io

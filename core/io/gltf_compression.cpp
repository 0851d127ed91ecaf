// Compressed glTF buffers: KHR_draco_mesh_compression primitives and
// EXT_meshopt_compression buffer views, decoded natively (gltf_compression.h).
// The tinygltf implementation is compiled in gltf.cpp; this file only uses its types.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io/gltf_compression.h"

#ifdef TORICUT_HAVE_DRACO
#include <draco/compression/decode.h>
#endif
#ifdef TORICUT_HAVE_MESHOPT
#include <meshoptimizer.h>
#endif

namespace toricut::io {

#ifdef TORICUT_HAVE_DRACO
// KHR_draco_mesh_compression (Khronos extension spec): the primitive's
// extension names a bufferView holding a Draco mesh and the Draco attribute id
// of POSITION. Decoded with Debian's libdraco (the decoder the page's
// draco3d is built from): positions per Draco point (dequantised), and the
// faces in Draco's order as indices into the points -- the same vertex and
// triangle order the page's DRACOLoader and glTF-Transform give.
Status decodeDraco(const tinygltf::Model& model, const tinygltf::Value& ext, const std::string& what,
                   size_t maxTriangles, std::vector<double>& xyz, size_t& numPositions, std::vector<double>& indices) {
  const std::string name = what + " KHR_draco_mesh_compression";
  if (!ext.IsObject() || !ext.Get("bufferView").IsInt() || !ext.Get("attributes").IsObject())
    return fail(Code::BadHeader, name + " needs an integer \"bufferView\" and an \"attributes\" object");
  const tinygltf::Value& position = ext.Get("attributes").Get("POSITION");
  if (!position.IsInt() || position.Get<int>() < 0)
    return fail(Code::BadHeader, name + " has no POSITION attribute id");
  const uint8_t* begin;
  size_t length, stride;
  if (Status s = bufferViewRange(model, ext.Get("bufferView").Get<int>(), name, begin, length, stride); !s.ok())
    return s;
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(begin), length);
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok())
    return fail(Code::ParseError, name + ": the Draco data (bufferView " +
                                      std::to_string(ext.Get("bufferView").Get<int>()) + ", " + std::to_string(length) +
                                      " bytes) does not decode: " + decoded.status().error_msg_string());
  const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  const draco::PointAttribute* attribute = mesh->GetAttributeByUniqueId(uint32_t(position.Get<int>()));
  if (!attribute)
    return fail(Code::BadHeader, name + ": the Draco mesh has no attribute with id " +
                                     std::to_string(position.Get<int>()) + " (named as POSITION)");
  if (attribute->num_components() != 3)
    return fail(Code::BadHeader, name + ": the Draco POSITION attribute has " +
                                     std::to_string(int(attribute->num_components())) + " components, not 3");
  if (size_t(mesh->num_faces()) > maxTriangles)
    return fail(Code::TooLarge, name + " decodes to " + std::to_string(mesh->num_faces()) +
                                    " triangles, over maxTriangles = " + std::to_string(maxTriangles));
  numPositions = mesh->num_points();
  xyz.resize(3 * numPositions);
  for (draco::PointIndex p(0); p < mesh->num_points(); ++p) {
    float v[3];
    if (!attribute->ConvertValue<float>(attribute->mapped_index(p), 3, v))
      return fail(Code::ParseError, name + ": Draco point " + std::to_string(p.value()) + " has no position");
    for (int k = 0; k < 3; ++k) xyz[3 * size_t(p.value()) + k] = v[k];
  }
  indices.resize(3 * size_t(mesh->num_faces()));
  for (draco::FaceIndex f(0); f < mesh->num_faces(); ++f)
    for (int k = 0; k < 3; ++k) indices[3 * size_t(f.value()) + k] = double(mesh->face(f)[k].value());
  return Status::success();
}
#endif

#ifdef TORICUT_HAVE_MESHOPT
// EXT_meshopt_compression (Khronos extension spec, the EXT version): each
// compressed bufferView names a source range in another buffer, a mode
// (ATTRIBUTES, TRIANGLES, INDICES), count, byteStride and a filter (NONE,
// OCTAHEDRAL, QUATERNION, EXPONENTIAL). Decoded with Debian's
// libmeshoptimizer 0.18 (vertex codec version 0, index codecs 0 and 1: what
// EXT_meshopt_compression allows; KHR_meshopt_compression's newer codecs are not
// in 0.18) into a new buffer the view then points at.
Status decodeMeshoptViews(tinygltf::Model& model, size_t maxBytes, int64_t& decodedViews) {
  const size_t views = model.bufferViews.size();
  uint64_t total = 0;
  for (size_t i = 0; i < views; ++i) {
    auto it = model.bufferViews[i].extensions.find("EXT_meshopt_compression");
    if (it == model.bufferViews[i].extensions.end()) continue;
    const tinygltf::Value& ext = it->second;
    const std::string name = "bufferView " + std::to_string(i) + " EXT_meshopt_compression";
    auto integer = [&](const char* key, int64_t fallback, int64_t& out) {
      const tinygltf::Value& v = ext.Get(key);
      if (!v.IsNumber() && !v.IsInt()) {
        out = fallback;
        return fallback >= 0;
      }
      const double d = v.GetNumberAsDouble();
      if (!(d >= 0 && d <= 9.0e15) || d != std::floor(d)) return false;
      out = int64_t(d);
      return true;
    };
    int64_t buffer, offset, length, stride, count;
    if (!ext.IsObject() || !integer("buffer", -1, buffer) || !integer("byteOffset", 0, offset) ||
        !integer("byteLength", -1, length) || !integer("byteStride", -1, stride) || !integer("count", -1, count))
      return fail(Code::BadHeader, name + " needs non-negative integers buffer, byteLength, byteStride and count");
    const std::string mode = ext.Get("mode").IsString() ? ext.Get("mode").Get<std::string>() : "";
    const std::string filter = ext.Get("filter").IsString() ? ext.Get("filter").Get<std::string>() : "NONE";
    if (size_t(buffer) >= model.buffers.size())
      return fail(Code::BadHeader, name + " refers to buffer " + std::to_string(buffer) + ", which does not exist");
    const std::vector<unsigned char>& source = model.buffers[size_t(buffer)].data;
    if (uint64_t(offset) > source.size() || uint64_t(length) > source.size() - uint64_t(offset))
      return fail(Code::Truncated, name + " reads bytes " + std::to_string(offset) + ".." +
                                       std::to_string(offset + length) + " of buffer " + std::to_string(buffer) +
                                       ", which has " + std::to_string(source.size()) + " bytes");
    if (mode == "ATTRIBUTES") {
      if (stride == 0 || stride % 4 != 0 || stride > 256)
        return fail(Code::BadHeader,
                    name + ": ATTRIBUTES byteStride " + std::to_string(stride) + " is not a multiple of 4 in 4..256");
    } else if (mode == "TRIANGLES" || mode == "INDICES") {
      if (stride != 2 && stride != 4) return fail(Code::BadHeader, name + ": " + mode + " byteStride must be 2 or 4");
      if (mode == "TRIANGLES" && count % 3 != 0)
        return fail(Code::BadHeader, name + ": TRIANGLES count is not a multiple of 3");
      if (filter != "NONE") return fail(Code::BadHeader, name + ": " + mode + " data cannot have a filter");
    } else {
      return fail(Code::BadHeader, name + ": unknown mode '" + mode + "' (ATTRIBUTES, TRIANGLES or INDICES)");
    }
    const uint64_t bytes = uint64_t(stride) * uint64_t(count);
    total += bytes;
    if (bytes > maxBytes || total > maxBytes)
      return fail(Code::TooLarge,
                  name + " decodes to " + std::to_string(bytes) + " bytes, over maxBytes " + std::to_string(maxBytes));
    std::vector<unsigned char> out(static_cast<size_t>(bytes));
    const unsigned char* in = source.data() + offset;
    int rc = 0;
    if (mode == "ATTRIBUTES")
      rc = meshopt_decodeVertexBuffer(out.data(), size_t(count), size_t(stride), in, size_t(length));
    else if (mode == "TRIANGLES")
      rc = meshopt_decodeIndexBuffer(out.data(), size_t(count), size_t(stride), in, size_t(length));
    else rc = meshopt_decodeIndexSequence(out.data(), size_t(count), size_t(stride), in, size_t(length));
    if (rc != 0)
      return fail(Code::ParseError, name + " (" + mode + ", " + std::to_string(count) + " elements of " +
                                        std::to_string(stride) + " bytes) does not decode" +
                                        (rc == -1 ? ": its codec version is newer than libmeshoptimizer 0.18 decodes"
                                                  : ": the data is malformed"));
    if (filter == "OCTAHEDRAL") {
      if (stride != 4 && stride != 8)
        return fail(Code::BadHeader, name + ": OCTAHEDRAL filter needs byteStride 4 or 8");
      meshopt_decodeFilterOct(out.data(), size_t(count), size_t(stride));
    } else if (filter == "QUATERNION") {
      if (stride != 8) return fail(Code::BadHeader, name + ": QUATERNION filter needs byteStride 8");
      meshopt_decodeFilterQuat(out.data(), size_t(count), size_t(stride));
    } else if (filter == "EXPONENTIAL") {
      meshopt_decodeFilterExp(out.data(), size_t(count), size_t(stride));
    } else if (filter != "NONE") {
      return fail(Code::BadHeader, name + ": unknown filter '" + filter + "'");
    }
    tinygltf::Buffer decoded;
    decoded.data = std::move(out);
    model.buffers.push_back(std::move(decoded));
    tinygltf::BufferView& view = model.bufferViews[i];
    view.buffer = int(model.buffers.size() - 1);
    view.byteOffset = 0;
    view.byteLength = size_t(bytes);
    if (mode == "ATTRIBUTES") view.byteStride = size_t(stride);
    ++decodedViews;
  }
  return Status::success();
}
#endif

}  // namespace toricut::io

// glTF 2.0 reader (.gltf JSON with data: URIs or side-car files, .glb binary
// container) through tinygltf. Collects every TRIANGLES / TRIANGLE_STRIP /
// TRIANGLE_FAN primitive of every mesh reachable from the default scene
// (scene 0 if none is marked), in depth-first node order, with each node's
// world transform (matrix or T*R*S, composed down the hierarchy) applied; when
// the caller asks, each vertex's NORMAL and TEXCOORD_0 too (Collector::addAttributes;
// not for Draco primitives, whose attributes stay compressed). Draco primitives
// and meshopt buffer views are decoded by gltf_compression.cpp.
// Reference: Khronos glTF 2.0 specification, §3.5 (Meshes: topology, winding
// under a mirroring transform), §3.6 (Accessors: strides, sparse, normalized
// integers), §4.4 (GLB container).
// tinygltf checks little of the accessor / buffer-view geometry, so every read
// here is bounds-checked against the buffer before it happens.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "io/gltf_compression.h"
#include "io/parsers.h"

namespace toricut::io {
namespace {

constexpr const char* kGltf1Refused =
    "glTF 1.0 is not supported; convert to 2.0 (for example with the Khronos glTF-Pipeline or Blender)";

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;
constexpr uint32_t kChunkBin = 0x004E4942;
// Checks the GLB container before tinygltf sees it, so a truncated or
// inconsistent file is reported with the offset instead of being misread.
Status checkGlb(const uint8_t* data, size_t size, size_t& length, size_t& jsonOffset, size_t& jsonLength) {
  if (size < 12)
    return fail(Code::Truncated, "GLB needs a 12-byte header but the file has " + std::to_string(size) + " bytes");
  if (loadLe<uint32_t>(data) != kGlbMagic) return fail(Code::BadHeader, "GLB does not start with 'glTF'");
  const uint32_t version = loadLe<uint32_t>(data + 4);
  if (version == 1) return fail(Code::BadHeader, std::string(kGltf1Refused) + " (GLB container version 1)");
  if (version != 2)
    return fail(Code::BadHeader, "GLB version " + std::to_string(version) + " (only glTF 2 is supported)");
  length = loadLe<uint32_t>(data + 8);
  if (length > size)
    return fail(Code::Truncated, "GLB header says " + std::to_string(length) + " bytes but the file ends at byte " +
                                     std::to_string(size));
  if (length < 20)
    return fail(Code::Truncated, "GLB ends at byte " + std::to_string(length) + " before its JSON chunk");
  jsonLength = loadLe<uint32_t>(data + 12);
  if (loadLe<uint32_t>(data + 16) != kChunkJson)
    return fail(Code::BadHeader, "GLB's first chunk (byte 12) is not JSON");
  jsonOffset = 20;
  if (uint64_t(jsonOffset) + jsonLength > length)
    return fail(Code::Truncated, "GLB JSON chunk claims " + std::to_string(jsonLength) +
                                     " bytes from byte 20 but the file ends at byte " + std::to_string(length));
  const uint64_t binHeader = jsonOffset + uint64_t(jsonLength);
  if (binHeader + 8 <= length) {
    const uint32_t binLength = loadLe<uint32_t>(data + binHeader);
    if (loadLe<uint32_t>(data + binHeader + 4) == kChunkBin && binHeader + 8 + binLength > length)
      return fail(Code::Truncated, "GLB BIN chunk claims " + std::to_string(binLength) + " bytes from byte " +
                                       std::to_string(binHeader + 8) + " but the file ends at byte " +
                                       std::to_string(length));
  }
  return Status::success();
}

// tinygltf converts "extras"/"extensions" with a recursive ParseJsonAsValue:
// 100000 nested arrays overflow the stack (found by fuzzing). Real glTF nests a
// few levels; scan the text (skipping strings) and refuse deep documents first.
constexpr int kMaxJsonDepth = 128;

Status checkJsonDepth(const char* json, size_t length) {
  int depth = 0;
  bool inString = false;
  for (size_t i = 0; i < length; ++i) {
    const char c = json[i];
    if (inString) {
      if (c == '\\') ++i;
      else if (c == '"') inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        return fail(Code::ParseError, "glTF JSON nests deeper than " + std::to_string(kMaxJsonDepth) +
                                          " levels (at byte " + std::to_string(i) + ")");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return Status::success();
}

// glTF 1.0 (asset.version "1.x", or the 1.0 structure: top-level dictionaries
// keyed by id instead of arrays, "scene" naming an id) is refused by name
// before tinygltf reads it as a 2.0 file with nothing in it (docs/robustness.md:
// assimp-testmodels' glTF/ directory). Without allowExternalFiles every buffer
// must be embedded (data: URI or the GLB BIN chunk): name the first one that is
// not, before tinygltf tries to open it.
//
// `rewritten` receives a corrected JSON text when tinygltf would refuse a valid
// file: a KHR_draco_mesh_compression primitive's "indices" accessor has no
// bufferView (the faces are in the Draco data), which tinygltf 2.8 rejects as
// "invalid bufferView"; such a primitive's "indices" is removed (the reader
// takes the faces from the Draco data). Empty when nothing needed changing.
Status checkJsonDocument(const char* json, size_t length, bool allowExternalFiles, std::string& rewritten) {
  rewritten.clear();
  nlohmann::json doc = nlohmann::json::parse(json, json + length, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) return fail(Code::ParseError, "glTF JSON is malformed");
  if (!doc.is_object()) return fail(Code::ParseError, "glTF JSON is not an object");
  auto asset = doc.find("asset");
  if (asset != doc.end() && asset->is_object()) {
    auto version = asset->find("version");
    if (version != asset->end()) {
      const bool one = (version->is_string() && version->get<std::string>().rfind("1", 0) == 0 &&
                        (version->get<std::string>().size() == 1 || version->get<std::string>()[1] == '.')) ||
                       (version->is_number() && version->get<double>() >= 1 && version->get<double>() < 2);
      if (one) return fail(Code::BadHeader, std::string(kGltf1Refused) + " (asset.version is " + version->dump() + ")");
    }
  }
  for (const char* key : {"accessors", "bufferViews", "buffers", "meshes", "nodes", "scenes"}) {
    auto it = doc.find(key);
    if (it != doc.end() && it->is_object())
      return fail(Code::BadHeader,
                  std::string(kGltf1Refused) + " (\"" + key + "\" is a dictionary, as in glTF 1.0, not an array)");
  }
  if (auto scene = doc.find("scene"); scene != doc.end() && scene->is_string())
    return fail(Code::BadHeader, std::string(kGltf1Refused) + " (\"scene\" names an id, as in glTF 1.0)");
  bool changed = false;
  auto meshes = doc.find("meshes");
  auto accessors = doc.find("accessors");
  if (meshes != doc.end() && meshes->is_array() && accessors != doc.end() && accessors->is_array())
    for (nlohmann::json& mesh : *meshes) {
      if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
      for (nlohmann::json& primitive : mesh["primitives"]) {
        if (!primitive.is_object() || !primitive.contains("extensions") || !primitive["extensions"].is_object() ||
            !primitive["extensions"].contains("KHR_draco_mesh_compression") || !primitive.contains("indices") ||
            !primitive["indices"].is_number_unsigned())
          continue;
        const size_t index = primitive["indices"].get<size_t>();
        if (index < accessors->size() && (*accessors)[index].is_object() &&
            !(*accessors)[index].contains("bufferView")) {
          primitive.erase("indices");
          changed = true;
        }
      }
    }
#ifdef TORICUT_HAVE_MESHOPT
  // tinygltf keeps extension numbers as 32-bit ints (2^40 became 0): check
  // EXT_meshopt_compression's numbers here, where they are exact.
  if (auto views = doc.find("bufferViews"); views != doc.end() && views->is_array())
    for (size_t i = 0; i < views->size(); ++i) {
      const nlohmann::json& view = (*views)[i];
      if (!view.is_object() || !view.contains("extensions") || !view["extensions"].is_object()) continue;
      auto ext = view["extensions"].find("EXT_meshopt_compression");
      if (ext == view["extensions"].end() || !ext->is_object()) continue;
      for (const char* key : {"buffer", "byteOffset", "byteLength", "byteStride", "count"}) {
        auto v = ext->find(key);
        if (v != ext->end() && v->is_number() && !(v->get<double>() <= double(std::numeric_limits<int32_t>::max())))
          return fail(Code::TooLarge, "bufferView " + std::to_string(i) + " EXT_meshopt_compression " + key + " " +
                                          v->dump() + " is over 2^31-1");
      }
    }
  // EXT_meshopt_compression: a buffer marked "fallback" has no data (only
  // uncompressed readers would need it) and tinygltf cannot load it. It
  // becomes a one-byte embedded buffer; the compressed bufferViews that point
  // into it are decoded after loading (decodeMeshoptViews).
  if (auto buffers = doc.find("buffers"); buffers != doc.end() && buffers->is_array())
    for (nlohmann::json& buffer : *buffers) {
      if (!buffer.is_object() || buffer.contains("uri") || !buffer.contains("extensions") ||
          !buffer["extensions"].is_object() || !buffer["extensions"].contains("EXT_meshopt_compression"))
        continue;
      const nlohmann::json& ext = buffer["extensions"]["EXT_meshopt_compression"];
      if (!ext.is_object() || !ext.value("fallback", false)) continue;
      buffer["uri"] = "data:application/octet-stream;base64,AA==";  // one zero byte (tinygltf refuses an empty one)
      buffer["byteLength"] = 1;
      changed = true;
    }
#endif
  if (changed) rewritten = doc.dump();
  if (allowExternalFiles) return Status::success();
  auto buffers = doc.find("buffers");
  if (buffers == doc.end() || !buffers->is_array()) return Status::success();
  for (size_t i = 0; i < buffers->size(); ++i) {
    const nlohmann::json& buffer = (*buffers)[i];
    if (!buffer.is_object()) continue;
    auto uri = buffer.find("uri");
    if (uri == buffer.end() || !uri->is_string()) continue;
    const std::string text = uri->get<std::string>();
    if (text.rfind("data:", 0) != 0)
      return fail(Code::ExternalResource, "glTF buffer " + std::to_string(i) + " refers to the external file '" + text +
                                              "'; load the .gltf together with its files, or use a .glb");
  }
  return Status::success();
}

// Filesystem callbacks for tinygltf: only used for side-car buffers, and only
// when the caller allowed external files.
struct FileAccess {
  bool allowed = false;
  size_t maxBytes = 0;
};

bool fileExists(const std::string& path, void* user) {
  if (!static_cast<FileAccess*>(user)->allowed) return false;
  std::ifstream in(path, std::ios::binary);
  return bool(in);
}
std::string expandPath(const std::string& path, void*) { return path; }
bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  const FileAccess& access = *static_cast<FileAccess*>(user);
  if (!access.allowed) {
    if (err) *err = "external files are not allowed";
    return false;
  }
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) {
    if (err) *err = "cannot open";
    return false;
  }
  const std::streamoff bytes = in.tellg();
  if (bytes < 0 || uint64_t(bytes) > access.maxBytes) {
    if (err) *err = "file too large";
    return false;
  }
  out->resize(size_t(bytes));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(out->data()), bytes);
  return bool(in);
}
bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "writing is not supported";
  return false;
}
// Images are irrelevant to topology: accept and drop them.
bool ignoreImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

size_t componentSize(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

// One component as double. Normalized integers map to [0,1] / [-1,1] (glTF 2.0 spec §3.11).
double readComponent(const uint8_t* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double v = int8_t(*p);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double v = loadLe<int16_t>(p);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const double v = loadLe<uint16_t>(p);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT: return loadLe<int32_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return loadLe<uint32_t>(p);
    default: return loadLe<float>(p);
  }
}

}  // namespace

// Byte range [begin, begin + length) of a buffer view, validated (gltf_compression.h).
Status bufferViewRange(const tinygltf::Model& model, int viewIndex, const std::string& what, const uint8_t*& begin,
                       size_t& length, size_t& stride) {
  if (viewIndex < 0 || size_t(viewIndex) >= model.bufferViews.size())
    return fail(Code::BadHeader,
                what + " refers to bufferView " + std::to_string(viewIndex) + ", which does not exist");
  const tinygltf::BufferView& view = model.bufferViews[size_t(viewIndex)];
  if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
    return fail(Code::BadHeader, "bufferView " + std::to_string(viewIndex) + " refers to a missing buffer");
  const std::vector<unsigned char>& data = model.buffers[size_t(view.buffer)].data;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
    return fail(Code::Truncated, "bufferView " + std::to_string(viewIndex) + " (bytes " +
                                     std::to_string(view.byteOffset) + ".." +
                                     std::to_string(view.byteOffset + view.byteLength) + ") lies outside buffer " +
                                     std::to_string(view.buffer) + " of " + std::to_string(data.size()) + " bytes");
  begin = data.data() + view.byteOffset;
  length = view.byteLength;
  stride = view.byteStride;
  return Status::success();
}

namespace {

// Reads an accessor as doubles, `components` per element, dense then sparse.
// maxZeroFilled bounds an accessor without a bufferView, the only one whose
// count no byte of the input backs.
Status readAccessor(const tinygltf::Model& model, int accessorIndex, int expectedType, const std::string& what,
                    size_t maxZeroFilled, std::vector<double>& out, size_t& count) {
  if (accessorIndex < 0 || size_t(accessorIndex) >= model.accessors.size())
    return fail(Code::BadHeader,
                what + " refers to accessor " + std::to_string(accessorIndex) + ", which does not exist");
  const tinygltf::Accessor& accessor = model.accessors[size_t(accessorIndex)];
  const std::string name = what + " (accessor " + std::to_string(accessorIndex) + ")";
  if (accessor.type != expectedType) return fail(Code::BadHeader, name + " has the wrong element type");
  const size_t components = expectedType == TINYGLTF_TYPE_VEC3 ? 3 : expectedType == TINYGLTF_TYPE_VEC2 ? 2 : 1;
  const size_t csize = componentSize(accessor.componentType);
  if (csize == 0)
    return fail(Code::BadHeader, name + " has an unsupported component type " + std::to_string(accessor.componentType));
  const size_t elementSize = csize * components;
  count = accessor.count;
  if (accessor.bufferView < 0) {
    // No buffer view: all zeros (then usually sparse). No data bounds the count,
    // so it is checked against the triangle limit here, before allocating (a
    // 200-byte file claiming 2^31 zero positions asked for 48 GiB).
    if (count > maxZeroFilled)
      return fail(Code::TooLarge, name + " has no bufferView and " + std::to_string(count) + " elements, over the " +
                                      std::to_string(maxZeroFilled) + " allowed by maxTriangles");
    out.assign(count * components, 0.0);
  } else {
    const uint8_t* begin;
    size_t length, stride;
    if (Status s = bufferViewRange(model, accessor.bufferView, name, begin, length, stride); !s.ok()) return s;
    if (stride == 0) stride = elementSize;
    if (stride < elementSize) return fail(Code::BadHeader, name + " has a byteStride smaller than its element");
    if (count > 0) {
      const uint64_t last = uint64_t(accessor.byteOffset) + uint64_t(stride) * (count - 1) + elementSize;
      if (count > length || last > length)
        return fail(Code::Truncated, name + " needs " + std::to_string(count) + " elements of " +
                                         std::to_string(elementSize) + " bytes (stride " + std::to_string(stride) +
                                         ") from byte " + std::to_string(accessor.byteOffset) + " of a " +
                                         std::to_string(length) + "-byte bufferView");
    }
    out.resize(count * components);
    for (size_t i = 0; i < count; ++i) {
      const uint8_t* p = begin + accessor.byteOffset + i * stride;
      for (size_t k = 0; k < components; ++k)
        out[i * components + k] = readComponent(p + k * csize, accessor.componentType, accessor.normalized);
    }
  }
  if (accessor.sparse.isSparse) {
    const size_t sparseCount = size_t(std::max(0, accessor.sparse.count));
    const uint8_t *indexBegin, *valueBegin;
    size_t indexLength, valueLength, unusedStride;
    if (Status s = bufferViewRange(model, accessor.sparse.indices.bufferView, name + " sparse indices", indexBegin,
                                   indexLength, unusedStride);
        !s.ok())
      return s;
    if (Status s = bufferViewRange(model, accessor.sparse.values.bufferView, name + " sparse values", valueBegin,
                                   valueLength, unusedStride);
        !s.ok())
      return s;
    const size_t isize = componentSize(accessor.sparse.indices.componentType);
    if (isize == 0 || accessor.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
      return fail(Code::BadHeader, name + " has sparse indices of an unsupported type");
    const uint64_t indexEnd = uint64_t(std::max(0, accessor.sparse.indices.byteOffset)) + uint64_t(isize) * sparseCount;
    const uint64_t valueEnd =
        uint64_t(std::max(0, accessor.sparse.values.byteOffset)) + uint64_t(elementSize) * sparseCount;
    if (indexEnd > indexLength || valueEnd > valueLength)
      return fail(Code::Truncated, name + " sparse data runs past its bufferView");
    for (size_t j = 0; j < sparseCount; ++j) {
      const double target = readComponent(indexBegin + accessor.sparse.indices.byteOffset + j * isize,
                                          accessor.sparse.indices.componentType, false);
      if (!(target >= 0 && target < double(count)))
        return fail(Code::IndexOutOfRange, name + " sparse index " + std::to_string(j) + " is out of range");
      const uint8_t* p = valueBegin + accessor.sparse.values.byteOffset + j * elementSize;
      for (size_t k = 0; k < components; ++k)
        out[size_t(target) * components + k] =
            readComponent(p + k * csize, accessor.componentType, accessor.normalized);
    }
  }
  return Status::success();
}

Eigen::Matrix4d localTransform(const tinygltf::Node& node) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (node.matrix.size() == 16) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m(r, c) = node.matrix[size_t(4 * c + r)];  // column-major
    return m;
  }
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  if (node.translation.size() == 3)
    t.translate(Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]));
  if (node.rotation.size() == 4) {
    // glTF stores quaternions as (x, y, z, w); Eigen's constructor takes (w, x, y, z).
    Eigen::Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    if (q.norm() > 0) t.rotate(q.normalized());
  }
  if (node.scale.size() == 3) t.scale(Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]));
  return t.matrix();
}

struct Collector {
  const tinygltf::Model& model;
  const ReadOptions& options;
  Mesh& soup;
  ReadInfo& info;
  SoupAttributes* attributes;  // null: positions only
  int64_t skippedPrimitives = 0;
  int64_t primitivesWithoutPositions = 0;
  int64_t dracoPrimitives = 0;
  // Every primitive so far had NORMAL (TEXCOORD_0): a primitive without it, or
  // with an unreadable one, drops that attribute for the whole file.
  bool allNormals = true, allUvs = true;

  // NORMAL and TEXCOORD_0 of a primitive's `count` vertices, appended to
  // attributes->vertexNormals / vertexUvs: normals by the inverse transpose of the
  // node's transform, renormalised; UVs with v turned up (1 - v, read.h
  // MeshAttributes). A missing or unreadable accessor never fails the read.
  void addAttributes(const tinygltf::Primitive& primitive, bool draco, const Eigen::Matrix4d& world, size_t count,
                     const std::string& what) {
    if (!attributes) return;
    if (allNormals) {
      const Eigen::Matrix3d normalMatrix = world.topLeftCorner<3, 3>().inverse().transpose();
      allNormals = !draco && appendVertexFloats<3>(
                                 primitive, "NORMAL", TINYGLTF_TYPE_VEC3, count, what, attributes->vertexNormals,
                                 [&](const double* in, float* f) {
                                   const Eigen::Vector3d m = normalMatrix * Eigen::Vector3d(in[0], in[1], in[2]);
                                   const double length = m.norm();
                                   return length > 0 && toFiniteFloat(m[0] / length, f[0]) &&
                                          toFiniteFloat(m[1] / length, f[1]) && toFiniteFloat(m[2] / length, f[2]);
                                 });
      if (!allNormals) attributes->vertexNormals.clear();
    }
    if (allUvs) {
      allUvs = !draco && appendVertexFloats<2>(primitive, "TEXCOORD_0", TINYGLTF_TYPE_VEC2, count, what,
                                               attributes->vertexUvs, [](const double* in, float* f) {
                                                 return toFiniteFloat(in[0], f[0]) && toFiniteFloat(1.0 - in[1], f[1]);
                                               });
      if (!allUvs) attributes->vertexUvs.clear();
    }
  }

  // The VEC-`N` accessor of attribute `name` for a primitive's `count` vertices,
  // each element turned into N floats by `convert(in, out)` and appended to
  // `out`. False when the attribute is missing, unreadable, of another count, or
  // `convert` refuses an element (the caller then drops the attribute).
  template <size_t N, class Convert>
  bool appendVertexFloats(const tinygltf::Primitive& primitive, const char* name, int type, size_t count,
                          const std::string& what, std::vector<float>& out, Convert convert) const {
    auto attribute = primitive.attributes.find(name);
    if (attribute == primitive.attributes.end()) return false;
    std::vector<double> values;
    size_t n = 0;
    if (!readAccessor(model, attribute->second, type, what + " " + name, count, values, n).ok() || n != count)
      return false;
    for (size_t v = 0; v < count; ++v) {
      float f[N];
      if (!convert(&values[N * v], f)) return false;
      out.insert(out.end(), f, f + N);
    }
    return true;
  }

  Status addMesh(int meshIndex, const Eigen::Matrix4d& world) {
    if (meshIndex < 0 || size_t(meshIndex) >= model.meshes.size())
      return fail(Code::BadHeader, "a node refers to mesh " + std::to_string(meshIndex) + ", which does not exist");
    const tinygltf::Mesh& mesh = model.meshes[size_t(meshIndex)];
    // A mirroring transform reverses the winding (glTF 2.0 spec §3.7.4): flip to keep the
    // faces counter-clockwise seen from outside.
    const bool flip = world.topLeftCorner<3, 3>().determinant() < 0;
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& primitive = mesh.primitives[p];
      const std::string what = "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(p);
      int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        ++skippedPrimitives;
        continue;
      }
      auto position = primitive.attributes.find("POSITION");
      if (position == primitive.attributes.end()) {
        ++primitivesWithoutPositions;
        continue;
      }
      std::vector<double> xyz;
      size_t numPositions = 0;
      std::vector<double> indexValues;
      size_t numIndices = 0;
      bool indexed = primitive.indices >= 0;
      // At most 3 vertices per triangle (and int32 indices) for a mesh within the limits.
      const size_t maxZeroFilled = std::min(size_t(std::numeric_limits<int32_t>::max()),
                                            3 * std::min(options.maxTriangles, size_t(1) << 40) + 2);
      auto draco = primitive.extensions.find("KHR_draco_mesh_compression");
      if (draco != primitive.extensions.end()) {
#ifdef TORICUT_HAVE_DRACO
        // The decoded mesh replaces the accessors (they only give counts and bounds).
        if (Status s = decodeDraco(model, draco->second, what, options.maxTriangles, xyz, numPositions, indexValues);
            !s.ok())
          return s;
        numIndices = indexValues.size();
        indexed = true;
        mode = TINYGLTF_MODE_TRIANGLES;  // Draco decodes to a triangle list
        ++dracoPrimitives;
#else
        return fail(Code::ParseError, what +
                                          " is KHR_draco_mesh_compression-compressed, which this build does not "
                                          "decode (the native build decodes it with libdraco; the page with three.js)");
#endif
      } else {
        if (Status s = readAccessor(model, position->second, TINYGLTF_TYPE_VEC3, what + " POSITION", maxZeroFilled, xyz,
                                    numPositions);
            !s.ok())
          return s;
        numIndices = numPositions;
      }
      if (draco == primitive.extensions.end() && primitive.indices >= 0) {
        if (primitive.indices < int(model.accessors.size())) {
          const int ct = model.accessors[size_t(primitive.indices)].componentType;
          if (ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
              ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            return fail(Code::BadHeader, what + " indices must be unsigned byte, short or int");
        }
        if (Status s = readAccessor(model, primitive.indices, TINYGLTF_TYPE_SCALAR, what + " indices", maxZeroFilled,
                                    indexValues, numIndices);
            !s.ok())
          return s;
      }
      const size_t newTriangles =
          mode == TINYGLTF_MODE_TRIANGLES ? numIndices / 3 : (numIndices >= 3 ? numIndices - 2 : 0);
      if (soup.numTriangles() + newTriangles > options.maxTriangles)
        return fail(Code::TooLarge,
                    "glTF has more than maxTriangles = " + std::to_string(options.maxTriangles) + " triangles");
      if (soup.numVertices() + numPositions > size_t(std::numeric_limits<int32_t>::max()))
        return fail(Code::TooLarge, "glTF has more than 2^31-1 vertices");
      if (mode == TINYGLTF_MODE_TRIANGLES && numIndices % 3 != 0)
        info.warnings.push_back(what + ": " + std::to_string(numIndices % 3) + " trailing indices ignored");

      addAttributes(primitive, draco != primitive.extensions.end(), world, numPositions, what);
      const size_t base = soup.numVertices();
      for (size_t v = 0; v < numPositions; ++v) {
        const Eigen::Vector4d p4 = world * Eigen::Vector4d(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2], 1.0);
        for (int k = 0; k < 3; ++k) {
          if (!std::isfinite(p4[k]))
            return fail(Code::NonFinite, what + " vertex " + std::to_string(v) + " has a non-finite coordinate (" +
                                             describeNumber(p4[k]) + ")");
          soup.positions.push_back(p4[k]);
        }
      }
      std::vector<int32_t> corner(numIndices);
      for (size_t i = 0; i < numIndices; ++i) {
        const double value = indexed ? indexValues[i] : double(i);
        if (!(value < double(numPositions)))
          return fail(Code::IndexOutOfRange, what + " index " + std::to_string(i) + " is " + describeNumber(value) +
                                                 " but the primitive has " + std::to_string(numPositions) +
                                                 " vertices");
        corner[i] = int32_t(base + size_t(value));
      }
      auto emit = [&](int32_t a, int32_t b, int32_t c) {
        if (flip) std::swap(b, c);
        soup.triangles.insert(soup.triangles.end(), {a, b, c});
      };
      for (size_t t = 0; t < newTriangles; ++t) {
        if (mode == TINYGLTF_MODE_TRIANGLES) {
          emit(corner[3 * t], corner[3 * t + 1], corner[3 * t + 2]);
        } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
          // glTF 2.0 spec §3.7.2.1: p_i = {v_i, v_{i+(1+i%2)}, v_{i+(2-i%2)}} keeps a consistent winding.
          emit(corner[t], corner[t + 1 + t % 2], corner[t + 2 - t % 2]);
        } else {
          emit(corner[0], corner[t + 1], corner[t + 2]);
        }
      }
      info.fileVertices += int64_t(numPositions);
      info.fileFaces += int64_t(newTriangles);
    }
    return Status::success();
  }

  // Depth-first, pre-order, children in order; an explicit stack so a deep
  // hierarchy cannot overflow the call stack.
  Status addScene(const std::vector<int>& roots) {
    std::vector<char> visited(model.nodes.size(), 0);
    std::vector<std::pair<int, Eigen::Matrix4d>> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, Eigen::Matrix4d::Identity());
    while (!stack.empty()) {
      const auto [nodeIndex, parent] = stack.back();
      stack.pop_back();
      if (nodeIndex < 0 || size_t(nodeIndex) >= model.nodes.size())
        return fail(Code::BadHeader,
                    "the scene refers to node " + std::to_string(nodeIndex) + ", which does not exist");
      if (visited[size_t(nodeIndex)])
        return fail(Code::BadHeader,
                    "node " + std::to_string(nodeIndex) + " is reached twice: the node hierarchy is not a tree");
      visited[size_t(nodeIndex)] = 1;
      const tinygltf::Node& node = model.nodes[size_t(nodeIndex)];
      const Eigen::Matrix4d world = parent * localTransform(node);
      if (node.mesh >= 0)
        if (Status s = addMesh(node.mesh, world); !s.ok()) return s;
      for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.emplace_back(*it, world);
    }
    return Status::success();
  }
};

}  // namespace

Status parseGltf(const uint8_t* data, size_t size, bool binary, const std::string& baseDir, const ReadOptions& options,
                 Mesh& soup, ReadInfo& info, SoupAttributes* attributes) {
  size_t length = size, jsonOffset = 0, jsonLength = size;
  if (binary)
    if (Status s = checkGlb(data, size, length, jsonOffset, jsonLength); !s.ok()) return s;
  if (Status s = checkJsonDepth(reinterpret_cast<const char*>(data) + jsonOffset, jsonLength); !s.ok()) return s;
  std::string rewritten;
  if (Status s = checkJsonDocument(reinterpret_cast<const char*>(data) + jsonOffset, jsonLength,
                                   options.allowExternalFiles, rewritten);
      !s.ok())
    return s;
  // A rewritten JSON replaces the original: the text itself, or the GLB's JSON
  // chunk (padded with spaces to 4 bytes, glTF 2.0 spec §4.4.3) followed by the original chunks after it.
  std::vector<uint8_t> replaced;
  if (!rewritten.empty()) {
    if (binary) {
      while (rewritten.size() % 4) rewritten.push_back(' ');
      const size_t rest = length - (jsonOffset + jsonLength);
      const uint64_t total = 20 + uint64_t(rewritten.size()) + rest;
      if (total > std::numeric_limits<uint32_t>::max()) return fail(Code::TooLarge, "GLB over 4 GiB");
      replaced.resize(size_t(total));
      const uint32_t header[5] = {kGlbMagic, 2, uint32_t(total), uint32_t(rewritten.size()), kChunkJson};
      std::memcpy(replaced.data(), header, sizeof header);
      std::memcpy(replaced.data() + 20, rewritten.data(), rewritten.size());
      if (rest) std::memcpy(replaced.data() + 20 + rewritten.size(), data + jsonOffset + jsonLength, rest);
    } else {
      replaced.assign(rewritten.begin(), rewritten.end());
    }
    data = replaced.data();
    length = replaced.size();
  }

  tinygltf::Model model;
  std::string err, warn;
  FileAccess access{options.allowExternalFiles, options.maxBytes};
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(tinygltf::FsCallbacks{&fileExists, &expandPath, &readWholeFile, &refuseWrite, &access});
  loader.SetImageLoader(&ignoreImage, nullptr);
  bool loaded = false;
  try {
    loaded = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, data, unsigned(length), baseDir)
                    : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(data),
                                                 unsigned(length), baseDir);
  } catch (const std::bad_alloc&) {
    return fail(Code::OutOfMemory, "out of memory while parsing glTF");
  } catch (const std::exception& e) {
    return fail(Code::ParseError, std::string("glTF parser failed: ") + e.what());
  }
  if (!loaded) {
    while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
    const bool missingFile =
        err.find("File not found") != std::string::npos || err.find("File read error") != std::string::npos;
    return fail(missingFile ? Code::ExternalResource : Code::ParseError, "glTF: " + err);
  }
  // Supported natively (docs/robustness.md): KHR_draco_mesh_compression with
  // libdraco (TORICUT_HAVE_DRACO) and EXT_meshopt_compression with
  // libmeshoptimizer 0.18 (TORICUT_HAVE_MESHOPT), both under the CMake option
  // TORICUT_NATIVE_COMPRESSED_GLTF. The WASM build leaves compressed glTF to
  // the page's three.js decoders.
  for (const std::string& ext : model.extensionsRequired) {
#ifdef TORICUT_HAVE_DRACO
    if (ext == "KHR_draco_mesh_compression") continue;
#endif
#ifdef TORICUT_HAVE_MESHOPT
    if (ext == "EXT_meshopt_compression") continue;
#endif
    if (ext == "KHR_draco_mesh_compression" || ext == "EXT_meshopt_compression" || ext == "KHR_meshopt_compression")
      return fail(Code::ParseError, "glTF requires extension " + ext + ", which this reader does not decode");
  }

#ifdef TORICUT_HAVE_MESHOPT
  int64_t meshoptViews = 0;
  if (Status s = decodeMeshoptViews(model, options.maxBytes, meshoptViews); !s.ok()) return s;
  if (meshoptViews > 0)
    info.warnings.push_back("decoded " + std::to_string(meshoptViews) + " EXT_meshopt_compression bufferViews");
#endif
  Collector collector{model, options, soup, info, attributes};
  Status s;
  if (!model.scenes.empty()) {
    const size_t scene =
        model.defaultScene >= 0 && size_t(model.defaultScene) < model.scenes.size() ? size_t(model.defaultScene) : 0;
    s = collector.addScene(model.scenes[scene].nodes);
  } else if (!model.nodes.empty()) {
    // No scene: every node that is nobody's child is a root.
    std::vector<char> isChild(model.nodes.size(), 0);
    for (const tinygltf::Node& node : model.nodes)
      for (int c : node.children)
        if (c >= 0 && size_t(c) < model.nodes.size()) isChild[size_t(c)] = 1;
    std::vector<int> roots;
    for (size_t n = 0; n < model.nodes.size(); ++n)
      if (!isChild[n]) roots.push_back(int(n));
    s = collector.addScene(roots);
  } else {
    for (size_t m = 0; m < model.meshes.size() && s.ok(); ++m)
      s = collector.addMesh(int(m), Eigen::Matrix4d::Identity());
  }
  if (!s.ok()) return s;
  if (attributes) {
    // Only primitives that reached the soup were asked; one without an attribute cleared it.
    if (!collector.allNormals) attributes->vertexNormals.clear();
    if (!collector.allUvs) attributes->vertexUvs.clear();
  }
  if (collector.skippedPrimitives > 0)
    info.warnings.push_back("skipped " + std::to_string(collector.skippedPrimitives) + " point / line primitives");
  if (collector.dracoPrimitives > 0)
    info.warnings.push_back("decoded " + std::to_string(collector.dracoPrimitives) +
                            " KHR_draco_mesh_compression primitives (positions as quantised by the encoder)");
  if (collector.primitivesWithoutPositions > 0)
    info.warnings.push_back("skipped " + std::to_string(collector.primitivesWithoutPositions) +
                            " primitives without POSITION");
  if (soup.triangles.empty())
    return fail(Code::NoTriangles, "glTF has no triangle primitives in its default scene" +
                                       (collector.skippedPrimitives ? " (only points / lines)" : std::string()));
  return Status::success();
}

}  // namespace toricut::io

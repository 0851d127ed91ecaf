// Mesh writers (see write.h). The GLB goes through tinygltf's serializer
// (WriteGltfSceneToStream, binary) from a Model built here with one buffer.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "io/write.h"

namespace toricut {
namespace {

void appendNumber(std::string& out, double v) {
  char buffer[32];
  const int n = std::snprintf(buffer, sizeof buffer, "%.17g", v);
  out.append(buffer, size_t(n));
}

template <typename T>
void appendLe(std::vector<uint8_t>& out, T value) {
  // Little-endian hosts only (x86, ARM, WebAssembly), like the readers.
  uint8_t bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.insert(out.end(), bytes, bytes + sizeof(T));
}

template <typename T>
void appendBytes(std::vector<unsigned char>& out, const T* values, size_t count) {
  const auto* p = reinterpret_cast<const unsigned char*>(values);
  out.insert(out.end(), p, p + count * sizeof(T));
}

void alignTo4(std::vector<unsigned char>& out) {
  while (out.size() % 4) out.push_back(0);
}

std::array<float, 3> paletteColor(int32_t label) {
  // Golden-angle hues: neighbouring labels get clearly different colours.
  const double hue = std::fmod(label * 137.50776405, 360.0) / 60.0;
  const double x = 1.0 - std::fabs(std::fmod(hue, 2.0) - 1.0);
  const double s = 0.65, v = 0.9, c = v * s, m = v - c;
  // (r, g, b) less m in each sixth of the hue circle.
  const double sextant[6][3] = {{c, c * x, 0}, {c * x, c, 0}, {0, c, c * x},
                                {0, c * x, c}, {c * x, 0, c}, {c, 0, c * x}};
  const int k = int(hue);
  const double* rgb = sextant[k >= 0 && k < 5 ? k : 5];
  const double r = rgb[0], g = rgb[1], b = rgb[2];
  return {float(r + m), float(g + m), float(b + m)};
}

}  // namespace

std::string writeObj(const Mesh& mesh) {
  std::string out = "# toricut\n";
  for (size_t v = 0; v < mesh.numVertices(); ++v) {
    out += "v ";
    for (int k = 0; k < 3; ++k) {
      if (k) out += ' ';
      appendNumber(out, mesh.positions[3 * v + size_t(k)]);
    }
    out += '\n';
  }
  for (size_t t = 0; t < mesh.numTriangles(); ++t)
    out += "f " + std::to_string(mesh.corner(t, 0) + 1) + ' ' + std::to_string(mesh.corner(t, 1) + 1) + ' ' +
           std::to_string(mesh.corner(t, 2) + 1) + '\n';
  return out;
}

std::string writeOff(const Mesh& mesh) {
  std::string out = "OFF\n" + std::to_string(mesh.numVertices()) + ' ' + std::to_string(mesh.numTriangles()) + " 0\n";
  for (size_t v = 0; v < mesh.numVertices(); ++v) {
    for (int k = 0; k < 3; ++k) {
      if (k) out += ' ';
      appendNumber(out, mesh.positions[3 * v + size_t(k)]);
    }
    out += '\n';
  }
  for (size_t t = 0; t < mesh.numTriangles(); ++t)
    out += "3 " + std::to_string(mesh.corner(t, 0)) + ' ' + std::to_string(mesh.corner(t, 1)) + ' ' +
           std::to_string(mesh.corner(t, 2)) + '\n';
  return out;
}

std::vector<uint8_t> writeBinaryStl(const Mesh& mesh) {
  std::vector<uint8_t> out(80, 0);
  const char title[] = "binary STL written by toricut";
  std::memcpy(out.data(), title, sizeof title - 1);
  out.reserve(84 + 50 * mesh.numTriangles());
  appendLe(out, uint32_t(mesh.numTriangles()));
  for (size_t t = 0; t < mesh.numTriangles(); ++t) {
    const Vec3 a = mesh.position(size_t(mesh.corner(t, 0))), b = mesh.position(size_t(mesh.corner(t, 1))),
               c = mesh.position(size_t(mesh.corner(t, 2)));
    const Vec3 n = normalized(cross(b - a, c - a));
    for (int k = 0; k < 3; ++k) appendLe(out, float(n[size_t(k)]));
    for (const Vec3& p : {a, b, c})
      for (int k = 0; k < 3; ++k) appendLe(out, float(p[size_t(k)]));
    appendLe(out, uint16_t(0));
  }
  return out;
}

std::vector<uint8_t> writePly(const Mesh& mesh) {
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment toricut\nelement vertex " + std::to_string(mesh.numVertices()) +
      "\nproperty double x\nproperty double y\nproperty double z\nelement face " + std::to_string(mesh.numTriangles()) +
      "\nproperty list uchar int vertex_indices\nend_header\n";
  std::vector<uint8_t> out(header.begin(), header.end());
  out.reserve(header.size() + mesh.positions.size() * 8 + mesh.numTriangles() * 13);
  for (double c : mesh.positions) appendLe(out, c);
  for (size_t t = 0; t < mesh.numTriangles(); ++t) {
    out.push_back(3);
    for (int k = 0; k < 3; ++k) appendLe(out, int32_t(mesh.corner(t, k)));
  }
  return out;
}

std::vector<uint8_t> writePartsGlb(const Mesh& mesh, const std::vector<int32_t>& labels,
                                   const std::vector<std::array<float, 3>>& colors) {
  // Group triangles by label, in increasing label order; "rest" (-1) last.
  std::map<int32_t, std::vector<size_t>> groups;
  std::vector<size_t> rest;
  for (size_t t = 0; t < mesh.numTriangles(); ++t) {
    const int32_t label = t < labels.size() ? labels[t] : -1;
    if (label >= 0) groups[label].push_back(t);
    else rest.push_back(t);
  }

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "toricut";
  model.buffers.emplace_back();
  std::vector<unsigned char>& bin = model.buffers[0].data;
  tinygltf::Scene scene;

  auto addView = [&](size_t offset, size_t length, int target) {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = offset;
    view.byteLength = length;
    view.target = target;
    model.bufferViews.push_back(view);
    return int(model.bufferViews.size() - 1);
  };
  auto addAccessor = [&](int view, int componentType, int type, size_t count) {
    tinygltf::Accessor accessor;
    accessor.bufferView = view;
    accessor.byteOffset = 0;
    accessor.componentType = componentType;
    accessor.type = type;
    accessor.count = count;
    model.accessors.push_back(accessor);
    return int(model.accessors.size() - 1);
  };

  auto addPart = [&](const std::string& name, const std::vector<size_t>& faces, int32_t label,
                     const std::array<float, 3>& color) {
    // Compact the part's vertices in order of first use.
    std::map<int32_t, uint32_t> local;
    std::vector<float> positions;
    std::vector<uint32_t> indices;
    indices.reserve(faces.size() * 3);
    for (size_t t : faces)
      for (int k = 0; k < 3; ++k) {
        const int32_t v = mesh.corner(t, k);
        auto [it, inserted] = local.emplace(v, uint32_t(local.size()));
        if (inserted)
          for (int c = 0; c < 3; ++c) positions.push_back(float(mesh.positions[3 * size_t(v) + size_t(c)]));
        indices.push_back(it->second);
      }
    const size_t numVertices = positions.size() / 3;
    std::vector<double> lo(3, 0.0), hi(3, 0.0);
    for (int c = 0; c < 3; ++c) {
      lo[size_t(c)] = hi[size_t(c)] = positions.empty() ? 0.0 : positions[size_t(c)];
      for (size_t v = 0; v < numVertices; ++v) {
        lo[size_t(c)] = std::min(lo[size_t(c)], double(positions[3 * v + size_t(c)]));
        hi[size_t(c)] = std::max(hi[size_t(c)], double(positions[3 * v + size_t(c)]));
      }
    }
    const std::vector<float> ids(numVertices, float(label));

    alignTo4(bin);
    const size_t positionOffset = bin.size();
    appendBytes(bin, positions.data(), positions.size());
    const int positionAccessor =
        addAccessor(addView(positionOffset, positions.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, numVertices);
    model.accessors[size_t(positionAccessor)].minValues = lo;  // required for POSITION by the spec
    model.accessors[size_t(positionAccessor)].maxValues = hi;
    const size_t idOffset = bin.size();
    appendBytes(bin, ids.data(), ids.size());
    const int idAccessor = addAccessor(addView(idOffset, ids.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                                       TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, numVertices);
    const size_t indexOffset = bin.size();
    appendBytes(bin, indices.data(), indices.size());
    const int indexAccessor =
        addAccessor(addView(indexOffset, indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size());

    tinygltf::Material material;
    material.name = name;
    material.pbrMetallicRoughness.baseColorFactor = {color[0], color[1], color[2], 1.0};
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.doubleSided = true;  // cut boundaries let the inside show
    model.materials.push_back(material);

    tinygltf::Primitive primitive;
    primitive.attributes["POSITION"] = positionAccessor;
    primitive.attributes["_TORUS_ID"] = idAccessor;
    primitive.indices = indexAccessor;
    primitive.material = int(model.materials.size() - 1);
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh gltfMesh;
    gltfMesh.name = name;
    gltfMesh.primitives.push_back(primitive);
    model.meshes.push_back(gltfMesh);

    tinygltf::Node node;
    node.name = name;
    node.mesh = int(model.meshes.size() - 1);
    model.nodes.push_back(node);
    scene.nodes.push_back(int(model.nodes.size() - 1));
  };

  for (const auto& [label, faces] : groups)
    addPart("torus_" + std::to_string(label), faces, label,
            size_t(label) < colors.size() ? colors[size_t(label)] : paletteColor(label));
  if (!rest.empty()) addPart("rest", rest, -1, {0.6f, 0.6f, 0.6f});
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  std::ostringstream stream;
  tinygltf::TinyGLTF writer;
  writer.WriteGltfSceneToStream(&model, stream, /*prettyPrint=*/false, /*writeBinary=*/true);
  const std::string bytes = stream.str();
  return std::vector<uint8_t>(bytes.begin(), bytes.end());
}

namespace {
Status writeBytes(const std::string& path, const char* data, size_t size) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return fail(Code::IoError, "cannot open '" + path + "' for writing");
  out.write(data, std::streamsize(size));
  out.close();
  if (!out) return fail(Code::IoError, "writing '" + path + "' failed");
  return Status::success();
}
}  // namespace

Status writeFile(const std::string& path, const std::string& contents) {
  return writeBytes(path, contents.data(), contents.size());
}

Status writeFile(const std::string& path, const std::vector<uint8_t>& contents) {
  return writeBytes(path, reinterpret_cast<const char*>(contents.data()), contents.size());
}

}  // namespace toricut

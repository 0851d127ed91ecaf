// The WebAssembly binding: a thin embind layer over core/api (the same JSON the
// native CLI prints) and core/generate. Arrays are copied in and out, so a JS
// caller never holds a view into the wasm heap (which dies when memory grows)
// and never has to .delete() anything. Errors come back as values
// ({ok:false, code, message}), never as thrown numbers.
//
//   info(bytes, fileName, optionsJson) -> JSON string        (toricut::infoJson)
//   decompose(bytes, fileName, optionsJson, onProgress) -> JSON string
//                                                             (toricut::decomposeJson; when the bytes,
//                                                             name and weld tolerance are those of the
//                                                             last successful read(), its mesh is used
//                                                             instead of reading them again; that
//                                                             reading is freed by the call either way)
//   generate(kind, paramsJson) -> {ok, positions: Float64Array, triangles: Int32Array}
//                                 | {ok:false, code, message}
//   read(bytes, fileName, optionsJson) -> {ok, format, positions: Float64Array, triangles: Int32Array,
//                                          normals?: Float32Array, uvs?: Float32Array}
//                                 | {ok:false, code, message}   (toricut::readMesh: the welded mesh
//                                   whose triangles decompose's labels refer to; options {"weldTolerance"}).
//                                   normals / uvs: the file's own (core/io/read.h MeshAttributes), per
//                                   triangle corner in the order of `triangles` (corner i of triangle t
//                                   at 3t+i: normals 9 floats per triangle, uvs 6, v up as in OBJ);
//                                   absent when the file does not give one for every corner. Sources:
//                                   OBJ vn / vt (f v/vt/vn), PLY nx ny nz and u v (s t, texture_u
//                                   texture_v), glTF NORMAL / TEXCOORD_0, STL facet normals; OFF none.
//                                   options {"diagnose": true} add `info`: the JSON string info()
//                                   returns for the same bytes, from this one reading of the file.
//   version() -> string
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <cstdint>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/api.h"
#include "generate/generate.h"
#include "io/read.h"
#include "mesh/mesh.h"
#include "mesh/status.h"

namespace {

using emscripten::val;

std::string errorJson(toricut::Code code, const std::string& message) {
  return nlohmann::ordered_json{{"ok", false}, {"code", toricut::codeName(code)}, {"message", message}}.dump();
}

val errorObject(toricut::Code code, const std::string& message) {
  val result = val::object();
  result.set("ok", false);
  result.set("code", std::string(toricut::codeName(code)));
  result.set("message", message);
  return result;
}

// Copies a Uint8Array / ArrayBuffer / any ArrayBuffer view into `out`.
bool copyBytes(const val& bytes, std::vector<uint8_t>& out) {
  val uint8Array = val::global("Uint8Array");
  val view = val::undefined();
  if (bytes.instanceof (uint8Array)) {
    view = bytes;
  } else if (bytes.instanceof (val::global("ArrayBuffer"))) {
    view = uint8Array.new_(bytes);
  } else if (val::global("ArrayBuffer").call<bool>("isView", bytes)) {
    view = uint8Array.new_(bytes["buffer"], bytes["byteOffset"], bytes["byteLength"]);
  } else {
    return false;
  }
  out.resize(view["length"].as<size_t>());
  // No allocation between creating the heap view and filling it, so the view
  // cannot be detached by memory growth.
  val(emscripten::typed_memory_view(out.size(), out.data())).call<void>("set", view);
  return true;
}

std::string info(const val& bytes, const std::string& fileName, const std::string& optionsJson) {
  try {
    std::vector<uint8_t> data;
    if (!copyBytes(bytes, data)) {
      return errorJson(toricut::Code::InvalidArgument, "info: bytes must be a Uint8Array or an ArrayBuffer");
    }
    return toricut::infoJson(data.data(), data.size(), fileName, optionsJson);
  } catch (const std::bad_alloc&) {
    return errorJson(toricut::Code::OutOfMemory, "info: out of memory");
  } catch (const std::exception& e) {
    return errorJson(toricut::Code::InvalidArgument, std::string("info: ") + e.what());
  } catch (...) {  // anything else would reach JS as a bare number (a C++ exception pointer)
    return errorJson(toricut::Code::InvalidArgument, "info: unexpected C++ exception");
  }
}

// The last successful read(): the next decompose() uses its mesh instead of
// reading the file again when it is given the same bytes (the page's next call;
// core/api ReadCache), and frees it either way.
struct LastRead {
  std::vector<uint8_t> bytes;
  std::string fileName;
  double weldTolerance = 0;
  toricut::Mesh mesh;
  toricut::ReadInfo info;
  bool valid = false;
};
LastRead& lastRead() {
  static LastRead last;
  return last;
}

std::string decompose(const val& bytes, const std::string& fileName, const std::string& optionsJson,
                      const val& onProgress) {
  try {
    std::vector<uint8_t> data;
    if (!copyBytes(bytes, data)) {
      return errorJson(toricut::Code::InvalidArgument, "decompose: bytes must be a Uint8Array or an ArrayBuffer");
    }
    toricut::ProgressFn progress;
    if (onProgress.typeOf().as<std::string>() == "function") {
      progress = [&onProgress](const std::string& stage, double fraction) { onProgress(stage, fraction); };
    }
    // The last read is used once and then freed: a large file's copy and mesh
    // do not stay in the heap while the result is made and after.
    LastRead last = std::move(lastRead());
    lastRead() = LastRead{};
    toricut::ReadCache cache;
    if (last.valid) cache = {&last.bytes, &last.fileName, last.weldTolerance, &last.mesh, &last.info};
    return toricut::decomposeJson(data.data(), data.size(), fileName, optionsJson, progress, false,
                                  last.valid ? &cache : nullptr, [&data] { std::vector<uint8_t>().swap(data); });
  } catch (const std::bad_alloc&) {
    return errorJson(toricut::Code::OutOfMemory, "decompose: out of memory");
  } catch (const std::exception& e) {
    return errorJson(toricut::Code::InvalidArgument, std::string("decompose: ") + e.what());
  } catch (...) {  // anything else would reach JS as a bare number (a C++ exception pointer)
    return errorJson(toricut::Code::InvalidArgument, "decompose: unexpected C++ exception");
  }
}

// {ok: true, positions, triangles}; slice() copies out of the heap, so the
// returned arrays survive memory growth.
val meshObject(const toricut::Mesh& mesh) {
  val result = val::object();
  result.set("ok", true);
  result.set("positions",
             val(emscripten::typed_memory_view(mesh.positions.size(), mesh.positions.data())).call<val>("slice"));
  result.set("triangles",
             val(emscripten::typed_memory_view(mesh.triangles.size(), mesh.triangles.data())).call<val>("slice"));
  return result;
}

// paramsJson: {"holes": 3, "resolution": 2, "noise": 0.1, ...}; "" means {}.
val generate(const std::string& kind, const std::string& paramsJson) {
  try {
    toricut::GenerateParams params;
    nlohmann::json json = nlohmann::json::parse(paramsJson.empty() ? std::string("{}") : paramsJson, nullptr, false);
    if (json.is_discarded() || !json.is_object()) {
      return errorObject(toricut::Code::InvalidArgument, "generate: paramsJson must be a JSON object");
    }
    for (const auto& [name, value] : json.items()) {  // nlohmann's object is a std::map: sorted, deterministic
      if (!value.is_number()) {
        return errorObject(toricut::Code::InvalidArgument, "generate: parameter \"" + name + "\" is not a number");
      }
      params.values.emplace_back(name, value.get<double>());
    }
    toricut::Mesh mesh;
    toricut::Status status = toricut::generate(kind, params, mesh);
    if (!status.ok()) return errorObject(status.code, status.message);
    return meshObject(mesh);
  } catch (const std::bad_alloc&) {
    return errorObject(toricut::Code::OutOfMemory, "generate: out of memory");
  } catch (const std::exception& e) {
    return errorObject(toricut::Code::InvalidArgument, std::string("generate: ") + e.what());
  } catch (...) {  // anything else would reach JS as a bare number (a C++ exception pointer)
    return errorObject(toricut::Code::InvalidArgument, "generate: unexpected C++ exception");
  }
}

// The page's display mesh: the core's own reading, so the view and the labels agree by construction.
val read(const val& bytes, const std::string& fileName, const std::string& optionsJson) {
  try {
    std::vector<uint8_t> data;
    if (!copyBytes(bytes, data)) {
      return errorObject(toricut::Code::InvalidArgument, "read: bytes must be a Uint8Array or an ArrayBuffer");
    }
    toricut::ReadOptions options;
    nlohmann::json json = nlohmann::json::parse(optionsJson.empty() ? std::string("{}") : optionsJson, nullptr, false);
    if (json.is_discarded() || !json.is_object()) {
      return errorObject(toricut::Code::InvalidArgument, "read: optionsJson must be a JSON object");
    }
    bool diagnose = false;
    for (const auto& [name, value] : json.items()) {
      if (name == "diagnose" && value.is_boolean()) {
        diagnose = value.get<bool>();
        continue;
      }
      if (name != "weldTolerance" || !value.is_number() || !(value.get<double>() >= 0)) {
        return errorObject(toricut::Code::InvalidArgument,
                           "read: the options are \"weldTolerance\", a number >= 0, and \"diagnose\", a boolean");
      }
      options.weldTolerance = value.get<double>();
    }
    LastRead& last = lastRead();
    last = LastRead{};  // frees the previous file's copy before reading the next one
    toricut::Mesh mesh;
    toricut::ReadInfo info;
    toricut::MeshAttributes attributes;
    toricut::Status status = toricut::readMesh(data.data(), data.size(), fileName, options, mesh, info, &attributes);
    if (!status.ok()) return errorObject(status.code, status.message);
    last.bytes = std::move(data);
    last.fileName = fileName;
    last.weldTolerance = options.weldTolerance;
    last.mesh = mesh;
    last.info = info;
    last.valid = true;
    val result = meshObject(mesh);
    result.set("format", info.format);
    if (diagnose) result.set("info", toricut::infoJsonOfMesh(mesh, info));
    if (!attributes.normals.empty()) {
      result.set(
          "normals",
          val(emscripten::typed_memory_view(attributes.normals.size(), attributes.normals.data())).call<val>("slice"));
    }
    if (!attributes.uvs.empty()) {
      result.set("uvs",
                 val(emscripten::typed_memory_view(attributes.uvs.size(), attributes.uvs.data())).call<val>("slice"));
    }
    return result;
  } catch (const std::bad_alloc&) {
    return errorObject(toricut::Code::OutOfMemory, "read: out of memory");
  } catch (const std::exception& e) {
    return errorObject(toricut::Code::InvalidArgument, std::string("read: ") + e.what());
  } catch (...) {
    return errorObject(toricut::Code::InvalidArgument, "read: unexpected C++ exception");
  }
}

std::string version() { return TORICUT_VERSION; }

}  // namespace

EMSCRIPTEN_BINDINGS(toricut) {
  emscripten::function("info", &info);
  emscripten::function("decompose", &decompose);
  emscripten::function("generate", &generate);
  emscripten::function("read", &read);
  emscripten::function("version", &version);
}

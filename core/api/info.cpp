// infoJson: read + weld (core/io), diagnose (core/topology/report.h), JSON.
// Every failure becomes {"ok":false,"code","message"}; nothing throws out.
#include <cmath>
#include <new>
#include <nlohmann/json.hpp>

#include "api/api.h"
#include "io/read.h"
#include "topology/report.h"

namespace toricut {
namespace {

std::string infoError(Code code, const std::string& message) {
  // Messages may quote raw file bytes: replace invalid UTF-8 instead of throwing.
  return nlohmann::ordered_json{{"ok", false}, {"code", codeName(code)}, {"message", message}}.dump(
      -1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

// options: {"weldTolerance": T} with T >= 0 (absolute distance); "" = {}.
Status parseInfoOptions(const std::string& text, ReadOptions& options) {
  if (text.empty()) return Status::success();
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return fail(Code::InvalidArgument, "options are not a JSON object");
  for (const auto& [key, value] : j.items()) {
    if (key == "weldTolerance" && value.is_number()) {
      const double t = value.get<double>();
      if (!(t >= 0) || !std::isfinite(t))
        return fail(Code::InvalidArgument, "weldTolerance must be a finite number >= 0");
      options.weldTolerance = t;
    } else {
      return fail(Code::InvalidArgument, "unknown option or wrong type: \"" + key + "\"");
    }
  }
  return Status::success();
}

template <class ReadFn>
std::string infoWith(const std::string& optionsJson, ReadOptions options, ReadFn&& read) {
  try {
    Status status = parseInfoOptions(optionsJson, options);
    if (!status.ok()) return infoError(status.code, status.message);
    Mesh mesh;
    ReadInfo info;
    status = read(options, mesh, info);
    if (!status.ok()) return infoError(status.code, status.message);
    const Report report = diagnose(mesh, info);
    if (report.reasonCode == Code::OutOfMemory) return infoError(Code::OutOfMemory, report.reason);
    return reportToJson(report, info);
  } catch (const std::bad_alloc&) {
    return infoError(Code::OutOfMemory, "out of memory while reading or diagnosing the mesh");
  }
}

}  // namespace

std::string infoJson(const uint8_t* data, size_t size, const std::string& fileName, const std::string& optionsJson,
                     bool allowExternalFiles) {
  ReadOptions options;
  options.allowExternalFiles = allowExternalFiles;
  return infoWith(optionsJson, options, [&](const ReadOptions& o, Mesh& mesh, ReadInfo& info) {
    return readMesh(data, size, fileName, o, mesh, info);
  });
}

std::string infoJsonOfMesh(const Mesh& welded, const ReadInfo& info) {
  try {
    const Report report = diagnose(welded, info);
    if (report.reasonCode == Code::OutOfMemory) return infoError(Code::OutOfMemory, report.reason);
    return reportToJson(report, info);
  } catch (const std::bad_alloc&) {
    return infoError(Code::OutOfMemory, "out of memory while diagnosing the mesh");
  }
}

std::string infoJsonFromFile(const std::string& path, const std::string& optionsJson) {
  ReadOptions options;
  options.allowExternalFiles = true;
  return infoWith(optionsJson, options,
                  [&](const ReadOptions& o, Mesh& mesh, ReadInfo& info) { return readMeshFile(path, o, mesh, info); });
}

}  // namespace toricut

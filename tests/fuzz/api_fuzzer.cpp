// libFuzzer harness for the whole entry path on small inputs: toricut::infoJson
// then toricut::decomposeJson (core/api/api.h) on the same bytes. The first
// byte picks the file name (and so the extension fallback of format
// detection); inputs over 4 KB are skipped so each run stays fast. Checks the
// API contract: every answer is a JSON object with a boolean "ok", and a
// failure names a code.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "api/api.h"

namespace {

constexpr size_t kMaxInput = 4096;
const char* const kNames[] = {"input.obj", "input.ply", "input.stl", "input.off", "input.gltf", "input.glb"};

void checkAnswer(const std::string& text) {
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object() || !doc.contains("ok") || !doc["ok"].is_boolean()) std::abort();
  if (!doc["ok"].get<bool>() && !(doc.contains("code") && doc["code"].is_string())) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > kMaxInput) return 0;
  const std::string name = kNames[data[0] % (sizeof kNames / sizeof kNames[0])];
  checkAnswer(toricut::infoJson(data + 1, size - 1, name, "{}"));
  checkAnswer(toricut::decomposeJson(data + 1, size - 1, name, "{}"));
  return 0;
}

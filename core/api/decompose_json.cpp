#include "api/decompose_json.h"

#include <algorithm>
#include <new>
#include <nlohmann/json.hpp>

#include "api/api.h"
#include "topology/report.h"
#include "verify/border_measures.h"

namespace toricut {

using nlohmann::json;

std::string errorJson(const Status& s) {
  // Messages may quote raw file bytes: replace invalid UTF-8 instead of throwing.
  return json{{"ok", false}, {"code", codeName(s.code)}, {"message", s.message}}.dump(-1, ' ', false,
                                                                                      json::error_handler_t::replace);
}

Status parseDecomposeOptions(const std::string& text, DecomposeRequest& out) {
  out = DecomposeRequest{};
  if (text.empty()) return Status::success();
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return fail(Code::InvalidArgument, "options are not a JSON object: " + text);
  for (const auto& [key, value] : j.items()) {
    const bool number = value.is_number();
    if (key == "alpha" && number) out.options.alpha = value.get<double>();
    else if (key == "beta" && number) out.options.beta = value.get<double>();
    else if (key == "weldTolerance" && number) out.weldTolerance = value.get<double>();
    else if (key == "maxIterations" && value.is_number_integer()) out.options.maxIterations = value.get<int>();
    else if (key == "maxRefinements" && value.is_number_integer()) out.options.maxRefinements = value.get<int>();
    else if (key == "disjoint" && value.is_boolean()) out.options.disjoint = value.get<bool>();
    else if (key == "includeMesh" && value.is_boolean()) out.includeMesh = value.get<bool>();
    else if (key == "trace" && value.is_boolean()) out.options.trace = value.get<bool>();
    else if (key == "smoothBorders" && value.is_boolean()) out.options.smoothBorders = value.get<bool>();
    else return fail(Code::InvalidArgument, "unknown option or wrong type: \"" + key + "\"");
  }
  if (!(out.options.alpha >= 0) || !(out.options.beta >= 0) || !(out.weldTolerance >= 0))
    return fail(Code::InvalidArgument, "alpha, beta and weldTolerance must be >= 0");
  if (out.options.maxIterations < 1 || out.options.maxIterations > 10000)
    return fail(Code::InvalidArgument, "maxIterations must be in 1..10000");
  if (out.options.maxRefinements < 0 || out.options.maxRefinements > 4)
    return fail(Code::InvalidArgument, "maxRefinements must be in 0..4");
  return Status::success();
}

namespace {
json points(const Mesh& m, const std::vector<std::vector<int32_t>>& loops) {
  json out = json::array();
  for (const auto& loop : loops) {
    json pts = json::array();
    for (int32_t v : loop) pts.push_back({m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]});
    out.push_back(std::move(pts));
  }
  return out;
}
double boundingBoxDiagonal(const Mesh& m) {
  if (m.numVertices() == 0) return 0.0;
  Vec3 lo = m.position(0), hi = lo;
  for (size_t v = 1; v < m.numVertices(); ++v)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], m.position(v)[k]);
      hi[k] = std::max(hi[k], m.position(v)[k]);
    }
  return norm(hi - lo);
}

// Total length of the borders between parts (closed loops include their closing edge).
double cutLength(const Mesh& m, const std::vector<std::vector<int32_t>>& cuts, const std::vector<uint8_t>& closed) {
  double length = 0.0;
  for (size_t c = 0; c < cuts.size(); ++c) {
    const auto& p = cuts[c];
    for (size_t j = 0; j + 1 < p.size(); ++j) length += norm(m.position(p[j + 1]) - m.position(p[j]));
    if (c < closed.size() && closed[c] && p.size() > 2) length += norm(m.position(p.front()) - m.position(p.back()));
  }
  return length;
}
}  // namespace

std::string resultToJson(const Status& status, const DecomposeResult& r, const ReadInfo& info,
                         const DecomposeRequest& request, const PreparedMesh* prepared) {
  json j;
  j["ok"] = status.ok();
  if (!status.ok()) {
    j["code"] = codeName(status.code);
    j["message"] = status.message;
  }
  j["input"] = {{"format", info.format},
                {"fileVertices", info.fileVertices},
                {"fileFaces", info.fileFaces},
                {"triangles", info.triangles},
                {"mergedVertices", info.mergedVertices}};
  j["genus"] = r.genus;
  j["numParts"] = r.numParts;
  j["labels"] = r.labels;
  json parts = json::array();
  for (const DecomposedPart& p : r.parts)
    parts.push_back({{"label", p.label},
                     {"component", p.component},
                     {"faces", p.faces},
                     {"area", p.area},
                     {"genus", p.genus},
                     {"boundaryLoops", p.boundaryLoops}});
  j["parts"] = std::move(parts);
  json comps = json::array();
  for (const DecomposedComponent& c : r.components)
    comps.push_back(
        {{"genus", c.genus},
         {"faces", c.faces},
         {"boundaryLoops", c.boundaryLoops},
         {"firstLabel", c.firstLabel},
         {"pureTunnels", c.pureTunnels},
         {"pureHandles", c.pureHandles},
         {"neither", c.neither},
         {"iterations", c.iterations},
         {"goodCycles", c.goodCycles},
         {"terminalsFromBasis", c.terminalsFromBasis},
         {"terminalsExtracted", c.terminalsExtracted},
         {"seedSource",
          {{"terminals", c.seedsFromTerminals}, {"loops", c.seedsFromLoops}, {"afterRipUp", c.seedsAfterRipUp}}},
         {"maxFlows", c.maxFlows}});
  // decompose() numbers components as prepare() does on the input (by smallest
  // input triangle; refinement keeps that order), so entry i is component i.
  if (prepared && prepared->components.size() == comps.size())
    for (size_t i = 0; i < comps.size(); ++i)
      comps[i]["repaired"] = json::parse(repairsToJsonText(prepared->components[i].repaired));
  j["components"] = std::move(comps);
  if (prepared)
    j["repaired"] = {
        {"degenerateFaces", prepared->droppedDegenerate}, {"duplicateFaces", prepared->droppedDuplicate},
        {"twoSidedFaces", prepared->droppedTwoSided},     {"detachedDroppedFaces", prepared->droppedDetached},
        {"splitVertices", prepared->splitVertices},       {"flippedFaces", prepared->flippedFaces}};
  // Border placement (core/verify/border_measures.h, docs/algorithm.md §6.8).
  const BorderMeasures bm = measureBorders(r.mesh, r.labels, r.terminals);
  j["measures"] = {{"bboxDiagonal", boundingBoxDiagonal(r.mesh)},
                   {"cutLength", cutLength(r.mesh, r.cuts, r.cutClosed)},
                   {"balance", bm.balance},
                   {"largestPartAreaRatio", bm.largestPartAreaRatio},
                   {"creaseFraction", bm.creaseFraction},
                   {"turnMean", bm.turnMeanDegrees},
                   {"turnP95", bm.turnP95Degrees},
                   {"turnMax", bm.turnMaxDegrees},
                   {"turnSharpFraction", bm.sharpTurnFraction},
                   {"turnVertices", bm.turnVertices}};
  j["cuts"] = points(r.mesh, r.cuts);
  j["cutVertices"] = r.cuts;
  j["cutsClosed"] = r.cutClosed;
  j["tunnels"] = points(r.mesh, r.tunnels);
  j["tunnelVertices"] = r.tunnels;
  j["handles"] = points(r.mesh, r.handles);
  j["handleVertices"] = r.handles;
  j["otherCycles"] = points(r.mesh, r.otherCycles);
  j["otherCycleVertices"] = r.otherCycles;
  j["terminals"] = points(r.mesh, r.terminals);
  j["terminalVertices"] = r.terminals;
  const Certificate& c = r.certificate;
  json cparts = json::array();
  for (const CertificatePart& p : c.partList)
    cparts.push_back({{"label", p.label},
                      {"component", p.component},
                      {"faces", p.faces},
                      {"euler", p.euler},
                      {"boundaryLoops", p.boundaryLoops},
                      {"genus", p.genus},
                      {"connected", p.connected}});
  j["certificate"] = {{"ok", c.ok},
                      {"inputGenus", c.inputGenus},
                      {"parts", c.parts},
                      {"cutsClosed", c.cutsClosed},
                      {"cyclesIndependent", c.cyclesIndependent},
                      {"cycleRank", c.cycleRank},
                      {"terminalsOk", c.terminalsOk},
                      {"failures", c.failures},
                      {"partList", std::move(cparts)}};
  j["timings"] = {{"pre", r.timings.pre},
                  {"cycles", r.timings.cycles},
                  {"decomp", r.timings.decomp},
                  {"verify", r.timings.verify},
                  {"total", r.timings.total}};
  j["options"] = {{"alpha", request.options.alpha},
                  {"beta", request.options.beta},
                  {"disjoint", request.options.disjoint},
                  {"weldTolerance", request.weldTolerance},
                  {"maxIterations", request.options.maxIterations},
                  {"maxRefinements", request.options.maxRefinements},
                  {"trace", request.options.trace},
                  {"smoothBorders", request.options.smoothBorders}};
  const bool refined = r.refinementLevels > 0 || r.smoothedBorders > 0;
  j["refined"] = refined;
  j["refinementLevels"] = r.refinementLevels;
  j["smoothedBorders"] = r.smoothedBorders;
  if (refined || request.includeMesh)
    j["mesh"] = {{"positions", r.mesh.positions}, {"triangles", r.mesh.triangles}, {"inputTriangle", r.inputTriangle}};
  std::vector<std::string> warnings = info.warnings;
  if (prepared) warnings.insert(warnings.end(), prepared->warnings.begin(), prepared->warnings.end());
  warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
  j["warnings"] = std::move(warnings);
  if (request.options.trace) j["trace"] = r.trace;
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string decomposeJson(const uint8_t* data, size_t size, const std::string& fileName, const std::string& optionsJson,
                          const ProgressFn& progress, bool allowExternalFiles, ReadCache* cache,
                          const std::function<void()>& release) {
  try {
    DecomposeRequest request;
    Status st = parseDecomposeOptions(optionsJson, request);
    if (!st.ok()) return errorJson(st);
    if (progress) progress("read", 0);
    ReadOptions ro;
    ro.weldTolerance = request.weldTolerance;
    ro.allowExternalFiles = allowExternalFiles;
    Mesh mesh;
    ReadInfo info;
    const bool cached = cache && cache->bytes && cache->fileName && cache->mesh && cache->info &&
                        cache->bytes->size() == size && *cache->fileName == fileName &&
                        cache->weldTolerance == ro.weldTolerance && !allowExternalFiles &&
                        (size == 0 || std::equal(data, data + size, cache->bytes->begin()));
    if (cached) {
      mesh = std::move(*cache->mesh);
      info = *cache->info;
    } else {
      st = readMesh(data, size, fileName, ro, mesh, info);
      if (!st.ok()) return errorJson(st);
    }
    // The file's bytes (the caller's and the cache's) and the cache's mesh are not needed past this point.
    if (cache && cache->bytes) std::vector<uint8_t>().swap(*cache->bytes);
    if (cache && cache->mesh) *cache->mesh = Mesh();
    if (release) release();
    if (progress) progress("read", 1);
    // The decision `info` gives (topology/prepare.h), before any work.
    PreparedMesh prepared;
    st = prepareForDecomposition(mesh, prepared);
    keepReportOnly(prepared);  // only its report is printed: decompose() prepares its own
    if (!st.ok()) return errorJson(st);
    DecomposeResult result;
    st = decompose(mesh, request.options, result, progress);
    if (!st.ok() && st.code != Code::VerifyFailed) {
      if (!request.options.trace) return errorJson(st);
      json j = json::parse(errorJson(st));  // with the seed and min-cut stages' diagnostics
      j["trace"] = result.trace;
      return j.dump(-1, ' ', false, json::error_handler_t::replace);
    }
    return resultToJson(st, result, info, request, &prepared);
  } catch (const std::bad_alloc&) {
    return errorJson(fail(Code::OutOfMemory, "out of memory"));
  } catch (const std::exception& e) {
    return errorJson(fail(Code::InvalidArgument, e.what()));
  }
}

}  // namespace toricut

// reportToJson: the diagnosis report as stable JSON (schema: docs/info-schema.md).
// Keys keep a fixed order (ordered_json) so the output reads like the table.
#include <nlohmann/json.hpp>

#include "topology/report.h"

namespace toricut {

static nlohmann::ordered_json repairsToJson(const ComponentRepairs& r) {
  return {{"degenerateFaces", r.degenerateFaces},
          {"duplicateFaces", r.duplicateFaces},
          {"twoSidedFaces", r.twoSidedFaces},
          {"splitVertices", r.splitVertices}};
}

std::string repairsToJsonText(const ComponentRepairs& repaired) { return repairsToJson(repaired).dump(); }

std::string reportToJson(const Report& r, const ReadInfo& info) {
  using Json = nlohmann::ordered_json;
  Json j;
  j["ok"] = true;
  j["input"] = {{"format", info.format},
                {"fileVertices", info.fileVertices},
                {"fileFaces", info.fileFaces},
                {"triangles", info.triangles},
                {"mergedVertices", info.mergedVertices}};
  j["vertices"] = r.vertices;
  j["edges"] = r.edges;
  j["faces"] = r.faces;
  j["euler"] = r.euler;
  j["unreferencedVertices"] = r.unreferencedVertices;
  j["invalidFaces"] = r.invalidFaces;
  j["degenerateFaces"] = r.degenerateFaces;
  j["zeroAreaFaces"] = r.zeroAreaFaces;
  j["duplicateFaces"] = r.duplicateFaces;
  j["oppositeDuplicateFaces"] = r.oppositeDuplicateFaces;
  j["twoSidedFaces"] = r.twoSidedFaces;
  j["detachedDroppedFaces"] = r.detachedDroppedFaces;
  Json edges = Json::array();
  for (const auto& e : r.firstNonManifoldEdges) edges.push_back({e[0], e[1]});
  j["nonManifoldEdges"] = {{"count", r.nonManifoldEdges}, {"first", edges}};
  j["nonManifoldVertices"] = {{"count", r.nonManifoldVertices}, {"first", r.firstNonManifoldVertices}};
  j["splitVertices"] = r.splitVertices;
  j["boundaryEdges"] = r.boundaryEdges;
  j["boundaryLoops"] = r.boundaryLoops;
  j["orientable"] = r.orientabilityDefined ? Json(r.orientable) : Json(nullptr);
  j["consistentlyOriented"] = r.consistentlyOriented;
  j["inconsistentEdges"] = r.inconsistentEdges;
  j["flippedFaces"] = r.flippedFacesDefined ? Json(r.flippedFaces) : Json(nullptr);
  Json components = Json::array();
  for (const ReportComponent& c : r.components) {
    Json jc = {{"faces", c.faces},
               {"vertices", c.vertices},
               {"edges", c.edges},
               {"boundaryEdges", c.boundaryEdges},
               {"boundaryLoops", c.boundaryLoops},
               {"euler", c.euler},
               {"manifold", c.manifold},
               {"orientable", c.manifold || !c.orientable ? Json(c.orientable) : Json(nullptr)},
               {"genus", c.genusDefined ? Json(c.genus) : Json(nullptr)}};
    if (!c.genusDefined) jc["genusUndefinedReason"] = c.genusUndefinedReason;
    jc["repaired"] = repairsToJson(c.repaired);
    components.push_back(std::move(jc));
  }
  j["componentCount"] = r.components.size();
  j["components"] = std::move(components);
  j["genus"] = r.genusDefined ? Json(r.genus) : Json(nullptr);
  if (r.hasBoundingBox) {
    j["boundingBox"] = {{"min", r.boundingBoxMin}, {"max", r.boundingBoxMax}};
  } else {
    j["boundingBox"] = nullptr;
  }
  j["decomposable"] = r.decomposable;
  j["reasonCode"] = codeName(r.reasonCode);
  j["reason"] = r.reason;
  j["warnings"] = r.warnings;
  // Non-finite numbers cannot occur (positions are validated by the readers);
  // `replace` keeps any invalid UTF-8 in a reader warning from throwing.
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace toricut

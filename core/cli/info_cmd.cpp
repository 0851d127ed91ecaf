// toricut info FILE [--json] [--weld-tolerance T]: the diagnosis report
// (core/topology/report.h) as a table, or as the infoJson document with --json.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "api/api.h"
#include "cli/commands.h"

namespace toricut {
namespace {

using Json = nlohmann::ordered_json;

int usage() {
  std::fprintf(stderr, "usage: toricut info FILE [--json] [--weld-tolerance T]\n");
  return 2;
}

std::string num(const Json& v) { return v.is_null() ? std::string("undefined") : v.dump(); }

void printTable(const std::string& file, const Json& j) {
  const Json& in = j["input"];
  std::printf("file            %s (%s: %s vertices, %s faces, %s triangles; %s merged by welding)\n", file.c_str(),
              in["format"].get<std::string>().c_str(), num(in["fileVertices"]).c_str(), num(in["fileFaces"]).c_str(),
              num(in["triangles"]).c_str(), num(in["mergedVertices"]).c_str());
  std::printf("vertices        %s (%s unreferenced)\n", num(j["vertices"]).c_str(),
              num(j["unreferencedVertices"]).c_str());
  std::printf("edges           %s\n", num(j["edges"]).c_str());
  std::printf("faces           %s (dropped: %s degenerate, %s duplicate; %s zero-area kept)\n", num(j["faces"]).c_str(),
              num(j["degenerateFaces"]).c_str(), num(j["duplicateFaces"]).c_str(), num(j["zeroAreaFaces"]).c_str());
  std::printf("euler           %s\n", num(j["euler"]).c_str());
  std::printf("boundary        %s loops (%s edges)\n", num(j["boundaryLoops"]).c_str(),
              num(j["boundaryEdges"]).c_str());
  std::printf("non-manifold    %s edges, %s vertices\n", num(j["nonManifoldEdges"]["count"]).c_str(),
              num(j["nonManifoldVertices"]["count"]).c_str());
  const std::string flipped = j["flippedFaces"].is_null() ? std::string("cannot be re-oriented")
                                                          : num(j["flippedFaces"]) + " faces re-oriented";
  std::printf("orientation     %s, %s (%s)\n",
              j["orientable"].is_null()     ? "orientability undefined (not a manifold)"
              : j["orientable"].get<bool>() ? "orientable"
                                            : "NOT orientable",
              j["consistentlyOriented"].get<bool>() ? "consistent" : "inconsistent", flipped.c_str());
  if (!j["boundingBox"].is_null()) {
    const Json& lo = j["boundingBox"]["min"];
    const Json& hi = j["boundingBox"]["max"];
    std::printf("bounding box    [%g, %g, %g] .. [%g, %g, %g]\n", lo[0].get<double>(), lo[1].get<double>(),
                lo[2].get<double>(), hi[0].get<double>(), hi[1].get<double>(), hi[2].get<double>());
  }
  std::printf("genus           %s\n", num(j["genus"]).c_str());
  std::printf("\n%-9s %9s %9s %9s %6s %8s %7s\n", "component", "faces", "vertices", "edges", "loops", "euler", "genus");
  int index = 0;
  for (const Json& c : j["components"]) {
    std::printf("%-9d %9s %9s %9s %6s %8s %7s%s%s\n", index++, num(c["faces"]).c_str(), num(c["vertices"]).c_str(),
                num(c["edges"]).c_str(), num(c["boundaryLoops"]).c_str(), num(c["euler"]).c_str(),
                num(c["genus"]).c_str(), c.contains("genusUndefinedReason") ? "  " : "",
                c.contains("genusUndefinedReason") ? c["genusUndefinedReason"].get<std::string>().c_str() : "");
  }
  std::printf("\ndecomposable    %s: %s\n", j["decomposable"].get<bool>() ? "yes" : "no",
              j["reason"].get<std::string>().c_str());
  for (const Json& w : j["warnings"]) std::printf("warning: %s\n", w.get<std::string>().c_str());
}

}  // namespace

int runInfo(int argc, char** argv) {
  std::string file;
  bool json = false;
  double tolerance = 0;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json") {
      json = true;
    } else if (a == "--weld-tolerance" && i + 1 < argc) {
      char* end = nullptr;
      tolerance = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != 0 || !(tolerance >= 0) || !std::isfinite(tolerance)) {
        std::fprintf(stderr, "toricut info: --weld-tolerance needs a number >= 0, got '%s'\n", argv[i]);
        return usage();
      }
    } else if (a == "-h" || a == "--help") {
      usage();
      return 0;
    } else if (!a.empty() && a[0] != '-' && file.empty()) {
      file = a;
    } else {
      std::fprintf(stderr, "toricut info: unknown or incomplete argument '%s'\n", a.c_str());
      return usage();
    }
  }
  if (file.empty()) return usage();

  const std::string options = tolerance > 0 ? Json{{"weldTolerance", tolerance}}.dump() : std::string();
  const std::string doc = infoJsonFromFile(file, options);
  const Json j = Json::parse(doc, nullptr, false);
  const bool ok = !j.is_discarded() && j.value("ok", false);
  if (json) std::printf("%s\n", doc.c_str());
  if (!ok) {
    const std::string message = j.is_discarded() ? std::string("internal error: invalid JSON") : j.value("message", "");
    std::fprintf(stderr, "toricut: %s: %s\n", file.c_str(), message.c_str());
    return 1;
  }
  if (!json) printTable(file, j);
  return 0;
}

}  // namespace toricut

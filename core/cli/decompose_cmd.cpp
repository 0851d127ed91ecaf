// toricut decompose FILE [--json OUT] [--parts-dir DIR] [--glb OUT] [--alpha A]
//                        [--beta B] [--disjoint] [--weld-tolerance T] [--max-iterations N] [--trace]
//                        [--smooth-borders]
#include <sys/stat.h>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "api/decompose_json.h"
#include "cli/commands.h"
#include "io/read.h"
#include "io/write.h"

namespace toricut {

namespace {

int usage() {
  std::fprintf(
      stderr,
      "usage: toricut decompose FILE [--json OUT|-] [--parts-dir DIR] [--glb OUT]\n"
      "                          [--alpha A] [--beta B] [--disjoint] [--weld-tolerance T]\n"
      "                          [--max-iterations N] [--max-refinements N] [--include-mesh] [--trace] [--quiet]\n"
      "                          [--smooth-borders] [--keep-refinement]\n"
      "  --include-mesh  write the result's mesh into the JSON even when it was not refined\n"
      "  --max-refinements N  rounds of local refinement allowed where the seeds do not fit (0..4, default 4)\n"
      "  --keep-refinement  return the mesh as refined for the seeds (refinement is otherwise taken back\n"
      "                     where no border or terminal needs it)\n"
      "  --smooth-borders  straighten the borders inside the faces next to them (splits those faces;\n"
      "                    the JSON then carries the refined mesh); certified again, else left as they were\n"
      "  --trace  print the min-cut stage's diagnostics (one line per attempt and round) to stderr\n");
  return 2;
}

// Paul Tol's "muted" scheme (colour-blind safe), cycled.
std::vector<std::array<float, 3>> palette(int n) {
  static const std::array<float, 3> kTol[] = {
      {0.800f, 0.400f, 0.467f}, {0.200f, 0.133f, 0.533f}, {0.867f, 0.800f, 0.467f},
      {0.067f, 0.467f, 0.200f}, {0.533f, 0.800f, 0.933f}, {0.533f, 0.133f, 0.333f},
      {0.267f, 0.667f, 0.600f}, {0.600f, 0.600f, 0.200f}, {0.667f, 0.267f, 0.600f}};
  std::vector<std::array<float, 3>> out;
  for (int i = 0; i < n; ++i) out.push_back(kTol[i % 9]);
  return out;
}

bool parseNumber(const char* s, double& out) {
  char* end = nullptr;
  out = std::strtod(s, &end);
  return end && *end == 0 && end != s;
}

struct DecomposeArgs {
  std::string file, jsonOut, partsDir, glbOut;
  DecomposeRequest req;
  bool quiet = false;
};

// The command line into `args`. Returns -1 to go on, else the exit code.
int parseDecomposeArgs(int argc, char** argv, DecomposeArgs& args) {
  DecomposeRequest& req = args.req;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](double& out) {
      if (i + 1 >= argc || !parseNumber(argv[i + 1], out)) return false;
      ++i;
      return true;
    };
    double x = 0;
    if (a == "--json" && i + 1 < argc) args.jsonOut = argv[++i];
    else if (a == "--parts-dir" && i + 1 < argc) args.partsDir = argv[++i];
    else if (a == "--glb" && i + 1 < argc) args.glbOut = argv[++i];
    else if (a == "--alpha" && value(x)) req.options.alpha = x;
    else if (a == "--beta" && value(x)) req.options.beta = x;
    else if (a == "--weld-tolerance" && value(x)) req.weldTolerance = x;
    else if (a == "--max-iterations" && value(x)) req.options.maxIterations = static_cast<int>(x);
    else if (a == "--max-refinements" && value(x) && x >= 0 && x <= 4 && x == static_cast<int>(x))
      req.options.maxRefinements = static_cast<int>(x);
    else if (a == "--disjoint") req.options.disjoint = true;
    else if (a == "--smooth-borders") req.options.smoothBorders = true;
    else if (a == "--keep-refinement") req.options.keepRefinement = true;
    else if (a == "--include-mesh") req.includeMesh = true;
    else if (a == "--quiet") args.quiet = true;
    else if (a == "--trace") req.options.trace = true;
    else if (a == "-h" || a == "--help") return usage(), 0;
    else if (!a.empty() && a[0] != '-' && args.file.empty()) args.file = a;
    else {
      std::fprintf(stderr, "toricut decompose: unknown or incomplete argument '%s'\n", a.c_str());
      return usage();
    }
  }
  if (args.file.empty()) return usage();
  return -1;
}

// One OBJ per part, torus_<label>.obj in `dir`. False (with a message) when one cannot be written.
bool writePartFiles(const DecomposeResult& r, const std::string& dir) {
  mkdir(dir.c_str(), 0755);
  for (int32_t p = 0; p < r.numParts; ++p) {
    Mesh part;
    std::vector<int32_t> map(r.mesh.numVertices(), -1);
    for (size_t t = 0; t < r.mesh.numTriangles(); ++t) {
      if (r.labels[t] != p) continue;
      for (int k = 0; k < 3; ++k) {
        const int32_t v = r.mesh.corner(t, k);
        if (map[v] < 0) {
          map[v] = static_cast<int32_t>(part.numVertices());
          const Vec3 q = r.mesh.position(v);
          part.positions.insert(part.positions.end(), q.begin(), q.end());
        }
        part.triangles.push_back(map[v]);
      }
    }
    const std::string path = dir + "/torus_" + std::to_string(p) + ".obj";
    if (!writeFile(path, writeObj(part)).ok()) {
      std::fprintf(stderr, "toricut: cannot write %s\n", path.c_str());
      return false;
    }
  }
  return true;
}

// The result as a table on stdout.
void printSummary(const std::string& file, const Mesh& mesh, const DecomposeResult& r) {
  std::printf("%s: %zu triangles, genus %d -> %d parts, certificate: %s\n", file.c_str(), mesh.numTriangles(), r.genus,
              r.numParts, r.certificate.ok ? "verified" : "FAILED");
  if (r.refinementLevels)
    std::printf("refined where the seeds needed room (%d round(s)): %zu triangles; labels refer to the refined mesh\n",
                r.refinementLevels, r.mesh.numTriangles());
  if (r.smoothedBorders)
    std::printf("%d border(s) straightened inside their faces: %zu triangles; labels refer to the refined mesh\n",
                r.smoothedBorders, r.mesh.numTriangles());
  std::printf("%6s %9s %12s %6s %9s\n", "part", "faces", "area", "genus", "boundary");
  for (const DecomposedPart& p : r.parts)
    std::printf("%6d %9d %12.6g %6d %9d\n", p.label, p.faces, p.area, p.genus, p.boundaryLoops);
  std::printf("cuts: %zu   tunnels: %zu   handles: %zu   other cycles: %zu\n", r.cuts.size(), r.tunnels.size(),
              r.handles.size(), r.otherCycles.size());
  std::printf("time (ms): pre %.1f  cycles %.1f  decomp %.1f  verify %.1f  total %.1f\n", r.timings.pre,
              r.timings.cycles, r.timings.decomp, r.timings.verify, r.timings.total);
}

}  // namespace

int runDecompose(int argc, char** argv) {
  DecomposeArgs args;
  if (const int code = parseDecomposeArgs(argc, argv, args); code >= 0) return code;
  const std::string& file = args.file;
  ReadOptions ro;
  ro.weldTolerance = args.req.weldTolerance;
  ro.allowExternalFiles = true;
  Mesh mesh;
  ReadInfo info;
  Status st = readMeshFile(file, ro, mesh, info);
  if (!st.ok()) {
    std::fprintf(stderr, "toricut: %s: %s\n", file.c_str(), st.message.c_str());
    return 1;
  }
  // The decision `info` gives (topology/prepare.h), before any work.
  PreparedMesh prepared;
  st = prepareForDecomposition(mesh, prepared);
  keepReportOnly(prepared);  // only its report is printed: decompose() prepares its own
  DecomposeResult r;
  if (st.ok()) st = decompose(mesh, args.req.options, r);
  for (const std::string& line : r.trace) std::fprintf(stderr, "%s\n", line.c_str());
  bool quiet = args.quiet;
  if (!args.jsonOut.empty()) {
    const std::string doc =
        st.ok() || st.code == Code::VerifyFailed ? resultToJson(st, r, info, args.req, &prepared) : errorJson(st);
    if (args.jsonOut == "-") {
      std::fwrite(doc.data(), 1, doc.size(), stdout);
      std::fputc('\n', stdout);
      quiet = true;
    } else if (!writeFile(args.jsonOut, doc).ok()) {
      std::fprintf(stderr, "toricut: cannot write %s\n", args.jsonOut.c_str());
      return 1;
    }
  }
  if (!quiet) {
    // What the reader skipped and preparation repaired reaches the user here too (as in `info`).
    for (const auto* list : {&info.warnings, &prepared.warnings, &r.warnings})
      for (const std::string& w : *list) std::fprintf(stderr, "warning: %s\n", w.c_str());
  }
  if (!st.ok()) {
    std::fprintf(stderr, "toricut: %s: %s (%s)\n", file.c_str(), st.message.c_str(), codeName(st.code));
    return 1;
  }
  if (!args.glbOut.empty() && !writeFile(args.glbOut, writePartsGlb(r.mesh, r.labels, palette(r.numParts))).ok()) {
    std::fprintf(stderr, "toricut: cannot write %s\n", args.glbOut.c_str());
    return 1;
  }
  if (!args.partsDir.empty() && !writePartFiles(r, args.partsDir)) return 1;
  if (!quiet) printSummary(file, mesh, r);
  return 0;
}

}  // namespace toricut

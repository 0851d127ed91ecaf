// toricut generate KIND [--PARAM VALUE ...] -o FILE | toricut generate --list:
// a procedural mesh of known genus (core/generate/generate.h), written in the
// format named by the output's extension (core/io/write.h).
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cli/commands.h"
#include "generate/generate.h"
#include "io/write.h"

namespace toricut {
namespace {

int usage() {
  std::fprintf(stderr,
               "usage: toricut generate KIND [--PARAM VALUE ...] -o FILE.{obj,off,ply,stl}\n"
               "       toricut generate --list\n");
  return 2;
}

std::string lowerExtension(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

Status writeByExtension(const std::string& path, const std::string& ext, const Mesh& mesh) {
  if (ext == "obj") return writeFile(path, writeObj(mesh));
  if (ext == "off") return writeFile(path, writeOff(mesh));
  if (ext == "ply") return writeFile(path, writePly(mesh));
  return writeFile(path, writeBinaryStl(mesh));
}

}  // namespace

int runGenerate(int argc, char** argv) {
  std::string kind, out;
  GenerateParams params;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--list") {
      for (const GeneratorInfo& g : generatorKinds())
        std::printf("%-10s genus %-3d %s\n", g.kind.c_str(), g.genus, g.help.c_str());
      return 0;
    }
    if (a == "-h" || a == "--help") {
      usage();
      return 0;
    }
    if ((a == "-o" || a == "--output") && i + 1 < argc) {
      out = argv[++i];
    } else if (a.size() > 2 && a.compare(0, 2, "--") == 0 && i + 1 < argc) {
      char* end = nullptr;
      const double v = std::strtod(argv[i + 1], &end);
      if (end == argv[i + 1] || *end != 0) {
        std::fprintf(stderr, "toricut generate: %s needs a number, got '%s'\n", a.c_str(), argv[i + 1]);
        return usage();
      }
      params.values.emplace_back(a.substr(2), v);
      ++i;
    } else if (!a.empty() && a[0] != '-' && kind.empty()) {
      kind = a;
    } else {
      std::fprintf(stderr, "toricut generate: unknown or incomplete argument '%s'\n", a.c_str());
      return usage();
    }
  }
  if (kind.empty() || out.empty()) return usage();
  const std::string ext = lowerExtension(out);
  if (ext != "obj" && ext != "off" && ext != "ply" && ext != "stl") {
    std::fprintf(stderr, "toricut generate: cannot write '%s': the extension must be .obj, .off, .ply or .stl\n",
                 out.c_str());
    return 2;
  }
  Mesh mesh;
  Status status = generate(kind, params, mesh);
  if (status.code == Code::InvalidArgument) {
    std::fprintf(stderr, "toricut generate: %s\n", status.message.c_str());
    return 2;
  }
  if (status.ok()) status = writeByExtension(out, ext, mesh);
  if (!status.ok()) {
    std::fprintf(stderr, "toricut: %s: %s\n", out.c_str(), status.message.c_str());
    return 1;
  }
  return 0;
}

}  // namespace toricut

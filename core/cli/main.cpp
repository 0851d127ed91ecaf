// toricut: command-line front end. One file per subcommand (core/cli/*_cmd.cpp);
// adding a subcommand is one line in kCommands.
#include <cstdio>
#include <cstring>
#include <string>

#include "cli/commands.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#ifndef TORICUT_VERSION
#define TORICUT_VERSION "unknown"
#endif

namespace {

struct Command {
  const char* name;
  int (*run)(int argc, char** argv);
  const char* synopsis;
};

constexpr Command kCommands[] = {
    {"info", toricut::runInfo, "info FILE [--json] [--weld-tolerance T]        diagnose a mesh file"},
    {"generate", toricut::runGenerate,
     "generate KIND [--PARAM VALUE ...] -o FILE    write a procedural mesh (--list: kinds)"},
    {"decompose", toricut::runDecompose,
     "decompose FILE [options]                      cut into genus-1 parts (--help)"},
    {"bench", toricut::runBench,
     "bench [--runs N] [--quick] [--cases LIST]        benchmark table (docs/benchmark.md; --help)"},
};

void printHelp(std::FILE* out) {
  std::fprintf(out, "toricut %s: cut a mesh of genus g into g parts of genus 1 (Chen & Gopi)\n\nusage:\n",
               TORICUT_VERSION);
  for (const Command& c : kCommands) std::fprintf(out, "  toricut %s\n", c.synopsis);
  std::fprintf(out,
               "  toricut --help | --version\n\n"
               "Formats: .obj .off .ply .stl .gltf .glb (read); .obj .off .ply .stl (generate).\n"
               "Exit codes: 0 success, 1 bad input, 2 usage error.\n");
}

// The stages allocate and free arrays of megabytes in turn (per vertex, per
// halfedge). By default glibc maps each such block anew and returns it on free,
// so every reuse pays a page fault per page; kept in the heap instead, the
// process reuses them: 7-12 % less wall time from 340k to 800k triangles at
// the same peak RSS (docs/benchmark.md, "Freed memory kept in the process").
// A process-wide choice, so the front end's, not the library's.
void keepFreedMemory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // blocks up to 32 MiB from the heap (glibc's largest)
  mallopt(M_TRIM_THRESHOLD, 1 << 30);   // and the heap's top returned only beyond 1 GiB free
#endif
}

}  // namespace

int main(int argc, char** argv) {
  keepFreedMemory();
  if (argc < 2) {
    printHelp(stderr);
    return 2;
  }
  const std::string first = argv[1];
  if (first == "--help" || first == "-h" || first == "help") {
    printHelp(stdout);
    return 0;
  }
  if (first == "--version") {
    std::printf("toricut %s\n", TORICUT_VERSION);
    return 0;
  }
  for (const Command& c : kCommands)
    if (first == c.name) return c.run(argc - 2, argv + 2);
  std::fprintf(stderr, "toricut: unknown command '%s' (see toricut --help)\n", first.c_str());
  return 2;
}

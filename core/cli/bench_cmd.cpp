// toricut bench [--runs N] [--quick] [--cases LIST] [--folder DIR] [--meshes DIR]
//               [--timeout SECONDS] [--json OUT|-] [--list]
//
// The benchmark (docs/benchmark.md): the paper's Table 1 (paper §6) reproduced
// with procedural meshes of the same triangle count and genus, a scaling series
// in #triangles and in genus, and real meshes (libcgal-demo). Each case runs in
// a forked child process, so its peak memory (ru_maxrss from wait4) is that
// case's alone and a case that exceeds --timeout is killed (SIGALRM) and
// reported as "timeout" instead of hanging the run. The child runs the same
// decompose() the CLI and the WASM binding run and reports every run's stage
// timings; the table shows the median per stage.
//
// scripts/bench.mjs reads `--list` (the case table, one source of truth) and
// `--json` (native medians) and adds the WASM build's numbers in Node.
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <dirent.h>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "decompose/decompose.h"
#include "generate/generate.h"
#include "io/read.h"
#include "io/write.h"

namespace toricut {

namespace {

struct BenchCase {
  std::string name;
  std::string group;  // quick, table1, tris, genus, big, real, folder
  std::string kind;   // generator kind, or "file"
  std::vector<std::pair<std::string, double>> params;
  std::string path;  // for kind == "file"
  int expectedTriangles = 0;
  int expectedGenus = 0;
  std::string paper;  // the paper's Table 1 figure for the same size, "" if none
};

// Triangle count of makeHolePlate / makeGridPlate: each solid unit cell is
// s*s quads on top and bottom (4 s^2 triangles), each unit of wall (outer rim
// and hole rims) is s*nz quads (2 s nz triangles).
int plateTriangles(int rows, int cols, int s, int nz) {
  const int cells = (2 * rows + 1) * (2 * cols + 1) - rows * cols;
  const int wallUnits = 2 * (2 * rows + 1) + 2 * (2 * cols + 1) + 4 * rows * cols;
  return 4 * cells * s * s + 2 * wallUnits * s * nz;
}

// The plate/grid case closest to `target` triangles (same genus = rows*cols):
// cell subdivision s and wall layers nz in [ceil(s/4), s] (near-isotropic
// wall triangles; the generator's default is nz = s/2), ties to nz nearest s/2.
BenchCase plateCase(const std::string& name, const std::string& group, int rows, int cols, int target,
                    const std::string& paper) {
  int bestS = 1, bestNz = 1;
  long bestErr = -1;
  for (int s = 1; s <= 256; ++s)
    for (int nz = (s + 3) / 4; nz <= s; ++nz) {
      const long err = std::labs(static_cast<long>(plateTriangles(rows, cols, s, nz)) - target);
      if (bestErr < 0 || err < bestErr ||
          (err == bestErr && s == bestS && std::abs(2 * nz - s) < std::abs(2 * bestNz - s))) {
        bestErr = err;
        bestS = s;
        bestNz = nz;
      }
    }
  BenchCase c;
  c.name = name;
  c.group = group;
  const int nz = bestNz;
  if (rows == 1) {
    c.kind = "plate";
    c.params = {{"holes", cols}, {"s", bestS}, {"nz", nz}};
  } else {
    c.kind = "grid";
    c.params = {{"rows", rows}, {"cols", cols}, {"s", bestS}, {"nz", nz}};
  }
  c.expectedTriangles = plateTriangles(rows, cols, bestS, nz);
  c.expectedGenus = rows * cols;
  c.paper = paper;
  return c;
}

std::vector<BenchCase> builtinCases(const std::string& meshDir) {
  std::vector<BenchCase> cases;
  cases.push_back(plateCase("quick-plate-g3", "quick", 1, 3, 1500, ""));
  // Paper Table 1 rows (seconds: total, with t_cycles / t_decomp where large).
  cases.push_back(plateCase("t1-2k-g5", "table1", 1, 5, 2420, "Fig.12a 2,420 g5: 0.120 s"));
  cases.push_back(plateCase("t1-30k-g5", "table1", 1, 5, 29734, "Fig.1 29,734 g5: 1.164 s"));
  cases.push_back(plateCase("t1-50k-g4", "table1", 1, 4, 50000, "Fig.13a 50,000 g4: 2.738 s"));
  cases.push_back(plateCase("t1-63k-g8", "table1", 1, 8, 63454, "Fig.12c 63,454 g8: 7.118 s"));
  cases.push_back(plateCase("t1-220k-g2", "table1", 1, 2, 220390, "Fig.12b 220,390 g2: 3.476 s"));
  cases.push_back(
      plateCase("t1-342k-g64", "table1", 8, 8, 342064, "Fig.12g 342,064 g64: 100.607 s (cycles 32.2, decomp 67.4)"));
  // Scaling in #triangles: the same 8-hole plate.
  for (int k : {50, 100, 200, 400, 800})
    cases.push_back(plateCase("tris-" + std::to_string(k) + "k-g8", "tris", 1, 8, k * 1000, ""));
  // Scaling in genus at ~200k triangles: grids 2x4 .. 8x16.
  const int grids[][2] = {{2, 4}, {4, 4}, {4, 8}, {8, 8}, {8, 16}};
  for (const auto& rc : grids)
    cases.push_back(plateCase("genus-200k-g" + std::to_string(rc[0] * rc[1]), "genus", rc[0], rc[1], 200000, ""));
  // The memory target: 1M triangles, genus >= 100.
  cases.push_back(plateCase("big-1m-g128", "big", 8, 16, 1000000, ""));
  const struct {
    const char* file;
    int genus;
  } real[] = {{"cheese.off", 133}, {"turbine.off", 11}, {"refined_elephant.off", 0}};
  for (const auto& r : real) {
    BenchCase c;
    c.name = std::string("real-") + r.file;
    c.name = c.name.substr(0, c.name.size() - 4);
    c.group = "real";
    c.kind = "file";
    c.path = meshDir + "/" + r.file;
    c.expectedGenus = r.genus;
    cases.push_back(c);
  }
  return cases;
}

bool hasMeshExtension(const std::string& name) {
  const size_t dot = name.rfind('.');
  if (dot == std::string::npos) return false;
  std::string ext = name.substr(dot + 1);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext == "obj" || ext == "off" || ext == "ply" || ext == "stl" || ext == "gltf" || ext == "glb";
}

std::vector<BenchCase> folderCases(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d))
      if (hasMeshExtension(e->d_name)) names.push_back(e->d_name);
    closedir(d);
  }
  std::sort(names.begin(), names.end());  // deterministic order
  std::vector<BenchCase> cases;
  for (const std::string& n : names) {
    BenchCase c;
    c.name = "user-" + n;
    c.group = "folder";
    c.kind = "file";
    c.path = dir + "/" + n;
    cases.push_back(c);
  }
  return cases;
}

// One run's numbers, as the child reports them.
struct RunResult {
  DecomposeTimings t;
  double cpuMs = 0;  // user + system CPU of the whole process (all threads) during this run
  bool certified = false;
  int triangles = 0, genus = 0, refinements = 0;
  std::string error;
};

struct CaseResult {
  std::string status = "ok";  // ok, timeout, error, missing
  std::string message;
  std::vector<RunResult> runs;
  long peakRssKb = 0;
  double wallMs = 0;
  int triangles = 0;  // of the loaded mesh, known even when a run fails
};

Status loadCase(const BenchCase& c, Mesh& mesh) {
  if (c.kind == "file") {
    ReadOptions ro;
    ro.allowExternalFiles = true;
    ReadInfo info;
    return readMeshFile(c.path, ro, mesh, info);
  }
  GenerateParams p;
  p.values = c.params;
  return generate(c.kind, p, mesh);
}

double cpuMs(int who) {
  rusage ru{};
  getrusage(who, &ru);
  return (ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) * 1e3 + (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-3;
}

// The child: load (generated in memory, or read), decompose `runs` times,
// one line per run on `fd`: "pre cycles decomp verify total certified tris genus refinements cpu".
[[noreturn]] void childMain(const BenchCase& c, int runs, int fd) {
  FILE* out = fdopen(fd, "w");
  Mesh mesh;
  Status st = loadCase(c, mesh);
  if (!st.ok()) {
    std::fprintf(out, "error %s\n", st.message.c_str());
    std::fclose(out);
    _exit(3);
  }
  std::fprintf(out, "mesh %zu\n", mesh.numTriangles());
  std::fflush(out);
  for (int r = 0; r < runs; ++r) {
    DecomposeResult res;
    const double cpu0 = cpuMs(RUSAGE_SELF);
    st = decompose(mesh, DecomposeOptions{}, res);
    const double cpu = cpuMs(RUSAGE_SELF) - cpu0;
    if (!st.ok() && st.code != Code::VerifyFailed) {
      std::fprintf(out, "error %s (%s)\n", st.message.c_str(), codeName(st.code));
      std::fclose(out);
      _exit(3);
    }
    std::fprintf(out, "run %.3f %.3f %.3f %.3f %.3f %d %zu %d %d %.3f\n", res.timings.pre, res.timings.cycles,
                 res.timings.decomp, res.timings.verify, res.timings.total, res.certificate.ok ? 1 : 0,
                 mesh.numTriangles(), res.genus, res.refinementLevels, cpu);
    std::fflush(out);
  }
  std::fclose(out);
  _exit(0);
}

double nowMs() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

CaseResult runCase(const BenchCase& c, int runs, int timeoutSeconds) {
  CaseResult result;
  if (c.kind == "file") {
    struct stat sb;
    if (stat(c.path.c_str(), &sb) != 0) {
      result.status = "missing";
      result.message = c.path + " not found";
      return result;
    }
  }
  int fds[2];
  if (pipe(fds) != 0) {
    result.status = "error";
    result.message = "pipe failed";
    return result;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  const double t0 = nowMs();
  const pid_t pid = fork();
  if (pid < 0) {
    result.status = "error";
    result.message = "fork failed";
    return result;
  }
  if (pid == 0) {
    close(fds[0]);
    if (timeoutSeconds > 0) alarm(static_cast<unsigned>(timeoutSeconds));  // SIGALRM ends the child
    childMain(c, runs, fds[1]);
  }
  close(fds[1]);
  std::string text;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n > 0) text.append(buf, static_cast<size_t>(n));
    else if (n == 0 || errno != EINTR) break;
  }
  close(fds[0]);
  int wstatus = 0;
  rusage ru{};
  while (wait4(pid, &wstatus, 0, &ru) < 0 && errno == EINTR) {
  }
  result.wallMs = nowMs() - t0;
  result.peakRssKb = ru.ru_maxrss;  // kilobytes on Linux
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    if (line.rfind("run ", 0) == 0) {
      RunResult r;
      int cert = 0;
      if (std::sscanf(line.c_str() + 4, "%lf %lf %lf %lf %lf %d %d %d %d %lf", &r.t.pre, &r.t.cycles, &r.t.decomp,
                      &r.t.verify, &r.t.total, &cert, &r.triangles, &r.genus, &r.refinements, &r.cpuMs) == 10) {
        r.certified = cert != 0;
        result.runs.push_back(r);
      }
    } else if (line.rfind("mesh ", 0) == 0) {
      result.triangles = std::atoi(line.c_str() + 5);
    } else if (line.rfind("error ", 0) == 0) {
      result.status = "error";
      result.message = line.substr(6);
    }
  }
  if (WIFSIGNALED(wstatus)) {
    result.status = WTERMSIG(wstatus) == SIGALRM ? "timeout" : "error";
    if (result.status == "error") result.message = std::string("killed by signal ") + strsignal(WTERMSIG(wstatus));
    else result.message = "exceeded " + std::to_string(timeoutSeconds) + " s";
  } else if (result.status == "ok" && static_cast<int>(result.runs.size()) != runs) {
    result.status = "error";
    result.message = "child exited with status " + std::to_string(WEXITSTATUS(wstatus));
  }
  return result;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

DecomposeTimings medianTimings(const std::vector<RunResult>& runs) {
  std::vector<double> pre, cycles, decomp, verify, total;
  for (const RunResult& r : runs) {
    pre.push_back(r.t.pre);
    cycles.push_back(r.t.cycles);
    decomp.push_back(r.t.decomp);
    verify.push_back(r.t.verify);
    total.push_back(r.t.total);
  }
  return {median(pre), median(cycles), median(decomp), median(verify), median(total)};
}

nlohmann::json caseJson(const BenchCase& c) {
  nlohmann::json params = nlohmann::json::object();
  for (const auto& kv : c.params) params[kv.first] = kv.second;
  return {{"name", c.name},
          {"group", c.group},
          {"kind", c.kind},
          {"params", params},
          {"path", c.path},
          {"expectedTriangles", c.expectedTriangles},
          {"expectedGenus", c.expectedGenus},
          {"paper", c.paper}};
}

bool selected(const BenchCase& c, const std::vector<std::string>& wanted) {
  for (const std::string& w : wanted)
    if (w == "all" || w == c.name || w == c.group) return true;
  return false;
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  size_t pos = 0;
  while (pos <= s.size()) {
    size_t end = s.find(',', pos);
    if (end == std::string::npos) end = s.size();
    if (end > pos) out.push_back(s.substr(pos, end - pos));
    pos = end + 1;
  }
  return out;
}

int usage() {
  std::fprintf(stderr,
               "usage: toricut bench [--runs N] [--quick] [--cases LIST] [--folder DIR] [--meshes DIR]\n"
               "                     [--timeout SECONDS] [--json OUT|-] [--list]\n"
               "  LIST: comma-separated case names or groups: quick, table1, tris, genus, big, real,\n"
               "        folder, all (default: table1,tris,genus,real,folder)\n"
               "  --meshes DIR: where cheese.off, turbine.off, refined_elephant.off are\n"
               "        (default .cache/cgal/data/meshes); --timeout per case (default 1800 s: cheese.off takes ~9 min "
               "natively)\n");
  return 2;
}

}  // namespace

int runBench(int argc, char** argv) {
  int runs = 3, timeoutSeconds = 1800;
  bool quick = false, list = false;
  std::string casesArg = "table1,tris,genus,real,folder", folder, jsonOut;
  std::string meshDir = ".cache/cgal/data/meshes";
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "--runs" && hasValue) runs = std::atoi(argv[++i]);
    else if (a == "--timeout" && hasValue) timeoutSeconds = std::atoi(argv[++i]);
    else if (a == "--cases" && hasValue) casesArg = argv[++i];
    else if (a == "--folder" && hasValue) folder = argv[++i];
    else if (a == "--meshes" && hasValue) meshDir = argv[++i];
    else if (a == "--json" && hasValue) jsonOut = argv[++i];
    else if (a == "--quick") quick = true;
    else if (a == "--list") list = true;
    else if (a == "-h" || a == "--help") return usage(), 0;
    else {
      std::fprintf(stderr, "toricut bench: unknown or incomplete argument '%s'\n", a.c_str());
      return usage();
    }
  }
  if (runs < 1 || timeoutSeconds < 0) return usage();
  if (quick) {
    casesArg = "quick";
    runs = 1;
  }
  std::vector<BenchCase> all = builtinCases(meshDir);
  if (!folder.empty())
    for (BenchCase& c : folderCases(folder)) all.push_back(c);
  const std::vector<std::string> wanted = splitList(casesArg);
  std::vector<BenchCase> cases;
  for (const BenchCase& c : all)
    if (selected(c, wanted)) cases.push_back(c);
  if (cases.empty()) {
    std::fprintf(stderr, "toricut bench: no case matches '%s'\n", casesArg.c_str());
    return 2;
  }
  if (list) {
    nlohmann::json arr = nlohmann::json::array();
    for (const BenchCase& c : cases) arr.push_back(caseJson(c));
    std::printf("%s\n", arr.dump(1).c_str());
    return 0;
  }

  const bool tableToStdout = jsonOut != "-";
  if (tableToStdout) {
    std::printf(
        "| case | #tri | g | t_pre | t_cycles | t_decomp | t_verify | t_total | CPU | peak RSS | certified | paper "
        "|\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|\n");
    std::fflush(stdout);
  }
  nlohmann::json doc = {{"runs", runs}, {"timeoutSeconds", timeoutSeconds}, {"cases", nlohmann::json::array()}};
  bool allCertified = true;
  for (const BenchCase& c : cases) {
    const CaseResult r = runCase(c, runs, timeoutSeconds);
    nlohmann::json j = caseJson(c);
    j["status"] = r.status;
    j["message"] = r.message;
    j["peakRssKb"] = r.peakRssKb;
    j["wallMs"] = r.wallMs;
    nlohmann::json runList = nlohmann::json::array();
    bool certified = !r.runs.empty();
    for (const RunResult& run : r.runs) {
      runList.push_back({{"pre", run.t.pre},
                         {"cycles", run.t.cycles},
                         {"decomp", run.t.decomp},
                         {"verify", run.t.verify},
                         {"total", run.t.total},
                         {"cpu", run.cpuMs},
                         {"certified", run.certified}});
      certified = certified && run.certified;
    }
    j["runList"] = runList;
    j["certified"] = certified;
    const DecomposeTimings m = medianTimings(r.runs);
    std::vector<double> cpus;
    for (const RunResult& run : r.runs) cpus.push_back(run.cpuMs);
    const double cpu = median(cpus);
    j["median"] = {{"pre", m.pre},       {"cycles", m.cycles}, {"decomp", m.decomp},
                   {"verify", m.verify}, {"total", m.total},   {"cpu", cpu}};
    const int tris = r.triangles ? r.triangles : c.expectedTriangles;
    const int genus = r.runs.empty() ? c.expectedGenus : r.runs[0].genus;
    j["triangles"] = tris;
    j["genus"] = genus;
    j["refinements"] = r.runs.empty() ? 0 : r.runs[0].refinements;
    doc["cases"].push_back(j);
    if (r.status != "missing") allCertified = allCertified && certified && r.status == "ok";
    if (tableToStdout) {
      if (r.status == "ok")
        std::printf("| %s | %d | %d | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f MB | %s | %s |\n", c.name.c_str(),
                    tris, genus, m.pre, m.cycles, m.decomp, m.verify, m.total, cpu, r.peakRssKb / 1024.0,
                    certified ? "yes" : "NO", c.paper.c_str());
      else
        std::printf("| %s | %d | %d | %s | | | | | | %.0f MB | no | %s |\n", c.name.c_str(), tris, genus,
                    (r.status + (r.message.empty() ? "" : ": " + r.message)).c_str(), r.peakRssKb / 1024.0,
                    c.paper.c_str());
      std::fflush(stdout);
    }
  }
  if (!jsonOut.empty()) {
    const std::string text = doc.dump(1) + "\n";
    if (jsonOut == "-") std::fwrite(text.data(), 1, text.size(), stdout);
    else if (!writeFile(jsonOut, text).ok()) {
      std::fprintf(stderr, "toricut: cannot write %s\n", jsonOut.c_str());
      return 1;
    }
  }
  return allCertified ? 0 : 1;
}

}  // namespace toricut

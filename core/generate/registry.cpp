// The generic generator entry point used by the CLI and the WASM binding:
// kind names, parameter names and defaults, validation and size limits.
#include <cmath>
#include <new>
#include <string>

#include "generate/generate.h"

namespace toricut {
namespace {

// Far above every documented use (the genus-64 benchmark plate is ~370k triangles).
constexpr double kMaxTriangles = 8e6;

}  // namespace

double GenerateParams::get(const std::string& name, double fallback) const {
  double value = fallback;
  for (const auto& kv : values)  // the last occurrence wins
    if (kv.first == name) value = kv.second;
  return value;
}

std::vector<GeneratorInfo> generatorKinds() {
  const std::string common =
      "; all kinds: noise (0, sigma as a fraction of the mean edge), seed (1), subdivide (0 levels of 1->4)";
  return {
      {"torus", 1, "R (2), r (0.6), nu (48), nv (16); resolution sets nu and nv = resolution/3" + common},
      {"plate", 3,
       "holes (3), s (4 cells per unit), nz (2 wall layers), h (0.5 half thickness); resolution sets s" + common},
      {"grid", 4, "rows (2), cols (2), s (3), nz (1), h (0.5); genus rows*cols; resolution sets s" + common},
      {"chain", 3, "k (3 tori), resolution (32 segments around each torus)" + common},
      {"trefoil", 1, "samples (150), nv (12), tube (0.35); resolution sets samples and nv = resolution/12" + common},
      {"rings", 2, "resolution (40 segments around each ring)" + common},
      {"dumbbell", 2, "resolution (32 segments around each torus)" + common},
  };
}

Status generate(const std::string& kind, const GenerateParams& params, Mesh& out) {
  try {
    bool bad = false;
    std::string badName;
    // Integer parameter in [lo, hi]; anything else marks the request invalid.
    auto integer = [&](const std::string& name, double fallback, int lo, int hi) {
      const double v = params.get(name, fallback);
      if (!std::isfinite(v) || v != std::floor(v) || v < lo || v > hi) {
        if (!bad)
          badName = name + " = " + std::to_string(v) + " (expected an integer in [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "])";
        bad = true;
        return lo;
      }
      return static_cast<int>(v);
    };
    auto real = [&](const std::string& name, double fallback, double lo, double hi) {
      const double v = params.get(name, fallback);
      if (!std::isfinite(v) || v < lo || v > hi) {
        if (!bad)
          badName = name + " = " + std::to_string(v) + " (expected a number in [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "])";
        bad = true;
        return lo;
      }
      return v;
    };
    const double noise = real("noise", 0.0, 0.0, 1.0);
    const int seed = integer("seed", 1, 0, 2147483647);
    const int levels = integer("subdivide", 0, 0, 4);
    const double growth = std::pow(4.0, levels);
    double estimate = 0;
    Mesh mesh;
    if (kind == "torus") {
      const int res = integer("resolution", 48, 3, 4096);
      const double R = real("R", 2.0, 1e-9, 1e9);
      const double r = real("r", 0.6, 1e-9, 1e9);
      const int nu = integer("nu", res, 3, 8192);
      const int nv = integer("nv", std::max(3, res / 3), 3, 8192);
      if (!bad && r >= R) return fail(Code::InvalidArgument, "torus: r must be smaller than R (self-intersection)");
      estimate = 2.0 * nu * nv;
      if (!bad && estimate * growth <= kMaxTriangles) mesh = makeTorus(R, r, nu, nv);
    } else if (kind == "plate" || kind == "grid") {
      const bool plate = kind == "plate";
      const int rows = plate ? 1 : integer("rows", 2, 0, 256);
      const int cols = plate ? integer("holes", 3, 0, 4096) : integer("cols", 2, 0, 256);
      const int s = integer("s", integer("resolution", plate ? 4 : 3, 1, 256), 1, 256);
      const int nz = integer("nz", plate ? 2 : 1, 1, 256);
      const double h = real("h", 0.5, 1e-9, 1e9);
      const double cells = (2.0 * rows + 1) * (2.0 * cols + 1);
      estimate = cells * (4.0 * s * s + 8.0 * s * nz);
      if (!bad && estimate * growth <= kMaxTriangles)
        mesh = plate ? makeHolePlate(cols, s, nz, h) : makeGridPlate(rows, cols, s, nz, h);
    } else if (kind == "chain") {
      const int k = integer("k", 3, 1, 1024);
      const int res = integer("resolution", 32, 12, 4096);
      estimate = 1.2 * k * res * res;
      if (!bad && estimate * growth <= kMaxTriangles) mesh = makeTorusChain(k, res);
    } else if (kind == "trefoil") {
      const int res = integer("resolution", 150, 24, 100000);
      const int samples = integer("samples", res, 24, 100000);
      const int nv = integer("nv", std::max(3, res / 12), 3, 4096);
      const double tube = real("tube", 0.35, 1e-9, 0.5);
      estimate = 2.0 * samples * nv;
      if (!bad && estimate * growth <= kMaxTriangles) mesh = makeTrefoil(samples, nv, tube);
    } else if (kind == "rings" || kind == "dumbbell") {
      const int res = integer("resolution", kind == "rings" ? 40 : 32, 12, 4096);
      estimate = 2.5 * res * res;
      if (!bad && estimate * growth <= kMaxTriangles) mesh = kind == "rings" ? makeLinkedRings(res) : makeDumbbell(res);
    } else {
      std::string names;
      for (const GeneratorInfo& info : generatorKinds()) names += (names.empty() ? "" : ", ") + info.kind;
      return fail(Code::InvalidArgument, "unknown generator kind \"" + kind + "\" (known: " + names + ")");
    }
    if (bad) return fail(Code::InvalidArgument, kind + ": " + badName);
    if (estimate * growth > kMaxTriangles)
      return fail(Code::TooLarge, kind + ": about " + std::to_string(static_cast<long long>(estimate * growth)) +
                                      " triangles requested, limit " +
                                      std::to_string(static_cast<long long>(kMaxTriangles)));
    for (int i = 0; i < levels; ++i) mesh = subdivide(mesh);
    if (noise > 0) mesh = addNoise(mesh, noise, static_cast<uint32_t>(seed));
    out = std::move(mesh);
    return Status::success();
  } catch (const std::bad_alloc&) {
    return fail(Code::OutOfMemory, "out of memory generating \"" + kind + "\"");
  }
}

}  // namespace toricut

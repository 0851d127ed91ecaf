// Procedural meshes with known genus: closed, consistently oriented (outward,
// counter-clockwise seen from outside), edge- and vertex-manifold triangle
// meshes. Used by the tests, the page's gallery and the benchmark.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/status.h"
#include "mesh/subdivide.h"

namespace toricut {

// Torus with major radius R, minor radius r; nu segments around the axis, nv around the tube.
Mesh makeTorus(double R = 2.0, double r = 0.6, int nu = 48, int nv = 16);

// Thick plate of unit cells, nx*ny cells, with square holes (each hole is one
// removed unit cell; holes never touch each other or the rim). Each unit cell
// is subdivided s*s on top and bottom; walls have nz layers; thickness 2h.
// makeHolePlate(n): a 1-row plate with n holes (genus n).
Mesh makeHolePlate(int holes, int s = 4, int nz = 2, double h = 0.5);
// A plate with a rows x cols grid of holes (genus rows*cols; 8x8 = 64).
Mesh makeGridPlate(int rows, int cols, int s = 3, int nz = 1, double h = 0.5);

// k tori in a row, each joined to the next by a short tube (genus k).
Mesh makeTorusChain(int k, int resolution = 32);

// A tube of radius `tube` around the trefoil knot (genus 1, knotted tunnel).
Mesh makeTrefoil(int samples = 150, int nv = 12, double tube = 0.35);

// Two Hopf-linked rings joined by a bridge tube (genus 2, paper Fig. 12f).
Mesh makeLinkedRings(int resolution = 40);

// Two equal tori joined by a long straight tube along x, mirror-symmetric
// about the plane x = 0 (genus 2, paper Fig. 11).
Mesh makeDumbbell(int resolution = 32);

// Adds Gaussian noise of standard deviation `sigma * mean edge length` to every
// vertex (fixed seed: deterministic). Returns a copy.
Mesh addNoise(const Mesh& mesh, double sigma, uint32_t seed = 1);

// Uniform 1->4 subdivision, for resolution control: subdivide() of mesh/subdivide.h.

struct GeneratorInfo {
  std::string kind;  // "torus", "plate", "grid", "chain", "trefoil", "rings", "dumbbell"
  int genus;         // of the mesh produced with default parameters
  std::string help;  // one line: parameters
};
std::vector<GeneratorInfo> generatorKinds();

// Generic entry point used by the CLI and the WASM binding:
// kind + integer parameters by name ("holes", "rows", "cols", "k", "s", "nz",
// "resolution", ...); a missing parameter takes its default.
// `resolution` scales every generator; `noise` (double, fraction of mean edge) adds noise.
struct GenerateParams {
  std::vector<std::pair<std::string, double>> values;
  double get(const std::string& name, double fallback) const;
};
Status generate(const std::string& kind, const GenerateParams& params, Mesh& out);

}  // namespace toricut

// G2-G5 of docs/algorithm.md §8: thick plates of unit cells with square holes.
// The solid region is a set of unit cells in the xy plane; the top (z = +h) and
// bottom (z = -h) skins are s x s grids per cell, and every cell side that faces
// a hole or the outside gets a wall of s x nz quads. Vertices live on an
// integer lattice (I, J, K) and are shared through a dense lattice index, so
// the mesh is welded by construction and built in O(cells * s^2).
#include <algorithm>
#include <vector>

#include "generate/generate.h"
#include "generate/mesh_builder.h"

namespace toricut {
namespace {

using generate_detail::MeshBuilder;

struct CellPlate {
  int nx = 0, ny = 0;
  std::vector<char> solid;  // nx * ny
  bool isSolid(int cx, int cy) const {
    return cx >= 0 && cy >= 0 && cx < nx && cy < ny && solid[static_cast<size_t>(cy) * nx + cx];
  }
};

Mesh buildPlate(const CellPlate& plate, int s, int nz, double h) {
  s = std::max(s, 1);
  nz = std::max(nz, 1);
  const int ni = plate.nx * s + 1, nj = plate.ny * s + 1;
  std::vector<int32_t> index(static_cast<size_t>(ni) * nj * (nz + 1), -1);
  MeshBuilder b;
  // Centred on the origin so symmetric plates are symmetric about x = 0 and y = 0.
  const double x0 = 0.5 * plate.nx, y0 = 0.5 * plate.ny;
  auto vertex = [&](int I, int J, int K) {
    int32_t& slot = index[(static_cast<size_t>(K) * nj + J) * ni + I];
    if (slot < 0)
      slot = b.addVertex({static_cast<double>(I) / s - x0, static_cast<double>(J) / s - y0, -h + 2.0 * h * K / nz});
    return slot;
  };
  for (int cy = 0; cy < plate.ny; ++cy)
    for (int cx = 0; cx < plate.nx; ++cx) {
      if (!plate.isSolid(cx, cy)) continue;
      const int I0 = cx * s, J0 = cy * s;
      for (int a = 0; a < s; ++a)
        for (int c = 0; c < s; ++c) {
          const int I = I0 + a, J = J0 + c;
          // Top: ccw seen from +z. Bottom: the same quad reversed (ccw seen from -z).
          // Vertices are created on first use: name them in a fixed order (argument
          // evaluation order is unspecified, and g++ and clang differ).
          const int32_t t00 = vertex(I, J, nz), t10 = vertex(I + 1, J, nz), t11 = vertex(I + 1, J + 1, nz),
                        t01 = vertex(I, J + 1, nz);
          b.addQuad(t00, t10, t11, t01);
          const int32_t b00 = vertex(I, J, 0), b01 = vertex(I, J + 1, 0), b11 = vertex(I + 1, J + 1, 0),
                        b10 = vertex(I + 1, J, 0);
          b.addQuad(b00, b01, b11, b10);
        }
      // Walls: walk the cell side in direction d with d x z = outward normal, so
      // quad (P_a,K), (P_a+1,K), (P_a+1,K+1), (P_a,K+1) is ccw seen from outside.
      struct Side {
        int dcx, dcy, startI, startJ, stepI, stepJ;
      };
      const Side sides[4] = {
          {+1, 0, I0 + s, J0, 0, +1},      // +x side, walk +y
          {-1, 0, I0, J0 + s, 0, -1},      // -x side, walk -y
          {0, +1, I0 + s, J0 + s, -1, 0},  // +y side, walk -x
          {0, -1, I0, J0, +1, 0},          // -y side, walk +x
      };
      for (const Side& sd : sides) {
        if (plate.isSolid(cx + sd.dcx, cy + sd.dcy)) continue;
        for (int a = 0; a < s; ++a) {
          const int Ia = sd.startI + a * sd.stepI, Ja = sd.startJ + a * sd.stepJ;
          const int Ib = Ia + sd.stepI, Jb = Ja + sd.stepJ;
          for (int K = 0; K < nz; ++K) {
            const int32_t w0 = vertex(Ia, Ja, K), w1 = vertex(Ib, Jb, K), w2 = vertex(Ib, Jb, K + 1),
                          w3 = vertex(Ia, Ja, K + 1);
            b.addQuad(w0, w1, w2, w3);
          }
        }
      }
    }
  return b.finish();
}

// rows x cols holes; each hole is one cell, separated from the next hole and
// from the rim by one solid cell, so holes never touch (not even diagonally).
CellPlate holeGrid(int rows, int cols) {
  CellPlate p;
  p.nx = 2 * cols + 1;
  p.ny = 2 * rows + 1;
  p.solid.assign(static_cast<size_t>(p.nx) * p.ny, 1);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) p.solid[static_cast<size_t>(2 * r + 1) * p.nx + (2 * c + 1)] = 0;
  return p;
}

}  // namespace

Mesh makeHolePlate(int holes, int s, int nz, double h) { return buildPlate(holeGrid(1, std::max(holes, 0)), s, nz, h); }

Mesh makeGridPlate(int rows, int cols, int s, int nz, double h) {
  return buildPlate(holeGrid(std::max(rows, 0), std::max(cols, 0)), s, nz, h);
}

}  // namespace toricut

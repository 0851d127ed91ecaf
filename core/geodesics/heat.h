// Geodesic distance by the heat method (Crane, Weischedel, Wardetzky 2013),
// used for the distance-to-tunnels term of eq. (1) (paper §5.4). Factor once,
// solve for any number of source sets.
#pragma once

#include <memory>
#include <vector>

#include "mesh/halfedges.h"
#include "mesh/mesh.h"
#include "mesh/status.h"

namespace toricut {

class HeatGeodesics {
 public:
  HeatGeodesics();
  ~HeatGeodesics();
  HeatGeodesics(HeatGeodesics&&) noexcept;
  HeatGeodesics& operator=(HeatGeodesics&&) noexcept;

  // Builds the cotan Laplacian (clamped, intrinsic-mollified), lumped mass and
  // factorises (A - tL) and the Poisson operator once. t = timeScale * h^2.
  // The mesh must be closed or with boundary; unused vertices are allowed.
  Status build(const Mesh& mesh, const Halfedges& he, double timeScale = 1.0);

  // Distance from the vertex set `sources` to every vertex: finite, >= 0, 0 at
  // the sources. Vertices in other connected components get the maximum value
  // found in the sources' components.
  std::vector<double> distance(const std::vector<int32_t>& sources) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace toricut

// Analytic test shapes shared by the geometry tests (exact vertex layouts,
// so tests can name loops and compare with closed-form curvature/distances).
#pragma once

#include "mesh/mesh.h"

namespace toricut::testing {

// Torus with vertex (i, j) = i * nv + j at longitude angle 2 pi i / nu (around
// the z axis) and tube angle 2 pi j / nv; outward, counter-clockwise.
Mesh torus(double R, double r, int nu, int nv);
// Icosphere of radius r after `levels` 1->4 subdivisions.
Mesh icosphere(double r, int levels);

}  // namespace toricut::testing

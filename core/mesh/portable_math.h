// Inverse trigonometry from +, *, / and sqrt only. Those are correctly rounded
// in IEEE 754 on every platform, while libm's atan2/acos differ in the last
// bit between glibc (native) and musl (WebAssembly). Angles steer shortest
// paths and spanning trees, where one ulp can flip a tie; with these the native
// and WASM builds take the same decisions and return identical results.
#pragma once

#include <cmath>

namespace toricut {

// atan(z) for any z: two half-angle reductions (atan z = 2 atan(z / (1 + sqrt(1 + z^2))))
// bring |z| <= 1 to |z| <= tan(pi/16) ~ 0.2, then the odd Taylor series to z^21
// (error < 1e-16 there).
inline double portableAtan(double z) {
  const bool invert = std::fabs(z) > 1;
  double x = invert ? 1 / z : z;
  x = x / (1 + std::sqrt(1 + x * x));
  x = x / (1 + std::sqrt(1 + x * x));
  const double x2 = x * x;
  double sum = 0;
  for (int k = 21; k >= 1; k -= 2) sum = sum * x2 + ((k / 2) % 2 ? -1.0 : 1.0) / k;
  const double a = 4 * x * sum;
  constexpr double kHalfPi = 1.57079632679489661923;
  return invert ? (z > 0 ? kHalfPi - a : -kHalfPi - a) : a;
}

// atan2(y, x) in (-pi, pi].
inline double portableAtan2(double y, double x) {
  constexpr double kPi = 3.14159265358979323846;
  if (x > 0) return portableAtan(y / x);
  if (x < 0) return y >= 0 ? portableAtan(y / x) + kPi : portableAtan(y / x) - kPi;
  return y > 0 ? kPi / 2 : y < 0 ? -kPi / 2 : 0.0;
}

// acos(c) for c in [-1, 1] (clamped).
inline double portableAcos(double c) {
  c = c < -1 ? -1 : c > 1 ? 1 : c;
  return portableAtan2(std::sqrt(1 - c * c), c);
}

}  // namespace toricut

// The one mesh struct of the project: flat arrays that map 1:1 to a three.js
// BufferGeometry (position attribute and index).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace toricut {

using Vec3 = std::array<double, 3>;

struct Mesh {
  std::vector<double> positions;   // x,y,z per vertex (stride 3)
  std::vector<int32_t> triangles;  // a,b,c per triangle (stride 3), counter-clockwise seen from outside

  size_t numVertices() const { return positions.size() / 3; }
  size_t numTriangles() const { return triangles.size() / 3; }
  Vec3 position(size_t v) const { return {positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]}; }
  int32_t corner(size_t t, int i) const { return triangles[3 * t + i]; }
};

// Small vector helpers shared by the geometric stages.
inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
Vec3 normalized(const Vec3& a);  // returns {0,0,0} for a zero vector

// The sine of triangle (a, b, c)'s least angle, 2 area / (the two longest
// sides' product), 0 when degenerate: a fatness with no transcendental
// function, so it is the same natively and in WebAssembly.
double leastAngleSine(const Vec3& a, const Vec3& b, const Vec3& c);

// A key for the undirected edge between vertices a and b (either order).
inline uint64_t edgeKey(int32_t a, int32_t b) {
  const uint32_t lo = static_cast<uint32_t>(a < b ? a : b), hi = static_cast<uint32_t>(a < b ? b : a);
  return (uint64_t{lo} << 32) | hi;
}

}  // namespace toricut

// The per-format parsers behind readMesh (internal to core/io). Each fills a
// triangle soup: `soup.positions` = the file's vertex list in file order,
// `soup.triangles` = faces in file order, fan-triangulated. Each validates
// indices and coordinates itself (it knows the line / offset to name) and checks
// element counts against the remaining bytes and options.maxTriangles before
// allocating. Welding happens afterwards in readMesh.
// `attributes` (may be null: then nothing is collected) receives the file's
// normals and UVs, per soup vertex or per soup triangle corner (SoupAttributes);
// readMesh turns them into MeshAttributes (per corner of the triangles).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "io/read.h"

namespace toricut::io {

// A parser fills at most one of each pair: `vertex*` (3 / 2 floats per soup
// vertex) where the file's attributes belong to its vertices, `corner*` (3 / 2
// per soup triangle corner, in soup.triangles order) where they belong to face
// corners. A list is left empty unless every vertex (corner) has a value.
struct SoupAttributes {
  std::vector<float> vertexNormals, vertexUvs;
  std::vector<float> cornerNormals, cornerUvs;
};

// The scalar of type T in the sizeof(T) bytes at p, read as little-endian (any
// alignment). STL, GLB and binary_little_endian PLY are little-endian, and so is
// every host we build for (x86, ARM, WebAssembly); big-endian PLY is swapped first.
template <class T>
T loadLe(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// `v` as a float when it is finite and within float's range (a cast of a
// larger double would be undefined behaviour); false otherwise.
inline bool toFiniteFloat(double v, float& out) {
  if (!(v >= -3.4028234663852886e38 && v <= 3.4028234663852886e38)) return false;
  out = float(v);
  return true;
}

Status parseObj(const uint8_t* data, size_t size, const ReadOptions& options, Mesh& soup, ReadInfo& info,
                SoupAttributes* attributes);
Status parseOff(const uint8_t* data, size_t size, const ReadOptions& options, Mesh& soup, ReadInfo& info,
                SoupAttributes* attributes);
Status parsePly(const uint8_t* data, size_t size, const ReadOptions& options, Mesh& soup, ReadInfo& info,
                SoupAttributes* attributes);
Status parseStl(const uint8_t* data, size_t size, bool binary, const ReadOptions& options, Mesh& soup, ReadInfo& info,
                SoupAttributes* attributes);
// binary = .glb container; baseDir is where side-car files are looked up (only
// when options.allowExternalFiles).
Status parseGltf(const uint8_t* data, size_t size, bool binary, const std::string& baseDir, const ReadOptions& options,
                 Mesh& soup, ReadInfo& info, SoupAttributes* attributes);

// True if `data` is an ascii STL ("solid" then facet / endsolid keywords) rather
// than a binary STL whose 80-byte header happens to start with "solid".
bool looksLikeAsciiStl(const uint8_t* data, size_t size);
// True if the first statements are OBJ statements and at least one is `v` or `f`.
bool looksLikeObj(const uint8_t* data, size_t size);
// True if the first keyword (after comments) is an OFF header (OFF, COFF, NOFF, 4OFF, STCNOFF, ...).
bool looksLikeOff(const uint8_t* data, size_t size);

// Appends a fan triangulation of polygon `poly[0..n)` to `tris`.
void appendFan(const int32_t* poly, size_t n, std::vector<int32_t>& tris);

std::string describeNumber(double v);  // "nan", "inf", "-inf" or the value

}  // namespace toricut::io

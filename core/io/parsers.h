// The per-format parsers behind readMesh (internal to core/io). Each fills a
// triangle soup: `soup.positions` = the file's vertex list in file order,
// `soup.triangles` = faces in file order, fan-triangulated. Each validates
// indices and coordinates itself (it knows the line / offset to name) and checks
// element counts against the remaining bytes and options.maxTriangles before
// allocating. Welding happens afterwards in readMesh.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "io/read.h"

namespace toricut::io {

Status parseObj(const uint8_t* data, size_t size, const ReadOptions& options, Mesh& soup, ReadInfo& info);
Status parseOff(const uint8_t* data, size_t size, const ReadOptions& options, Mesh& soup, ReadInfo& info);
Status parsePly(const uint8_t* data, size_t size, const ReadOptions& options, Mesh& soup, ReadInfo& info);
Status parseStl(const uint8_t* data, size_t size, bool binary, const ReadOptions& options, Mesh& soup,
                ReadInfo& info);
// binary = .glb container; baseDir is where side-car files are looked up (only
// when options.allowExternalFiles).
Status parseGltf(const uint8_t* data, size_t size, bool binary, const std::string& baseDir,
                 const ReadOptions& options, Mesh& soup, ReadInfo& info);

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

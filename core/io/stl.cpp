// STL reader, binary and ascii. Binary: an 80-byte header, a little-endian
// uint32 triangle count, then 50 bytes per triangle (normal, 3 vertices as
// float32, a uint16 attribute). Ascii: solid / facet normal / outer loop /
// vertex x y z / endloop / endfacet / endsolid (several solids allowed; a loop
// with more than 3 vertices is fan-triangulated). STL stores each triangle's
// corners separately, so the soup has 3 vertices per triangle and readMesh's
// weld restores the connectivity. The winding defines the orientation; the
// facet normals are only returned as attributes (each facet's normal on its
// corners) when the caller asks and every facet has a finite, non-zero one
// (many exporters write 0 0 0). Reference: 3D Systems, "StereoLithography Interface
// Specification" (1989).
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "io/parsers.h"
#include "io/text_scan.h"

namespace toricut::io {
namespace {

constexpr size_t kHeaderBytes = 84;
constexpr size_t kTriangleBytes = 50;

// The facet normals as per-vertex attributes of the soup (each facet's corners
// are its own soup vertices), or nothing when one is zero or not finite.
void keepFacetNormals(std::vector<float>& perVertex, SoupAttributes* attributes) {
  if (!attributes) return;
  for (size_t i = 0; i < perVertex.size(); i += 3) {
    const float x = perVertex[i], y = perVertex[i + 1], z = perVertex[i + 2];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || (x == 0 && y == 0 && z == 0)) return;
  }
  attributes->vertexNormals = std::move(perVertex);
}

Status parseBinaryStl(const uint8_t* data, size_t size, const ReadOptions& options, Mesh& soup, ReadInfo& info,
                      SoupAttributes* attributes) {
  if (size < kHeaderBytes)
    return fail(Code::Truncated,
                "binary STL needs an 84-byte header but the file has " + std::to_string(size) + " bytes");
  const uint32_t count = loadLe<uint32_t>(data + 80);
  if (count > options.maxTriangles)
    return fail(Code::TooLarge, "binary STL header claims " + std::to_string(count) + " triangles, over maxTriangles " +
                                    std::to_string(options.maxTriangles));
  const uint64_t expected = kHeaderBytes + uint64_t(count) * kTriangleBytes;
  if (expected > size) {
    const uint64_t complete = (size - kHeaderBytes) / kTriangleBytes;
    return fail(Code::Truncated, "binary STL header claims " + std::to_string(count) + " triangles (" +
                                     std::to_string(expected) + " bytes) but the file ends at byte " +
                                     std::to_string(size) + ", inside triangle " + std::to_string(complete));
  }
  if (expected < size)
    info.warnings.push_back("binary STL has " + std::to_string(size - expected) +
                            " bytes after its last triangle (ignored)");
  soup.positions.resize(size_t(count) * 9);
  soup.triangles.resize(size_t(count) * 3);
  std::vector<float> normals(attributes ? size_t(count) * 9 : 0);
  for (size_t t = 0; t < count; ++t) {
    if (attributes)
      for (int k = 0; k < 9; ++k)
        normals[t * 9 + size_t(k)] = loadLe<float>(data + kHeaderBytes + t * kTriangleBytes + 4 * (k % 3));
    const uint8_t* record = data + kHeaderBytes + t * kTriangleBytes + 12;  // after the normal
    for (int k = 0; k < 9; ++k) {
      const double c = loadLe<float>(record + 4 * k);
      if (!std::isfinite(c))
        return fail(Code::NonFinite, "triangle " + std::to_string(t) + " vertex " + std::to_string(k / 3) +
                                         " has a non-finite coordinate (" + describeNumber(c) + ") at byte " +
                                         std::to_string(kHeaderBytes + t * kTriangleBytes + 12 + 4 * size_t(k)));
      soup.positions[t * 9 + size_t(k)] = c;
    }
    for (int k = 0; k < 3; ++k) soup.triangles[t * 3 + size_t(k)] = int32_t(t * 3 + size_t(k));
  }
  info.fileVertices = int64_t(count) * 3;
  info.fileFaces = count;
  keepFacetNormals(normals, attributes);
  return Status::success();
}

Status parseAsciiStl(const uint8_t* data, size_t size, const ReadOptions& options, Mesh& soup, ReadInfo& info,
                     SoupAttributes* attributes) {
  LineScanner lines(reinterpret_cast<const char*>(data), size);
  std::string_view line, token;
  std::vector<int32_t> loop;
  bool inLoop = false;
  int64_t facets = 0;
  // The current facet's normal (`facet normal nx ny nz`; a facet without one, or
  // with one that does not parse, gets 0 0 0, which drops the normals).
  float facetNormal[3] = {0, 0, 0};
  std::vector<float> normals;
  auto at = [&] { return " (line " + std::to_string(lines.lineNumber()) + ")"; };
  while (lines.next(line)) {
    TokenScanner tokens(line);
    if (!tokens.next(token)) continue;
    if (token == "vertex") {
      if (!inLoop) return fail(Code::ParseError, "ascii STL vertex outside an outer loop" + at());
      double c[3];
      for (double& x : c) {
        if (!tokens.next(token) || !parseDouble(token, x))
          return fail(Code::ParseError, "ascii STL vertex needs three numbers" + at());
        if (!std::isfinite(x))
          return fail(Code::NonFinite, "vertex " + std::to_string(soup.numVertices()) +
                                           " has a non-finite coordinate (" + describeNumber(x) + ")" + at());
      }
      if (soup.positions.size() / 3 >= size_t(std::numeric_limits<int32_t>::max()))
        return fail(Code::TooLarge, "ascii STL has more than 2^31-1 vertices");
      loop.push_back(int32_t(soup.positions.size() / 3));
      soup.positions.insert(soup.positions.end(), c, c + 3);
      if (attributes) normals.insert(normals.end(), facetNormal, facetNormal + 3);
    } else if (token == "outer") {
      inLoop = true;
      loop.clear();
    } else if (token == "endloop") {
      if (loop.size() < 3)
        return fail(Code::BadFace, "facet " + std::to_string(facets) + " has " + std::to_string(loop.size()) +
                                       " vertices (needs at least 3)" + at());
      if (soup.triangles.size() / 3 + loop.size() - 2 > options.maxTriangles)
        return fail(Code::TooLarge,
                    "ascii STL has more than maxTriangles = " + std::to_string(options.maxTriangles) + " triangles");
      appendFan(loop.data(), loop.size(), soup.triangles);
      inLoop = false;
      ++facets;
    } else if (token == "facet") {
      facetNormal[0] = facetNormal[1] = facetNormal[2] = 0;
      std::string_view word;
      double n[3];
      float f[3];
      if (attributes && tokens.next(word) && word == "normal" && tokens.next(token) && parseDouble(token, n[0]) &&
          tokens.next(token) && parseDouble(token, n[1]) && tokens.next(token) && parseDouble(token, n[2]) &&
          toFiniteFloat(n[0], f[0]) && toFiniteFloat(n[1], f[1]) && toFiniteFloat(n[2], f[2]))
        for (int k = 0; k < 3; ++k) facetNormal[k] = f[k];
    } else if (token == "solid" || token == "endfacet" || token == "endsolid") {
      continue;
    } else {
      return fail(Code::ParseError, "unexpected '" + std::string(token) + "' in ascii STL" + at());
    }
  }
  if (inLoop) return fail(Code::Truncated, "ascii STL ends inside a facet" + at());
  info.fileVertices = int64_t(soup.numVertices());
  info.fileFaces = facets;
  keepFacetNormals(normals, attributes);
  return Status::success();
}

}  // namespace

bool looksLikeAsciiStl(const uint8_t* data, size_t size) {
  size_t start = 0;
  while (start < size && start < 256 && isSpace(char(data[start]))) ++start;
  data += start;
  size -= start;
  if (size < 5 || std::memcmp(data, "solid", 5) != 0) return false;
  // Many binary STL exporters also begin the 80-byte header with "solid": ascii
  // only if the start is text and names a facet or the end of the solid.
  if (!looksLikeText(data, size, 1024)) return false;
  const std::string_view head(reinterpret_cast<const char*>(data), size < 1024 ? size : 1024);
  return head.find("facet") != std::string_view::npos || head.find("endsolid") != std::string_view::npos;
}

Status parseStl(const uint8_t* data, size_t size, bool binary, const ReadOptions& options, Mesh& soup, ReadInfo& info,
                SoupAttributes* attributes) {
  return binary ? parseBinaryStl(data, size, options, soup, info, attributes)
                : parseAsciiStl(data, size, options, soup, info, attributes);
}

}  // namespace toricut::io

// Geomview OFF reader (the format of CGAL's data/meshes): header keyword
// [ST][C][N][4][n]OFF, "#" comments, counts "V F [E]", vertex lines whose first
// 3 (4 for homogeneous 4OFF) numbers are the position (normals, colours and
// texture coordinates after them are ignored), polygon faces "n i0 .. in-1
// [colour]" fan-triangulated. Reference: Geomview manual, "OFF files".
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "io/parsers.h"
#include "io/text_scan.h"

namespace toricut::io {
namespace {

struct OffHeader {
  bool homogeneous = false;       // 4OFF: x y z w
  bool dimensionFollows = false;  // nOFF: the dimension is the next number
  bool binary = false;
};

// Parses the keyword: optional prefixes from "STCN4n" then "OFF".
bool parseOffKeyword(std::string_view keyword, OffHeader& header) {
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF") return false;
  for (char c : keyword.substr(0, keyword.size() - 3)) {
    if (c == '4') header.homogeneous = true;
    else if (c == 'n') header.dimensionFollows = true;
    else if (c != 'S' && c != 'T' && c != 'C' && c != 'N') return false;
  }
  return true;
}

std::string atLine(int64_t line) { return " (line " + std::to_string(line) + ")"; }

// Next line with content after removing comments; false at the end of the buffer.
bool nextContentLine(LineScanner& lines, std::string_view& content) {
  std::string_view line;
  while (lines.next(line)) {
    content = trim(stripComment(line));
    if (!content.empty()) return true;
  }
  return false;
}

}  // namespace

bool looksLikeOff(const uint8_t* data, size_t size) {
  // No text check: "OFF BINARY" files are binary after the keyword, and the
  // keyword test alone cannot match binary data such as a PNG.
  LineScanner lines(reinterpret_cast<const char*>(data), size < 4096 ? size : 4096);
  std::string_view content, keyword;
  if (!nextContentLine(lines, content)) return false;
  TokenScanner tokens(content);
  OffHeader header;
  return tokens.next(keyword) && parseOffKeyword(keyword, header);
}

// OFF's optional per-vertex normals (NOFF) and texture coordinates (STOFF) are
// not read: `attributes` stays empty.
Status parseOff(const uint8_t* data, size_t size, const ReadOptions& options, Mesh& soup, ReadInfo& info,
                SoupAttributes* /*attributes*/) {
  LineScanner lines(reinterpret_cast<const char*>(data), size);
  std::string_view content, token;
  OffHeader header;
  if (!nextContentLine(lines, content)) return fail(Code::EmptyInput, "OFF file has no content");
  TokenScanner headerTokens(content);
  if (!headerTokens.next(token) || !parseOffKeyword(token, header))
    return fail(Code::BadHeader, "OFF file does not start with an OFF keyword" + atLine(lines.lineNumber()));

  // The counts may follow the keyword on the same line or come on later lines.
  std::vector<int64_t> numbers;
  TokenScanner rest(headerTokens.rest());
  const size_t needed = header.dimensionFollows ? 3 : 2;
  for (;;) {
    while (rest.next(token)) {
      if (token == "BINARY") {
        return fail(Code::BadHeader, "binary OFF is not supported (convert to ascii OFF, PLY or OBJ)");
      }
      int64_t value;
      if (!parseInt64(token, value) || value < 0)
        return fail(Code::BadHeader, "OFF counts must be non-negative integers, got '" + std::string(token) + "'" +
                                         atLine(lines.lineNumber()));
      numbers.push_back(value);
    }
    if (numbers.size() >= needed) break;
    if (!nextContentLine(lines, content))
      return fail(Code::BadHeader, "OFF file ends before the vertex and face counts");
    rest = TokenScanner(content);
  }
  size_t k = 0;
  if (header.dimensionFollows) {
    if (numbers[k] != 3)
      return fail(Code::BadHeader, "nOFF dimension " + std::to_string(numbers[k]) + " (only 3 is supported)");
    ++k;
  }
  const int64_t numVertices = numbers[k], numFaces = numbers[k + 1];
  const int64_t headerLine = lines.lineNumber();
  if (numVertices > std::numeric_limits<int32_t>::max())
    return fail(Code::TooLarge, "OFF header claims " + std::to_string(numVertices) + " vertices (limit 2^31-1)");
  if (uint64_t(numFaces) > options.maxTriangles)
    return fail(Code::TooLarge, "OFF header claims " + std::to_string(numFaces) + " faces, over maxTriangles " +
                                    std::to_string(options.maxTriangles));
  // Every vertex line holds at least 3 numbers ("0 0 0\n") and every face 4: a
  // count the remaining bytes cannot hold is a bad header, refused before allocating.
  const uint64_t minimumBytes = uint64_t(numVertices) * 5 + uint64_t(numFaces) * 7;
  if (minimumBytes > lines.remaining() + 1)
    return fail(Code::BadHeader, "OFF header claims " + std::to_string(numVertices) + " vertices and " +
                                     std::to_string(numFaces) + " faces but only " + std::to_string(lines.remaining()) +
                                     " bytes follow" + atLine(headerLine));

  soup.positions.resize(size_t(numVertices) * 3);
  const int dims = header.homogeneous ? 4 : 3;
  for (int64_t v = 0; v < numVertices; ++v) {
    if (!nextContentLine(lines, content))
      return fail(Code::Truncated,
                  "OFF file ends after " + std::to_string(v) + " of " + std::to_string(numVertices) + " vertices");
    TokenScanner tokens(content);
    double c[4] = {0, 0, 0, 1};
    for (int i = 0; i < dims; ++i) {
      if (!tokens.next(token) || !parseDouble(token, c[i]))
        return fail(Code::ParseError, "vertex " + std::to_string(v) + " needs " + std::to_string(dims) +
                                          " numeric coordinates" + atLine(lines.lineNumber()));
    }
    if (header.homogeneous) {
      for (int i = 0; i < 3; ++i) c[i] /= c[3];
    }
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(c[i]))
        return fail(Code::NonFinite, "vertex " + std::to_string(v) + " has a non-finite coordinate (" +
                                         describeNumber(c[i]) + ")" + atLine(lines.lineNumber()));
      soup.positions[size_t(v) * 3 + i] = c[i];
    }
  }

  soup.triangles.reserve(size_t(numFaces) * 3);
  std::vector<int32_t> polygon;
  for (int64_t f = 0; f < numFaces; ++f) {
    if (!nextContentLine(lines, content))
      return fail(Code::Truncated,
                  "OFF file ends after " + std::to_string(f) + " of " + std::to_string(numFaces) + " faces");
    TokenScanner tokens(content);
    int64_t count = 0;
    if (!tokens.next(token) || !parseInt64(token, count))
      return fail(Code::ParseError,
                  "face " + std::to_string(f) + " does not start with a vertex count" + atLine(lines.lineNumber()));
    if (count < 3)
      return fail(Code::BadFace, "face " + std::to_string(f) + " has " + std::to_string(count) +
                                     " vertices (needs at least 3)" + atLine(lines.lineNumber()));
    if (uint64_t(count) > content.size())
      return fail(Code::ParseError, "face " + std::to_string(f) + " claims " + std::to_string(count) +
                                        " vertices, more than the line holds" + atLine(lines.lineNumber()));
    polygon.clear();
    for (int64_t i = 0; i < count; ++i) {
      int64_t index;
      if (!tokens.next(token) || !parseInt64(token, index))
        return fail(Code::ParseError, "face " + std::to_string(f) + " needs " + std::to_string(count) +
                                          " integer indices" + atLine(lines.lineNumber()));
      if (index < 0 || index >= numVertices)
        return fail(Code::IndexOutOfRange, "face " + std::to_string(f) + " refers to vertex " + std::to_string(index) +
                                               " but there are " + std::to_string(numVertices) + " vertices" +
                                               atLine(lines.lineNumber()));
      polygon.push_back(int32_t(index));
    }
    if (soup.triangles.size() / 3 + polygon.size() - 2 > options.maxTriangles)
      return fail(Code::TooLarge, "OFF has more than maxTriangles = " + std::to_string(options.maxTriangles) +
                                      " triangles" + atLine(lines.lineNumber()));
    appendFan(polygon.data(), polygon.size(), soup.triangles);
  }
  info.fileVertices = numVertices;
  info.fileFaces = numFaces;
  return Status::success();
}

}  // namespace toricut::io

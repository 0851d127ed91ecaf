// Wavefront OBJ reader: `v x y z [w|r g b]` and `f` statements with v, v/vt,
// v//vn, v/vt/vn corners, 1-based or negative (relative) indices, polygons
// fan-triangulated; every other statement (vt, vn, g, o, s, usemtl, l, p, ...)
// is ignored. Reference: the Wavefront "Object Files (.obj)" appendix B1.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "io/parsers.h"
#include "io/text_scan.h"

namespace toricut::io {
namespace {

const char* kObjStatements[] = {"v",      "vt",    "vn",     "vp",   "f",      "l",     "p",        "g",
                                "o",      "s",     "mg",     "usemtl", "mtllib", "cstype", "deg",   "bmat",
                                "step",   "curv",  "curv2",  "surf", "parm",   "trim",  "hole",     "scrv",
                                "sp",     "end",   "con",    "bevel", "c_interp", "d_interp", "lod",  "usemap",
                                "maplib", "shadow_obj", "trace_obj", "call", "csh", "fo"};

bool isObjStatement(std::string_view keyword) {
  for (const char* s : kObjStatements)
    if (keyword == s) return true;
  return false;
}

std::string lineRef(int64_t line) { return "line " + std::to_string(line); }

}  // namespace

bool looksLikeObj(const uint8_t* data, size_t size) {
  if (!looksLikeText(data, size)) return false;
  LineScanner lines(reinterpret_cast<const char*>(data), size);
  std::string_view line, keyword;
  int statements = 0;
  bool geometry = false;
  // Judge by the first statements only: a long OBJ file is OBJ from its start.
  while (statements < 64 && lines.next(line)) {
    TokenScanner tokens(stripComment(line));
    if (!tokens.next(keyword)) continue;
    if (!isObjStatement(keyword)) return false;
    if (keyword == "v" || keyword == "f") geometry = true;
    ++statements;
  }
  if (geometry) return true;
  // Headers of comments and groups can be long; look for a vertex anywhere.
  while (lines.next(line)) {
    TokenScanner tokens(stripComment(line));
    if (!tokens.next(keyword)) continue;
    if (keyword == "v" || keyword == "f") return true;
  }
  return false;
}

Status parseObj(const uint8_t* data, size_t size, const ReadOptions& options, Mesh& soup, ReadInfo& info) {
  const char* text = reinterpret_cast<const char*>(data);
  std::string_view line, token;

  // Pass 1 counts vertices so that positive indices can be checked even when a
  // face refers to a vertex defined later in the file (legal and seen in practice).
  int64_t totalVertices = 0;
  {
    LineScanner lines(text, size);
    while (lines.next(line)) {
      TokenScanner tokens(line);
      if (tokens.next(token) && token == "v") ++totalVertices;
    }
  }
  if (totalVertices > std::numeric_limits<int32_t>::max())
    return fail(Code::TooLarge, "OBJ has " + std::to_string(totalVertices) + " vertices (limit 2^31-1)");
  soup.positions.reserve(size_t(totalVertices) * 3);

  LineScanner lines(text, size);
  std::vector<int32_t> polygon;
  int64_t vertices = 0, faces = 0;
  while (lines.next(line)) {
    TokenScanner tokens(stripComment(line));
    if (!tokens.next(token)) continue;
    if (token == "v") {
      double xyz[3];
      for (double& c : xyz) {
        if (!tokens.next(token) || !parseDouble(token, c))
          return fail(Code::ParseError, lineRef(lines.lineNumber()) + ": vertex " + std::to_string(vertices) +
                                            " needs three numeric coordinates");
        if (!std::isfinite(c))
          return fail(Code::NonFinite, lineRef(lines.lineNumber()) + ": vertex " + std::to_string(vertices) +
                                           " has a non-finite coordinate (" + describeNumber(c) + ")");
      }
      soup.positions.insert(soup.positions.end(), xyz, xyz + 3);
      ++vertices;
    } else if (token == "f") {
      polygon.clear();
      while (tokens.next(token)) {
        const std::string_view vertexPart = token.substr(0, token.find('/'));
        int64_t index = 0;
        if (!parseInt64(vertexPart, index))
          return fail(Code::ParseError,
                      lineRef(lines.lineNumber()) + ": face corner '" + std::string(token) + "' is not an index");
        int64_t resolved;
        if (index == 0) {
          return fail(Code::IndexOutOfRange,
                      lineRef(lines.lineNumber()) + ": face index 0 (OBJ indices start at 1)");
        } else if (index > 0) {
          resolved = index - 1;
          if (resolved >= totalVertices)
            return fail(Code::IndexOutOfRange, lineRef(lines.lineNumber()) + ": face index " +
                                                   std::to_string(index) + " but the file has only " +
                                                   std::to_string(totalVertices) + " vertices");
        } else {
          resolved = vertices + index;  // -1 = the latest vertex so far
          if (resolved < 0)
            return fail(Code::IndexOutOfRange, lineRef(lines.lineNumber()) + ": relative face index " +
                                                   std::to_string(index) + " but only " +
                                                   std::to_string(vertices) + " vertices precede it");
        }
        polygon.push_back(int32_t(resolved));
      }
      if (polygon.size() < 3)
        return fail(Code::BadFace, lineRef(lines.lineNumber()) + ": face " + std::to_string(faces) + " has " +
                                       std::to_string(polygon.size()) + " vertices (needs at least 3)");
      if (soup.triangles.size() / 3 + (polygon.size() - 2) > options.maxTriangles)
        return fail(Code::TooLarge, "OBJ has more than " + std::to_string(options.maxTriangles) +
                                        " triangles (maxTriangles), at " + lineRef(lines.lineNumber()));
      appendFan(polygon.data(), polygon.size(), soup.triangles);
      ++faces;
    }
  }
  info.fileVertices = vertices;
  info.fileFaces = faces;
  return Status::success();
}

}  // namespace toricut::io

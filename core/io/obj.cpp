// Wavefront OBJ reader: `v x y z [w|r g b]` and `f` statements with v, v/vt,
// v//vn, v/vt/vn corners, 1-based or negative (relative) indices, polygons
// fan-triangulated; `vt u [v [w]]` and `vn x y z` are read when the caller asks
// for the attributes (the corners' vt / vn indices then give per-corner UVs and
// normals; a missing or out-of-range vt / vn index leaves that attribute out
// for the whole file, it never fails the read); every other statement (vp, g, o,
// s, usemtl, l, p, ...) is ignored. Reference: the Wavefront "Object Files
// (.obj)" appendix B1.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "io/parsers.h"
#include "io/text_scan.h"

namespace toricut::io {
namespace {

const char* kObjStatements[] = {"v",      "vt",         "vn",        "vp",     "f",        "l",        "p",    "g",
                                "o",      "s",          "mg",        "usemtl", "mtllib",   "cstype",   "deg",  "bmat",
                                "step",   "curv",       "curv2",     "surf",   "parm",     "trim",     "hole", "scrv",
                                "sp",     "end",        "con",       "bevel",  "c_interp", "d_interp", "lod",  "usemap",
                                "maplib", "shadow_obj", "trace_obj", "call",   "csh",      "fo"};

bool isObjStatement(std::string_view keyword) {
  for (const char* s : kObjStatements)
    if (keyword == s) return true;
  return false;
}

std::string lineRef(int64_t line) { return "line " + std::to_string(line); }

// The vt / vn index of a corner "v/vt/vn" (part 1 or 2), resolved to 0-based,
// or -1 when absent or invalid. `total` is the file's count, `sofar` the count
// before this line (for relative indices).
int64_t attributeIndex(std::string_view corner, int part, int64_t total, int64_t sofar) {
  for (int k = 0; k < part; ++k) {
    const size_t slash = corner.find('/');
    if (slash == std::string_view::npos) return -1;
    corner.remove_prefix(slash + 1);
  }
  corner = corner.substr(0, corner.find('/'));
  int64_t index = 0;
  if (corner.empty() || !parseInt64(corner, index) || index == 0) return -1;
  const int64_t resolved = index > 0 ? index - 1 : sofar + index;
  return resolved >= 0 && resolved < total ? resolved : -1;
}

// Per soup corner, the `width` floats of its vt / vn value `corner[c]` (an
// index into `values` / `ok`, -1 = none), appended to `out`; `out` is left
// empty when any corner has no usable value.
void gatherCornerValues(const std::vector<int32_t>& corner, const std::vector<float>& values,
                        const std::vector<char>& ok, size_t width, std::vector<float>& out) {
  out.reserve(width * corner.size());
  for (const int32_t i : corner) {
    if (i < 0 || size_t(i) >= ok.size() || !ok[size_t(i)]) {
      out.clear();
      return;
    }
    out.insert(out.end(), values.begin() + width * size_t(i), values.begin() + width * size_t(i) + width);
  }
}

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

Status parseObj(const uint8_t* data, size_t size, const ReadOptions& options, Mesh& soup, ReadInfo& info,
                SoupAttributes* attributes) {
  const char* text = reinterpret_cast<const char*>(data);
  std::string_view line, token;

  // Pass 1 counts vertices so that positive indices can be checked even when a
  // face refers to a vertex defined later in the file (legal and seen in practice).
  int64_t totalVertices = 0, totalUvs = 0, totalNormals = 0;
  {
    LineScanner lines(text, size);
    while (lines.next(line)) {
      TokenScanner tokens(line);
      if (!tokens.next(token)) continue;
      if (token == "v") ++totalVertices;
      else if (token == "vt") ++totalUvs;
      else if (token == "vn") ++totalNormals;
    }
  }
  // Attributes: the values as read (a non-finite or missing component makes
  // that value unusable), and per soup corner its vt / vn index (-1 = none).
  const int64_t kMaxAttributes = std::numeric_limits<int32_t>::max();
  bool wantUvs = attributes && totalUvs > 0 && totalUvs <= kMaxAttributes;
  bool wantNormals = attributes && totalNormals > 0 && totalNormals <= kMaxAttributes;
  std::vector<float> uvValues, normalValues;
  std::vector<char> uvOk, normalOk;
  std::vector<int32_t> cornerUv, cornerNormal, polygonUv, polygonNormal;
  int64_t uvs = 0, normals = 0;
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
    } else if (token == "vt" && wantUvs) {
      double uv[2] = {0, 0};
      bool ok = true;
      for (int k = 0; k < 2; ++k) {
        if (!tokens.next(token)) {
          if (k == 0) ok = false;  // `vt u` alone is fine: v = 0 (the spec's default)
          break;
        }
        ok = ok && parseDouble(token, uv[k]);
      }
      float f[2] = {0, 0};
      ok = ok && toFiniteFloat(uv[0], f[0]) && toFiniteFloat(uv[1], f[1]);
      uvValues.insert(uvValues.end(), f, f + 2);
      uvOk.push_back(ok);
      ++uvs;
    } else if (token == "vn" && wantNormals) {
      double n[3] = {0, 0, 0};
      bool ok = true;
      float f[3] = {0, 0, 0};
      for (int k = 0; k < 3; ++k)
        ok = ok && tokens.next(token) && parseDouble(token, n[k]) && toFiniteFloat(n[k], f[k]);
      normalValues.insert(normalValues.end(), f, f + 3);
      normalOk.push_back(ok);
      ++normals;
    } else if (token == "f") {
      polygon.clear();
      polygonUv.clear();
      polygonNormal.clear();
      while (tokens.next(token)) {
        if (wantUvs) polygonUv.push_back(int32_t(attributeIndex(token, 1, totalUvs, uvs)));
        if (wantNormals) polygonNormal.push_back(int32_t(attributeIndex(token, 2, totalNormals, normals)));
        const std::string_view vertexPart = token.substr(0, token.find('/'));
        int64_t index = 0;
        if (!parseInt64(vertexPart, index))
          return fail(Code::ParseError,
                      lineRef(lines.lineNumber()) + ": face corner '" + std::string(token) + "' is not an index");
        int64_t resolved;
        if (index == 0) {
          return fail(Code::IndexOutOfRange, lineRef(lines.lineNumber()) + ": face index 0 (OBJ indices start at 1)");
        } else if (index > 0) {
          resolved = index - 1;
          if (resolved >= totalVertices)
            return fail(Code::IndexOutOfRange, lineRef(lines.lineNumber()) + ": face index " + std::to_string(index) +
                                                   " but the file has only " + std::to_string(totalVertices) +
                                                   " vertices");
        } else {
          resolved = vertices + index;  // -1 = the latest vertex so far
          if (resolved < 0)
            return fail(Code::IndexOutOfRange, lineRef(lines.lineNumber()) + ": relative face index " +
                                                   std::to_string(index) + " but only " + std::to_string(vertices) +
                                                   " vertices precede it");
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
      if (wantUvs) appendFan(polygonUv.data(), polygonUv.size(), cornerUv);
      if (wantNormals) appendFan(polygonNormal.data(), polygonNormal.size(), cornerNormal);
      ++faces;
    }
  }
  info.fileVertices = vertices;
  info.fileFaces = faces;
  // Per-corner values; any corner without a usable vt (vn) leaves UVs (normals) out.
  if (wantUvs) gatherCornerValues(cornerUv, uvValues, uvOk, 2, attributes->cornerUvs);
  if (wantNormals) gatherCornerValues(cornerNormal, normalValues, normalOk, 3, attributes->cornerNormals);
  return Status::success();
}

}  // namespace toricut::io

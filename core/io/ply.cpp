// PLY reader (Turk's polygon file format): ascii, binary_little_endian and
// binary_big_endian; scalar properties of any type (char/uchar/short/ushort/
// int/uint/float/double and the int8..float64 names), the "vertex" element's
// x, y, z, the "face" element's vertex_indices (or vertex_index) list with any
// count / index types, fan-triangulated. When the caller asks for attributes,
// the vertex element's nx, ny, nz (normals) and u, v / s, t / texture_u,
// texture_v / texture_s, texture_t (UVs) are read too. Every other property and
// element is skipped. Reference: http://paulbourke.net/dataformats/ply/
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "io/parsers.h"
#include "io/text_scan.h"

namespace toricut::io {
namespace {

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool parseScalar(std::string_view name, Scalar& type) {
  struct Entry {
    const char* a;
    const char* b;
    Scalar type;
  };
  static const Entry kTypes[] = {{"char", "int8", Scalar::Int8},        {"uchar", "uint8", Scalar::UInt8},
                                 {"short", "int16", Scalar::Int16},     {"ushort", "uint16", Scalar::UInt16},
                                 {"int", "int32", Scalar::Int32},       {"uint", "uint32", Scalar::UInt32},
                                 {"float", "float32", Scalar::Float32}, {"double", "float64", Scalar::Float64}};
  for (const Entry& e : kTypes) {
    if (name == e.a || name == e.b) {
      type = e.type;
      return true;
    }
  }
  return false;
}

size_t scalarSize(Scalar t) {
  switch (t) {
    case Scalar::Int8:
    case Scalar::UInt8: return 1;
    case Scalar::Int16:
    case Scalar::UInt16: return 2;
    case Scalar::Int32:
    case Scalar::UInt32:
    case Scalar::Float32: return 4;
    case Scalar::Float64: return 8;
  }
  return 0;
}

bool isInteger(Scalar t) { return t != Scalar::Float32 && t != Scalar::Float64; }

struct Property {
  std::string name;
  bool isList = false;
  Scalar countType = Scalar::UInt8;
  Scalar valueType = Scalar::Float32;
};

struct Element {
  std::string name;
  int64_t count = 0;
  std::vector<Property> properties;
};

enum class Encoding { Ascii, LittleEndian, BigEndian };

// Bounds-checked reader of binary scalars.
struct BinaryCursor {
  const uint8_t* data;
  size_t size;
  size_t pos;
  bool bigEndian;

  bool read(Scalar t, double& out) {
    const size_t n = scalarSize(t);
    if (size - pos < n) return false;
    uint8_t b[8];
    std::memcpy(b, data + pos, n);
    pos += n;
    // PLY data is in the declared byte order: big-endian data is swapped into loadLe's.
    if (bigEndian)
      for (size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (t) {
      case Scalar::Int8: out = double(int8_t(b[0])); break;
      case Scalar::UInt8: out = double(b[0]); break;
      case Scalar::Int16: out = loadLe<int16_t>(b); break;
      case Scalar::UInt16: out = loadLe<uint16_t>(b); break;
      case Scalar::Int32: out = loadLe<int32_t>(b); break;
      case Scalar::UInt32: out = loadLe<uint32_t>(b); break;
      case Scalar::Float32: out = loadLe<float>(b); break;
      case Scalar::Float64: out = loadLe<double>(b); break;
    }
    return true;
  }
};

// Whitespace-separated tokens across lines, tracking the line number.
struct AsciiCursor {
  const char* p;
  const char* end;
  int64_t line;

  bool next(std::string_view& token) {
    while (p < end && isSpace(*p)) {
      if (*p == '\n') ++line;
      ++p;
    }
    if (p == end) return false;
    const char* start = p;
    while (p < end && !isSpace(*p)) ++p;
    token = std::string_view(start, size_t(p - start));
    return true;
  }
};

uint64_t saturatingMul(uint64_t a, uint64_t b) {
  if (a != 0 && b > std::numeric_limits<uint64_t>::max() / a) return std::numeric_limits<uint64_t>::max();
  return a * b;
}

struct Header {
  Encoding encoding = Encoding::Ascii;
  std::vector<Element> elements;
  size_t dataOffset = 0;
  int64_t dataLine = 0;  // line number of the last header line
};

// Header lines whose first word is not a PLY keyword (old Blender exporters
// wrote an unmarked "Created by Blender3D ..." line, see
// assimp-testmodels' PLY/Wuson.ply and docs/robustness.md) carry no element or
// property, so they are skipped with a warning naming the line, as other PLY
// readers do; a malformed line that starts with a keyword is still an error.
Status parseHeader(const uint8_t* data, size_t size, Header& header, std::vector<std::string>& warnings) {
  LineScanner lines(reinterpret_cast<const char*>(data), size);
  std::string_view line, token;
  if (!lines.next(line) || trim(line) != "ply") return fail(Code::BadHeader, "PLY file does not start with 'ply'");
  bool haveFormat = false;
  int64_t skipped = 0;  // header lines with an unknown first word
  for (;;) {
    if (!lines.next(line))
      return fail(Code::BadHeader,
                  "PLY header has no end_header line (file ends at byte " + std::to_string(size) + ")");
    const std::string where = " (header line " + std::to_string(lines.lineNumber()) + ")";
    TokenScanner tokens(line);
    if (!tokens.next(token)) continue;
    if (token == "end_header") break;
    if (token == "comment" || token == "obj_info") continue;
    if (token == "format") {
      std::string_view encoding;
      if (!tokens.next(encoding)) return fail(Code::BadHeader, "PLY format line without an encoding" + where);
      if (encoding == "ascii") header.encoding = Encoding::Ascii;
      else if (encoding == "binary_little_endian") header.encoding = Encoding::LittleEndian;
      else if (encoding == "binary_big_endian") header.encoding = Encoding::BigEndian;
      else return fail(Code::BadHeader, "unknown PLY format '" + std::string(encoding) + "'" + where);
      haveFormat = true;
    } else if (token == "element") {
      Element element;
      std::string_view name, count;
      if (!tokens.next(name) || !tokens.next(count) || !parseInt64(count, element.count) || element.count < 0)
        return fail(Code::BadHeader, "PLY element line needs a name and a non-negative count" + where);
      element.name = std::string(name);
      header.elements.push_back(std::move(element));
    } else if (token == "property") {
      if (header.elements.empty()) return fail(Code::BadHeader, "PLY property before any element" + where);
      Property property;
      std::string_view type, name;
      if (!tokens.next(type)) return fail(Code::BadHeader, "PLY property line without a type" + where);
      if (type == "list") {
        std::string_view countType, valueType;
        property.isList = true;
        if (!tokens.next(countType) || !tokens.next(valueType) || !parseScalar(countType, property.countType) ||
            !parseScalar(valueType, property.valueType))
          return fail(Code::BadHeader, "PLY list property needs two scalar types" + where);
        if (!isInteger(property.countType))
          return fail(Code::BadHeader, "PLY list count type must be an integer type" + where);
      } else if (!parseScalar(type, property.valueType)) {
        return fail(Code::BadHeader, "unknown PLY property type '" + std::string(type) + "'" + where);
      }
      if (!tokens.next(name)) return fail(Code::BadHeader, "PLY property without a name" + where);
      property.name = std::string(name);
      header.elements.back().properties.push_back(property);
    } else {
      // Shown as printable ASCII (the message goes into JSON), at most 60 bytes;
      // after five such lines only the count is added, so junk cannot flood the report.
      ++skipped;
      if (skipped <= 5) {
        std::string shown(trim(line).substr(0, 60));
        for (char& c : shown)
          if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
        warnings.push_back("skipped PLY header line " + std::to_string(lines.lineNumber()) + " (unknown keyword): \"" +
                           shown + "\"");
      }
    }
  }
  if (skipped > 5)
    warnings.push_back("skipped " + std::to_string(skipped - 5) + " more PLY header lines with unknown keywords");
  if (!haveFormat) return fail(Code::BadHeader, "PLY header has no format line");
  header.dataOffset = lines.offset();
  header.dataLine = lines.lineNumber();
  return Status::success();
}

// Reads one element instance. For the vertex element, `xyz` receives the
// positions; for the face element, `polygon` receives the list property `faceList`.
struct ElementReader {
  Encoding encoding;
  BinaryCursor binary;
  AsciiCursor ascii;

  bool value(Scalar t, double& out, std::string& error) {
    if (encoding != Encoding::Ascii) {
      if (!binary.read(t, out)) {
        error = "binary PLY ends at byte " + std::to_string(binary.size) + ", inside a " +
                std::to_string(scalarSize(t)) + "-byte value starting at byte " + std::to_string(binary.pos);
        return false;
      }
      return true;
    }
    std::string_view token;
    if (!ascii.next(token)) {
      error = "ascii PLY ends early (line " + std::to_string(ascii.line) + ")";
      return false;
    }
    if (!parseDouble(token, out)) {
      error = "ascii PLY value '" + std::string(token) + "' is not a number (line " + std::to_string(ascii.line) + ")";
      return false;
    }
    return true;
  }
  std::string where() const {
    return encoding == Encoding::Ascii ? "line " + std::to_string(ascii.line) : "byte " + std::to_string(binary.pos);
  }
};

}  // namespace

Status parsePly(const uint8_t* data, size_t size, const ReadOptions& options, Mesh& soup, ReadInfo& info,
                SoupAttributes* attributes) {
  Header header;
  if (Status s = parseHeader(data, size, header, info.warnings); !s.ok()) return s;

  // Locate what we need and check the counts before allocating anything.
  int vertexElement = -1, faceElement = -1;
  int xyz[3] = {-1, -1, -1};
  int normal[3] = {-1, -1, -1};  // nx, ny, nz
  int uv[2] = {-1, -1};          // u, v (or s, t / texture_u, texture_v / texture_s, texture_t)
  int faceList = -1;
  for (size_t e = 0; e < header.elements.size(); ++e) {
    const Element& element = header.elements[e];
    if (element.name == "vertex" && vertexElement < 0) {
      vertexElement = int(e);
      for (size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        if (property.isList) continue;
        for (int axis = 0; axis < 3; ++axis) {
          if (property.name == std::string(1, char('x' + axis))) xyz[axis] = int(p);
          if (property.name == "n" + std::string(1, char('x' + axis))) normal[axis] = int(p);
        }
        static const char* const kUvNames[][2] = {
            {"u", "v"}, {"s", "t"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}};
        for (const auto& names : kUvNames)
          for (int k = 0; k < 2; ++k)
            if (property.name == names[k] && uv[k] < 0) uv[k] = int(p);
      }
    } else if (element.name == "face" && faceElement < 0) {
      faceElement = int(e);
      for (size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        if (property.isList && (property.name == "vertex_indices" || property.name == "vertex_index")) {
          faceList = int(p);
          break;
        }
      }
      if (faceList < 0)
        for (size_t p = 0; p < element.properties.size() && faceList < 0; ++p)
          if (element.properties[p].isList) faceList = int(p);
    }
  }
  if (vertexElement < 0) return fail(Code::BadHeader, "PLY header has no 'vertex' element");
  if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)
    return fail(Code::BadHeader, "PLY vertex element lacks scalar x, y and z properties");
  const int64_t numVertices = header.elements[size_t(vertexElement)].count;
  const int64_t numFaces = faceElement >= 0 ? header.elements[size_t(faceElement)].count : 0;
  if (faceElement >= 0 && faceList < 0 && numFaces > 0)
    return fail(Code::BadHeader, "PLY face element has no vertex_indices list");
  if (faceList >= 0 && !isInteger(header.elements[size_t(faceElement)].properties[size_t(faceList)].valueType))
    return fail(Code::BadHeader, "PLY face indices must have an integer type");
  if (numVertices > std::numeric_limits<int32_t>::max())
    return fail(Code::TooLarge, "PLY header claims " + std::to_string(numVertices) + " vertices (limit 2^31-1)");
  if (uint64_t(numFaces) > options.maxTriangles)
    return fail(Code::TooLarge, "PLY header claims " + std::to_string(numFaces) + " faces, over maxTriangles " +
                                    std::to_string(options.maxTriangles));

  const size_t remaining = size - header.dataOffset;
  const bool ascii = header.encoding == Encoding::Ascii;
  uint64_t minimumBytes = 0;
  for (const Element& element : header.elements) {
    uint64_t perItem = 0;
    for (const Property& property : element.properties)
      perItem += ascii ? 2 : scalarSize(property.isList ? property.countType : property.valueType);
    minimumBytes = std::min(std::numeric_limits<uint64_t>::max() / 2,
                            minimumBytes + saturatingMul(uint64_t(element.count), perItem));
  }
  if (minimumBytes > remaining + (ascii ? 1 : 0)) {
    const std::string claim = "PLY header claims " + std::to_string(numVertices) + " vertices and " +
                              std::to_string(numFaces) + " faces, needing at least " + std::to_string(minimumBytes) +
                              " bytes of data after byte " + std::to_string(header.dataOffset) + ", but the file has " +
                              std::to_string(remaining);
    return fail(ascii ? Code::BadHeader : Code::Truncated, claim);
  }

  ElementReader reader{header.encoding,
                       BinaryCursor{data, size, header.dataOffset, header.encoding == Encoding::BigEndian},
                       AsciiCursor{reinterpret_cast<const char*>(data) + header.dataOffset,
                                   reinterpret_cast<const char*>(data) + size, header.dataLine + 1}};
  soup.positions.assign(size_t(numVertices) * 3, 0.0);
  const bool readNormals = attributes && normal[0] >= 0 && normal[1] >= 0 && normal[2] >= 0;
  const bool readUvs = attributes && uv[0] >= 0 && uv[1] >= 0;
  bool normalsFinite = true, uvsFinite = true;
  if (readNormals) attributes->vertexNormals.assign(size_t(numVertices) * 3, 0.0f);
  if (readUvs) attributes->vertexUvs.assign(size_t(numVertices) * 2, 0.0f);
  soup.triangles.reserve(size_t(numFaces) * 3);
  std::vector<int32_t> polygon;
  std::string error;
  for (size_t e = 0; e < header.elements.size(); ++e) {
    const Element& element = header.elements[e];
    if (element.properties.empty()) continue;  // nothing to read, however large the count
    const bool isVertex = int(e) == vertexElement, isFace = int(e) == faceElement;
    for (int64_t item = 0; item < element.count; ++item) {
      for (size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        if (!property.isList) {
          double value;
          if (!reader.value(property.valueType, value, error))
            return fail(Code::Truncated, error + " in element '" + element.name + "' item " + std::to_string(item));
          if (isVertex) {
            for (int axis = 0; axis < 3; ++axis) {
              if (int(p) != xyz[axis]) continue;
              if (!std::isfinite(value))
                return fail(Code::NonFinite, "vertex " + std::to_string(item) + " has a non-finite coordinate (" +
                                                 describeNumber(value) + ") at " + reader.where());
              soup.positions[size_t(item) * 3 + size_t(axis)] = value;
            }
            for (int axis = 0; axis < 3 && readNormals; ++axis)
              if (int(p) == normal[axis]) {
                normalsFinite =
                    toFiniteFloat(value, attributes->vertexNormals[size_t(item) * 3 + size_t(axis)]) && normalsFinite;
              }
            for (int k = 0; k < 2 && readUvs; ++k)
              if (int(p) == uv[k]) {
                uvsFinite = toFiniteFloat(value, attributes->vertexUvs[size_t(item) * 2 + size_t(k)]) && uvsFinite;
              }
          }
          continue;
        }
        double countValue;
        if (!reader.value(property.countType, countValue, error))
          return fail(Code::Truncated, error + " in element '" + element.name + "' item " + std::to_string(item));
        if (countValue < 0 || countValue != std::floor(countValue) || countValue > double(remaining))
          return fail(Code::ParseError, "element '" + element.name + "' item " + std::to_string(item) +
                                            " has an invalid list length " + describeNumber(countValue) + " at " +
                                            reader.where());
        const int64_t count = int64_t(countValue);
        const bool isIndexList = isFace && int(p) == faceList;
        if (isIndexList && count < 3)
          return fail(Code::BadFace, "face " + std::to_string(item) + " has " + std::to_string(count) +
                                         " vertices (needs at least 3) at " + reader.where());
        polygon.clear();
        for (int64_t i = 0; i < count; ++i) {
          double value;
          if (!reader.value(property.valueType, value, error))
            return fail(Code::Truncated, error + " in element '" + element.name + "' item " + std::to_string(item));
          if (!isIndexList) continue;
          if (!(value >= 0 && value < double(numVertices)) || value != std::floor(value))
            return fail(Code::IndexOutOfRange,
                        "face " + std::to_string(item) + " refers to vertex " + describeNumber(value) +
                            " but there are " + std::to_string(numVertices) + " vertices (at " + reader.where() + ")");
          polygon.push_back(int32_t(value));
        }
        if (isIndexList) {
          if (soup.triangles.size() / 3 + polygon.size() - 2 > options.maxTriangles)
            return fail(Code::TooLarge,
                        "PLY has more than maxTriangles = " + std::to_string(options.maxTriangles) + " triangles");
          appendFan(polygon.data(), polygon.size(), soup.triangles);
        }
      }
    }
  }
  info.fileVertices = numVertices;
  info.fileFaces = numFaces;
  if (readNormals && !normalsFinite) attributes->vertexNormals.clear();
  if (readUvs && !uvsFinite) attributes->vertexUvs.clear();
  return Status::success();
}

}  // namespace toricut::io

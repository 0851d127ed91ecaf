// readMesh: format detection and the read -> weld pipeline. The format is
// decided by content first (GLB magic, binary STL size 84 + 50n, "ply",
// OFF keyword, ascii "solid", JSON "{", OBJ statements) and only then by the
// file extension, so a mislabelled file is read by what it is, and binary junk
// named .obj is refused instead of being parsed as text.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <new>
#include <string>

#include "io/parsers.h"
#include "io/read.h"
#include "io/text_scan.h"

namespace toricut {
namespace io {

void appendFan(const int32_t* poly, size_t n, std::vector<int32_t>& tris) {
  for (size_t i = 1; i + 1 < n; ++i) tris.insert(tris.end(), {poly[0], poly[i], poly[i + 1]});
}

std::string describeNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace io

namespace {

enum class Format { Unknown, Obj, Gltf, Glb, Ply, StlAscii, StlBinary, Off };

const char* formatName(Format f) {
  switch (f) {
    case Format::Obj: return "obj";
    case Format::Gltf: return "gltf";
    case Format::Glb: return "glb";
    case Format::Ply: return "ply";
    case Format::StlAscii:
    case Format::StlBinary: return "stl";
    case Format::Off: return "off";
    default: return "unknown";
  }
}

std::string lowerExtension(const std::string& fileName) {
  const size_t slash = fileName.find_last_of("/\\");
  const size_t dot = fileName.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = fileName.substr(dot + 1);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool isBinaryStlSize(const uint8_t* data, size_t size) {
  if (size < 84) return false;
  const uint32_t count = io::loadLe<uint32_t>(data + 80);
  return uint64_t(84) + uint64_t(count) * 50 == size;
}

Format detectByContent(const uint8_t* data, size_t size) {
  if (size >= 4 && std::memcmp(data, "glTF", 4) == 0) return Format::Glb;
  // Text formats may start with a UTF-8 byte order mark and blank space.
  size_t start = 0;
  if (size >= 3 && data[0] == 0xEF && data[1] == 0xBB && data[2] == 0xBF) start = 3;
  const uint8_t* text = data + start;
  const size_t textSize = size - start;
  if (textSize >= 4 && std::memcmp(text, "ply", 3) == 0 && (text[3] == '\n' || text[3] == '\r')) return Format::Ply;
  if (io::looksLikeAsciiStl(text, textSize)) return Format::StlAscii;
  if (isBinaryStlSize(data, size)) return Format::StlBinary;
  if (io::looksLikeOff(text, textSize)) return Format::Off;
  size_t i = 0;
  while (i < textSize && io::isSpace(char(text[i]))) ++i;
  if (i < textSize && text[i] == '{') return Format::Gltf;
  if (io::looksLikeObj(text, textSize)) return Format::Obj;
  return Format::Unknown;
}

// The parser's attributes per corner of soup.triangles (the welded mesh keeps
// the soup's triangle order, so these are per corner of the result too).
void cornerAttributes(const Mesh& soup, io::SoupAttributes& soupAttributes, MeshAttributes& out) {
  const size_t corners = soup.triangles.size();
  const size_t vertices = soup.numVertices();
  auto perCorner = [&](std::vector<float>& perVertex, std::vector<float>& perCornerList, size_t width,
                       std::vector<float>& result) {
    if (perCornerList.size() == corners * width && corners > 0) {
      result = std::move(perCornerList);
    } else if (perVertex.size() == vertices * width && vertices > 0) {
      result.resize(corners * width);
      for (size_t c = 0; c < corners; ++c)
        std::copy_n(perVertex.begin() + ptrdiff_t(size_t(soup.triangles[c]) * width), width,
                    result.begin() + ptrdiff_t(c * width));
    }
  };
  perCorner(soupAttributes.vertexNormals, soupAttributes.cornerNormals, 3, out.normals);
  perCorner(soupAttributes.vertexUvs, soupAttributes.cornerUvs, 2, out.uvs);
}

Status readMeshImpl(const uint8_t* data, size_t size, const std::string& fileName, const std::string& baseDir,
                    const ReadOptions& options, Mesh& mesh, ReadInfo& info, MeshAttributes* attributes) {
  info = ReadInfo{};
  mesh = Mesh{};
  if (attributes) *attributes = MeshAttributes{};
  if (size == 0 || data == nullptr) return fail(Code::EmptyInput, "the input is empty (0 bytes)");
  if (size > options.maxBytes)
    return fail(Code::TooLarge,
                "the input has " + std::to_string(size) + " bytes, over maxBytes " + std::to_string(options.maxBytes));

  const std::string ext = lowerExtension(fileName);
  Format format = detectByContent(data, size);
  if (format == Format::Unknown) {
    // The extension only helps where content tests cannot be sure: a binary STL
    // whose size does not match its count (truncated or padded) and a text file
    // named .obj without recognisable statements (comments only, say). Anything else named .ply/.off/.glb/.gltf
    // failed the content test, so it is not that format.
    if (ext == "stl" && (size < 84 || !io::looksLikeText(data, size, 1024))) format = Format::StlBinary;
    else if (ext == "obj" && io::looksLikeText(data, size)) format = Format::Obj;  // then EmptyInput if no v / f
  }
  if (format == Format::Unknown) {
    const std::string named = fileName.empty() ? std::string("the input") : "'" + fileName + "'";
    return fail(Code::UnknownFormat, named + " is not an OBJ, glTF/GLB, PLY, STL or OFF file (content not recognised" +
                                         (ext.empty() ? std::string(")") : ", despite the ." + ext + " name)"));
  }
  info.format = formatName(format);
  if (!ext.empty() && ext != info.format && !(ext == "gltf" && format == Format::Glb) &&
      !(ext == "glb" && format == Format::Gltf))
    info.warnings.push_back("file named ." + ext + " but its content is " + info.format);

  Mesh soup;
  Status status;
  io::SoupAttributes soupAttributes;
  io::SoupAttributes* wanted = attributes ? &soupAttributes : nullptr;
  switch (format) {
    case Format::Obj: status = io::parseObj(data, size, options, soup, info, wanted); break;
    case Format::Off: status = io::parseOff(data, size, options, soup, info, wanted); break;
    case Format::Ply: status = io::parsePly(data, size, options, soup, info, wanted); break;
    case Format::StlAscii: status = io::parseStl(data, size, false, options, soup, info, wanted); break;
    case Format::StlBinary: status = io::parseStl(data, size, true, options, soup, info, wanted); break;
    case Format::Gltf: status = io::parseGltf(data, size, false, baseDir, options, soup, info, wanted); break;
    case Format::Glb: status = io::parseGltf(data, size, true, baseDir, options, soup, info, wanted); break;
    default: break;
  }
  if (!status.ok()) return status;
  if (soup.numVertices() == 0 && soup.numTriangles() == 0)
    return fail(Code::EmptyInput, "the " + info.format + " file has no vertices and no faces");
  if (soup.numTriangles() == 0)
    return fail(Code::NoTriangles,
                "the " + info.format + " file has " + std::to_string(soup.numVertices()) + " vertices but no faces");
  info.triangles = int64_t(soup.numTriangles());
  if (attributes) cornerAttributes(soup, soupAttributes, *attributes);
  info.mergedVertices = weldVertices(soup, options.weldTolerance, mesh);
  if (options.weldTolerance > 0)
    info.warnings.push_back("welded with tolerance " + io::describeNumber(options.weldTolerance) +
                            ": this can fuse nearby sheets (thin walls, close parts) into non-manifold geometry");
  return Status::success();
}

}  // namespace

Status readMesh(const uint8_t* data, size_t size, const std::string& fileName, const ReadOptions& options, Mesh& mesh,
                ReadInfo& info, MeshAttributes* attributes) {
  try {
    return readMeshImpl(data, size, fileName, std::string(), options, mesh, info, attributes);
  } catch (const std::bad_alloc&) {
    mesh = Mesh{};
    if (attributes) *attributes = MeshAttributes{};
    return fail(Code::OutOfMemory, "out of memory while reading '" + fileName + "'");
  } catch (const std::exception& e) {
    mesh = Mesh{};
    if (attributes) *attributes = MeshAttributes{};
    return fail(Code::ParseError, "reading '" + fileName + "' failed: " + e.what());
  }
}

Status readMeshFile(const std::string& path, const ReadOptions& options, Mesh& mesh, ReadInfo& info,
                    MeshAttributes* attributes) {
  try {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) return fail(Code::IoError, "cannot open '" + path + "'");
    const std::streamoff bytes = in.tellg();
    if (bytes < 0) return fail(Code::IoError, "cannot read '" + path + "'");
    if (uint64_t(bytes) > options.maxBytes)
      return fail(Code::TooLarge, "'" + path + "' has " + std::to_string(bytes) + " bytes, over maxBytes " +
                                      std::to_string(options.maxBytes));
    std::vector<uint8_t> data(static_cast<size_t>(bytes));
    in.seekg(0);
    if (bytes > 0 && !in.read(reinterpret_cast<char*>(data.data()), bytes))
      return fail(Code::IoError, "cannot read '" + path + "'");
    const size_t slash = path.find_last_of("/\\");
    const std::string baseDir = slash == std::string::npos ? std::string(".") : path.substr(0, slash);
    ReadOptions fileOptions = options;
    fileOptions.allowExternalFiles = true;
    return readMeshImpl(data.data(), data.size(), path, baseDir, fileOptions, mesh, info, attributes);
  } catch (const std::bad_alloc&) {
    mesh = Mesh{};
    if (attributes) *attributes = MeshAttributes{};
    return fail(Code::OutOfMemory, "out of memory while reading '" + path + "'");
  } catch (const std::exception& e) {
    mesh = Mesh{};
    if (attributes) *attributes = MeshAttributes{};
    return fail(Code::IoError, "reading '" + path + "' failed: " + e.what());
  }
}

}  // namespace toricut

// Status values returned across every module edge. Library code never throws
// out of a public function, prints, or exits: it returns a Status that names
// the defect and where it is (file line, face index, edge).
#pragma once

#include <string>
#include <utility>

namespace toricut {

enum class Code {
  Ok,
  EmptyInput,         // 0-byte buffer or a file with no geometry at all
  UnknownFormat,      // cannot tell the format, or the content is not the named format
  Truncated,          // binary data ends before the header says it should
  BadHeader,          // header malformed or claims an impossible element count
  TooLarge,           // input over the documented size / triangle limit
  ParseError,         // malformed text (with line number)
  NonFinite,          // NaN or Inf coordinate
  IndexOutOfRange,    // face refers to a vertex that does not exist (or OBJ index 0)
  BadFace,            // a face with fewer than 3 vertices
  NoTriangles,        // the file holds no triangles (e.g. glTF with only points)
  ExternalResource,   // glTF refers to an external file that cannot be loaded here
  NonManifoldEdge,    // an edge shared by more than two faces
  NonManifoldVertex,  // a vertex whose faces form more than one fan
  NonOrientable,      // Moebius strip, Klein bottle, ...
  GenusZero,          // nothing to decompose
  SplitFailed,        // the decomposition could not find a valid split after all fallbacks
  VerifyFailed,       // the independent certificate rejected the result
  OutOfMemory,
  IoError,  // cannot open / write a file
  InvalidArgument,
};

// Stable lower_snake names used in JSON and in the JS API ({ok:false, code}).
const char* codeName(Code code);

struct Status {
  Code code = Code::Ok;
  std::string message;

  bool ok() const { return code == Code::Ok; }
  static Status success() { return {}; }
};

inline Status fail(Code code, std::string message) { return Status{code, std::move(message)}; }

}  // namespace toricut

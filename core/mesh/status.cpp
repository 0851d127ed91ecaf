#include "mesh/status.h"

namespace toricut {

const char* codeName(Code code) {
  switch (code) {
    case Code::Ok: return "ok";
    case Code::EmptyInput: return "empty_input";
    case Code::UnknownFormat: return "unknown_format";
    case Code::Truncated: return "truncated";
    case Code::BadHeader: return "bad_header";
    case Code::TooLarge: return "too_large";
    case Code::ParseError: return "parse_error";
    case Code::NonFinite: return "non_finite";
    case Code::IndexOutOfRange: return "index_out_of_range";
    case Code::BadFace: return "bad_face";
    case Code::NoTriangles: return "no_triangles";
    case Code::ExternalResource: return "external_resource";
    case Code::NonManifoldEdge: return "non_manifold_edge";
    case Code::NonManifoldVertex: return "non_manifold_vertex";
    case Code::NonOrientable: return "non_orientable";
    case Code::GenusZero: return "genus_zero";
    case Code::SplitFailed: return "split_failed";
    case Code::VerifyFailed: return "verify_failed";
    case Code::OutOfMemory: return "out_of_memory";
    case Code::IoError: return "io_error";
    case Code::InvalidArgument: return "invalid_argument";
  }
  return "unknown";
}

}  // namespace toricut

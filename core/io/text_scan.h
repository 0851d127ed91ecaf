// Line and token scanning over a byte buffer for the text formats (OBJ, OFF,
// ascii PLY, ascii STL). Works on std::string_view slices of the input, never
// copies lines; numbers are parsed locale-independently enough for the "C"
// locale the library runs in (strtod on a NUL-terminated copy of one token,
// because std::from_chars<double> is missing from Emscripten's libc++).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace toricut::io {

// Splits a buffer into lines ending in "\n", "\r\n" or a lone "\r"; the last line
// may lack a terminator. lineNumber() is 1-based and refers to the last line returned.
class LineScanner {
 public:
  LineScanner(const char* data, size_t size) : cur_(data), begin_(data), end_(data + size) {}
  bool next(std::string_view& line);
  int64_t lineNumber() const { return line_; }
  size_t offset() const { return size_t(cur_ - begin_); }  // byte offset of the next line
  size_t remaining() const { return size_t(end_ - cur_); }

 private:
  const char* cur_;
  const char* begin_;
  const char* end_;
  int64_t line_ = 0;
};

// Whitespace-separated tokens of one line.
class TokenScanner {
 public:
  explicit TokenScanner(std::string_view text) : rest_(text) {}
  bool next(std::string_view& token);
  std::string_view rest() const { return rest_; }

 private:
  std::string_view rest_;
};

inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
std::string_view trim(std::string_view s);
// Removes a trailing "# comment".
std::string_view stripComment(std::string_view s);

// The whole token must be a number. Accepts "nan"/"inf" (the caller reports NonFinite).
bool parseDouble(std::string_view token, double& out);
// Decimal integer with optional sign; false on overflow or trailing characters.
bool parseInt64(std::string_view token, int64_t& out);

// True when the first `probe` bytes contain no NUL and few control characters:
// separates text formats from binary data such as a PNG named .obj.
bool looksLikeText(const uint8_t* data, size_t size, size_t probe = 4096);

}  // namespace toricut::io

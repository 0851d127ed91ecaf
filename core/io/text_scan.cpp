#include "io/text_scan.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

namespace toricut::io {

bool LineScanner::next(std::string_view& line) {
  if (cur_ >= end_) return false;
  const char* start = cur_;
  const char* p = start;
  while (p < end_ && *p != '\n' && *p != '\r') ++p;
  line = std::string_view(start, size_t(p - start));
  if (p < end_) {
    if (*p == '\r' && p + 1 < end_ && p[1] == '\n') p += 2;
    else ++p;
  }
  cur_ = p;
  ++line_;
  return true;
}

bool TokenScanner::next(std::string_view& token) {
  size_t i = 0;
  while (i < rest_.size() && isSpace(rest_[i])) ++i;
  if (i == rest_.size()) {
    rest_ = {};
    return false;
  }
  size_t j = i;
  while (j < rest_.size() && !isSpace(rest_[j])) ++j;
  token = rest_.substr(i, j - i);
  rest_ = rest_.substr(j);
  return true;
}

std::string_view trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && isSpace(s[b])) ++b;
  while (e > b && isSpace(s[e - 1])) --e;
  return s.substr(b, e - b);
}

std::string_view stripComment(std::string_view s) {
  const size_t hash = s.find('#');
  return hash == std::string_view::npos ? s : s.substr(0, hash);
}

bool parseDouble(std::string_view token, double& out) {
  if (token.empty()) return false;
  // strtod needs a terminated string; tokens are short, so a stack copy is enough.
  char small[80];
  std::string large;
  const char* text;
  if (token.size() < sizeof(small)) {
    std::memcpy(small, token.data(), token.size());
    small[token.size()] = '\0';
    text = small;
  } else {
    large.assign(token.data(), token.size());
    text = large.c_str();
  }
  char* endPtr = nullptr;
  errno = 0;
  out = std::strtod(text, &endPtr);
  // ERANGE on underflow still yields a usable (denormal or zero) value; on overflow
  // strtod returns +-HUGE_VAL, which the NonFinite check reports.
  return endPtr == text + token.size();
}

bool parseInt64(std::string_view token, int64_t& out) {
  size_t i = 0;
  bool negative = false;
  if (i < token.size() && (token[i] == '+' || token[i] == '-')) {
    negative = token[i] == '-';
    ++i;
  }
  if (i == token.size()) return false;
  uint64_t value = 0;
  const uint64_t limit = uint64_t(std::numeric_limits<int64_t>::max());
  for (; i < token.size(); ++i) {
    const char c = token[i];
    if (c < '0' || c > '9') return false;
    value = value * 10 + uint64_t(c - '0');
    if (value > limit) return false;
  }
  out = negative ? -int64_t(value) : int64_t(value);
  return true;
}

bool looksLikeText(const uint8_t* data, size_t size, size_t probe) {
  const size_t n = size < probe ? size : probe;
  size_t control = 0;
  for (size_t i = 0; i < n; ++i) {
    const uint8_t c = data[i];
    if (c == 0) return false;
    if (c < 32 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v') ++control;
  }
  return control * 100 <= n;  // allow a stray control byte, not binary data
}

}  // namespace toricut::io

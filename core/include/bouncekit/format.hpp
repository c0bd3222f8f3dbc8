#pragma once
// Numbers in messages: %g with enough digits (std::to_string prints 1e-15 as 0.000000).
#include <charconv>
#include <cstdio>
#include <string>

namespace bouncekit {

inline std::string fmt_g(double v, int digits = 8) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// The shortest text that reads back as v exactly (nan, inf, -inf where not
// finite): table cells that lose no bit, so that two runs compare to the last bit.
inline std::string exact_g(double v) {
  if (v != v) return "nan";  // whatever its sign bit
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace bouncekit

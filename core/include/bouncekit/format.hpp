#pragma once
// Numbers in messages: %g with enough digits (std::to_string prints 1e-15 as 0.000000).
#include <cstdio>
#include <string>

namespace bouncekit {

inline std::string fmt_g(double v, int digits = 8) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace bouncekit

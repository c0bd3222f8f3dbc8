#pragma once
// FNV-1a 64-bit of a byte string: the identity of a set of inputs (a case's
// physics, a film table's procedure, a campaign task's) and a checkpoint's
// checksum; not a cryptographic hash.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace bouncekit {

inline std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// The same as 16 hex digits.
inline std::string fnv1a_hex(std::string_view bytes) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(fnv1a(bytes)));
  return b;
}

}  // namespace bouncekit

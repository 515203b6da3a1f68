// FNV-1a 64 over bytes, and as 16 hex digits: checksums and identities
// (checkpoints, the physics stamp), never security.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace bedload {

inline std::uint64_t fnv1a64(const char* p, size_t n, std::uint64_t h = 1469598103934665603ull) {
  for (size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(p[i]);
    h *= 1099511628211ull;
  }
  return h;
}

// Hash of a text (FNV-1a 64) as 16 hex digits.
inline std::string text_hash(const std::string& text) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx",
                static_cast<unsigned long long>(fnv1a64(text.data(), text.size())));
  return buf;
}

}  // namespace bedload

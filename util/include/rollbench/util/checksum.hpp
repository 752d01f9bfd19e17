// rollbench — the checksum of the files a run reads back (checkpoints, sample files): 64-bit
// FNV-1a over the bytes (Fowler, Noll, Vo; the offset basis 14695981039346656037 and the prime
// 1099511628211 of the 64-bit variant). It detects corruption (a flipped byte, a truncated or
// spliced file), not tampering: it is not a cryptographic hash. Units: none.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace rollbench {

inline std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 14695981039346656037ull) {
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// The checksum as 16 lower-case hex digits (the text files' form).
inline std::string checksum_hex(std::uint64_t h) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

}  // namespace rollbench

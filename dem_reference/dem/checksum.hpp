// 64-bit FNV-1a over bytes: the checksum that ends each aspi-dem checkpoint (Fowler, Noll and
// Vo's published offset basis and prime).
#pragma once

#include <cstddef>
#include <cstdint>

namespace aspi::dem {

inline constexpr std::uint64_t kFnv1aOffsetBasis = 14695981039346656037ULL;

/// FNV-1a of n bytes, continuing from h (the offset basis to start).
inline std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h = kFnv1aOffsetBasis) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace aspi::dem

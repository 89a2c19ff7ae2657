// Internal, shared by the stages that make seeded choices (style's textures
// and papers, synthesis's quilting): values from an integer hash of (seed,
// indices), never a running generator, so a value does not depend on which
// thread computes it or in what order — the bytes are the same for a fixed
// seed at any thread count.
#pragma once
#include <cstdint>

namespace photic::detail {

// SplitMix64's finaliser: a bijection of 64-bit words with good avalanche.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

inline std::uint64_t hashOf(std::uint64_t seed, std::int64_t i) { return mix64(seed ^ mix64(std::uint64_t(i))); }
inline std::uint64_t hashOf(std::uint64_t seed, std::int64_t i, std::int64_t j) {
  return mix64(hashOf(seed, i) ^ (std::uint64_t(j) * 0xd6e8feb86659fd93ull));
}

// The top 53 bits as a double in [0, 1).
inline double unit(std::uint64_t h) { return double(h >> 11) * (1.0 / 9007199254740992.0); }

}  // namespace photic::detail

// Internal to src/synthesis: seeded choices by an integer hash of (seed,
// indices), never a running generator, so a block's random pick does not
// depend on which thread ran before it (SPEC §6 results are the same bytes for
// a fixed seed at any thread count). The same SplitMix64 finaliser as the
// style stage's noise (src/style/noise.h), kept here so the stages stay apart.
#pragma once
#include <cstddef>
#include <cstdint>

namespace photic::synthesis_detail {

// SplitMix64's finaliser: a bijection of 64-bit words with good avalanche.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

inline std::uint64_t hashOf(std::uint64_t seed, std::int64_t i, std::int64_t j) {
  return mix64(mix64(seed ^ mix64(std::uint64_t(i))) ^ (std::uint64_t(j) * 0xd6e8feb86659fd93ull));
}

// An index in [0, n) from a hash (n ≥ 1): the top 53 bits as a fraction.
inline std::size_t pickIndex(std::uint64_t h, std::size_t n) {
  const double u = double(h >> 11) * (1.0 / 9007199254740992.0);
  const auto k = std::size_t(u * double(n));
  return k < n ? k : n - 1;
}

}  // namespace photic::synthesis_detail

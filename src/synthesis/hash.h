// Internal to src/synthesis: seeded choices by an integer hash of (seed,
// indices), never a running generator, so a block's random pick does not
// depend on which thread ran before it (SPEC §6 results are the same bytes for
// a fixed seed at any thread count), from core's hash (src/core/hash.h), as
// the style stage's textures are.
#pragma once
#include <cstddef>
#include <cstdint>

#include "../core/hash.h"

namespace photic::synthesis_detail {

using detail::hashOf;

// An index in [0, n) from a hash (n ≥ 1): the top 53 bits as a fraction.
inline std::size_t pickIndex(std::uint64_t h, std::size_t n) {
  const auto k = std::size_t(detail::unit(h) * double(n));
  return k < n ? k : n - 1;
}

}  // namespace photic::synthesis_detail

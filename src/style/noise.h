// Internal: the hashed noise every media texture and the procedural paper
// draw from (SPEC §5.6). Values come from an integer hash of (seed, lattice
// point), never from a running generator, so a texel's value does not depend
// on which thread computes it or in what order: the bytes are the same for a
// fixed seed at any thread count.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "../core/hash.h"

namespace photic::style_detail {

using detail::hashOf;
using detail::mix64;
using detail::unit;

inline double hash01(std::uint64_t seed, std::int64_t i) { return unit(hashOf(seed, i)); }
inline double hash01(std::uint64_t seed, std::int64_t i, std::int64_t j) { return unit(hashOf(seed, i, j)); }

// Quintic fade 6f⁵ − 15f⁴ + 10f³: C² joins between lattice cells.
inline double fade(double f) { return f * f * f * (f * (f * 6 - 15) + 10); }

inline double lerp(double a, double b, double f) { return a + (b - a) * f; }

// Value noise in [0, 1) along a line: hashed lattice values at the integers,
// faded in between.
inline double valueNoise(std::uint64_t seed, double x) {
  const double fx = std::floor(x);
  const auto i = std::int64_t(fx);
  return lerp(hash01(seed, i), hash01(seed, i + 1), fade(x - fx));
}

// Value noise in [0, 1) over the plane. A period > 0 wraps the lattice
// every that many cells in its direction (a tileable texture; different
// periods in x and y stretch the features and still tile); 0 does not wrap.
inline double valueNoise(std::uint64_t seed, double x, double y, std::int64_t periodX, std::int64_t periodY) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto wrap = [](std::int64_t k, std::int64_t period) {
    return period > 0 ? ((k % period) + period) % period : k;
  };
  const std::int64_t i0 = wrap(std::int64_t(fx), periodX), i1 = wrap(std::int64_t(fx) + 1, periodX);
  const std::int64_t j0 = wrap(std::int64_t(fy), periodY), j1 = wrap(std::int64_t(fy) + 1, periodY);
  const double u = fade(x - fx), v = fade(y - fy);
  return lerp(lerp(hash01(seed, i0, j0), hash01(seed, i1, j0), u), lerp(hash01(seed, i0, j1), hash01(seed, i1, j1), u),
              v);
}
inline double valueNoise(std::uint64_t seed, double x, double y, std::int64_t period = 0) {
  return valueNoise(seed, x, y, period, period);
}

// valueNoise(seed, x, y, periodX, periodY) with its lattice hashed once: a
// table of periodX × periodY values, so a texture that samples one tiling
// lattice many times (the procedural paper) pays two lookups and a fade per
// sample instead of four hashes. Same values to the bit as valueNoise.
class PeriodicValueNoise {
 public:
  PeriodicValueNoise(std::uint64_t seed, std::int64_t periodX, std::int64_t periodY)
      : px_(std::max<std::int64_t>(1, periodX)), py_(std::max<std::int64_t>(1, periodY)),
        values_(std::size_t(px_) * std::size_t(py_)) {
    for (std::int64_t j = 0; j < py_; ++j)
      for (std::int64_t i = 0; i < px_; ++i) values_[std::size_t(j * px_ + i)] = hash01(seed, i, j);
  }
  double operator()(double x, double y) const {
    const double fx = std::floor(x), fy = std::floor(y);
    const std::int64_t i0 = wrap(std::int64_t(fx), px_), i1 = wrap(std::int64_t(fx) + 1, px_);
    const std::int64_t j0 = wrap(std::int64_t(fy), py_), j1 = wrap(std::int64_t(fy) + 1, py_);
    const double u = fade(x - fx), v = fade(y - fy);
    return lerp(lerp(at(i0, j0), at(i1, j0), u), lerp(at(i0, j1), at(i1, j1), u), v);
  }

 private:
  static std::int64_t wrap(std::int64_t k, std::int64_t period) { return ((k % period) + period) % period; }
  double at(std::int64_t i, std::int64_t j) const { return values_[std::size_t(j * px_ + i)]; }
  std::int64_t px_, py_;
  std::vector<double> values_;
};

inline double smoothstep(double e0, double e1, double x) {
  const double f = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return f * f * (3 - 2 * f);
}

}  // namespace photic::style_detail

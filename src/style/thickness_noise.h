// Internal: the style stage's random numbers. Every draw is a pure function
// of (context seed, stroke id, purpose, index), so a stroke's numbers never
// depend on which strokes ran before it or on which thread (modifiers.h).
#pragma once
#include <cmath>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace photic::detail {

// Murmur3's 64-bit finaliser: a bijective avalanche of the key.
inline std::uint64_t avalanche(std::uint64_t x) {
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdull;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ull;
  return x ^ (x >> 33);
}

// The key of one purpose's draws for one stroke.
inline std::uint64_t drawKey(std::uint64_t seed, std::uint64_t id, std::uint64_t purpose) {
  return avalanche(avalanche(avalanche(seed + 0x9e3779b97f4a7c15ull) ^ id) + purpose * 0xd6e8feb86659fd93ull);
}

// The index-th uniform number in [0, 1) of a key (53 random bits; not
// <random>'s distributions, whose algorithms the library may change).
inline double uniformDraw(std::uint64_t key, std::uint64_t index) {
  return double(avalanche(key ^ avalanche(index + 1)) >> 11) * 0x1.0p-53;
}

// What each random draw is for (the `purpose` of drawKey).
enum DrawPurpose : std::uint64_t {
  kRandomStroke = 1, kRandomAlong, kThicknessNoise, kDisplacement,
};

// Smooth 1D noise along a stroke of arc length `length`. Knots every
// `period` (closed strokes: the loop divided into round(length / period) >= 1
// equal cells, knots wrapping, so the noise is periodic); open strokes start
// at a random phase within the first cell.
class StrokeNoise {
 public:
  StrokeNoise(std::uint64_t key, double period, double length, bool closed) : key_(key) {
    if (closed && length > 0) {
      cells_ = std::max<std::uint64_t>(1, std::uint64_t(std::llround(length / period)));
      cell_ = length / double(cells_);
    } else {
      cell_ = period;
      phase_ = uniformDraw(key, 0);
    }
  }

  // Value noise: the knots' values in [-1, 1], smoothstep between them.
  double value(double s) const {
    const auto [k, t] = locate(s);
    const double w = t * t * (3 - 2 * t);
    return (1 - w) * knot(k) + w * knot(k + 1);
  }

  // Gradient (Perlin) noise: slopes in [-1, 1] at the knots, quintic fade;
  // doubled, so the range is [-1, 1] (the 1D bound is 1/2, at t = 1/2).
  double gradient(double s) const {
    const auto [k, t] = locate(s);
    const double w = t * t * t * (t * (6 * t - 15) + 10);
    return 2 * ((1 - w) * knot(k) * t + w * knot(k + 1) * (t - 1));
  }

 private:
  struct Place {
    std::uint64_t k;
    double t;
  };
  Place locate(double s) const {
    const double x = std::max(0.0, s / cell_ + phase_);
    const double f = std::floor(x);
    return {std::uint64_t(f), std::clamp(x - f, 0.0, 1.0)};
  }
  double knot(std::uint64_t k) const { return 2 * uniformDraw(key_, 1 + (cells_ ? k % cells_ : k)) - 1; }

  std::uint64_t key_;
  std::uint64_t cells_ = 0;  // 0: open, knots never wrap
  double cell_ = 1, phase_ = 0;
};

}  // namespace photic::detail

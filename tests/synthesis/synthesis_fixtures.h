// Synthetic images for the synthesis tests: value noise of a few octaves (so
// neighbourhoods are distinct), a known filter (emboss), crops and PSNR.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "photic/synthesis/image.h"

namespace photic::test {

inline double latticeValue(std::uint64_t seed, int i, int j) {
  std::uint64_t x = seed * 0x9e3779b97f4a7c15ull ^ (std::uint64_t(i) * 0xbf58476d1ce4e5b9ull) ^
                    (std::uint64_t(j) * 0x94d049bb133111ebull);
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return double((x ^ (x >> 31)) >> 11) / 9007199254740992.0;
}

inline double valueNoise(std::uint64_t seed, double x, double y) {
  const int i = int(std::floor(x)), j = int(std::floor(y));
  const double u = x - i, v = y - j;
  const double su = u * u * (3 - 2 * u), sv = v * v * (3 - 2 * v);
  const double top = latticeValue(seed, i, j) * (1 - su) + latticeValue(seed, i + 1, j) * su;
  const double bottom = latticeValue(seed, i, j + 1) * (1 - su) + latticeValue(seed, i + 1, j + 1) * su;
  return top * (1 - sv) + bottom * sv;
}

// Octaves of 16, 8, 4 and 2 px, in [0, 1].
inline FloatImage noiseImage(int w, int h, int channels, std::uint64_t seed) {
  FloatImage im(w, h, channels);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) {
        double s = 0, norm = 0, amp = 1;
        for (int o = 0; o < 4; ++o, amp *= 0.6) {
          const double cell = 16.0 / (1 << o);
          s += amp * valueNoise(seed * 31 + std::uint64_t(o * 7 + c), x / cell, y / cell);
          norm += amp;
        }
        im.at(x, y, c) = float(s / norm);
      }
  return im;
}

// F: a 3 × 3 emboss plus a tone curve, per channel, borders clamped.
inline FloatImage embossed(const FloatImage& in) {
  FloatImage out(in.width, in.height, in.channels);
  const auto at = [&](int x, int y, int c) {
    return in.at(std::clamp(x, 0, in.width - 1), std::clamp(y, 0, in.height - 1), c);
  };
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x)
      for (int c = 0; c < in.channels; ++c) {
        const double e = 0.5 + 2.0 * (at(x + 1, y + 1, c) - at(x - 1, y - 1, c)) + 0.3 * (at(x, y, c) - 0.5);
        out.at(x, y, c) = float(std::clamp(e * e, 0.0, 1.0));
      }
  return out;
}

inline FloatImage crop(const FloatImage& in, int x0, int y0, int w, int h) {
  FloatImage out(w, h, in.channels);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < in.channels; ++c) out.at(x, y, c) = in.at(x0 + x, y0 + y, c);
  return out;
}

// Peak signal-to-noise ratio (peak 1) over the pixels where mask(x, y).
template <class Mask>
double psnr(const FloatImage& a, const FloatImage& b, Mask mask) {
  double se = 0;
  std::size_t n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      if (!mask(x, y)) continue;
      for (int c = 0; c < a.channels; ++c) {
        const double d = double(a.at(x, y, c)) - b.at(x, y, std::min(c, b.channels - 1));
        se += d * d, ++n;
      }
    }
  return n == 0 || se == 0 ? 99.0 : 10 * std::log10(double(n) / se);
}
inline double psnr(const FloatImage& a, const FloatImage& b) {
  return psnr(a, b, [](int, int) { return true; });
}

}  // namespace photic::test

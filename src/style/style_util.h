// Internal: small helpers the style stage's images share.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "photic/core/error.h"

namespace photic::style_detail {

// The largest image side the stage makes (a 16384² RGBA image is 1 GiB).
inline constexpr int kMaxImageSide = 16384;

// A component in [0, 1] as its byte, round(255 v); NaN becomes 0.
inline std::uint8_t toByte(double v) {
  return std::uint8_t(std::lround((v > 0 ? std::min(v, 1.0) : 0.0) * 255.0));
}

inline void checkImageSize(const char* what, int width, int height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    throw ParameterError(std::string(what) + ": size " + std::to_string(width) + " x " + std::to_string(height) +
                         " (each side must be in [1, " + std::to_string(kMaxImageSide) + "])");
}

}  // namespace photic::style_detail

// The synthesis stage's images (SPEC §6): float samples in [0, 1], one
// (luminance) or three (RGB) interleaved channels, row-major from the
// top-left. Image analogies compare neighbourhoods of such images and blend
// pyramid levels, which 8-bit RGBA (core/RasterImage.h) cannot hold.
#pragma once
#include <cstddef>
#include <vector>

#include "photic/core/RasterImage.h"

namespace photic {

struct FloatImage {
  int width = 0, height = 0, channels = 0;
  std::vector<float> data;  // width * height * channels

  FloatImage() = default;
  FloatImage(int w, int h, int c) : width(w), height(h), channels(c), data(std::size_t(w) * std::size_t(h) * std::size_t(c), 0.0f) {}
  bool empty() const { return width <= 0 || height <= 0 || channels <= 0; }
  std::size_t index(int x, int y, int c = 0) const {
    return (std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels) + std::size_t(c);
  }
  float& at(int x, int y, int c = 0) { return data[index(x, y, c)]; }
  float at(int x, int y, int c = 0) const { return data[index(x, y, c)]; }
};

// Which samples synthesis works on: Luminance (Y = 0.2126 R + 0.7152 G +
// 0.0722 B of the sRGB values, one channel) or Colour (R, G, B).
enum class ColourMode { Luminance, Colour };

// RGBA → FloatImage (alpha dropped: composited over white first, as a
// drawing on paper is seen).
FloatImage toFloatImage(const RasterImage& image, ColourMode mode);
// FloatImage (1 or 3 channels, clamped to [0, 1]) → opaque RGBA; one
// channel becomes grey.
RasterImage toRasterImage(const FloatImage& image);
// Y of a 3-channel image (a 1-channel image is returned as is).
FloatImage luminanceOf(const FloatImage& image);

}  // namespace photic

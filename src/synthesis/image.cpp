#include "photic/synthesis/image.h"

#include <algorithm>
#include <cmath>

#include "photic/core/error.h"

namespace photic {

namespace {

float luminance(float r, float g, float b) { return 0.2126f * r + 0.7152f * g + 0.0722f * b; }

std::uint8_t toByte(float v) { return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

}  // namespace

FloatImage toFloatImage(const RasterImage& image, ColourMode mode) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
    throw ParameterError("synthesis image: " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                         " with " + std::to_string(image.rgba.size()) + " bytes is not an RGBA image");
  const int channels = mode == ColourMode::Luminance ? 1 : 3;
  FloatImage out(image.width, image.height, channels);
  const std::size_t n = std::size_t(image.width) * std::size_t(image.height);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = &image.rgba[4 * i];
    const float a = p[3] / 255.0f;
    float rgb[3];
    for (int c = 0; c < 3; ++c) rgb[c] = (p[c] / 255.0f) * a + (1 - a);  // over white
    if (channels == 1) out.data[i] = luminance(rgb[0], rgb[1], rgb[2]);
    else
      for (int c = 0; c < 3; ++c) out.data[3 * i + std::size_t(c)] = rgb[c];
  }
  return out;
}

RasterImage toRasterImage(const FloatImage& image) {
  if (image.channels != 1 && image.channels != 3)
    throw ParameterError("synthesis image: " + std::to_string(image.channels) + " channels (expected 1 or 3)");
  RasterImage out;
  out.width = image.width;
  out.height = image.height;
  const std::size_t n = std::size_t(image.width) * std::size_t(image.height);
  out.rgba.resize(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c)
      out.rgba[4 * i + std::size_t(c)] =
          toByte(image.data[i * std::size_t(image.channels) + std::size_t(image.channels == 1 ? 0 : c)]);
    out.rgba[4 * i + 3] = 255;
  }
  return out;
}

FloatImage luminanceOf(const FloatImage& image) {
  if (image.channels == 1) return image;
  if (image.channels != 3)
    throw ParameterError("synthesis image: " + std::to_string(image.channels) + " channels (expected 1 or 3)");
  FloatImage out(image.width, image.height, 1);
  for (std::size_t i = 0; i < out.data.size(); ++i)
    out.data[i] = luminance(image.data[3 * i], image.data[3 * i + 1], image.data[3 * i + 2]);
  return out;
}

}  // namespace photic

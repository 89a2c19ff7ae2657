#include <algorithm>
#include <array>

#include "photic/core/RasterImage.h"

namespace photic {

RasterImage rasterFromChannels(const std::uint8_t* samples, int width, int height, int channels, int alphaChannel) {
  RasterImage image;
  image.width = width;
  image.height = height;
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  image.rgba.resize(pixels * 4);
  // Which stored sample becomes R, G and B: the colour channels in order,
  // skipping the alpha channel; grey (one or two colour channels) repeats the first.
  std::array<int, 3> colour{};
  int colours = 0;
  for (int c = 0; c < channels && colours < 3; ++c)
    if (c != alphaChannel) colour[std::size_t(colours++)] = c;
  if (colours < 3) colour = {colour[0], colour[0], colour[0]};
  const bool hasAlpha = alphaChannel >= 0 && alphaChannel < channels;
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint8_t* s = samples + i * std::size_t(channels);
    std::uint8_t* d = image.rgba.data() + i * 4;
    for (int k = 0; k < 3; ++k) d[k] = s[colour[std::size_t(k)]];
    d[3] = hasAlpha ? s[alphaChannel] : 255;
  }
  return image;
}

}  // namespace photic

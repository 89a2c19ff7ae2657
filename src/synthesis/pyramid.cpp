#include "photic/synthesis/pyramid.h"

#include <algorithm>
#include <cmath>

#include "photic/core/error.h"

namespace photic {

namespace {

constexpr float kBinomial[5] = {1 / 16.f, 4 / 16.f, 6 / 16.f, 4 / 16.f, 1 / 16.f};

// One level down: blur along x at the kept columns, then along y at the kept rows.
FloatImage reduce(const FloatImage& in) {
  const int w = (in.width + 1) / 2, h = (in.height + 1) / 2, c = in.channels;
  FloatImage rows(w, in.height, c);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < c; ++k) {
        float s = 0;
        for (int t = -2; t <= 2; ++t) s += kBinomial[t + 2] * in.at(std::clamp(2 * x + t, 0, in.width - 1), y, k);
        rows.at(x, y, k) = s;
      }
  FloatImage out(w, h, c);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < c; ++k) {
        float s = 0;
        for (int t = -2; t <= 2; ++t) s += kBinomial[t + 2] * rows.at(x, std::clamp(2 * y + t, 0, in.height - 1), k);
        out.at(x, y, k) = s;
      }
  return out;
}

}  // namespace

std::vector<FloatImage> gaussianPyramid(const FloatImage& image, int levels) {
  if (image.empty()) throw ParameterError("pyramid: empty image");
  if (levels < 1 || levels > maximumLevels(image.width, image.height))
    throw ParameterError("pyramid levels: " + std::to_string(levels) + " (must be in 1.." +
                         std::to_string(maximumLevels(image.width, image.height)) + " for " +
                         std::to_string(image.width) + " x " + std::to_string(image.height) + ")");
  std::vector<FloatImage> out{image};
  for (int k = 1; k < levels; ++k) out.push_back(reduce(out.back()));
  return out;
}

int automaticLevels(int width, int height, int minSide, int maxLevels) {
  int levels = 1, side = std::min(width, height);
  while (levels < maxLevels && (side + 1) / 2 >= minSide) side = (side + 1) / 2, ++levels;
  return levels;
}

int maximumLevels(int width, int height) {
  const int side = std::max(1, std::min(width, height));
  return 1 + int(std::floor(std::log2(double(side))));
}

}  // namespace photic

// Synthetic photographs with known edges: shapes of flat grey on a flat
// background, anti-aliased by 4 × 4 supersampling, so an edge lies where the
// shape's boundary is, at any size; and the checks the photo tests share.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "photic/core/RasterImage.h"
#include "photic/core/error.h"
#include "photic/core/vec.h"
#include "photic/photo/edges.h"

namespace photic::testing {

inline RasterImage flatImage(int width, int height, double grey) {
  RasterImage image;
  image.width = width;
  image.height = height;
  const auto v = std::uint8_t(std::lround(std::clamp(grey, 0.0, 1.0) * 255));
  image.rgba.assign(std::size_t(width) * std::size_t(height) * 4, v);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

// Paints grey where inside(x, y) holds (continuous coordinates, pixel (i, j)
// covering [i, i+1] × [j, j+1]), weighted by the pixel's covered fraction.
inline void paint(RasterImage& image, double grey, const std::function<bool(double, double)>& inside) {
  for (int j = 0; j < image.height; ++j)
    for (int i = 0; i < image.width; ++i) {
      int covered = 0;
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) covered += inside(i + (a + 0.5) / 4, j + (b + 0.5) / 4);
      if (covered == 0) continue;
      std::uint8_t* p = image.rgba.data() + (std::size_t(j) * std::size_t(image.width) + std::size_t(i)) * 4;
      for (int k = 0; k < 3; ++k) {
        const double mixed = (p[k] / 255.0) * (1 - covered / 16.0) + grey * covered / 16.0;
        p[k] = std::uint8_t(std::lround(mixed * 255));
      }
    }
}

inline void paintDisk(RasterImage& image, double grey, Vec2 centre, double radius) {
  paint(image, grey, [=](double x, double y) { return std::hypot(x - centre.x, y - centre.y) <= radius; });
}

inline void paintRectangle(RasterImage& image, double grey, Vec2 lo, Vec2 hi) {
  paint(image, grey, [=](double x, double y) { return x >= lo.x && x <= hi.x && y >= lo.y && y <= hi.y; });
}

// The triangle a, b, c (either winding).
inline void paintTriangle(RasterImage& image, double grey, Vec2 a, Vec2 b, Vec2 c) {
  const auto side = [](Vec2 p, Vec2 q, double x, double y) {
    return (q.x - p.x) * (y - p.y) - (q.y - p.y) * (x - p.x);
  };
  paint(image, grey, [=](double x, double y) {
    const double s1 = side(a, b, x, y), s2 = side(b, c, x, y), s3 = side(c, a, x, y);
    return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
  });
}

// Adds uniform noise of ±amplitude (grey units), seeded.
inline void addNoise(RasterImage& image, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    image.rgba[i] = std::uint8_t(std::clamp(std::lround(image.rgba[i] + 255 * u(rng)), 0L, 255L));
  }
}

// A scene of several shapes at scale k (k = 1: 320 × 240).
inline RasterImage shapesScene(double k) {
  RasterImage image = flatImage(int(std::lround(320 * k)), int(std::lround(240 * k)), 0.9);
  paintDisk(image, 0.2, Vec2(90 * k, 80 * k), 45 * k);
  paintRectangle(image, 0.45, Vec2(170 * k, 40 * k), Vec2(290 * k, 110 * k));
  paintTriangle(image, 0.1, Vec2(60 * k, 220 * k), Vec2(150 * k, 140 * k), Vec2(230 * k, 215 * k));
  return image;
}

inline double chainLength(const EdgeChain& c) {
  double length = 0;
  for (std::size_t i = 1; i < c.points.size(); ++i) length += norm(c.points[i] - c.points[i - 1]);
  if (c.closed && c.points.size() > 2) length += norm(c.points.front() - c.points.back());
  return length;
}

// call() throws ParameterError with a one-line message naming `field`.
template <class Call>
void expectParameterErrorNaming(Call&& call, const std::string& field) {
  try {
    call();
    ADD_FAILURE() << "expected ParameterError for " << field;
  } catch (const ParameterError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(field), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

}  // namespace photic::testing

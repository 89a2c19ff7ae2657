// Strokes and image measurements shared by the media, pencil and paper tests
// (SPEC §5.6).
#pragma once
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "photic/core/RasterImage.h"
#include "photic/core/error.h"
#include "photic/dbsc/bspline.h"
#include "photic/style/media.h"

namespace photic::test {

constexpr double kPi = 3.14159265358979323846;

// A cubic DBSC along the segment a → b with n >= 4 control disks evenly
// spaced (uniform knots) and the given radius at each.
inline DiskBSpline segmentCurve(Vec2 a, Vec2 b, const std::vector<double>& radii) {
  DiskBSpline c;
  c.degree = 3;
  const int n = int(radii.size());
  for (int i = 0; i < n; ++i) c.disks.push_back({a + (b - a) * (double(i) / (n - 1)), radii[std::size_t(i)]});
  c.knots.assign(4, 0.0);
  for (int j = 1; j <= n - 4; ++j) c.knots.push_back(double(j) / (n - 3));
  c.knots.insert(c.knots.end(), 4, 1.0);
  return c;
}

inline DiskBSpline constantSegment(Vec2 a, Vec2 b, double radius, int disks = 6) {
  return segmentCurve(a, b, std::vector<double>(std::size_t(disks), radius));
}

inline MediaStroke strokeOf(DiskBSpline curve, Medium medium, Vec3 colour = {0, 0, 0}, double opacity = 1,
                            std::uint64_t seed = 7) {
  return {.curve = std::move(curve), .medium = medium, .colour = colour, .opacity = opacity, .seed = seed};
}

inline MediaOptions optionsOf(int width, int height, const Paper* paper = nullptr) {
  return {.width = width, .height = height, .scale = 1, .paper = paper};
}

inline const std::uint8_t* pixel(const RasterImage& image, int x, int y) {
  return &image.rgba[(std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 4];
}
inline int alphaAt(const RasterImage& image, int x, int y) { return pixel(image, x, y)[3]; }

// Σ alpha / 255 over the image: the covered area in pixels.
inline double alphaSum(const RasterImage& image) {
  double sum = 0;
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) sum += image.rgba[i] / 255.0;
  return sum;
}

// The message of the ParameterError that f throws (a test failure if it
// throws none), checked to be one non-empty line.
template <class F>
std::string parameterErrorOf(F&& f) {
  try {
    f();
  } catch (const ParameterError& e) {
    const std::string message = e.what();
    EXPECT_FALSE(message.empty());
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    return message;
  }
  ADD_FAILURE() << "no ParameterError thrown";
  return "";
}

}  // namespace photic::test

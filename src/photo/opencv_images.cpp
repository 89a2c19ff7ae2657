#include "opencv_images.h"

#include <cstdint>
#include <string>

#include "../core/parallel.h"
#include "photic/core/error.h"

namespace photic::detail {

void checkImage(const RasterImage& image, const char* what) {
  const std::string name(what);
  if (image.width < 1 || image.height < 1)
    throw ParameterError(name + ": empty image (" + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + ")");
  if (image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
    throw ParameterError(name + ": " + std::to_string(image.rgba.size()) + " bytes of RGBA for " +
                         std::to_string(image.width) + "x" + std::to_string(image.height) + " pixels");
}

namespace {

inline std::uint8_t overWhite(std::uint8_t c, std::uint8_t a) {
  return std::uint8_t((unsigned(c) * a + 255u * (255u - a) + 127u) / 255u);
}

// Runs body(row) for every row; each row is written by one iteration only.
template <class F>
void forEachRow(int height, F&& body) {
  parallelFor(std::size_t(height), 16, [&](std::size_t y) { body(int(y)); });
}

}  // namespace

cv::Mat bgrOverWhite(const RasterImage& image) {
  cv::Mat out(image.height, image.width, CV_8UC3);
  forEachRow(image.height, [&](int y) {
    const std::uint8_t* s = image.rgba.data() + std::size_t(y) * std::size_t(image.width) * 4;
    std::uint8_t* d = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < image.width; ++x, s += 4, d += 3) {
      d[0] = overWhite(s[2], s[3]);
      d[1] = overWhite(s[1], s[3]);
      d[2] = overWhite(s[0], s[3]);
    }
  });
  return out;
}

cv::Mat luminanceOverWhite(const RasterImage& image) {
  cv::Mat out(image.height, image.width, CV_32FC1);
  forEachRow(image.height, [&](int y) {
    const std::uint8_t* s = image.rgba.data() + std::size_t(y) * std::size_t(image.width) * 4;
    float* d = out.ptr<float>(y);
    for (int x = 0; x < image.width; ++x, s += 4) {
      const float r = overWhite(s[0], s[3]), g = overWhite(s[1], s[3]), b = overWhite(s[2], s[3]);
      d[x] = (0.2126f * r + 0.7152f * g + 0.0722f * b) * (1.0f / 255.0f);
    }
  });
  return out;
}

RasterImage rasterFromMat(const cv::Mat& m) {
  RasterImage image;
  image.width = m.cols;
  image.height = m.rows;
  image.rgba.resize(std::size_t(m.cols) * std::size_t(m.rows) * 4);
  const bool grey = m.type() == CV_8UC1;
  forEachRow(m.rows, [&](int y) {
    const std::uint8_t* s = m.ptr<std::uint8_t>(y);
    std::uint8_t* d = image.rgba.data() + std::size_t(y) * std::size_t(m.cols) * 4;
    for (int x = 0; x < m.cols; ++x, d += 4) {
      if (grey) {
        d[0] = d[1] = d[2] = s[x];
        d[3] = 255;
      } else {
        for (int k = 0; k < 4; ++k) d[k] = s[4 * x + k];
      }
    }
  });
  return image;
}

}  // namespace photic::detail

// Internal to src/photo: RasterImage ↔ cv::Mat. Every OpenCV call of the
// stage holds detail::openCvMutex() (core/opencv_lock.h).
#pragma once
#include <opencv2/core.hpp>

#include "../core/opencv_lock.h"
#include "photic/core/RasterImage.h"

namespace photic::detail {

// ParameterError "<what>: ..." unless 1 <= width, height and rgba holds
// 4 · width · height bytes.
void checkImage(const RasterImage& image, const char* what);

// Straight alpha composited over white, as paper shows through a photograph
// with holes: c' = (a c + (255 − a) 255) / 255.
// CV_8UC3 in OpenCV's BGR order.
cv::Mat bgrOverWhite(const RasterImage& image);
// CV_32FC1 luminance in [0, 1] of the gamma-encoded colour (Rec. 709 weights:
// Y = 0.2126 R + 0.7152 G + 0.0722 B).
cv::Mat luminanceOverWhite(const RasterImage& image);

// The RasterImage of a CV_8UC1 matrix (grey spread to RGB, opaque) or of a
// CV_8UC4 one (RGBA as stored).
RasterImage rasterFromMat(const cv::Mat& m);

}  // namespace photic::detail

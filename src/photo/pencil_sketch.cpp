// pencilSketchBaseline (pencil_sketch.h): cv::pencilSketch, OpenCV photo module.
#include "photic/photo/pencil_sketch.h"

#include <opencv2/photo.hpp>

#include <cmath>
#include <string>

#include "../core/number_text.h"
#include "opencv_images.h"
#include "photic/core/error.h"

namespace photic {

namespace {

// The ranges OpenCV documents for pencilSketch: (0, hi].
void requireRange(double v, const char* field, double hi) {
  if (!std::isfinite(v) || v <= 0 || v > hi)
    throw ParameterError(std::string("pencil sketch parameter ") + field + " must be in (0, " +
                         detail::numberText(hi) + "] (got " + detail::numberText(v) + ")");
}

}  // namespace

RasterImage pencilSketchBaseline(const RasterImage& image, const PencilSketchParameters& params) {
  requireRange(params.sigmaS, "sigmaS", 200);
  requireRange(params.sigmaR, "sigmaR", 1);
  requireRange(params.shadeFactor, "shadeFactor", 0.1);
  detail::checkImage(image, "pencilSketchBaseline");
  const cv::Mat bgr = detail::bgrOverWhite(image);
  cv::Mat grey, colour;
  {
    const std::lock_guard<std::mutex> lock(detail::openCvMutex());
    cv::pencilSketch(bgr, grey, colour, float(params.sigmaS), float(params.sigmaR), float(params.shadeFactor));
  }
  return detail::rasterFromMat(grey);
}

}  // namespace photic

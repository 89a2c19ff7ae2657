// The baseline `--from-image` is compared with (docs/photo.md): OpenCV's
// pencil sketch (Gastal & Oliveira's domain transform, normalized-convolution
// filter, with a pencil texture; cv::pencilSketch of the photo module).
#pragma once
#include "photic/core/RasterImage.h"

namespace photic {

// cv::pencilSketch's parameters, OpenCV's defaults: sigma_s the spatial extent
// of the edge-preserving filter (pixels, (0, 200]), sigma_r its range extent
// (colour distance, (0, 1]), shade_factor the strength of the pencil shading
// ((0, 0.1]).
struct PencilSketchParameters {
  double sigmaS = 60, sigmaR = 0.07, shadeFactor = 0.02;
};

// The grey pencil sketch of the image (alpha composited over white first),
// as an opaque RGBA image with R = G = B. Throws ParameterError for a
// parameter outside its range or an inconsistent image.
RasterImage pencilSketchBaseline(const RasterImage& image, const PencilSketchParameters& params = {});

}  // namespace photic

// Edges of a photograph as chains of points: the 2D lines `--from-image`
// draws (docs/photo.md). Luminance → Gaussian blur → Sobel gradient → Canny
// (OpenCV, L2 gradient, hysteresis) → the edge pixels linked into chains.
//
// Scale: every length below is in pixels of a 1024 px wide image and is
// multiplied by s = width / 1024 before use, so one photograph at two sizes
// gives the same drawing, scaled. Gradients are measured the same way: with
// Y the luminance in [0, 1] after the blur, the gradient magnitude is
//
//     g = s · |∇Y|        (∇ by the 3×3 Sobel operator divided by 8)
//
// in luminance per pixel of the 1024 px image, so a step of contrast c
// blurred by σ gives g = c / (√(2π) σ) at its centre at any image size
// (the default σ = 2: a black–white step peaks at g ≈ 0.20).
#pragma once
#include <vector>

#include "photic/core/RasterImage.h"
#include "photic/core/vec.h"

namespace photic {

struct EdgeParameters {
  // Standard deviation of the Gaussian blur before the gradient (px at 1024
  // width); 0: no blur.
  double blurSigma = 2.0;
  // Canny's hysteresis thresholds on g (above): pixels with g >= high start
  // edges, pixels with g >= low continue them. highThreshold = 0: automatic,
  // Otsu's threshold of the histogram of g over the image (the level that
  // best splits "flat" from "edge" pixels), at least 0.02 (a contrast of
  // 0.1) and at least lowThreshold. lowThreshold = 0: lowRatio · high.
  double lowThreshold = 0, highThreshold = 0;
  double lowRatio = 0.4;
  // Chains of fewer pixels are dropped, and branches of fewer pixels from a
  // junction to a free end (spurs) are cut off, shortest first, while the
  // junction keeps two others (px at 1024 width, at least 2 at any size).
  int minChainPixels = 32;
  // Standard deviation, along the chain, of the smoothing of the points (px
  // at 1024 width): round(2 σ²) passes of the [1 2 1]/4 filter (each adds
  // variance 1/2), ends of open chains fixed; 0: pixel centres as traced.
  double smoothing = 2.0;
  // Good continuation at a junction: the two branches with the smallest
  // turning angle (directions read 8 px at 1024 width along each) continue
  // each other when it is at most this (degrees); then the next pair; the
  // rest end there.
  double continuationDegrees = 50;
  // Bridge gaps: a single missing pixel after a free end (Canny leaves the
  // pixel out where edges meet or turn sharply) is filled whatever the
  // directions; then free chain ends at most gapPixels apart (px at 1024
  // width, never less than 2.9 px) are joined, closest first, when each
  // points at the other within continuationDegrees; a chain whose two ends
  // are joined so is closed.
  bool linkGaps = true;
  double gapPixels = 4;
};

// Throws ParameterError naming the first field out of range: blurSigma,
// smoothing, gapPixels outside [0, 100]; a threshold outside [0, 10];
// lowThreshold > highThreshold with both given; lowRatio outside [0, 1];
// minChainPixels < 1; continuationDegrees outside [0, 180]; NaN anywhere.
void validate(const EdgeParameters& p);

struct EdgeChain {
  // Pixel centres (pixel (i, j) is the point (i + 0.5, j + 0.5), y down),
  // subpixel after smoothing; consecutive points are neighbouring pixels,
  // or the two sides of a junction or a linked gap (a few pixels apart).
  std::vector<Vec2> points;
  // Per point: g at the traced pixel over the 95th percentile of g at all
  // Canny edge pixels of the image, clipped to [0, 1].
  std::vector<double> strength;
  bool closed = false;  // the last point joins the first (which is not repeated)
};

// The edge chains of the image (alpha composited over white first).
// Deterministic: the same image and parameters give the same chains in the
// same order for any thread count. Order, by the traced pixels (before
// smoothing): an open chain runs from its end first in raster order, a
// closed one starts at its pixel first in raster order, and chains are
// sorted lexicographically by their pixels' raster indices. Throws
// ParameterError for bad parameters or an inconsistent image
// (width or height < 1, rgba.size() != 4 · width · height).
std::vector<EdgeChain> edgeChains(const RasterImage& image, const EdgeParameters& params = {});

}  // namespace photic

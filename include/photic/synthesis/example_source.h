// A, the unfiltered example, when the user gives only the style example A′
// (SPEC §6: "an edge-preserving smoothing (anisotropic diffusion or a
// similar smart blur)"). A should keep A′'s tone and its big shapes and lose
// the strokes, so that matching A against B compares shading, not hatching.
// docs/synthesis.md ("The example source") gives the measurements behind the default.
#pragma once
#include "photic/synthesis/image.h"

namespace photic {

enum class ExampleSmoothing {
  // Perona–Malik diffusion whose conductance reads the gradient of a
  // Gaussian-smoothed image (Catté et al. 1992): strokes finer than
  // strokeScale do not stop it, tone edges wider than that do. The default.
  Diffusion,
  // OpenCV's domain-transform filter (Gastal & Oliveira 2011,
  // cv::edgePreservingFilter) on the 8-bit image, kept for comparison.
  DomainTransform,
};

struct ExampleSourceParameters {
  ExampleSmoothing method = ExampleSmoothing::Diffusion;
  // Diffusion: explicit steps (1 … 2000) of size timeStep ((0, 0.25], the
  // stable range of the 4-neighbour scheme); kappa (> 0) the edge contrast,
  // in luminance per pixel of the smoothed image, above which diffusion
  // stops; strokeScale (σ in pixels, (0, 64]) about the spacing of the
  // strokes to remove.
  int iterations = 60;
  double timeStep = 0.25;
  double kappa = 0.04;
  double strokeScale = 3;
  // DomainTransform: recursive (false) or normalized-convolution (true)
  // filter, sigmaS the spatial extent in pixels ((0, 200]), sigmaR the range
  // extent ((0, 1]).
  bool normalizedConvolution = false;
  double sigmaS = 60;
  double sigmaR = 0.4;
};

// A for the style example aPrime (1 or 3 channels): the same size and
// channels. Throws ParameterError naming the field for a bad parameter or
// image.
FloatImage exampleSource(const FloatImage& aPrime, const ExampleSourceParameters& p = {});

}  // namespace photic

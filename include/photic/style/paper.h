// Paper for the media of SPEC §5.6: a tileable height field (the paper's
// tooth) that pencil, charcoal and the brushes read, and the opaque paper
// image the output stage draws the media over.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "photic/core/RasterImage.h"
#include "photic/core/vec.h"

namespace photic {

// heights: width × height texels, row-major from the top-left, each in
// [0, 1] (1: the top of the tooth, 0: the deepest valley). The field tiles:
// texel (x, y) is (x mod width, y mod height). reflectance: the colour of
// the paper's top, components in [0, 1] (the bytes' scale, as the output
// stage's colours). grainShading: how much a valley darkens the paper image,
// colour = reflectance · (1 − grainShading · (1 − h)); proceduralPaper and
// paperFromImage set 0.03 + 0.05 · roughness (the grain shows, faintly).
struct Paper {
  int width = 0, height = 0;
  std::vector<float> heights;
  Vec3 reflectance{0.97, 0.96, 0.93};
  double grainShading = 0.1;
};

// The paper generator's knobs (texel units):
//   roughness in [0, 1]: heights span [1 − roughness, 1] (0: a flat sheet);
//   grain > 0: the size of the finest tooth in texels;
//   fibres >= 0: fibre streaks per 1000 texels² (thin ridges, a third of
//     them grooves, 8–40 texels long, gently curving: the felt of the sheet);
//   size >= 8: the square tile's side.
struct PaperParameters {
  double roughness = 0.6;
  double grain = 1.5;
  double fibres = 1.0;
  int size = 512;
};

// "smooth" (roughness 0.3, grain 1, fibres 0.5), "medium" (0.6, 1.5, 1),
// "rough" (1, 2, 1.5); ParameterError listing the names otherwise.
PaperParameters paperParameters(const std::string& kind);

// A tileable procedural paper. n = four octaves of value noise at cells
// grain · 2^k (k = 0..3, amplitudes 1, 0.7, 0.35, 0.15) over a domain warp
// (bumps not shaped by the lattice), plus 0.45 × noise stretched 8 : 1 along
// x (the felt's direction), percentile-normalised (below), plus the fibres,
// normalised again and skewed up, n^0.7 (paper is a plateau with pits); then
// h = 1 − roughness · (1 − n). Every octave has a whole number of cells per
// tile, so the tile wraps without a seam. Deterministic for a seed. Throws
// ParameterError naming a bad field.
Paper proceduralPaper(const PaperParameters& params, std::uint64_t seed);
Paper proceduralPaper(const std::string& kind, std::uint64_t seed);

// A paper from a scanned or painted tile (e.g. the bundled assets/papers/):
// h = 1 − roughness · (1 − Y'), Y' the pixel's luminance (Rec. 709 weights of
// the bytes / 255) normalised over the image, its 0.5th and 99.5th
// percentiles to 0 and 1, clamped (a uniform image gives h = 1). The image
// is taken to tile. Throws ParameterError for an image of size 0, one whose
// byte count is not 4 · width · height, or a roughness outside [0, 1].
Paper paperFromImage(const RasterImage& image, double roughness = 1.0);

// The height at texel coordinates (x, y) (texel centres at integers),
// bilinear between texels, wrapping.
double paperHeight(const Paper& paper, double x, double y);

// The height under drawing pixel (px, py) when the tile is scaled by `scale`
// (one texel spans `scale` pixels; scale = drawing width / 1024 so that the
// grain looks the same at every size): paperHeight((px + 0.5) / scale − 0.5,
// (py + 0.5) / scale − 0.5). Media and paperImage read the paper this way,
// so a pencil's grain lies on the background's grain.
double paperHeightAtPixel(const Paper& paper, int px, int py, double scale);

// The opaque paper background at the drawing's size: each pixel
// reflectance · (1 − grainShading · (1 − h)) with h = paperHeightAtPixel.
// Throws ParameterError for an empty paper, a size below 1 or a scale not > 0.
RasterImage paperImage(const Paper& paper, int width, int height, double scale);

// Checks a paper (size >= 1, heights.size() == width · height, every height
// in [0, 1], reflectance in [0, 1], grainShading in [0, 1]); throws
// ParameterError naming `what` and the field.
void validatePaper(const Paper& paper, const std::string& what = "paper");

}  // namespace photic

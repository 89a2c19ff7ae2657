// Artistic media on disk B-spline strokes (SPEC §5.6, dissertation 6.3–6.4):
// each stroke's interior is triangulated over its (t, u) parameterisation
// (SPEC §5.3), its medium's texture is read there as an alpha map, and the
// marks are composited in order by the medium's rule into one image with
// straight alpha that the output stage draws over the paper.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "photic/core/RasterImage.h"
#include "photic/core/vec.h"
#include "photic/dbsc/bspline.h"
#include "photic/style/paper.h"
#include "photic/style/pencil.h"

namespace photic {

// Names: "ink", "dry-brush", "wet-brush", "thick-brush", "charcoal",
// "pencil". The parser throws ParameterError listing them.
enum class Medium { Ink, DryBrush, WetBrush, ThickBrush, Charcoal, Pencil };
std::string toString(Medium medium);
Medium mediumFromString(const std::string& name);

// How a mark combines with what is below it.
enum class Compositing { Over, Replace, Add, Min };
std::string toString(Compositing rule);

// ink: Over; thick-brush: Replace (opaque paint, the later stroke covers);
// wet-brush: Add (pigment density accumulates); dry-brush, charcoal, pencil:
// Min (dry media: the darkest mark wins, so a line drawn twice, as sketchy
// rounds and overshoots do, keeps its tone instead of blackening where it
// crosses itself; the dissertation lists graphite among the dry media).
Compositing compositingOf(Medium medium);

// A pixel in straight (not premultiplied) alpha: colour components and
// alpha in [0, 1]. Alpha 0 is "nothing here" (its colour is not used).
struct MediaPixel {
  Vec3 colour;
  double alpha = 0;
};

// One mark over what is below. below = (C, A), mark = (c, a) as the
// texture gives it (a = texture alpha × opacity), k = the pixel's coverage
// by the stroke in [0, 1] (anti-aliasing), α = k a:
//   Over:    A' = α + A (1 − α),  C' = (α c + (1 − α) A C) / A'
//   Replace: A' = k a + (1 − k) A, C' = (k a c + (1 − k) A C) / A'
//            (fully covered: exactly the mark, whatever was below)
//   Add:     S = A + α, A' = min(1, S), C' = (A C + α c) / S
//            (densities add; the colour is their density-weighted mean)
//   Min:     the darker of the two over white paper wins whole, darkness
//            measured as Y = 1 − A (1 − lum(C)), lum with Rec. 709 weights:
//            (c, α) if 1 − α (1 − lum(c)) < 1 − A (1 − lum(C)), else (C, A)
// Where A' = 0 the result is (C, 0). Inputs are clamped to [0, 1].
MediaPixel compositePixel(Compositing rule, const MediaPixel& below, const MediaPixel& mark, double coverage);

// One stroke. colour: components in [0, 1] on the bytes' scale (the output
// stage's parseColor gives them), used as is: no transfer curve. opacity in
// [0, 1] multiplies the texture's alpha. grade: the pencil's (pencil only).
// pressure in [0, 1]: the pencil's and the charcoal's hand pressure (SPEC
// §5.6), for the dry brush how much paint the bristles give (less pressure,
// more skipping); the other media ignore it. seed: the stroke's texture
// (with MediaOptions::seed).
struct MediaStroke {
  DiskBSpline curve;
  Medium medium = Medium::Ink;
  Vec3 colour{0, 0, 0};
  double opacity = 1;
  PencilGrade grade = PencilGrade::HB;
  double pressure = 1;
  std::uint64_t seed = 0;
};

// width × height: the image (>= 1 each, at most 16384). scale > 0: the
// drawing width / 1024; texture features, the paper's texels and the jitter
// are sized for a 1024-pixel drawing and scaled by it, so every size looks
// alike. paper: the sheet pencil, charcoal and the brushes read (nullptr:
// a built-in smooth paper, proceduralPaper("smooth", 1)); it is not drawn
// (paperImage draws it). tolerance > 0: the triangulation's chord error in
// pixels (dbsc triangulate). seed: mixed with each stroke's seed. jitter
// >= 0 (d_rnd of 6.3.3, pixels at 1024 wide): every stroke point is shown
// displaced by independent uniform offsets in [−d, d] in x and y, d =
// jitter · scale, which makes lines "fluffy"; 0 draws them as they are.
struct MediaOptions {
  int width = 1024, height = 1024;
  double scale = 1;
  const Paper* paper = nullptr;
  double tolerance = 0.25;
  std::uint64_t seed = 1;
  double jitter = 0;
};

// Renders the strokes in order into an RGBA image with straight alpha,
// alpha 0 (bytes 0, 0, 0, 0) where no stroke is. Per stroke: triangulate
// (SPEC §5.3), rasterise with 16 samples per pixel (one in each row and
// column of a 16 × 16 sub-grid; coverage k = the covered fraction of the 16,
// the union of the stroke's triangles), read the
// texture at the pixel centre's stroke coordinates — s, the arc length along
// the centre curve in pixels (so a texture does not stretch with the
// parameterisation; in the caps s runs on past the ends along the end
// tangents) and u across (in the caps, the across component of the offset
// from the end disk's centre, over its radius) — and composite with
// compositingOf(medium). Pencil marks have alpha pencilMark(h, pressure, ρ,
// grade) × opacity with h the paper's height under the pixel
// (paperHeightAtPixel), ρ the fraction of the way from the centre line to
// the boundary. Textures are documented in docs/media.md.
// Bytes: round(255 v) of the final colour and alpha; the same for a fixed
// seed at any thread count. Throws ParameterError naming the option or the
// stroke (its index) and the field; control disks must lie within 10⁶
// pixels of the origin (centres and radii).
RasterImage renderMedia(const std::vector<MediaStroke>& strokes, const MediaOptions& options);

}  // namespace photic

// Internal: the media's procedural stroke textures (SPEC §5.6), read as
// alpha maps at a pixel's stroke coordinates (stroke_raster.h).
#pragma once
#include <cstdint>

#include "photic/style/media.h"
#include "stroke_raster.h"

namespace photic::style_detail {

// What a texture knows of its stroke and the sheet.
struct MarkContext {
  Medium medium = Medium::Ink;
  std::uint64_t seed = 0;  // the stroke's, mixed with the options'
  double length = 0;       // centre arc length, pixels
  double radius = 0;       // mean half width, pixels
  double scale = 1;        // drawing width / 1024: features are sized for 1024
  PencilGrade grade = PencilGrade::HB;
  double pressure = 1;
  const Paper* paper = nullptr;  // never null here
};

// The mark at one pixel: alpha in [0, 1] (before opacity and coverage), and
// the colour as colour · shade + highlight (impasto ridges; 1 and 0 for
// media without).
struct MarkSample {
  double alpha = 1, shade = 1, highlight = 0;
};

// The texture of ctx.medium at coordinates c, for drawing pixel (px, py)
// (where the paper is read).
MarkSample sampleMark(const MarkContext& ctx, const TextureCoords& c, int px, int py);

}  // namespace photic::style_detail

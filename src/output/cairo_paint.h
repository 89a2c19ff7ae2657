// The cairo painter the PNG rasteriser and the PDF writer share: one drawing
// order, one set of widths, caps, joins, dashes and fills, whatever the
// surface (an image surface in pixels, a PDF page scaled to points).
#pragma once
#include <cairo.h>

#include <memory>

#include "photic/output/Drawing.h"

namespace photic::detail {

// Cairo's image surfaces hold at most 32767 pixels a side; rasters are kept
// well inside that (and inside memory: 16384² RGBA is 1 GiB).
constexpr int kMaxRasterSide = 16384;

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using CairoSurface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using CairoContext = std::unique_ptr<cairo_t, ContextDeleter>;

// Size in 1..kMaxRasterSide and 4 bytes per pixel; throws ParameterError.
void checkImage(const RasterImage& image);

// Paints a validated drawing onto `cr` in the drawing's pixel coordinates
// (the caller sets any scale): the paper, or else a white background
// (Background::White; Transparent paints nothing), the underlay, then each
// layer: its polylines stroked one by one (round caps and joins, the layer's
// width and dashes, opacity = layer × polyline), then its media image at the
// layer's opacity if it has one, else its shapes filled one by one (nonzero
// rule, opacity = layer × shape). Images are straight alpha, premultiplied
// for cairo (c·a/255, rounded), and stretched over width × height (nearest
// filter at equal size, so pixels map onto themselves). Throws
// ParameterError when cairo fails.
void paintDrawing(cairo_t* cr, const Drawing& drawing, Background background);

}  // namespace photic::detail

// The 2D drawing every output writer reads: named layers of styled polylines
// in pixel coordinates (origin top-left, y down), over an optional raster
// underlay (a shaded render). The SVG and the PNG are both drawn from this one
// struct, so they always agree.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "photic/core/Camera.h"
#include "photic/core/RasterImage.h"  // the underlay; also what includers of this header have always got
#include "photic/core/vec.h"
#include "photic/lines/LineSet.h"

namespace photic {

struct Polyline2D {
  std::vector<Vec2> points;
  bool closed = false;
  // Multiplies the layer's opacity (fading by strength, a stroke's own
  // opacity); in [0, 1].
  double opacity = 1.0;
  // "#rrggbb" drawn instead of the layer's colour (strokes coloured one by
  // one to show a segmentation); empty: the layer's.
  std::string color;
};

struct LineStyle {
  std::string color = "#000000";  // #rrggbb
  double width = 1.5;             // pixels at the drawing's size
  double opacity = 1.0;
  bool dashed = false;

  bool operator==(const LineStyle&) const = default;
};

// A layer of lines or of strokes (the strokes stage's, one layer per
// segmentation level, e.g. "strokes K=90"): either way polylines in pixels,
// each with its own opacity and, optionally, colour.
struct DrawingLayer {
  std::string name;  // shown as the layer name in Inkscape, e.g. "pel" or "pel hidden"
  LineStyle style;
  std::vector<Polyline2D> polylines;
};

struct Drawing {
  int width = 1024, height = 1024;
  // Drawn below every layer, stretched over the drawing's width × height (at
  // the same size it maps pixel to pixel). The SVG gets it as its own bottom
  // layer "shading".
  std::optional<RasterImage> underlay;
  std::vector<DrawingLayer> layers;  // drawn in order: later layers on top
};

// Projects 3D polylines to pixels. Under perspective, parts behind the near
// plane are cut away (a polyline may split in two).
std::vector<Polyline2D> projectPolylines(const std::vector<Polyline>& lines, const Projector& projector);
// The same, every piece of lines[i] drawn at opacity[i] (opacity.size() == lines.size()).
std::vector<Polyline2D> projectPolylines(const std::vector<Polyline>& lines, const Projector& projector,
                                         const std::vector<double>& opacity);

// "#rrggbb" → components in [0,1]; throws ParameterError on anything else.
struct Rgb { double r = 0, g = 0, b = 0; };
Rgb parseColor(const std::string& hex);

// Dash and gap lengths in pixels for a dashed style. Both writers use it, so
// the SVG and the PNG show the same dashes.
struct DashPattern { double on = 0, off = 0; };
DashPattern dashPattern(const LineStyle& style);

// What every writer relies on: size >= 1, valid colours, finite widths >= 0,
// opacities in [0,1], finite points, an underlay (if any) of size >= 1 holding
// 4 bytes per pixel. Throws ParameterError naming the layer or the underlay.
void validateDrawing(const Drawing& drawing);

}  // namespace photic

// The 2D drawing every output writer reads: named layers of styled polylines
// and filled outlines (DBSC strokes, SPEC §5.2) in pixel coordinates (origin
// top-left, y down), each layer optionally with a media image (SPEC §5.6),
// over an optional raster underlay (a shaded render) and paper. The SVG, the
// PNG and the PDF are all drawn from this one struct, so they always agree.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "photic/core/Camera.h"
#include "photic/core/RasterImage.h"  // the underlay; also what includers of this header have always got
#include "photic/core/vec.h"
#include "photic/dbsc/outline.h"  // CubicBezier: the outlines of DBSC strokes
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

// A filled region bounded by closed contours of cubic Béziers: the outline of
// a DBSC stroke (outlineBeziers gives one contour; a closed DBSC has two, the
// outer and the inner ring in opposite orientations). Filled by the nonzero
// winding rule with no stroke: a point is inside when the contours wind
// round it a nonzero number of times in total, so a ring's hole stays empty
// and overlapping pieces of one outline are not cut out.
// Each contour is the path M p0 (C p1 p2 p3)… Z of its segments in order; a
// segment whose p0 is not the previous p3 is joined to it by a straight line,
// as Z joins the last p3 to the first p0. Empty contours draw nothing.
struct FilledShape {
  std::vector<std::vector<CubicBezier>> contours;
  // Multiplies the layer's opacity; in [0, 1].
  double opacity = 1.0;
  // "#rrggbb" filled instead of the layer's colour; empty: the layer's.
  std::string color;
};

// A layer of lines or of strokes (the strokes stage's, one layer per
// segmentation level, e.g. "strokes K=90"): polylines in pixels, each with
// its own opacity and, optionally, colour, then filled shapes.
// Media (SPEC §5.6): the style stage renders a layer's strokes with a medium
// (brush, charcoal, pencil) into a straight-alpha RGBA image, stretched over
// the drawing's width × height (at that size pixel for pixel). The raster
// writers (PNG, PDF) paint that image, at the layer's opacity, INSTEAD of
// filling the shapes: the texture is the look. The SVG keeps the shapes as
// vector paths and adds the image as a sub-layer "<name> media" only when
// mediaInSvg (an editable file without a large embedded picture by default).
struct DrawingLayer {
  std::string name;  // shown as the layer name in Inkscape, e.g. "pel" or "pel hidden"
  LineStyle style;
  std::vector<Polyline2D> polylines;
  // The {} initialisers keep brace-initialised layers ({name, style, {}})
  // free of missing-initialiser warnings.
  std::vector<FilledShape> shapes{};
  std::shared_ptr<const RasterImage> media{};
  bool mediaInSvg = false;
};

struct Drawing {
  int width = 1024, height = 1024;
  // Drawn below every layer, stretched over the drawing's width × height (at
  // the same size it maps pixel to pixel). The SVG gets it as its own bottom
  // layer "shading".
  std::optional<RasterImage> underlay;
  std::vector<DrawingLayer> layers;  // drawn in order: later layers on top
  // Paper (SPEC §5.6, the pencil's height field as an image): an opaque image
  // drawn first, instead of the flat background, stretched like the
  // underlay; the SVG gets it as its own bottom layer "paper". Shared, so
  // copies of a drawing do not copy its pixels.
  std::shared_ptr<const RasterImage> paper{};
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

// Dash and gap lengths in pixels for a dashed style. Every writer uses it, so
// the SVG, the PNG and the PDF show the same dashes.
struct DashPattern { double on = 0, off = 0; };
DashPattern dashPattern(const LineStyle& style);

// What every writer relies on: size >= 1, valid colours, finite widths >= 0,
// opacities in [0,1], finite points and control points; an underlay, paper
// and media (if any) of size >= 1 holding 4 bytes per pixel; paper opaque
// (alpha 255 everywhere). Throws ParameterError (one line) naming the layer
// (and the polyline or shape), the underlay or the paper.
void validateDrawing(const Drawing& drawing);

}  // namespace photic

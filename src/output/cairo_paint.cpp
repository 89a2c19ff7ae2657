#include "cairo_paint.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "photic/core/error.h"
#include "shape_path.h"

namespace photic::detail {

namespace {
// Cairo stores coordinates as 24.8 fixed point (about ±8.4 million pixels) and
// silently wraps beyond that; projected lines close to the near plane can get
// there, so they are cut to this square first (far outside any image).
constexpr double kCairoSafeBound = 1 << 21;
// Halvings of a Bézier that straddles the safe square's border before the
// remaining piece is taken as its chord: 60 halvings bring a piece of 2^81
// pixels (far beyond any projection) down to the square's size.
constexpr int kMaxSplitDepth = 60;

bool insideBound(Vec2 p) { return std::abs(p.x) <= kCairoSafeBound && std::abs(p.y) <= kCairoSafeBound; }

Vec2 clampToBound(Vec2 p) {
  return {std::clamp(p.x, -kCairoSafeBound, kCairoSafeBound), std::clamp(p.y, -kCairoSafeBound, kCairoSafeBound)};
}

// Liang–Barsky: the parameter range [t0, t1] of a + t (b - a) inside the safe
// square; false when the segment misses it.
bool clipSegment(Vec2 a, Vec2 b, double& t0, double& t1) {
  t0 = 0;
  t1 = 1;
  const Vec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x + kCairoSafeBound, kCairoSafeBound - a.x, a.y + kCairoSafeBound,
                       kCairoSafeBound - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  return t0 <= t1;
}

// One stroked path: its points and its arc length from the polyline's start,
// which becomes the dash offset so cut pieces keep the dash phase of the SVG.
struct Piece {
  std::vector<Vec2> points;
  double startLength = 0;
};

std::vector<Piece> clipToSafeBound(const Polyline2D& line) {
  std::vector<Piece> pieces;
  Piece current;
  const auto flush = [&] {
    if (current.points.size() >= 2) pieces.push_back(std::move(current));
    current = Piece{};
  };
  const std::size_t n = line.points.size();
  const std::size_t segments = line.closed ? n : n - 1;
  double length = 0;
  for (std::size_t k = 0; k < segments; ++k) {
    const Vec2 a = line.points[k], b = line.points[(k + 1) % n];
    const double segLength = norm(b - a);
    double t0, t1;
    if (!clipSegment(a, b, t0, t1)) {
      flush();
    } else {
      if (current.points.empty() || t0 > 0) {
        flush();
        current.points.push_back(a + (b - a) * t0);
        current.startLength = length + t0 * segLength;
      }
      current.points.push_back(a + (b - a) * t1);
      if (t1 < 1) flush();
    }
    length += segLength;
  }
  flush();
  return pieces;
}

void strokePath(cairo_t* cr, const std::vector<Vec2>& points, bool close) {
  cairo_new_path(cr);
  cairo_move_to(cr, points[0].x, points[0].y);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x, points[i].y);
  if (close) cairo_close_path(cr);
  cairo_stroke(cr);
}

void strokePolylines(cairo_t* cr, const DrawingLayer& layer, Rgb layerColor) {
  const LineStyle& style = layer.style;
  if (style.width <= 0 || style.opacity <= 0) return;
  cairo_set_line_width(cr, style.width);
  const DashPattern pattern = dashPattern(style);
  const double dashes[2] = {pattern.on, pattern.off};
  // Each polyline is stroked on its own, as SVG strokes each element: where
  // two lines of a translucent layer cross, the overlap is darker in both.
  for (const Polyline2D& line : layer.polylines) {
    if (line.points.size() < 2) continue;
    const Rgb c = line.color.empty() ? layerColor : parseColor(line.color);
    if (line.opacity != 1.0) cairo_set_source_rgba(cr, c.r, c.g, c.b, style.opacity * line.opacity);
    else cairo_set_source_rgba(cr, c.r, c.g, c.b, style.opacity);
    const bool safe = std::all_of(line.points.begin(), line.points.end(), insideBound);
    if (safe) {
      if (style.dashed) cairo_set_dash(cr, dashes, 2, 0);
      strokePath(cr, line.points, line.closed);
      continue;
    }
    for (const Piece& piece : clipToSafeBound(line)) {
      if (style.dashed) cairo_set_dash(cr, dashes, 2, piece.startLength);
      strokePath(cr, piece.points, false);
    }
  }
  cairo_set_dash(cr, nullptr, 0, 0);
}

// traceContours' sink for cairo. Inside the safe square the path is the
// shape's own. Outside it the path is mapped onto the square by the clamp
// P(x, y) = (clamp x, clamp y), the nearest point of the square: the straight
// homotopy from a point to P of it never enters the square's interior, so the
// winding number round every interior point (what the nonzero rule fills) is
// unchanged, and the image shows exactly the shape. A segment is clamped
// exactly (it is straight between the parameters where it crosses x = ±B or
// y = ±B); a Bézier piece whose control box misses the square is first
// replaced by its chord (both lie in that box, which holds no point of the
// square, so no winding number there changes).
struct CairoPathSink {
  cairo_t* cr;

  void moveTo(Vec2 p) const {
    const Vec2 q = clampToBound(p);
    cairo_move_to(cr, q.x, q.y);
  }
  void lineTo(Vec2 from, Vec2 to) const {
    double ts[4];
    int n = 0;
    const Vec2 d = to - from;
    for (const double bound : {-kCairoSafeBound, kCairoSafeBound}) {
      if (d.x != 0)
        if (const double t = (bound - from.x) / d.x; t > 0 && t < 1) ts[n++] = t;
      if (d.y != 0)
        if (const double t = (bound - from.y) / d.y; t > 0 && t < 1) ts[n++] = t;
    }
    std::sort(ts, ts + n);
    for (int i = 0; i < n; ++i) {
      const Vec2 q = clampToBound(from + d * ts[i]);
      cairo_line_to(cr, q.x, q.y);
    }
    const Vec2 q = clampToBound(to);
    cairo_line_to(cr, q.x, q.y);
  }
  void curveTo(const CubicBezier& b) const { curvePiece(b, 0); }
  void close(Vec2 from, Vec2 start) const {
    if (from.x != start.x || from.y != start.y) lineTo(from, start);
    cairo_close_path(cr);
  }

  void curvePiece(const CubicBezier& b, int depth) const {
    const double loX = std::min({b.p0.x, b.p1.x, b.p2.x, b.p3.x}), hiX = std::max({b.p0.x, b.p1.x, b.p2.x, b.p3.x});
    const double loY = std::min({b.p0.y, b.p1.y, b.p2.y, b.p3.y}), hiY = std::max({b.p0.y, b.p1.y, b.p2.y, b.p3.y});
    const double B = kCairoSafeBound;
    if (loX >= -B && hiX <= B && loY >= -B && hiY <= B) {
      cairo_curve_to(cr, b.p1.x, b.p1.y, b.p2.x, b.p2.y, b.p3.x, b.p3.y);
      return;
    }
    if (loX > B || hiX < -B || loY > B || hiY < -B || depth >= kMaxSplitDepth) {
      lineTo(b.p0, b.p3);
      return;
    }
    // de Casteljau at t = 1/2.
    const Vec2 a = (b.p0 + b.p1) * 0.5, m = (b.p1 + b.p2) * 0.5, c = (b.p2 + b.p3) * 0.5;
    const Vec2 am = (a + m) * 0.5, mc = (m + c) * 0.5, mid = (am + mc) * 0.5;
    curvePiece({b.p0, a, am, mid}, depth + 1);
    curvePiece({mid, mc, c, b.p3}, depth + 1);
  }
};

void fillShapes(cairo_t* cr, const DrawingLayer& layer, Rgb layerColor) {
  if (layer.style.opacity <= 0) return;
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  const CairoPathSink sink{cr};
  // One fill per shape, as the SVG has one <path> per shape: translucent
  // shapes that overlap are darker where they do.
  for (const FilledShape& shape : layer.shapes) {
    if (!hasPath(shape) || shape.opacity <= 0) continue;
    const Rgb c = shape.color.empty() ? layerColor : parseColor(shape.color);
    cairo_set_source_rgba(cr, c.r, c.g, c.b, layer.style.opacity * shape.opacity);
    cairo_new_path(cr);
    traceContours(shape.contours, sink);
    cairo_fill(cr);
  }
}

// Paints a straight-alpha image over what is there at `alpha`, stretched over
// the whole drawing. At equal sizes the nearest filter maps every pixel onto
// itself, so shading, media and lines register exactly and nothing is
// resampled.
void paintImage(cairo_t* cr, const RasterImage& image, int width, int height, double alpha) {
  checkImage(image);
  CairoSurface surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw ParameterError(std::string("image could not be prepared: ") +
                         cairo_status_to_string(cairo_surface_status(surface.get())));
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  const std::uint8_t* in = image.rgba.data();
  const auto premultiply = [](std::uint32_t v, std::uint32_t a) { return (v * a + 127) / 255; };
  for (int y = 0; y < image.height; ++y) {
    unsigned char* row = data + static_cast<std::ptrdiff_t>(y) * stride;
    for (int x = 0; x < image.width; ++x, in += 4) {
      const std::uint32_t a = in[3];
      const std::uint32_t px = (a << 24) | (premultiply(in[0], a) << 16) | (premultiply(in[1], a) << 8) |
                               premultiply(in[2], a);
      std::memcpy(row + 4 * x, &px, 4);
    }
  }
  cairo_surface_mark_dirty(surface.get());

  cairo_save(cr);
  const bool sameSize = image.width == width && image.height == height;
  cairo_scale(cr, static_cast<double>(width) / image.width, static_cast<double>(height) / image.height);
  cairo_set_source_surface(cr, surface.get(), 0, 0);
  cairo_pattern_t* pattern = cairo_get_source(cr);
  cairo_pattern_set_filter(pattern, sameSize ? CAIRO_FILTER_NEAREST : CAIRO_FILTER_GOOD);
  // Without padding a stretched image fades toward transparent at its border.
  cairo_pattern_set_extend(pattern, CAIRO_EXTEND_PAD);
  cairo_rectangle(cr, 0, 0, image.width, image.height);
  cairo_clip(cr);
  cairo_paint_with_alpha(cr, alpha);
  cairo_restore(cr);
}
}  // namespace

void checkImage(const RasterImage& image) {
  if (image.width < 1 || image.height < 1 || image.width > kMaxRasterSide || image.height > kMaxRasterSide)
    throw ParameterError("image size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                         ": width and height must be in 1.." + std::to_string(kMaxRasterSide));
  if (image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw ParameterError("image of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                         " pixels holds " + std::to_string(image.rgba.size()) + " bytes instead of 4 per pixel");
}

void paintDrawing(cairo_t* cr, const Drawing& drawing, Background background) {
  cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
  if (drawing.paper) {
    paintImage(cr, *drawing.paper, drawing.width, drawing.height, 1.0);
  } else if (background == Background::White) {
    // A new surface is transparent black: painting white over it gives white,
    // and no operator other than OVER reaches a PDF (which would fall back to
    // an image for some).
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_rectangle(cr, 0, 0, drawing.width, drawing.height);
    cairo_fill(cr);
  }
  if (drawing.underlay) paintImage(cr, *drawing.underlay, drawing.width, drawing.height, 1.0);
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_GRAY);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const DrawingLayer& layer : drawing.layers) {
    const Rgb layerColor = parseColor(layer.style.color);
    strokePolylines(cr, layer, layerColor);
    if (layer.media) paintImage(cr, *layer.media, drawing.width, drawing.height, layer.style.opacity);
    else fillShapes(cr, layer, layerColor);
  }
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
    throw ParameterError(std::string("drawing could not be rendered: ") + cairo_status_to_string(cairo_status(cr)));
}

}  // namespace photic::detail

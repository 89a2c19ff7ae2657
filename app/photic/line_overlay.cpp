#include "line_overlay.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "photic/output/writers.h"

namespace photic::gui {

LineOverlay rasterizeLines(const Drawing& full) {
  const auto start = std::chrono::steady_clock::now();
  LineOverlay out;
  // Only the lines' bounding box is rendered (less to draw, upload and blend
  // in software GL). The points move by whole pixels, which leaves cairo's
  // coverage of every pixel as it is in the full-size picture.
  // Media, paper and an underlay (shading from an example) are images over
  // the whole drawing: drawn whole.
  bool images = bool(full.paper) || bool(full.underlay);
  for (const DrawingLayer& layer : full.layers) images |= bool(layer.media);
  if (images) {
    out.image = rasterize(full, Background::Transparent);
    out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return out;
  }
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300, widest = 0;
  auto grow = [&](Vec2 p) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  };
  for (const DrawingLayer& layer : full.layers) {
    if (!layer.polylines.empty()) widest = std::max(widest, layer.style.width);
    for (const Polyline2D& line : layer.polylines)
      for (const Vec2& p : line.points) grow(p);
    // A Bézier lies in the hull of its control points.
    for (const FilledShape& shape : layer.shapes)
      for (const auto& contour : shape.contours)
        for (const CubicBezier& b : contour) grow(b.p0), grow(b.p1), grow(b.p2), grow(b.p3);
  }
  const double pad = std::ceil(widest / 2) + 2;  // half the stroke, round caps, antialiasing
  const int left = std::max(0, int(std::floor(x0 - pad))), top = std::max(0, int(std::floor(y0 - pad)));
  const int right = std::min(full.width, int(std::ceil(x1 + pad)));
  const int bottom = std::min(full.height, int(std::ceil(y1 + pad)));
  if (right > left && bottom > top) {
    Drawing crop;
    crop.width = right - left;
    crop.height = bottom - top;
    crop.layers = full.layers;
    const Vec2 shift{double(left), double(top)};
    for (DrawingLayer& layer : crop.layers) {
      for (Polyline2D& line : layer.polylines)
        for (Vec2& p : line.points) p = p - shift;
      for (FilledShape& shape : layer.shapes)
        for (auto& contour : shape.contours)
          for (CubicBezier& b : contour) b = {b.p0 - shift, b.p1 - shift, b.p2 - shift, b.p3 - shift};
    }
    out.image = rasterize(crop, Background::Transparent);
    out.x = left;
    out.y = top;
  }
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace photic::gui

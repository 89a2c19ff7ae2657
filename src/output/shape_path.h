// The path of a FilledShape's contours as every writer draws it (Drawing.h):
// per non-empty contour M p0, then C p1 p2 p3 per segment, a straight line
// before a segment whose p0 is not the previous p3, and Z. The SVG writer
// turns the calls into path data, the cairo painter into cairo path calls,
// so the files agree on what the outline is.
#pragma once
#include <vector>

#include "photic/output/Drawing.h"

namespace photic::detail {

// Sink: moveTo(Vec2 p); lineTo(Vec2 from, Vec2 to); curveTo(const
// CubicBezier&) (from its p0, which is the current point); close(Vec2 from,
// Vec2 start) (the straight closing line from the last p3 back to p0, which
// may be empty).
template <class Sink>
void traceContours(const std::vector<std::vector<CubicBezier>>& contours, Sink& sink) {
  for (const std::vector<CubicBezier>& contour : contours) {
    if (contour.empty()) continue;
    const Vec2 start = contour.front().p0;
    sink.moveTo(start);
    Vec2 current = start;
    for (const CubicBezier& segment : contour) {
      if (segment.p0.x != current.x || segment.p0.y != current.y) sink.lineTo(current, segment.p0);
      sink.curveTo(segment);
      current = segment.p3;
    }
    sink.close(current, start);
  }
}

// True when the shape has a segment to draw.
inline bool hasPath(const FilledShape& shape) {
  for (const auto& contour : shape.contours)
    if (!contour.empty()) return true;
  return false;
}

}  // namespace photic::detail

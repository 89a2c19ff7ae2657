// What the media benchmark draws: a model's strokes at its default view as
// disk B-spline curves of constant radius. A stand-in until thickness
// schemes and the DBSC fitting of strokes (issue 10) join the pipeline: each
// stroke's fitted points become a cubic DBSC by least squares
// (approximateDisks), one control disk per 8 points (at least 4).
#pragma once
#include <algorithm>
#include <string>
#include <vector>

#include "photic/dbsc/bspline.h"
#include "photic/strokes/strokes.h"
#include "strokes_inputs.h"

namespace photic::bench {

inline std::vector<DiskBSpline> constantRadiusCurves(const StrokeSet& set, double radius) {
  std::vector<DiskBSpline> curves;
  for (const Stroke& stroke : set.strokes) {
    std::vector<Vec2> points;
    for (const Vec2& p : stroke.points)
      if (points.empty() || norm(p - points.back()) > 1e-6) points.push_back(p);
    if (points.size() < 4) continue;
    const int n = int(points.size());
    try {
      curves.push_back(approximateDisks(points, std::vector<double>(points.size(), radius), 3,
                                        std::clamp(n / 8, 4, n), Parameterization::ChordLength));
    } catch (const ParameterError&) {
      // A stroke the least-squares fit refuses (none in the bundled views) is left out.
    }
  }
  return curves;
}

// The default drawing's strokes (strokes stage enabled, its defaults) at
// `width` × `width` pixels as constant-radius DBSCs.
inline std::vector<DiskBSpline> defaultDrawingCurves(const std::string& model, int width, double radius) {
  StrokeParameters params;
  params.enabled = true;
  return constantRadiusCurves(sketchStrokes(defaultDrawingLines(model, width), params, width), radius);
}

}  // namespace photic::bench

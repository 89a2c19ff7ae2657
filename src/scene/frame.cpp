// composeDrawing (frame.h): the last, cheap stage, run on every render, so a
// style edit costs only this (benchmark restyle/...).
#include "photic/scene/frame.h"

#include <algorithm>
#include <cmath>

#include "frame_internal.h"

namespace photic {

namespace {

double pixelLength(const std::vector<Polyline2D>& lines) {
  double total = 0;
  for (const Polyline2D& l : lines) {
    const auto& p = l.points;
    for (std::size_t i = 1; i < p.size(); ++i) total += norm(p[i] - p[i - 1]);
    if (l.closed && p.size() > 2) total += norm(p.front() - p.back());
  }
  return total;
}

}  // namespace

namespace detail {

double fadeReference(const LineSet& set) {
  if (set.threshold > 0) return set.threshold;
  std::vector<double> s;
  for (const Polyline& l : set.lines) s.push_back(l.strength);
  if (s.empty()) return 0;
  std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
  return s[s.size() / 2];
}

}  // namespace detail

double strengthOpacity(double strength, double reference) {
  if (!(reference > 0) || !std::isfinite(strength)) return 1.0;
  return std::clamp(0.25 + 0.75 * (strength - reference) / (3 * reference), 0.25, 1.0);
}

Drawing composeDrawing(const Frame& frame, const Scene& scene, std::vector<LineTypeStats>* stats) {
  Drawing drawing;
  drawing.width = scene.output.width;
  drawing.height = scene.output.height;
  std::vector<DrawingLayer> hidden, visible;
  if (stats) stats->clear();
  for (const FrameLines& fl : frame.lines) {
    const LineSet& lines = *fl.lines;
    const VisibleLines& split = *fl.split;
    const LineTypeSettings& settings = scene.lineType(fl.type);
    const std::string name = toString(fl.type);
    // Fading: one reference for the visible and hidden pieces of this type;
    // 0 (no fading) gives every piece opacity 1.
    const double reference = settings.fadeByStrength ? detail::fadeReference(lines) : 0.0;
    auto opacities = [&](const std::vector<Polyline>& pieces) {
      std::vector<double> o;
      o.reserve(pieces.size());
      for (const Polyline& p : pieces) o.push_back(strengthOpacity(p.strength, reference));
      return o;
    };
    DrawingLayer v{name, settings.visible, projectPolylines(split.visible, frame.projector, opacities(split.visible))};
    DrawingLayer h{name + " hidden", settings.hidden,
                   projectPolylines(split.hidden, frame.projector, opacities(split.hidden))};
    if (stats) {
      LineTypeStats s;
      s.type = fl.type;
      s.candidates = lines.candidates;
      s.threshold = lines.threshold;
      s.polylines = lines.lines.size();
      s.vertices = lines.vertexCount();
      s.visiblePieces = split.visible.size();
      s.hiddenPieces = split.hidden.size();
      s.visibleLengthModel = frame.transform.lengthToModel(totalLength(split.visible));
      s.hiddenLengthModel = frame.transform.lengthToModel(totalLength(split.hidden));
      s.visibleLengthPixels = pixelLength(v.polylines);
      s.hiddenLengthPixels = pixelLength(h.polylines);
      stats->push_back(s);
    }
    // Stroked types are drawn by their strokes instead.
    const bool replaced = frame.strokes && cutsIntoStrokes(scene.strokes.parameters, fl.type);
    if (!replaced) visible.push_back(std::move(v));
    if (scene.output.hiddenLines) hidden.push_back(std::move(h));
  }
  // Hidden layers first: everything visible is drawn on top of them.
  for (auto& l : hidden) drawing.layers.push_back(std::move(l));
  for (auto& l : visible) drawing.layers.push_back(std::move(l));
  if (frame.strokes)
    for (auto& l : strokeLayers(*frame.strokes, scene.strokes)) drawing.layers.push_back(std::move(l));
  if (frame.shading) drawing.underlay = *frame.shading;
  detail::applyStyledLayers(drawing, frame, scene);
  return drawing;
}

}  // namespace photic

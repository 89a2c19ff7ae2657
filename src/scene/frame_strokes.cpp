// The strokes stage's place in a frame (frame.h): what it reads from the kept
// frame, and the layers its strokes become.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "photic/scene/frame.h"
#include "photic/scene/photo_drawing.h"
#include "frame_internal.h"

namespace photic {

namespace detail {

std::string strokeColor(std::size_t i) {
  const double h = std::fmod(0.13 + 0.618033988749895 * double(i), 1.0) * 6;
  const double s = 0.75, v = 0.85, c = v * s, x = c * (1 - std::fabs(std::fmod(h, 2.0) - 1)), m = v - c;
  double r = 0, g = 0, b = 0;
  switch (int(h)) {
    case 0: r = c, g = x; break;
    case 1: r = x, g = c; break;
    case 2: g = c, b = x; break;
    case 3: g = x, b = c; break;
    case 4: r = x, b = c; break;
    default: r = c, b = x; break;
  }
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", int(std::lround((r + m) * 255)), int(std::lround((g + m) * 255)),
                int(std::lround((b + m) * 255)));
  return text;
}

std::string strokeLayerName(const StrokeSet& strokes, const Stroke& stroke, const SceneStrokes& settings) {
  const int K = strokes.levelK[std::size_t(stroke.level)];
  if (K == kEdgeChainLevel) return "edges";  // a photograph's chains, not cut into strokes (photo_drawing.h)
  std::string name = K > 0 ? "strokes K=" + std::to_string(K) : "strokes " + toString(Segmentation::CurvatureBreaks);
  if (settings.layerPerType) name += ' ' + toString(stroke.type);
  return name;
}

bool levelHidden(const SceneStrokes& settings, int level) {
  const auto& hidden = settings.hiddenLevels;
  return std::find(hidden.begin(), hidden.end(), level) != hidden.end();
}

}  // namespace detail

std::vector<StrokeInputLine> strokeInputs(const Frame& frame, const StrokeParameters& parameters) {
  std::vector<StrokeInputLine> out;
  const Camera& camera = frame.projector.camera();
  const bool perspective = camera.projection == Camera::Projection::Perspective;
  for (const FrameLines& fl : frame.lines) {
    if (!fl.split || !cutsIntoStrokes(parameters, fl.type)) continue;
    const VisibleLines& split = *fl.split;
    for (std::size_t i = 0; i < split.visible.size(); ++i) {
      const Polyline& piece = split.visible[i];
      const PieceOrigin origin = pieceOrigin(piece, split.visibleSource[i], camera);
      StrokeInputLine line;
      auto flush = [&] {
        if (line.points.size() >= 2) out.push_back(line);
        line.points.clear(), line.depth.clear(), line.gradientMagnitude.clear();
      };
      line.type = fl.type;
      line.strength = piece.strength;
      line.source = int(split.visibleSource[i].source);
      bool cut = false;
      for (std::size_t k = 0; k < piece.vertices.size(); ++k) {
        const Vec3 p = piece.vertices[k].position;
        if (perspective && !(frame.projector.depth(p) > 1e-9)) {
          flush();
          cut = true;
          continue;
        }
        line.points.push_back(frame.projector.toPixel(p));
        line.depth.push_back(origin.depth[k]);
        line.gradientMagnitude.push_back(piece.vertices[k].gradientMagnitude);
      }
      line.closed = piece.closed && !cut;
      flush();
    }
  }
  return out;
}

StrokesKey strokesKey(const Frame& frame, const StrokeParameters& parameters) {
  StrokesKey key{{}, frame.projector.width(), frame.projector.height(), parameters};
  key.parameters.opacity = 1;
  key.parameters.colorByStroke = false;
  for (const FrameLines& fl : frame.lines)
    if (cutsIntoStrokes(parameters, fl.type)) key.pieces.push_back(fl.split);
  return key;
}

std::vector<DrawingLayer> strokeLayers(const StrokeSet& strokes, const SceneStrokes& settings) {
  std::vector<DrawingLayer> layers;
  // Layer of (level, type): found or made in stroke order, so the layers come
  // out coarse to fine and, within a level, in the order types first appear.
  auto layerOf = [&](const Stroke& s) -> DrawingLayer& {
    const std::string name = detail::strokeLayerName(strokes, s, settings);
    for (DrawingLayer& l : layers)
      if (l.name == name) return l;
    return layers.emplace_back(DrawingLayer{name, settings.style, {}});
  };
  // Strokes come level by level (sketchStrokes sorts within a level), so the
  // layers come out coarse to fine. A stroke's sketchy rounds share its colour.
  std::size_t drawn = 0;
  for (const Stroke& s : strokes.strokes) {
    if (detail::levelHidden(settings, s.level)) continue;
    if (s.round == 0) ++drawn;
    Polyline2D p;
    p.points = s.points;
    p.closed = s.closed;
    p.opacity = settings.parameters.opacity;
    if (settings.parameters.colorByStroke) p.color = detail::strokeColor(drawn - 1);
    layerOf(s).polylines.push_back(std::move(p));
  }
  return layers;
}

}  // namespace photic

// The style stage's place in a frame (styled.h): the frame's visible pieces
// and strokes become stroke bodies (style/modifiers.h), DBSCs within the
// tolerance (dbsc/fit.h) and their outlines (dbsc/outline.h), grouped by the
// drawing layer they replace.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "../core/parallel.h"
#include "frame_internal.h"
#include "photic/dbsc/fit.h"
#include "photic/scene/frame.h"
#include "photic/scene/styled.h"

namespace photic {

namespace {

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

bool overrideMatches(const StyleOverride& o, LineType type, int level) {
  if (o.type && *o.type != type) return false;
  if (o.level && *o.level != level) return false;
  return true;
}

// Where each input goes: its layer, and what styleFrame keeps of it.
struct InputOrigin {
  std::string layer;
  LineType type = LineType::Pel;
  int level = -1, source = -1, round = 0;
  double strength = 0;
};

ThicknessInput thicknessInput(const std::vector<Vec2>& points, const std::vector<double>& depth,
                              const std::vector<double>& strength, bool closed, LineType type, int level,
                              std::uint64_t id) {
  ThicknessInput in;
  in.points = points;
  in.depth = depth;
  in.strength = strength;
  in.closed = closed;
  in.type = type;
  in.level = std::max(level, 0);
  in.id = id;
  return in;
}

// Isophote distances and brightness at every input point (the isophote
// scheme). isophoteDistances traces the level isophoteLevels(1) = {0.5}; the
// scheme's threshold is moved there by shifting the brightness, which moves
// the crossing of `threshold` to 0.5 and keeps the background (< 0) out.
void addIsophoteAttributes(std::vector<ThicknessInput>& inputs, const std::vector<float>& brightness, int width,
                           int height, double threshold) {
  std::vector<float> shifted(brightness.size());
  for (std::size_t i = 0; i < brightness.size(); ++i)
    shifted[i] = brightness[i] < 0 ? brightness[i]
                                   : float(std::clamp(double(brightness[i]) - threshold + 0.5, 0.0, 1.0));
  const std::vector<float> distance = isophoteDistances(shifted, width, height, 1);
  detail::parallelFor(inputs.size(), 16, [&](std::size_t i) {
    inputs[i].isophoteDistance = sampleGrid(distance, width, height, inputs[i].points);
    inputs[i].brightness = sampleGrid(brightness, width, height, inputs[i].points);
  });
}

}  // namespace

StrokeLook strokeLook(const SceneStyle& style, LineType type, int level) {
  StrokeLook look;
  look.medium = style.medium;
  look.grade = style.grade;
  look.pressure = style.pressure;
  bool medium = false, color = false, opacity = false, width = false, grade = false, pressure = false;
  for (const StyleOverride& o : style.overrides) {
    if (!overrideMatches(o, type, level)) continue;
    if (o.medium && !medium) look.medium = *o.medium, medium = true;
    if (!o.color.empty() && !color) look.color = o.color, color = true;
    if (o.opacity && !opacity) look.opacity = *o.opacity, opacity = true;
    if (o.widthFactor && !width) look.widthFactor = *o.widthFactor, width = true;
    if (o.grade && !grade) look.grade = *o.grade, grade = true;
    if (o.pressure && !pressure) look.pressure = *o.pressure, pressure = true;
  }
  return look;
}

StyledFrame styleFrame(const Frame& frame, const Scene& scene) {
  const SceneStyle& style = scene.style;
  const int width = frame.projector.width(), height = frame.projector.height();
  const double scale = width / 1024.0;
  std::vector<ThicknessInput> inputs;
  std::vector<InputOrigin> origins;

  // Plain visible lines: every drawn type not replaced by strokes, piece by
  // piece in the order composeDrawing projects them.
  for (const FrameLines& fl : frame.lines) {
    if (!fl.split) continue;
    if (frame.strokes && cutsIntoStrokes(scene.strokes.parameters, fl.type)) continue;
    StrokeParameters only;
    only.types = {fl.type};
    const std::vector<StrokeInputLine> pieces = strokeInputs(frame, only);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const StrokeInputLine& p = pieces[i];
      std::vector<double> strength(p.points.size(), p.strength);
      inputs.push_back(thicknessInput(p.points, p.depth, p.gradientMagnitude.empty() ? strength : p.gradientMagnitude,
                                      p.closed, fl.type, -1, inputs.size()));
      origins.push_back({toString(fl.type), fl.type, -1, int(i), 0, p.strength});
    }
  }
  // Strokes, in the stroke set's order (level by level, as their layers).
  if (frame.strokes) {
    const StrokeSet& set = *frame.strokes;
    for (std::size_t i = 0; i < set.strokes.size(); ++i) {
      const Stroke& s = set.strokes[i];
      if (detail::levelHidden(scene.strokes, s.level)) continue;
      inputs.push_back(thicknessInput(s.points, s.depth, s.gradientMagnitude, s.closed, s.type, s.level, inputs.size()));
      origins.push_back({detail::strokeLayerName(set, s, scene.strokes), s.type, s.level, int(i), s.round, s.strength});
    }
  }

  // Every layer the style covers, bodies or not, so composeDrawing replaces
  // the polylines of each (a layer whose pieces all drop stays empty).
  StyledFrame out;
  for (const InputOrigin& o : origins)
    if (std::none_of(out.layers.begin(), out.layers.end(), [&](const StyledLayer& l) { return l.name == o.layer; }))
      out.layers.push_back({o.layer, {}});
  out.stats.inputs = inputs.size();
  auto start = std::chrono::steady_clock::now();
  if (style.thickness.isophote.enabled && frame.brightness)
    addIsophoteAttributes(inputs, *frame.brightness, width, height, style.thickness.isophote.threshold);
  ThicknessContext context;
  context.scale = scale;
  context.seed = style.seed;
  bool anyDepth = false;
  for (const ThicknessInput& in : inputs)
    for (double d : in.depth)
      if (std::isfinite(d)) {
        context.nearDepth = anyDepth ? std::min(context.nearDepth, d) : d;
        context.farDepth = anyDepth ? std::max(context.farDepth, d) : d;
        anyDepth = true;
      }
  std::vector<StrokeBody> bodies = strokeBodies(inputs, style.thickness, style.modifiers, context);
  for (StrokeBody& b : bodies) {
    const double factor = strokeLook(style, b.type, origins[std::size_t(b.source)].level).widthFactor;
    if (factor != 1)
      for (double& r : b.radii) r *= factor;
  }
  out.stats.bodies = bodies.size();
  out.stats.bodiesMs = msSince(start);

  start = std::chrono::steady_clock::now();
  const double tolerance = style.tolerance * scale;
  std::vector<DiskBSpline> curves(bodies.size());
  detail::parallelFor(bodies.size(), 8, [&](std::size_t i) {
    curves[i] = fitDiskBSpline(bodies[i].points, bodies[i].radii, bodies[i].closed, tolerance);
  });
  out.stats.fitMs = msSince(start);
  start = std::chrono::steady_clock::now();
  std::vector<std::vector<BezierContour>> outlines = outlineContours(curves, tolerance, style.modifiers.cap);
  out.stats.outlineMs = msSince(start);

  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const InputOrigin& o = origins[std::size_t(bodies[i].source)];
    out.stats.controlDisks += curves[i].disks.size();
    const auto layer =
        std::find_if(out.layers.begin(), out.layers.end(), [&](const StyledLayer& l) { return l.name == o.layer; });
    layer->strokes.push_back({std::move(curves[i]), std::move(outlines[i]), o.type, o.level, o.source, o.strength, o.round});
  }
  return out;
}

StyleKey styleKey(const Frame& frame, const Scene& scene) {
  StyleKey key;
  for (const FrameLines& fl : frame.lines) key.inputs.push_back(fl.split);
  key.inputs.push_back(frame.strokes);
  if (scene.style.thickness.isophote.enabled) key.inputs.push_back(frame.brightness);
  key.width = frame.projector.width();
  key.height = frame.projector.height();
  key.style = scene.style;
  // Fields the bodies do not read: the look but for the width factors.
  key.style.medium = Medium::Ink;
  key.style.grade = PencilGrade::HB;
  key.style.pressure = 1;
  key.style.paper = {};
  key.style.jitter = 0;
  key.style.mediaInSvg = false;
  for (StyleOverride& o : key.style.overrides) o.medium.reset(), o.color.clear(), o.opacity.reset(), o.grade.reset(), o.pressure.reset();
  key.strokes = scene.strokes;
  key.strokes.style = {};
  key.strokes.parameters.opacity = 1;
  key.strokes.parameters.colorByStroke = false;
  return key;
}

}  // namespace photic

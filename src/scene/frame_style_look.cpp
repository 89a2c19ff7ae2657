// The look of a styled frame (styled.h): each body's colour and opacity,
// read the same way by the filled outlines composeDrawing draws and by the
// media images, so a medium only changes the marks' texture, never which
// colour a layer has.
#include <algorithm>
#include <chrono>
#include <map>

#include "frame_internal.h"
#include "photic/scene/frame.h"
#include "photic/scene/styled.h"

namespace photic {

namespace {

struct ShapeLook {
  std::string color;  // "#rrggbb"
  double opacity = 1; // times the layer style's opacity, which the writers apply
  StrokeLook look;
};

// What every layer's looks read from the frame, worked out once per compose:
// each fading type's reference strength, and with colour by stroke the hue
// index of every stroke (first rounds of shown strokes counted in the order
// strokeLayers draws them, so the outlines keep the polylines' hues; a
// stroke's later rounds share its first's).
struct LookContext {
  std::map<LineType, double> reference;
  std::vector<std::size_t> hue;
};

LookContext lookContext(const Frame& frame, const Scene& scene) {
  LookContext c;
  for (const FrameLines& fl : frame.lines)
    if (scene.lineType(fl.type).fadeByStrength) c.reference[fl.type] = detail::fadeReference(*fl.lines);
  if (scene.strokes.parameters.colorByStroke && frame.strokes) {
    const auto& all = frame.strokes->strokes;
    c.hue.resize(all.size());
    std::size_t drawn = 0;
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (detail::levelHidden(scene.strokes, all[i].level)) continue;
      if (all[i].round == 0) ++drawn;
      c.hue[i] = drawn == 0 ? 0 : drawn - 1;
    }
  }
  return c;
}

// Per body of the layer, in order. Plain lines: the type's visible colour,
// faded by strength where the type asks; strokes: strokes.style's colour (or
// a hue per stroke with colour by stroke) at the strokes' opacity; then the
// overrides' colour and opacity.
std::vector<ShapeLook> shapeLooks(const StyledLayer& layer, const LookContext& context, const Scene& scene) {
  const auto& reference = context.reference;
  const auto& hue = context.hue;
  std::vector<ShapeLook> out;
  out.reserve(layer.strokes.size());
  for (const StyledStroke& s : layer.strokes) {
    ShapeLook l;
    l.look = strokeLook(scene.style, s.type, s.level);
    if (s.level < 0) {
      const LineTypeSettings& t = scene.lineType(s.type);
      l.color = t.visible.color;
      const auto r = reference.find(s.type);
      l.opacity = r == reference.end() ? 1.0 : strengthOpacity(s.strength, r->second);
    } else {
      l.color = scene.strokes.style.color;
      l.opacity = scene.strokes.parameters.opacity;
      if (!hue.empty()) l.color = detail::strokeColor(hue[std::size_t(s.source)]);
    }
    if (!l.look.color.empty()) l.color = l.look.color;
    l.opacity *= l.look.opacity;
    out.push_back(std::move(l));
  }
  return out;
}

Vec3 colorComponents(const std::string& hex) {
  const Rgb c = parseColor(hex);
  return {c.r, c.g, c.b};
}

}  // namespace

bool hasMedia(const StyledFrame& styled, const Scene& scene) {
  for (const StyledLayer& layer : styled.layers)
    for (const StyledStroke& s : layer.strokes)
      if (strokeLook(scene.style, s.type, s.level).medium != Medium::Ink) return true;
  return false;
}

MediaLayers renderMediaLayers(const StyledFrame& styled, const Frame& frame, const Scene& scene,
                              const RasterImage* paperTile, StyleStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  MediaLayers out;
  const SceneStyle& style = scene.style;
  const int width = frame.projector.width(), height = frame.projector.height();
  const double scale = width / 1024.0;
  if (!hasMedia(styled, scene)) return out;
  const Paper paper = paperTile ? paperFromImage(*paperTile, style.paper.roughness)
                                : proceduralPaper(style.paper.kind, style.paper.seed);
  if (style.paper.visible) out.paper = std::make_shared<const RasterImage>(paperImage(paper, width, height, scale));
  MediaOptions options;
  options.width = width;
  options.height = height;
  options.scale = scale;
  options.paper = &paper;
  options.tolerance = style.tolerance * scale;
  options.seed = style.seed;
  options.jitter = style.jitter;
  std::size_t marks = 0;
  const LookContext context = lookContext(frame, scene);
  for (const StyledLayer& layer : styled.layers) {
    const std::vector<ShapeLook> looks = shapeLooks(layer, context, scene);
    if (std::none_of(looks.begin(), looks.end(), [](const ShapeLook& l) { return l.look.medium != Medium::Ink; }))
      continue;
    std::vector<MediaStroke> strokes;
    strokes.reserve(layer.strokes.size());
    for (std::size_t i = 0; i < layer.strokes.size(); ++i) {
      MediaStroke m;
      m.curve = layer.strokes[i].curve;
      m.medium = looks[i].look.medium;
      m.colour = colorComponents(looks[i].color);
      m.opacity = looks[i].opacity;
      m.grade = looks[i].look.grade;
      m.pressure = looks[i].look.pressure;
      m.seed = std::uint64_t(layer.strokes[i].source) * 0x9E3779B97F4A7C15ull + std::uint64_t(i);
      strokes.push_back(std::move(m));
    }
    marks += strokes.size();
    out.images.emplace_back(layer.name, std::make_shared<const RasterImage>(renderMedia(strokes, options)));
  }
  if (stats) {
    stats->mediaStrokes = marks;
    stats->mediaMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  return out;
}

void detail::applyStyledLayers(Drawing& drawing, const Frame& frame, const Scene& scene) {
  if (!frame.styled) return;
  const LookContext context = lookContext(frame, scene);
  for (const StyledLayer& styled : frame.styled->layers) {
    auto layer = std::find_if(drawing.layers.begin(), drawing.layers.end(),
                              [&](const DrawingLayer& l) { return l.name == styled.name; });
    if (layer == drawing.layers.end()) continue;
    layer->polylines.clear();
    const std::vector<ShapeLook> looks = shapeLooks(styled, context, scene);
    layer->shapes.reserve(styled.strokes.size());
    for (std::size_t i = 0; i < styled.strokes.size(); ++i)
      layer->shapes.push_back({styled.strokes[i].outline, std::clamp(looks[i].opacity, 0.0, 1.0), looks[i].color});
    if (frame.media) {
      for (const auto& [name, image] : frame.media->images)
        if (name == styled.name) layer->media = image;
      layer->mediaInSvg = scene.style.mediaInSvg;
    }
  }
  if (frame.media && frame.media->paper) drawing.paper = frame.media->paper;
}

}  // namespace photic

#include "photic/scene/photo_drawing.h"

#include <chrono>

#include "timing.h"

#include "photic/photo/photograph.h"
#include "photic/scene/frame.h"
#include "photic/scene/styled.h"

namespace photic {

RenderResult drawPhotograph(const RasterImage& photo, const Scene& scene, const EdgeParameters& edges) {
  {
    // Everything but the mesh: a photograph stands in for it.
    Scene check = scene;
    if (check.mesh.path.empty()) check.mesh.path = "photograph";
    validateScene(check);
  }
  const int width = scene.output.width, height = scene.output.height;
  RenderResult result;
  std::vector<EdgeChain> chains;
  result.addTiming("edges", detail::timedMs([&] {
    const RasterImage sized = photo.width == width && photo.height == height ? photo : resizePhotograph(photo, width);
    chains = edgeChains(sized, edges);
    // resizePhotograph keeps the aspect: map onto the output's height too.
    const double sy = sized.height > 0 ? double(height) / sized.height : 1;
    if (sy != 1)
      for (EdgeChain& c : chains)
        for (Vec2& p : c.points) p.y *= sy;
  }));

  // The chains as stroke inputs: no depth (a photograph has none: the depth
  // scheme gives factor 1), strength per point from the gradient.
  std::vector<StrokeInputLine> inputs;
  inputs.reserve(chains.size());
  for (std::size_t i = 0; i < chains.size(); ++i) {
    StrokeInputLine l;
    l.points = chains[i].points;
    l.gradientMagnitude = chains[i].strength;
    l.depth.assign(l.points.size(), 0.0);
    double s = 0;
    for (double v : chains[i].strength) s += v;
    l.strength = l.points.empty() ? 0 : s / double(l.points.size());
    l.type = LineType::Contour;
    l.source = int(i);
    l.closed = chains[i].closed;
    inputs.push_back(std::move(l));
  }

  // A frame of no lines: the camera only gives the projector its size.
  const Camera camera;
  auto frame = std::make_shared<Frame>(Frame{camera, Projector(camera, width, height), {}, {}, nullptr, nullptr});
  auto set = std::make_shared<StrokeSet>();
  Scene drawn = scene;
  drawn.style.enabled = true;
  for (LineTypeSettings& t : drawn.lines) t.enabled = false;
  if (scene.strokes.parameters.enabled) {
    StrokeStats stats;
    result.addTiming("strokes", detail::timedMs([&] {
      *set = sketchStrokes(inputs, scene.strokes.parameters, width, &stats);
    }));
    result.strokes = stats;
  } else {
    // One stroke per chain, on one level that strokeLayerName calls "edges".
    set->levelK = {kEdgeChainLevel};
    for (const StrokeInputLine& l : inputs) {
      Stroke s;
      s.points = l.points;
      s.depth = l.depth;
      s.gradientMagnitude = l.gradientMagnitude;
      s.parameter.assign(s.points.size(), 0.0);
      for (std::size_t k = 1; k < s.points.size(); ++k) s.parameter[k] = s.parameter[k - 1] + norm(s.points[k] - s.points[k - 1]);
      s.type = l.type;
      s.source = l.source;
      s.strength = l.strength;
      s.closed = l.closed;
      set->strokes.push_back(std::move(s));
    }
    drawn.strokes.parameters.opacity = 1;
    drawn.strokes.parameters.colorByStroke = false;
  }
  frame->strokes = set;

  StyleStats stats;
  result.addTiming("style", detail::timedMs([&] { frame->styled = std::make_shared<const StyledFrame>(styleFrame(*frame, drawn)); }));
  stats = frame->styled->stats;
  if (hasMedia(*frame->styled, drawn)) {
    std::optional<RasterImage> tile;
    if (!drawn.style.paper.image.empty()) tile = readPhotograph(drawn.style.paper.image);
    result.addTiming("media", detail::timedMs([&] {
      frame->media = std::make_shared<const MediaLayers>(
          renderMediaLayers(*frame->styled, *frame, drawn, tile ? &*tile : nullptr, &stats));
    }));
  }
  result.style = stats;
  result.addTiming("projection", detail::timedMs([&] { result.drawing = composeDrawing(*frame, drawn); }));
  result.frame = std::move(frame);
  return result;
}

}  // namespace photic

#include "example_job.h"

#include <algorithm>
#include <cmath>

#include "photic/render/shading.h"

namespace photic::gui {

ExampleJob::Key ExampleJob::keyOf(const Frame& frame, const Scene& scene, bool full) {
  Key k;
  k.camera = scene.camera;
  k.shading = scene.shading;
  k.main = scene.lights.main;
  const int w = frame.projector.width(), h = frame.projector.height();
  const double scale = full ? 1.0 : std::min(1.0, double(kPreviewSide) / std::max(w, h));
  k.width = std::max(1, int(std::lround(w * scale)));
  k.height = std::max(1, int(std::lround(h * scale)));
  if (exampleReadsLines(scene.shading.example)) {
    for (const FrameLines& fl : frame.lines) k.pieces.push_back(fl.split);
    k.strokes = frame.strokes;
  }
  return k;
}

void ExampleJob::start(std::shared_ptr<const Frame> frame, const Key& key, std::shared_ptr<const Geometry> geometry) {
  launch(key, [this, frame = std::move(frame), key, geometry = std::move(geometry)] {
    Outcome out;
    out.key = key;
    catchInto(out.error, [&] {
      ShadingParameters p;
      p.style = key.shading.style;
      p.light = key.main;
      p.toonBands = key.shading.toonBands;
      p.ambient = key.shading.ambient;
      p.background = Background::Transparent;
      const RasterImage b = renderShaded(*geometry, frame->camera, key.width, key.height, p);
      const double scale = double(key.width) / frame->projector.width();
      const std::vector<std::vector<Vec2>> lines = key.pieces.empty() ? std::vector<std::vector<Vec2>>{}
                                                                      : visibleFeatureLines(*frame, scale);
      const std::shared_ptr<const ExamplePair> pair = pairs_.get(key.shading.example);
      const std::function<bool(double)> progress = [this](double f) {
        job_.setProgress(f);
        return !job_.cancelled();
      };
      RasterImage image = exampleShading(b, lines, *pair, key.shading.example, &out.stats, &progress);
      if (!out.stats.cancelled) out.image = std::make_shared<const RasterImage>(std::move(image));
    });
    return out;
  });
}

}  // namespace photic::gui

#include "example_stage.h"

#include <chrono>

namespace photic::detail {

void ExampleStage::run(Frame& frame, const Scene& scene, RenderResult& result,
                       const std::function<void(const std::string&)>& cached,
                       const std::function<bool(double)>* progress) {
  const SceneShadingExample& example = scene.shading.example;
  if (!example.enabled() || !frame.shading) return;
  ExampleKey key;
  key.shading = frame.shading;
  key.example = example;
  key.styleTime = exampleFileTime(example.style);
  key.sourceTime = exampleFileTime(example.source);
  const bool readsLines = exampleReadsLines(example);
  if (readsLines) {
    for (const FrameLines& fl : frame.lines) key.pieces.push_back(fl.split);
    key.strokes = frame.strokes;
  }
  if (key_ == key) {
    cached("example");
  } else {
    const auto start = std::chrono::steady_clock::now();
    const std::shared_ptr<const ExamplePair> pair = pairs_.get(example);
    const std::vector<std::vector<Vec2>> lines = readsLines ? visibleFeatureLines(frame) : std::vector<std::vector<Vec2>>{};
    ExampleStats stats;
    RasterImage out = exampleShading(*frame.shading, lines, *pair, example, &stats, progress);
    result.addTiming("example", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    stats_ = stats;
    if (stats.cancelled) {
      key_.reset();
      result.example = stats_;
      return;
    }
    image_ = std::make_shared<const RasterImage>(std::move(out));
    key_ = std::move(key);
  }
  frame.shading = image_;
  result.example = stats_;
}

}  // namespace photic::detail

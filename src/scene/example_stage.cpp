#include "example_stage.h"

#include <chrono>

namespace photic::detail {

namespace {

std::filesystem::file_time_type fileTime(const std::string& path) {
  std::error_code ec;
  return path.empty() ? std::filesystem::file_time_type{} : std::filesystem::last_write_time(path, ec);
}

}  // namespace

void ExampleStage::run(Frame& frame, const Scene& scene, RenderResult& result,
                       const std::function<void(const std::string&)>& cached,
                       const std::function<bool(double)>* progress) {
  const SceneShadingExample& example = scene.shading.example;
  if (!example.enabled() || !frame.shading) return;
  ExampleKey key;
  key.shading = frame.shading;
  key.example = example;
  key.styleTime = fileTime(example.style);
  key.sourceTime = fileTime(example.source);
  const bool readsLines = example.method == ExampleMethod::FeatureGuided && example.features != ExampleFeatures::Edges;
  if (readsLines) {
    for (const FrameLines& fl : frame.lines) key.pieces.push_back(fl.split);
    key.strokes = frame.strokes;
  }
  if (key_ == key) {
    cached("example");
  } else {
    const auto start = std::chrono::steady_clock::now();
    // The files: decoded again only when their paths, times or mode change.
    ExampleKey files;
    files.example.style = example.style;
    files.example.source = example.source;
    files.example.colour = example.colour;
    files.styleTime = key.styleTime;
    files.sourceTime = key.sourceTime;
    if (pairKey_ != files) {
      pair_ = readExamplePair(example);
      pairKey_ = files;
    }
    const std::vector<std::vector<Vec2>> lines = readsLines ? visibleFeatureLines(frame) : std::vector<std::vector<Vec2>>{};
    ExampleStats stats;
    RasterImage out = exampleShading(*frame.shading, lines, pair_, example, &stats, progress);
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

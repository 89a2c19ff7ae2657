// Internal to scene/: the render session's example-shading stage
// (example_shading.h) with its cache: B′ is made again only when B (the
// shaded render), the example's fields or files, or — when the features read
// lines — the visible lines change.
#pragma once
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "photic/scene/example_shading.h"
#include "photic/scene/frame.h"
#include "photic/scene/pipeline.h"

namespace photic::detail {

struct ExampleKey {
  std::shared_ptr<const RasterImage> shading;  // B, by identity (the shading stage makes a new one per change)
  SceneShadingExample example;
  std::filesystem::file_time_type styleTime{}, sourceTime{};
  std::vector<std::shared_ptr<const VisibleLines>> pieces;  // when the features read lines
  std::shared_ptr<const StrokeSet> strokes;
  bool operator==(const ExampleKey&) const = default;
};

class ExampleStage {
 public:
  // Replaces frame.shading by B′ for a scene whose shading has an example,
  // adding the timing "example" (or naming it cached) and result.example.
  // A cancelled run keeps B and is made again by the next render.
  void run(Frame& frame, const Scene& scene, RenderResult& result, const std::function<void(const std::string&)>& cached,
           const std::function<bool(double)>* progress);

 private:
  std::optional<ExampleKey> key_;
  std::shared_ptr<const RasterImage> image_;
  ExampleStats stats_;
  ExamplePairCache pairs_;
};

}  // namespace photic::detail

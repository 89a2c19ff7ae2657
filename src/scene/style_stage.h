// Internal to scene/: the render session's style stages (styled.h) with
// their caches — the surface brightness the isophote scheme reads, the
// bodies and outlines, and the media images — each run only when the part
// of the scene it reads changed.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "photic/geometry/Geometry.h"
#include "photic/scene/frame.h"
#include "photic/scene/pipeline.h"
#include "photic/scene/styled.h"

namespace photic::detail {

struct BrightnessKey {
  std::uint64_t geometry = 0;
  SceneCamera camera;
  MainLight main = MainLight::Headlight;
  int width = 0, height = 0;
  bool operator==(const BrightnessKey&) const = default;
};

// What the media images read: the bodies, the whole style (look, paper,
// overrides), the colours and opacities of the layers, and the paper file.
struct MediaKey {
  std::shared_ptr<const StyledFrame> styled;
  SceneStyle style;
  SceneStrokes strokes;
  std::array<LineTypeSettings, kLineTypeCount> lines;
  std::filesystem::file_time_type paperTime{};
  bool operator==(const MediaKey&) const = default;
};

class StyleStage {
 public:
  // Fills frame.brightness, frame.styled and frame.media for a scene whose
  // style is enabled, adding the timings "brightness", "style" and "media"
  // (or naming them cached) and result.style. `cached` is the session's
  // callback that records a skipped stage.
  void run(Frame& frame, const Scene& scene, const Geometry& geometry, const Camera& camera,
           std::uint64_t geometryGeneration, RenderResult& result, const std::function<void(const std::string&)>& cached);

 private:
  std::optional<BrightnessKey> brightnessKey_;
  std::shared_ptr<const std::vector<float>> brightness_;
  std::optional<StyleKey> styleKey_;
  std::shared_ptr<const StyledFrame> styled_;
  std::optional<MediaKey> mediaKey_;
  std::shared_ptr<const MediaLayers> media_;
  StyleStats mediaStats_;
};

}  // namespace photic::detail

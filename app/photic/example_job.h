// The view's shading from an example on a worker thread (docs/gui.md,
// "Shading from an example"): the example analogy is seconds of work at the
// view's size, so the view shows a preview made at a reduced size (the
// longer side kPreviewSide pixels, upscaled under the lines) while the view
// moves, and the full view size when asked, with progress and cancel. The
// worker renders B (renderShaded, as the pipeline's shading stage does) from
// the kept frame's camera and the shared geometry, then runs the same
// exampleShading as the export, so a full-size run is what the export of the
// view's size draws.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "background_job.h"
#include "photic/geometry/Geometry.h"
#include "photic/scene/example_shading.h"
#include "photic/scene/frame.h"

namespace photic::gui {

constexpr int kPreviewSide = 256;

struct ExampleJobKey {
  SceneCamera camera;  // the view (the worker renders with the frame's working-space camera)
  SceneShading shading;
  MainLight main = MainLight::Headlight;
  int width = 0, height = 0;  // the size B′ is made at
  std::vector<std::shared_ptr<const VisibleLines>> pieces;
  std::shared_ptr<const StrokeSet> strokes;
  bool operator==(const ExampleJobKey&) const = default;
};

struct ExampleJobOutcome {
  ExampleJobKey key;
  std::shared_ptr<const RasterImage> image;  // B′ at key.width × key.height; null when failed or cancelled
  ExampleStats stats;
  std::string error;
};

class ExampleJob : public KeyedJob<ExampleJobKey, ExampleJobOutcome> {
 public:
  using Key = ExampleJobKey;
  using Outcome = ExampleJobOutcome;
  // The key of a run for `frame` at the view size (full) or the preview size.
  static Key keyOf(const Frame& frame, const Scene& scene, bool full);
  void start(std::shared_ptr<const Frame> frame, const Key& key, std::shared_ptr<const Geometry> geometry);

 private:
  // The decoded example kept across runs (the worker alone reads it).
  ExamplePairCache pairs_;
};

}  // namespace photic::gui

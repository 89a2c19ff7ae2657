// The style stage of the view on a worker thread (docs/gui.md, "Style"): the
// view render draws clean lines at once (viewportScene leaves the style
// out), and this job then turns the kept frame's lines, or the strokes the
// strokes job made, into DBSC bodies and media (scene/styled.h: runStyle)
// while the window keeps drawing. The worker reads only the frame and the
// geometry it was given (shared, immutable) and never the AppState.
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "background_job.h"
#include "photic/scene/frame.h"
#include "photic/scene/styled.h"

namespace photic::gui {

// What a run is for: the frame's inputs (styleKey) and every scene field the
// look reads (media colours, paper, overrides).
struct StyleJobKey {
  StyleKey style;
  SceneStyle look;
  SceneStrokes strokes;
  std::array<LineTypeSettings, kLineTypeCount> lines;
  bool operator==(const StyleJobKey&) const = default;
};

struct StyleJobOutcome {
  StyleJobKey key;
  StyleResult result;  // styled null when it failed
  std::string error;
};

class StyleJob : public KeyedJob<StyleJobKey, StyleJobOutcome> {
 public:
  using Key = StyleJobKey;
  using Outcome = StyleJobOutcome;
  static Key keyOf(const Frame& frame, const Scene& scene);

  // Starts a run (stopping one that runs); the frame and geometry are kept alive until done.
  void start(std::shared_ptr<const Frame> frame, const Scene& scene, std::shared_ptr<const Geometry> geometry);
};

}  // namespace photic::gui

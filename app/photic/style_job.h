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

class StyleJob {
 public:
  // What a run is for: the frame's inputs (styleKey) and every scene field
  // the look reads (media colours, paper, overrides).
  struct Key {
    StyleKey style;
    SceneStyle look;
    SceneStrokes strokes;
    std::array<LineTypeSettings, kLineTypeCount> lines;
    bool operator==(const Key&) const = default;
  };
  static Key keyOf(const Frame& frame, const Scene& scene);

  struct Outcome {
    Key key;
    StyleResult result;  // styled null when it failed
    std::string error;
  };

  StyleJob() = default;
  StyleJob(const StyleJob&) = delete;
  StyleJob& operator=(const StyleJob&) = delete;
  ~StyleJob();

  // Starts a run (stopping one that runs); the frame and geometry are kept alive until done.
  void start(std::shared_ptr<const Frame> frame, const Scene& scene, std::shared_ptr<const Geometry> geometry);
  bool running() const { return job_.running(); }
  const std::optional<Key>& startedKey() const { return started_; }
  // The outcome of a finished run, once. Empty while it runs.
  std::optional<Outcome> poll();
  void stop();

 private:
  BackgroundJob<Outcome> job_;
  std::optional<Key> started_;
};

}  // namespace photic::gui

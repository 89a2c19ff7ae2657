// The strokes stage of the view on a worker thread (docs/gui.md, "Strokes"):
// the view render draws clean lines at once (viewportScene leaves strokes
// out), and this job then cuts the kept frame's visible lines into strokes
// (scene/frame.h: strokeInputs, the strokes stage) while the window keeps
// drawing; the panel shows its progress and can cancel. The worker reads only
// the frame it was given (shared, immutable) and never the AppState.
#pragma once
#include <memory>
#include <optional>

#include "background_job.h"
#include "photic/scene/frame.h"

namespace photic::gui {

struct StrokesJobOutcome {
  StrokesKey key;
  std::shared_ptr<const StrokeSet> strokes;  // null when cancelled or failed
  StrokeStats stats;
  std::string error;
  bool cancelled = false;
};

// What a run is for (scene/frame.h): the stroked pieces, size and parameters.
class StrokesJob : public KeyedJob<StrokesKey, StrokesJobOutcome> {
 public:
  using Key = StrokesKey;
  using Outcome = StrokesJobOutcome;

  // Starts a run (stopping one that runs); the frame is kept alive until done.
  void start(std::shared_ptr<const Frame> frame, const StrokeParameters& parameters, int width);
};

}  // namespace photic::gui

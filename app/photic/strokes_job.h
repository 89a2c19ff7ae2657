// The strokes stage of the view on a worker thread (docs/gui.md, "Strokes"):
// the view render draws clean lines at once (viewportScene leaves strokes
// out), and this job then cuts the kept frame's visible lines into strokes
// (scene/frame.h: strokeInputs, the strokes stage) while the window keeps
// drawing; the panel shows its progress and can cancel. The worker reads only
// the frame it was given (shared, immutable) and never the AppState.
#pragma once
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "photic/scene/frame.h"

namespace photic::gui {

class StrokesJob {
 public:
  // What a run is for: the frame's visible pieces of the stroked types (the
  // cached VisibleLines they are), the width, and the parameters that decide
  // the strokes (opacity and colour by stroke only restyle).
  struct Key {
    std::vector<const VisibleLines*> pieces;
    int width = 0;
    StrokeParameters parameters;
    bool operator==(const Key&) const = default;
  };
  static Key keyOf(const Frame& frame, const StrokeParameters& parameters);

  struct Outcome {
    Key key;
    std::shared_ptr<const StrokeSet> strokes;  // null when cancelled or failed
    StrokeStats stats;
    std::string error;
    bool cancelled = false;
  };

  StrokesJob() = default;
  StrokesJob(const StrokesJob&) = delete;
  StrokesJob& operator=(const StrokesJob&) = delete;
  ~StrokesJob();

  // Starts a run (stopping one that runs); the frame is kept alive until done.
  void start(std::shared_ptr<const Frame> frame, const StrokeParameters& parameters, int width);
  bool running() const { return running_.load(); }
  const std::optional<Key>& startedKey() const { return started_; }
  double progress() const { return progress_.load(); }
  void cancel() { cancel_.store(true); }
  // The outcome of a finished run, once. Empty while it runs.
  std::optional<Outcome> poll();
  void stop();

 private:
  std::thread worker_;
  std::atomic<bool> running_{false}, cancel_{false};
  std::atomic<double> progress_{0};
  std::mutex mutex_;
  std::optional<Outcome> outcome_;
  std::optional<Key> started_;
};

}  // namespace photic::gui

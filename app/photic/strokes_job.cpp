#include "strokes_job.h"

#include <algorithm>

namespace photic::gui {

StrokesJob::Key StrokesJob::keyOf(const Frame& frame, const StrokeParameters& parameters) {
  Key key;
  key.width = frame.projector.width();
  key.parameters = parameters;
  key.parameters.opacity = 1;
  key.parameters.colorByStroke = false;
  const auto& types = parameters.types;
  for (const FrameLines& fl : frame.lines)
    if (types.empty() || std::find(types.begin(), types.end(), fl.type) != types.end())
      key.pieces.push_back(fl.split.get());
  return key;
}

StrokesJob::~StrokesJob() { stop(); }

void StrokesJob::start(std::shared_ptr<const Frame> frame, const StrokeParameters& parameters, int width) {
  stop();
  cancel_.store(false);
  progress_.store(0);
  started_ = keyOf(*frame, parameters);
  running_.store(true);
  worker_ = std::thread([this, frame = std::move(frame), parameters, width, key = *started_] {
    Outcome out;
    out.key = key;
    try {
      const std::function<bool(double)> progress = [this](double f) {
        progress_.store(f);
        return !cancel_.load();
      };
      auto set = std::make_shared<const StrokeSet>(
          sketchStrokes(strokeInputs(*frame, parameters.types), parameters, width, &out.stats, &progress));
      out.cancelled = cancel_.load();
      if (!out.cancelled) out.strokes = std::move(set);
    } catch (const std::exception& e) {
      out.error = e.what();
    } catch (...) {
      out.error = "unexpected internal error";
    }
    {
      std::lock_guard lock(mutex_);
      outcome_ = std::move(out);
    }
    running_.store(false);
  });
}

std::optional<StrokesJob::Outcome> StrokesJob::poll() {
  if (running_.load() || !worker_.joinable()) return std::nullopt;
  worker_.join();
  std::lock_guard lock(mutex_);
  auto out = std::move(outcome_);
  outcome_.reset();
  return out;
}

void StrokesJob::stop() {
  if (!worker_.joinable()) return;
  cancel_.store(true);
  worker_.join();
  std::lock_guard lock(mutex_);
  outcome_.reset();
  started_.reset();
}

}  // namespace photic::gui

#include "strokes_job.h"

namespace photic::gui {

void StrokesJob::start(std::shared_ptr<const Frame> frame, const StrokeParameters& parameters, int width) {
  Key key = strokesKey(*frame, parameters);
  launch(key, [this, frame = std::move(frame), parameters, width, key] {
    Outcome out;
    out.key = key;
    catchInto(out.error, [&] {
      const std::function<bool(double)> progress = [this](double f) {
        job_.setProgress(f);
        return !job_.cancelled();
      };
      auto set = std::make_shared<const StrokeSet>(
          sketchStrokes(strokeInputs(*frame, parameters), parameters, width, &out.stats, &progress));
      out.cancelled = job_.cancelled();
      if (!out.cancelled) out.strokes = std::move(set);
    });
    return out;
  });
}

}  // namespace photic::gui

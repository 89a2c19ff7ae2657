#include "style_job.h"

namespace photic::gui {

StyleJob::Key StyleJob::keyOf(const Frame& frame, const Scene& scene) {
  return {styleKey(frame, scene), scene.style, scene.strokes, scene.lines};
}

StyleJob::~StyleJob() { stop(); }

void StyleJob::start(std::shared_ptr<const Frame> frame, const Scene& scene, std::shared_ptr<const Geometry> geometry) {
  stop();
  started_ = keyOf(*frame, scene);
  job_.start([frame = std::move(frame), scene, geometry = std::move(geometry), key = *started_] {
    Outcome out;
    out.key = key;
    try {
      out.result = runStyle(*frame, scene, *geometry);
    } catch (const std::exception& e) {
      out.error = e.what();
    } catch (...) {
      out.error = "unexpected internal error";
    }
    return out;
  });
}

std::optional<StyleJob::Outcome> StyleJob::poll() { return job_.poll(); }

void StyleJob::stop() {
  if (job_.stop()) started_.reset();
}

}  // namespace photic::gui

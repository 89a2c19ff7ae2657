#include "style_job.h"

namespace photic::gui {

StyleJob::Key StyleJob::keyOf(const Frame& frame, const Scene& scene) {
  return {styleKey(frame, scene), scene.style, scene.strokes, scene.lines};
}

void StyleJob::start(std::shared_ptr<const Frame> frame, const Scene& scene, std::shared_ptr<const Geometry> geometry) {
  Key key = keyOf(*frame, scene);
  launch(key, [frame = std::move(frame), scene, geometry = std::move(geometry), key] {
    Outcome out;
    out.key = key;
    catchInto(out.error, [&] { out.result = runStyle(*frame, scene, *geometry); });
    return out;
  });
}

}  // namespace photic::gui

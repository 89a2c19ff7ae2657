// The background optimiser behind "Add light": designLight (scene/light_design.h)
// on a worker thread. It reads only the session's Geometry, mesh transform
// and a DesignView (whose occlusion tester the session owns); the main thread
// keeps rendering frames with the same session, which rebuilds none of them
// unless the mesh or the geometry options change, and AppState stops this
// worker before it lets them change (the shared_ptr keeps a replaced session
// alive until then). Results go back through poll().
#include "light_tool.h"

#include <stdexcept>

namespace photic::gui {

LightTool::~LightTool() { stop(); }

void LightTool::start(std::shared_ptr<RenderSession> session, std::vector<int> region, AuxiliaryLight::Type type,
                      LightGoal goal, DesignView view) {
  // A finished worker whose outcome nobody collected yet still blocks: the
  // caller polls first (start() joins it).
  if (job_.running()) throw std::logic_error("LightTool::start while running");
  session_ = std::move(session);
  // Read here, on the thread that owns the session; the shared pointer keeps
  // the geometry alive even if the session reloads the mesh meanwhile.
  std::shared_ptr<const Geometry> geometry = session_->sharedGeometry();
  const MeshTransform transform = session_->mesh().transform;
  job_.start([this, geometry = std::move(geometry), transform, region = std::move(region), type, goal,
              view = std::move(view)] {
    Outcome out;
    out.type = type;
    out.goal = goal;
    try {
      DesignedLight designed = designLight(
          *geometry, transform, region, type, goal, view, [this](double f) { job_.setProgress(f); },
          &job_.cancelFlag());
      if (designed.cancelled || job_.cancelled()) out.cancelled = true;
      else out.light = std::move(designed.light);
    } catch (const std::exception& e) {
      out.error = e.what();
    } catch (...) {
      out.error = "unexpected internal error";
    }
    if (job_.cancelled()) out.cancelled = true;
    return out;
  });
}

std::optional<LightTool::Outcome> LightTool::poll() {
  auto out = job_.poll();
  if (out) session_.reset();
  return out;
}

void LightTool::stop() {
  // The outcome of a stopped run is dropped: its mesh is about to change.
  if (job_.stop()) session_.reset();
}

}  // namespace photic::gui

// Mouse-driven view changes: arcball orbit, pan and zoom. Each works from
// the working-space camera the pipeline resolves (so what moves is exactly
// what is drawn) and writes the result back as a model-space SceneCamera.
#pragma once
#include "app_state.h"

namespace photic::gui {

// The live view as the pipeline resolves it (working space).
Camera workingCamera(const Document& document, const ViewState& view);

class CameraDrag {
 public:
  enum class Mode { Orbit, Pan };
  void begin(const Document& document, const ViewState& view, Mode mode, Vec2 pixel);
  bool active() const { return active_; }
  // The view with the pointer at `pixel`, always relative to begin() so a
  // drag does not drift, whatever the number of motion events.
  SceneCamera at(Vec2 pixel) const;
  void end() { active_ = false; }

 private:
  bool active_ = false;
  Mode mode_ = Mode::Orbit;
  Vec2 start_;
  SceneCamera startView_;
  Camera startCamera_;
  MeshTransform transform_;
  Viewport viewport_;
};

// The view zoomed by `ticks` wheel steps (> 0: closer). An orbit view keeps
// its orbit form; orthographic views change their height.
SceneCamera zoomedView(const Document& document, const ViewState& view, double ticks);

}  // namespace photic::gui

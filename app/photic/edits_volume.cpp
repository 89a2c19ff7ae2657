// A volume scene's edits (docs/gui.md, "Volume"): the Volume section and
// the script call these, each one undoable scene edit; surfaces are
// numbered from 0 here (the script's words from 1).
#include <cmath>
#include <string>

#include "app_state.h"
#include "photic/core/error.h"

namespace photic::gui {

namespace {

Scene volumeScene(const AppState& state) {
  const Scene& scene = state.document.scene();
  if (!scene.volume.enabled()) throw ParameterError("the open model is not a volume");
  return scene;
}

SceneSurface& surfaceOf(Scene& scene, int index) {
  const int n = int(scene.volume.surfaces.size());
  if (index < 0 || index >= n)
    throw ParameterError("no surface " + std::to_string(index + 1) + " (the volume has " + std::to_string(n) + ")");
  return scene.volume.surfaces[std::size_t(index)];
}

}  // namespace

void setIsovalue(AppState& state, int surface, double value, const std::string& mergeKey) {
  if (!std::isfinite(value)) throw ParameterError("isovalue must be a finite number");
  Scene next = volumeScene(state);
  SceneSurface& s = surfaceOf(next, surface);
  const std::string label = s.label();
  s.isovalue = value;
  commit(state, "Isovalue of " + label, next, mergeKey);
}

void setSurfaceSmoothing(AppState& state, int surface, int passes, const std::string& mergeKey) {
  Scene next = volumeScene(state);
  SceneSurface& s = surfaceOf(next, surface);
  s.smoothing = passes;
  commit(state, "Smoothing of " + s.label(), next, mergeKey);
}

void addSurface(AppState& state, double value) {
  if (!std::isfinite(value)) throw ParameterError("isovalue must be a finite number");
  Scene next = volumeScene(state);
  next.volume.surfaces.emplace_back().isovalue = value;
  commit(state, "Add a surface", next);
  state.tools.surface = -1;  // the new focus
}

void removeSurface(AppState& state, int surface) {
  Scene next = volumeScene(state);
  const std::string label = surfaceOf(next, surface).label();
  if (next.volume.surfaces.size() == 1) throw ParameterError("a volume needs at least one surface");
  next.volume.surfaces.erase(next.volume.surfaces.begin() + surface);
  commit(state, "Remove " + label, next);
  state.tools.surface = -1;
}

void setVoxelStep(AppState& state, int step, const std::string& mergeKey) {
  Scene next = volumeScene(state);
  next.volume.step = step;
  commit(state, "Voxel step " + std::to_string(step), next, mergeKey);
}

void editSurface(AppState& state, int surface) {
  Scene scene = volumeScene(state);
  surfaceOf(scene, surface);
  state.tools.surface = surface;
}

}  // namespace photic::gui

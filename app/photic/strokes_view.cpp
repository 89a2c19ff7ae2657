// The view's strokes (app_state.h, "strokes"): the worker's runs started,
// collected and composed into the view's drawing, and the strokes edits.
#include <algorithm>

#include "app_state.h"

namespace photic::gui {

void setStrokes(AppState& state, const SceneStrokes& strokes, const std::string& name, const std::string& mergeKey) {
  Scene next = state.document.scene();
  next.strokes = strokes;
  commit(state, name, next, mergeKey);
}

void updateStrokes(AppState& state) {
  ViewState& view = state.view;
  StrokesJob& job = state.tools.strokes;
  if (auto out = job.poll()) {
    if (!out->error.empty()) reportError(state.feedback, "strokes: " + out->error);
    if (out->strokes) {
      view.strokes.set = std::move(out->strokes);
      view.strokes.key = out->key;
      view.strokes.stats = out->stats;
      view.strokes.composedSerial = 0;
    } else {
      view.strokes.cancelled = out->key;  // not run again for this view and these parameters
    }
  }
  if (!state.document.open || !view.render.result || !view.render.result->frame) return;
  const Scene scene = currentScene(state.document, view);
  const StrokeParameters& params = scene.strokes.parameters;
  if (!params.enabled) {
    if (job.running()) job.stop();
    return;
  }
  const std::shared_ptr<const Frame>& frame = view.render.result->frame;
  const StrokesJob::Key key = strokesKey(*frame, params);
  if (view.strokes.key == key) {
    if (view.strokes.composedSerial == view.render.serial) return;
    // The view's new render (a restyle, say) drawn with the strokes it already has.
    Frame withStrokes = *frame;
    withStrokes.strokes = view.strokes.set;
    Scene shown = viewportScene(scene, view.viewport);
    shown.strokes = scene.strokes;
    RenderResult& result = *view.render.result;
    result.drawing = composeDrawing(withStrokes, shown, &result.lines);
    result.strokes = view.strokes.stats;
    view.render.overlay = rasterizeLines(result.drawing);
    view.render.composedWithStrokes = true;
    view.strokes.composedSerial = ++view.render.serial;
    return;
  }
  if (view.strokes.cancelled == key) return;
  if (job.running() && job.startedKey() == key) return;
  job.start(frame, params, frame->projector.width());
}

}  // namespace photic::gui

// The view's strokes and style (app_state.h, "strokes", "style"): the
// workers' runs started, collected and composed into the view's drawing, and
// the strokes edits. The strokes come first (the style stage reads them);
// while a worker runs, the view shows what it has.
#include <algorithm>

#include "app_state.h"

namespace photic::gui {

void setStrokes(AppState& state, const SceneStrokes& strokes, const std::string& name, const std::string& mergeKey) {
  Scene next = state.document.scene();
  next.strokes = strokes;
  commit(state, name, next, mergeKey);
}

void setStyle(AppState& state, const SceneStyle& style, const std::string& name, const std::string& mergeKey) {
  Scene next = state.document.scene();
  next.style = style;
  commit(state, name, next, mergeKey);
}

namespace {

void collect(AppState& state) {
  ViewState& view = state.view;
  if (auto out = state.tools.strokes.poll()) {
    if (!out->error.empty()) reportError(state.feedback, "strokes: " + out->error);
    if (out->strokes) {
      view.strokes.set = std::move(out->strokes);
      view.strokes.key = out->key;
      view.strokes.stats = out->stats;
    } else {
      view.strokes.cancelled = out->key;  // not run again for this view and these parameters
    }
  }
  if (auto out = state.tools.style.poll()) {
    if (!out->error.empty()) {
      reportError(state.feedback, "style: " + out->error);
      view.style.failed = out->key;  // not run again until something it reads changes
    } else {
      view.style.result = std::move(out->result);
      view.style.key = out->key;
    }
  }
}

}  // namespace

void updateStrokes(AppState& state) {
  collect(state);
  ViewState& view = state.view;
  StrokesJob& strokesJob = state.tools.strokes;
  StyleJob& styleJob = state.tools.style;
  if (!state.document.open || !view.render.result || !view.render.result->frame) return;
  const Scene scene = currentScene(state.document, view);
  const StrokeParameters& params = scene.strokes.parameters;
  const std::shared_ptr<const Frame>& frame = view.render.result->frame;

  // Strokes: the kept set when it is this view's, else a run for it.
  Frame shown = *frame;
  bool complete = true;
  if (!params.enabled) {
    if (strokesJob.running()) strokesJob.stop();
  } else {
    const StrokesJob::Key key = strokesKey(*frame, params);
    if (view.strokes.key == key) {
      shown.strokes = view.strokes.set;
    } else {
      complete = false;
      if (view.strokes.cancelled != key && !(strokesJob.running() && strokesJob.startedKey() == key))
        strokesJob.start(frame, params, frame->projector.width());
    }
  }
  // Style: on the lines or on the strokes once they are there.
  if (!scene.style.enabled) {
    if (styleJob.running()) styleJob.stop();
  } else if (complete) {
    const StyleJob::Key key = StyleJob::keyOf(shown, scene);
    if (view.style.key == key) {
      shown.styled = view.style.result.styled;
      shown.media = view.style.result.media;
    } else {
      complete = false;
      if (view.style.failed != key && !(styleJob.running() && styleJob.startedKey() == key))
        styleJob.start(std::make_shared<const Frame>(shown), scene, state.document.session->sharedGeometry());
    }
  }

  // Composed once per view render and per new worker result.
  const ViewState::Composed now{view.render.serial, shown.strokes, shown.styled, shown.media};
  if (!shown.strokes && !shown.styled) {
    view.render.composedWithStrokes = complete && (params.enabled || scene.style.enabled);
    return;
  }
  if (view.composed == now) return;
  Scene drawn = viewportScene(scene, view.viewport);
  drawn.strokes = scene.strokes;
  drawn.style = scene.style;
  RenderResult& result = *view.render.result;
  result.drawing = composeDrawing(shown, drawn, &result.lines);
  if (shown.strokes) result.strokes = view.strokes.stats;
  if (shown.styled) result.style = view.style.result.stats;
  view.render.overlay = rasterizeLines(result.drawing);
  view.render.composedWithStrokes = complete;
  view.render.serial++;
  view.composed = {view.render.serial, shown.strokes, shown.styled, shown.media};
}

}  // namespace photic::gui

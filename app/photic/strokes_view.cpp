// The view's strokes and style (app_state.h, "strokes", "style"): the
// workers' runs started, collected and composed into the view's drawing, and
// the strokes edits. The strokes come first (the style stage reads them);
// while a worker runs, the view shows what it has.
#include <algorithm>
#include <cmath>

#include "app_state.h"

namespace photic::gui {

void setStrokes(AppState& state, const SceneStrokes& strokes, const std::string& name, const std::string& mergeKey) {
  Scene next = state.document.scene();
  next.strokes = strokes;
  commit(state, name, next, mergeKey);
}

void requestFullExample(AppState& state) {
  ViewState& view = state.view;
  if (!view.render.result || !view.render.result->frame) return;
  const Scene scene = currentScene(state.document, view);
  if (!scene.shading.enabled || !scene.shading.example.enabled()) return;
  Frame shown = *view.render.result->frame;
  if (scene.strokes.parameters.enabled) shown.strokes = view.strokes.set;
  view.example.fullWanted = ExampleJob::keyOf(shown, scene, true);
}

void setStyle(AppState& state, const SceneStyle& style, const std::string& name, const std::string& mergeKey) {
  Scene next = state.document.scene();
  next.style = style;
  commit(state, name, next, mergeKey);
}

namespace {

// B′ bilinearly resized to the view (a preview is made smaller), once per
// image and size: the same pointer every frame, so the view composes only
// when something changed.
std::shared_ptr<const RasterImage> toViewSize(ViewState::Example& example, int width, int height) {
  const std::shared_ptr<const RasterImage>& image = example.image;
  if (image->width == width && image->height == height) return image;
  if (example.viewSized && example.viewSized->width == width && example.viewSized->height == height)
    return example.viewSized;
  auto out = std::make_shared<RasterImage>();
  out->width = width, out->height = height;
  out->rgba.resize(std::size_t(width) * std::size_t(height) * 4);
  const double sx = double(image->width) / width, sy = double(image->height) / height;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double u = std::clamp((x + 0.5) * sx - 0.5, 0.0, image->width - 1.0);
      const double v = std::clamp((y + 0.5) * sy - 0.5, 0.0, image->height - 1.0);
      const int x0 = int(u), y0 = int(v), x1 = std::min(x0 + 1, image->width - 1), y1 = std::min(y0 + 1, image->height - 1);
      const double fu = u - x0, fv = v - y0;
      for (int c = 0; c < 4; ++c) {
        const auto at = [&](int i, int j) { return double(image->rgba[(std::size_t(j) * std::size_t(image->width) + std::size_t(i)) * 4 + std::size_t(c)]); };
        const double top = at(x0, y0) * (1 - fu) + at(x1, y0) * fu, bottom = at(x0, y1) * (1 - fu) + at(x1, y1) * fu;
        out->rgba[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4 + std::size_t(c)] =
            std::uint8_t(std::lround(top * (1 - fv) + bottom * fv));
      }
    }
  example.viewSized = out;
  return out;
}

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
  if (auto out = state.tools.example.poll()) {
    if (!out->error.empty()) {
      reportError(state.feedback, "shading example: " + out->error);
      view.example.failed = out->key;
    } else if (out->image) {
      view.example.image = std::move(out->image);
      view.example.viewSized.reset();
      view.example.key = out->key;
      view.example.stats = out->stats;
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

  // Shading from an example: the full size when asked for this view, else
  // the preview; what the view had stays shown while a run for it works.
  ExampleJob& exampleJob = state.tools.example;
  const bool wantsExample = scene.shading.enabled && scene.shading.example.enabled();
  if (!wantsExample) {
    if (exampleJob.running()) exampleJob.stop();
  } else if (complete) {
    const ExampleJob::Key preview = ExampleJob::keyOf(shown, scene, false), full = ExampleJob::keyOf(shown, scene, true);
    const ExampleJob::Key& wanted = view.example.fullWanted == full ? full : preview;
    const int w = frame->projector.width(), h = frame->projector.height();
    if (view.example.key == wanted || (view.example.key == full && wanted == preview)) {
      shown.shading = toViewSize(view.example, w, h);
    } else {
      complete = false;
      if (view.example.key == preview) shown.shading = toViewSize(view.example, w, h);
      if (view.example.failed != wanted && !(exampleJob.running() && exampleJob.startedKey() == wanted))
        exampleJob.start(std::make_shared<const Frame>(shown), wanted, state.document.session->sharedGeometry());
    }
  }

  // Composed once per view render and per new worker result.
  const std::shared_ptr<const RasterImage> example = wantsExample ? shown.shading : nullptr;
  const ViewState::Composed now{view.render.serial, shown.strokes, shown.styled, shown.media, example};
  if (!shown.strokes && !shown.styled && !example) {
    view.render.composedWithStrokes = complete && (params.enabled || scene.style.enabled || wantsExample);
    return;
  }
  if (view.composed == now) return;
  Scene drawn = viewportScene(scene, view.viewport);
  drawn.strokes = scene.strokes;
  drawn.style = scene.style;
  if (!example) shown.shading = nullptr;  // the view shades with OpenGL
  RenderResult& result = *view.render.result;
  result.drawing = composeDrawing(shown, drawn, &result.lines);
  if (shown.strokes) result.strokes = view.strokes.stats;
  if (shown.styled) result.style = view.style.result.stats;
  if (example && view.example.key) result.example = view.example.stats;
  view.render.overlay = rasterizeLines(result.drawing);
  view.render.composedWithStrokes = complete;
  view.render.serial++;
  view.composed = {view.render.serial, shown.strokes, shown.styled, shown.media, example};
}

}  // namespace photic::gui

#include "script.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "gizmos.h"
#include "marker_layout.h"
#include "persistence.h"
#include "photic/core/error.h"

namespace photic::gui {

namespace {

constexpr int kDragSteps = 8;  // motion events (one per frame) of a scripted drag

std::vector<std::string> splitWords(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  std::string w;
  while (in >> w) words.push_back(w);
  return words;
}

// Everything after the command word, for paths that may hold spaces.
std::string rest(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 1; i < words.size(); ++i) out += (i > 1 ? " " : "") + words[i];
  return out;
}

}  // namespace

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

ScriptRunner::ScriptRunner(const std::string& path) : path_(path) {
  std::ifstream in(path);
  if (!in) throw ScriptError(path + ": cannot read the script");
  std::string text;
  int number = 0;
  while (std::getline(in, text)) {
    ++number;
    if (const auto hash = text.find('#'); hash != std::string::npos) text.erase(hash);
    auto words = splitWords(text);
    if (!words.empty()) lines_.push_back({number, std::move(words)});
  }
}

void ScriptRunner::fail(const std::string& message) const {
  std::string one = message;
  std::replace(one.begin(), one.end(), '\n', ' ');
  throw ScriptError(path_ + ":" + std::to_string(lineNumber_) + ": " + one);
}

Vec2 ScriptRunner::pixel(Viewport viewport, const std::string& x, const std::string& y) const {
  auto coordinate = [&](const std::string& s, int extent) {
    const bool percent = !s.empty() && s.back() == '%';
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(percent ? s.substr(0, s.size() - 1) : s, &used);
    } catch (...) {
      fail("'" + s + "' is not a coordinate (pixels, or a percentage like 50%)");
    }
    return percent ? v / 100 * extent : v;
  };
  return {coordinate(x, viewport.width), coordinate(y, viewport.height)};
}

void ScriptRunner::waitForLight(bool quietly) {
  waiting_ = true;
  waitQuietly_ = quietly;
}

void ScriptRunner::step(Ui& ui, AppState& state) {
  const Feedback& feedback = state.feedback;
  errorsBefore_ = feedback.errorCount;
  if (waitingStrokes_) {
    // Until the worker is idle and the view shows what it made (or it was cancelled).
    const bool idle = !state.tools.strokes.running() && !state.tools.style.running() && !state.tools.example.running();
    const Scene& scene = state.document.scene();
    const bool example = scene.shading.enabled && scene.shading.example.enabled();
    const bool wanted = state.document.open && (scene.strokes.parameters.enabled || scene.style.enabled || example);
    if (idle && (!wanted || state.view.render.composedWithStrokes || state.view.strokes.cancelled))
      waitingStrokes_ = false;
    else if (++waitedFrames_ > 6000) fail("wait-strokes: no strokes after 6000 frames");
    return;
  }
  if (waitingExport_) {
    // pollExport (the frame loop's, before this) counts the finished ones.
    if (feedback.exportsFinished > exportsBefore_) {
      waitingExport_ = false;
      exportsBefore_ = feedback.exportsFinished;
      if (feedback.lastExport != expectedExport_)
        fail("wait-export: expected the export " + expectedExport_ + ", it was " + feedback.lastExport);
    } else if (!state.tools.exporter.pending()) {
      fail("wait-export: no export is running");
    }
    return;
  }
  waitedFrames_ = 0;
  if (waiting_) {
    pollLightTool(state);
    if (feedback.lightRunsFinished > lightRunsBefore_) {
      waiting_ = false;
      if (!feedback.lastLightError.empty() && !waitQuietly_) fail("add light: " + feedback.lastLightError);
    } else if (!state.tools.lightTool.pending()) {
      fail("add light: the optimisation stopped before it finished");
    }
  } else if (!actions_.empty()) {
    auto action = std::move(actions_.front());
    actions_.pop_front();
    try {
      action();
    } catch (const ScriptError&) {
      throw;
    } catch (const std::exception& e) {
      fail(e.what());
    }
  } else if (next_ < lines_.size()) {
    const Line& line = lines_[next_++];
    lineNumber_ = line.number;
    try {
      run(ui, state, line);
    } catch (const ScriptError&) {
      throw;
    } catch (const std::exception& e) {
      fail(e.what());
    }
  }
  // What the window would show as an error banner fails the script.
  if (feedback.errorCount > errorsBefore_) {
    std::string last = "error";
    for (auto it = feedback.banners.rbegin(); it != feedback.banners.rend(); ++it)
      if (it->error) {
        last = it->text;
        break;
      }
    fail(last);
  }
}

double ScriptRunner::number(const std::string& text) const {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (...) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v)) fail("'" + text + "' is not a number");
  return v;
}

int ScriptRunner::integer(const std::string& text) const {
  const double v = number(text);
  if (v != std::floor(v)) fail("'" + text + "' is not a whole number");
  return static_cast<int>(v);
}

bool ScriptRunner::onOff(const std::string& text) const {
  if (text == "on" || text == "yes") return true;
  if (text == "off" || text == "no") return false;
  fail("expected on or off (got '" + text + "')");
}

void ScriptRunner::run(Ui& ui, AppState& s, const Line& line) {
  Document& document = s.document;
  ViewState& view = s.view;
  Tools& tools = s.tools;
  Feedback& feedback = s.feedback;
  const auto& w = line.words;
  const std::string& c = w[0];
  auto need = [&](std::size_t n, const char* usage) {
    if (w.size() != n + 1) fail(std::string("usage: ") + usage);
  };
  auto lightIndex = [&](const std::string& text) {
    const int n = integer(text);
    const int count = static_cast<int>(document.scene().lights.auxiliary.size());
    if (n < 1 || n > count) fail("no light " + text + " (lights are numbered 1.." + std::to_string(count) + ")");
    return n - 1;
  };
  // A drag: press, kDragSteps motion events, release, one per frame.
  auto drag = [&](Button button, Vec2 from, Vec2 to) {
    actions_.push_back([&ui, &s, button, from] { pointerPress(ui, s, button, from, false); });
    for (int i = 1; i <= kDragSteps; ++i) {
      const Vec2 p = from + (to - from) * (double(i) / kDragSteps);
      actions_.push_back([&ui, &s, p] { pointerMove(ui, s, p); });
    }
    actions_.push_back([&ui, &s, button, to] { pointerRelease(ui, s, button, to); });
  };

  if (runShadingCommand(s, w) || runVolumeCommand(s, w)) {
    // style, example, volume and their expectations (script_shading.cpp, script_volume.cpp)
  } else if (c == "expect-error") {
    // The inner command must fail (an exception or an error banner); the
    // script goes on, and the scene must be as it was (checked by later lines).
    // An exception becomes the banner the window would show.
    if (w.size() < 2) fail("usage: expect-error COMMAND ...");
    const Line inner{line.number, std::vector<std::string>(w.begin() + 1, w.end())};
    const std::uint64_t errors = feedback.errorCount;
    bool failed = false;
    try {
      run(ui, s, inner);
    } catch (const std::exception& e) {
      failed = true;
      if (feedback.errorCount == errors) reportError(feedback, e.what());
    }
    if (!failed && feedback.errorCount == errors) fail("expected '" + rest(w) + "' to fail, it succeeded");
    // The banner stays, as the window shows it (a screenshot can check it).
    errorsBefore_ = feedback.errorCount;
  } else if (c == "open" || c == "load") {
    if (w.size() < 2) fail(c == "open" ? "usage: open MESH|SCENE" : "usage: load SCENE.json");
    requestOpen(ui, s, rest(w));
  } else if (c == "lines") {
    need(2, "lines TYPE on|off");
    setLineEnabled(s, lineTypeFromString(w[1]), onOff(w[2]));
  } else if (c == "threshold") {
    need(2, "threshold TYPE VALUE|pNN");
    setThreshold(s, lineTypeFromString(w[1]), w[2]);
  } else if (c == "trim") {
    need(2, "trim TYPE VALUE");
    setTrim(s, lineTypeFromString(w[1]), number(w[2]));
  } else if (c == "shading") {
    need(1, "shading none|lambert|toon|gooch|hemisphere|flat");
    setShading(s, w[1]);
  } else if (c == "weld") {
    need(1, "weld on|off");
    setWeldVertices(s, onOff(w[1]));
  } else if (c == "hidden") {
    need(1, "hidden on|off");
    setHiddenLines(s, onOff(w[1]));
  } else if (c == "contours-on-creases") {
    need(1, "contours-on-creases on|off");
    setContoursOnCreases(s, onOff(w[1]));
  } else if (c == "grid-resolution") {
    need(2, "grid-resolution TYPE N");
    setGridResolution(s, lineTypeFromString(w[1]), integer(w[2]));
  } else if (c == "export-size") {
    need(1, "export-size WxH");
    const auto x = w[1].find('x');
    if (x == std::string::npos) fail("usage: export-size WxH");
    setExportSize(s, integer(w[1].substr(0, x)), integer(w[1].substr(x + 1)));
  } else if (c == "view") {
    need(2, "view AZIMUTH ELEVATION");
    setOrbitView(view, number(w[1]), number(w[2]));
  } else if (c == "reset-view") {
    resetView(view);
  } else if (c == "projection") {
    need(1, "projection perspective|orthographic");
    if (w[1] != "perspective" && w[1] != "orthographic") fail("usage: projection perspective|orthographic");
    setProjection(document, view,
                  w[1] == "perspective" ? Camera::Projection::Perspective : Camera::Projection::Orthographic);
  } else if (c == "zoom") {
    need(1, "zoom TICKS");
    pointerWheel(document, view, number(w[1]));
  } else if (c == "orbit-drag" || c == "pan-drag" || c == "drag") {
    need(4, "orbit-drag|pan-drag|drag X0 Y0 X1 Y1");
    const Button b = c == "orbit-drag" ? Button::Right : c == "pan-drag" ? Button::Middle : Button::Left;
    drag(b, pixel(view.viewport, w[1], w[2]), pixel(view.viewport, w[3], w[4]));
  } else if (c == "hover") {
    // hover X Y | hover off: where the pointer rests (the brush cursor);
    // a scripted run ignores the real pointer.
    if (w.size() == 2 && w[1] == "off") ui.hoverPixel = {-1, -1};
    else if (w.size() == 3) ui.hoverPixel = pixel(view.viewport, w[1], w[2]);
    else fail("usage: hover X Y | hover off");
  } else if (c == "click") {
    need(2, "click X Y");
    const Vec2 p = pixel(view.viewport, w[1], w[2]);
    lightRunsBefore_ = feedback.lightRunsFinished;
    const bool onMarker =
        view.showGizmos && markerAt(document, view, lightMarkers(document), p, kMarkerPickPixels) >= 0;
    pointerPress(ui, s, Button::Left, p, false);
    pointerRelease(ui, s, Button::Left, p);
    // With the light tool, a click off the markers must start an optimisation.
    if (tools.tool == Tool::Light && !onMarker) {
      if (!tools.lightTool.pending()) fail("light tool: no surface under " + w[1] + " " + w[2]);
      waitForLight(false);
    }
  } else if (c == "tool") {
    need(1, "tool orbit|brush|erase|light");
    const Tool all[] = {Tool::Orbit, Tool::Brush, Tool::Erase, Tool::Light};
    bool found = false;
    for (Tool t : all)
      if (w[1] == toolName(t)) tools.tool = t, found = true;
    if (!found) fail("unknown tool '" + w[1] + "' (expected orbit, brush, erase or light)");
  } else if (c == "brush-radius") {
    need(1, "brush-radius PIXELS");
    tools.brushRadiusPixels = number(w[1]);
  } else if (c == "light-radius") {
    need(1, "light-radius MODEL_UNITS");
    tools.lightRadiusModel = number(w[1]);
  } else if (c == "paint" || c == "erase") {
    need(2, "paint|erase X Y");
    brushAt(document, view, tools, pixel(view.viewport, w[1], w[2]), c == "erase");
  } else if (c == "grow" || c == "shrink") {
    need(1, "grow|shrink RINGS");
    growSelection(document, tools, feedback, c == "grow" ? integer(w[1]) : -integer(w[1]));
  } else if (c == "clear-selection") {
    clearSelection(tools);
  } else if (c == "add-light") {
    need(2, "add-light spot|point|directional add-detail|remove-lines");
    tools.newLightType = auxiliaryLightTypeFromString(w[1]);
    tools.newLightGoal = lightGoalFromString(w[2]);
    lightRunsBefore_ = feedback.lightRunsFinished;
    addLightForSelection(document, tools);
    waitForLight(false);
  } else if (c == "start-light") {
    // As add-light, without waiting: the frames go on while it runs.
    need(2, "start-light spot|point|directional add-detail|remove-lines");
    tools.newLightType = auxiliaryLightTypeFromString(w[1]);
    tools.newLightGoal = lightGoalFromString(w[2]);
    lightRunsBefore_ = feedback.lightRunsFinished;
    addLightForSelection(document, tools);
  } else if (c == "strokes") {
    // strokes on|off, or strokes NAME VALUE for segmentation, affinity, levels,
    // colour (on|off), sigma, spacing: the panel's edits.
    if (w.size() != 2 && w.size() != 3)
      fail("usage: strokes on|off | strokes segmentation|affinity|levels|colour|sigma|spacing VALUE");
    SceneStrokes next = document.scene().strokes;
    StrokeParameters& p = next.parameters;
    if (w.size() == 2) p.enabled = onOff(w[1]);
    else if (w[1] == "segmentation") p.segmentation = segmentationFromString(w[2]);
    else if (w[1] == "affinity") p.affinity.measure = affinityMeasureFromString(w[2]);
    else if (w[1] == "colour") p.colorByStroke = onOff(w[2]);
    else if (w[1] == "sigma") p.affinity.sigma = number(w[2]);
    else if (w[1] == "spacing") p.spacing = number(w[2]);
    else if (w[1] == "levels") {
      p.levels.clear();
      std::stringstream in(w[2]);
      for (std::string k; std::getline(in, k, ',');) p.levels.push_back(integer(k));
    } else fail("unknown strokes setting '" + w[1] + "'");
    setStrokes(s, next, "Strokes (script)");
  } else if (c == "wait-strokes") {
    waitingStrokes_ = true;
  } else if (c == "cancel-strokes") {
    tools.strokes.cancel();
  } else if (c == "expect-strokes") {
    // expect-strokes none|some|N: strokes in the view's drawing.
    need(1, "expect-strokes none|some|N");
    std::size_t n = 0;
    if (view.render.result)
      for (const DrawingLayer& l : view.render.result->drawing.layers)
        if (l.name.rfind("strokes", 0) == 0) n += l.polylines.size();
    const bool ok = w[1] == "none" ? n == 0 : w[1] == "some" ? n > 0 : int(n) == integer(w[1]);
    if (!ok) fail("expected " + w[1] + " strokes in the view, found " + std::to_string(n));
  } else if (c == "cancel-light") {
    tools.lightTool.cancel();
  } else if (c == "wait-light") {
    // Waits for a started optimisation; a cancelled one is not an error here.
    if (tools.lightTool.pending()) waitForLight(true);
  } else if (c == "select-light") {
    need(1, "select-light N");
    selectLight(tools, lightIndex(w[1]));
  } else if (c == "delete-light") {
    need(1, "delete-light N");
    deleteLight(s, lightIndex(w[1]));
  } else if (c == "drag-light") {
    need(3, "drag-light N X Y");
    const int index = lightIndex(w[1]);
    const Camera camera = workingCamera(document, view);
    const Projector projector(camera, view.viewport.width, view.viewport.height);
    std::optional<Vec2> from;
    for (const auto& m : lightMarkers(document)) {
      Vec2 at;
      bool edge = false;
      if (m.index == index && markerPixel(projector, m, at, edge)) from = at;  // where it is drawn
    }
    if (!from) fail("light " + w[1] + " has no marker to drag");
    drag(Button::Left, *from, pixel(view.viewport, w[2], w[3]));
  } else if (c == "undo") {
    undo(s);
  } else if (c == "redo") {
    redo(s);
  } else if (c == "save") {
    if (w.size() < 2) fail("usage: save SCENE.json");
    saveDocument(document, view, rest(w));
  } else if (c == "export") {
    if (w.size() < 2) fail("usage: export PATH.png|PATH.svg|PATH.pdf");
    exportDrawing(document, view, rest(w));
  } else if (c == "export-in-background") {
    // As the export dialog: the window goes on drawing while it renders.
    if (w.size() < 2) fail("usage: export-in-background PATH.png|PATH.svg|PATH.pdf");
    exportsBefore_ = feedback.exportsFinished;
    startExport(s, rest(w));
  } else if (c == "cancel-export") {
    if (!tools.exporter.running()) fail("cancel-export: no export is running");
    tools.exporter.cancel();
  } else if (c == "wait-export") {
    // wait-export [written|cancelled]: until the started export ends as said.
    if (w.size() > 2 || (w.size() == 2 && w[1] != "written" && w[1] != "cancelled"))
      fail("usage: wait-export [written|cancelled]");
    if (!tools.exporter.pending() && feedback.exportsFinished <= exportsBefore_)
      fail("wait-export: no export was started (export-in-background)");
    expectedExport_ = w.size() == 2 ? w[1] : "written";
    waitingExport_ = true;
  } else if (c == "autosave") {
    if (!autosave(document, view, feedback, 0, true)) fail("autosave: the scene has no unsaved changes");
  } else if (c == "expect-lights") {
    need(1, "expect-lights N");
    const auto n = document.scene().lights.auxiliary.size();
    if (int(n) != integer(w[1])) fail("expected " + w[1] + " lights, the scene has " + std::to_string(n));
  } else if (c == "expect-dirty") {
    need(1, "expect-dirty yes|no");
    const bool isDirty = dirty(document, view);
    if (isDirty != onOff(w[1])) fail(std::string("expected the scene to be ") + (isDirty ? "saved" : "unsaved"));
  } else if (c == "expect-selection") {
    need(1, "expect-selection none|some|N");
    const auto n = tools.selection.size();
    const bool ok = w[1] == "none" ? n == 0 : w[1] == "some" ? n > 0 : int(n) == integer(w[1]);
    if (!ok) fail("expected selection " + w[1] + ", it holds " + std::to_string(n) + " vertices");
  } else if (c == "expect-recovery") {
    need(1, "expect-recovery yes|no");
    if (hasRecovery() != onOff(w[1])) fail(std::string("expected ") + (hasRecovery() ? "no " : "a ") + "recovery file at " + recoveryPath());
  } else if (c == "show") {
    // Opens a window of the UI, for screenshots of it.
    if (w.size() == 3 && w[1] == "line-settings") {
      ui.openLineSettings = int(lineTypeFromString(w[2]));
      return;
    }
    need(1, "show help|open|save|export|unsaved|recovery|line-settings TYPE");
    if (w[1] == "help") ui.showHelp = true;
    else if (w[1] == "open") showOpenDialog(ui, s);
    else if (w[1] == "save") saveOrAsk(ui, document, view, feedback, true);
    else if (w[1] == "export") showExportDialog(ui, s);
    else if (w[1] == "unsaved") ui.askUnsaved = true;
    else if (w[1] == "recovery") ui.askRecovery = true;
    else fail("usage: show help|open|save|export|unsaved|recovery|line-settings TYPE");
  } else if (c == "scroll-panel") {
    // Scrolls the side panel to a section's header (or its top or bottom), as the wheel would.
    if (w.size() < 2) fail("usage: scroll-panel top|bottom|SECTION");
    ui.scrollTo = rest(w);
    const char* known[] = {"top", "bottom", "Tools", "Lines", "Strokes", "Style", "Lights", "Shading, geometry, export"};
    if (std::find(std::begin(known), std::end(known), ui.scrollTo) == std::end(known))
      fail("scroll-panel: no section '" + ui.scrollTo + "' (Tools, Lines, Strokes, Style, Lights, Shading, geometry, export)");
    actions_.push_back([] {});
  } else if (c == "expect-layout") {
    // The layout of the frame just drawn: everything reachable, inside the window, not over the model.
    need(0, "expect-layout");
    actions_.push_back([this, &ui, &s] {
      std::string all;
      for (const auto& p : layoutProblems(ui, s.view.viewport)) all += (all.empty() ? "" : "; ") + p;
      if (!all.empty()) fail("layout: " + all);
    });
  } else if (c == "expect-marker") {
    need(2, "expect-marker N edge|inside");
    const int index = lightIndex(w[1]);
    if (w[2] != "edge" && w[2] != "inside") fail("usage: expect-marker N edge|inside");
    const bool wanted = w[2] == "edge";
    actions_.push_back([this, &ui, index, wanted, n = w[1]] {
      const auto& markers = ui.layout.markers;
      const auto m = std::find_if(markers.begin(), markers.end(), [&](const auto& p) { return p.index == index; });
      if (m == markers.end()) fail("light " + n + " has no marker in the view");
      if (m->edge != wanted)
        fail("light " + n + "'s marker is " + (m->edge ? "an edge indicator" : "inside the view"));
    });
  } else if (c == "frames") {
    need(1, "frames N");
    for (int i = integer(w[1]); i > 0; --i) actions_.push_back([] {});
  } else if (c == "screenshot") {
    if (w.size() < 2) fail("usage: screenshot PATH.png");
    const std::string path = rest(w);
    // Two frames first, so every window has settled its layout.
    actions_.push_back([] {});
    actions_.push_back([this, path] { screenshot = path; });
  } else if (c == "spin") {
    need(2, "spin FRAMES DEGREES_PER_FRAME");
    const int frames = integer(w[1]);
    const double step = number(w[2]);
    // Turns the orbit about +Y, one step per frame, and measures those frames.
    for (int i = 1; i <= frames; ++i)
      actions_.push_back([this, &s, step] {
        double az = 0, el = 0;
        if (const auto* o = std::get_if<OrbitView>(&s.view.camera.view)) {
          az = o->azimuthDegrees;
          el = o->elevationDegrees;
        } else {
          const Vec3 e = normalized(workingCamera(s.document, s.view).eye);
          az = std::atan2(e.x, e.z) * 180 / 3.14159265358979323846;
          el = std::asin(std::clamp(e.y, -1.0, 1.0)) * 180 / 3.14159265358979323846;
        }
        setOrbitView(s.view, az + step, el);
        stats.measuring = true;
      });
  } else {
    fail("unknown command '" + c + "' (see docs/gui.md)");
  }
}

}  // namespace photic::gui

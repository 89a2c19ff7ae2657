// The named edits the panels and the script share, the brush selection and
// the light tools. Each scene edit is a copy of history.current() with one
// change, handed to commit() (app_state.cpp).
#include <algorithm>
#include <cmath>
#include <iterator>
#include <variant>

#include "app_state.h"
#include "photic/core/error.h"
#include "photic/geometry/geodesic.h"
#include "photic/lines/strength.h"
#include "photic/render/shading.h"

namespace photic::gui {

namespace {

Scene editable(const AppState& state) { return state.document.scene(); }

std::string lightLabel(const SceneLight& light, std::size_t index) {
  return light.name.empty() ? "light " + std::to_string(index + 1) : light.name;
}

}  // namespace

void setLineEnabled(AppState& state, LineType type, bool on) {
  Scene next = editable(state);
  editedLineType(next, state.tools, type).enabled = on;
  commit(state, std::string(on ? "Show " : "Hide ") + toString(type), next);
}

void setThreshold(AppState& state, LineType type, const std::string& text, const std::string& mergeKey) {
  const StrengthThreshold t = parseStrengthThreshold(text);
  const bool percentile = t.mode == StrengthThreshold::Mode::Percentile;
  // The same range photic-render accepts for --threshold.
  if (!std::isfinite(t.value) || t.value < 0 || (percentile && t.value > 100))
    throw ParameterError(toString(type) + " threshold: expected a strength >= 0 or pPERCENTILE with 0..100 (got '" +
                         text + "')");
  Scene next = editable(state);
  editedLineType(next, state.tools, type).threshold = t;
  commit(state, "Set " + toString(type) + " threshold", next, mergeKey);
}

void setTrim(AppState& state, LineType type, double trim, const std::string& mergeKey) {
  if (!hasTrim(type)) throw ParameterError(toString(type) + " has no trim");
  if (!std::isfinite(trim) || trim < 0) throw ParameterError(toString(type) + " trim must be a number >= 0");
  Scene next = editable(state);
  editedLineType(next, state.tools, type).trim = trim;
  commit(state, "Set " + toString(type) + " trim", next, mergeKey);
}

void setShading(AppState& state, const std::string& style) {
  Scene next = editable(state);
  if (style == "none") {
    next.shading.enabled = false;
  } else {
    next.shading.style = shadingStyleFromString(style);
    next.shading.enabled = true;
  }
  commit(state, "Shading " + style, next);
}

void setHiddenLines(AppState& state, bool on) {
  Scene next = editable(state);
  next.output.hiddenLines = on;
  commit(state, on ? "Show hidden lines" : "Hide hidden lines", next);
}

void setWeldVertices(AppState& state, bool on) {
  Scene next = editable(state);
  // Welding renumbers the vertices: a painted region would name others.
  for (const SceneLight& l : next.lights.auxiliary)
    if (std::holds_alternative<VertexRegion>(l.region))
      throw ParameterError("welding cannot change while a light's region is painted on the mesh's vertices");
  next.mesh.weldVertices = on;
  commit(state, on ? "Weld vertices" : "Keep coincident vertices apart", next);
}

void setGridResolution(AppState& state, LineType type, int resolution) {
  if (!lineTypeInfo(type).hasResolution) throw ParameterError(toString(type) + " has no grid resolution");
  Scene next = editable(state);
  editedLineType(next, state.tools, type).resolution = resolution;
  commit(state, "Grid resolution of " + toString(type) + " " + std::to_string(resolution), next);
}

void setContoursOnCreases(AppState& state, bool on) {
  Scene next = editable(state);
  editedLineType(next, state.tools, LineType::Contour).onCreases = on;
  commit(state, on ? "Contours on creases" : "No contours on creases", next);
}

void setExportSize(AppState& state, int width, int height) {
  Scene next = editable(state);
  next.output.width = width;
  next.output.height = height;
  commit(state, "Export size " + std::to_string(width) + "x" + std::to_string(height), next);
}

void deleteLight(AppState& state, int index) {
  Scene next = editable(state);
  auto& lights = next.lights.auxiliary;
  if (index < 0 || index >= static_cast<int>(lights.size()))
    throw ParameterError("no light " + std::to_string(index + 1) + " to delete (the scene has " +
                         std::to_string(lights.size()) + ")");
  const std::string label = lightLabel(lights[index], index);
  lights.erase(lights.begin() + index);
  commit(state, "Delete " + label, next);
  int& selected = state.tools.selectedLight;
  if (selected >= static_cast<int>(lights.size())) selected = static_cast<int>(lights.size()) - 1;
}

void brushAt(const Document& document, const ViewState& view, Tools& tools, Vec2 pixel, bool erase) {
  if (!document.open) throw ParameterError("no model is open");
  const std::vector<int> hit =
      brushVertices(*document.session, currentScene(document, view), view.viewport, pixel, tools.brushRadiusPixels);
  if (hit.empty()) return;
  std::vector<int> out;
  const std::vector<int>& selection = tools.selection;
  if (erase) std::set_difference(selection.begin(), selection.end(), hit.begin(), hit.end(), std::back_inserter(out));
  else std::set_union(selection.begin(), selection.end(), hit.begin(), hit.end(), std::back_inserter(out));
  if (out != selection) {
    tools.selection = std::move(out);
    ++tools.selectionRevision;
  }
}

void growSelection(const Document& document, Tools& tools, Feedback& feedback, int rings) {
  if (!document.open) throw ParameterError("no model is open");
  if (tools.selection.empty()) throw ParameterError("nothing is selected: paint a region with the brush first");
  tools.selection = growRegion(document.session->geometry(), tools.selection, rings);
  ++tools.selectionRevision;
  if (tools.selection.empty())
    reportInfo(feedback, "the selection was narrower than the rings removed and is now empty");
}

void clearSelection(Tools& tools) {
  if (tools.selection.empty()) return;
  tools.selection.clear();
  ++tools.selectionRevision;
}

void selectLight(Tools& tools, int index) {
  if (tools.selectedLight == index) return;
  tools.selectedLight = index;
  ++tools.selectionRevision;
}

namespace {
void startLight(const Document& document, Tools& tools, std::vector<int> region) {
  if (tools.lightTool.running()) throw ParameterError("a light is already being optimised (cancel it first)");
  tools.lightTool.start(document.session, std::move(region), tools.newLightType, tools.newLightGoal,
                        designViewOf(*document.session, document.scene()));
}
}  // namespace

void addLightForSelection(const Document& document, Tools& tools) {
  if (!document.open) throw ParameterError("no model is open");
  if (tools.selection.empty())
    throw ParameterError("add light: paint a region first (brush tool), or click the model with the light tool");
  startLight(document, tools, tools.selection);
}

bool addLightAtPixel(const Document& document, const ViewState& view, Tools& tools, Vec2 pixel) {
  if (!document.open) throw ParameterError("no model is open");
  const auto point = pickSurface(*document.session, currentScene(document, view), view.viewport, pixel);
  if (!point) return false;
  const double radius = document.session->mesh().transform.lengthToNormalized(lightDiscRadius(document, tools));
  std::vector<int> region = geodesicDisc(document.session->geometry(), *point, radius);
  // The disc is shown as the selection while the optimiser runs.
  tools.selection = region;
  ++tools.selectionRevision;
  startLight(document, tools, std::move(region));
  return true;
}

bool pollLightTool(AppState& state) {
  auto outcome = state.tools.lightTool.poll();
  if (!outcome) return false;
  Feedback& feedback = state.feedback;
  ++feedback.lightRunsFinished;
  feedback.lastLightError.clear();
  if (outcome->cancelled) {
    feedback.lastLightError = "the optimisation was cancelled";
    reportInfo(feedback, "add light: " + feedback.lastLightError);
    return false;
  }
  if (!outcome->light) {
    feedback.lastLightError = outcome->error;
    reportError(feedback, "add light: " + outcome->error);
    return false;
  }
  Scene next = editable(state);
  SceneLight light = *outcome->light;
  const std::size_t index = next.lights.auxiliary.size();
  if (light.name.empty()) light.name = toString(light.type) + " " + std::to_string(index + 1);
  next.lights.auxiliary.push_back(light);
  try {
    commit(state, "Add " + light.name + " (" + toString(outcome->goal) + ")", next);
  } catch (const std::exception& e) {
    feedback.lastLightError = e.what();
    reportError(feedback, std::string("add light: ") + e.what());
    return false;
  }
  selectLight(state.tools, static_cast<int>(index));
  clearSelection(state.tools);
  return true;
}

}  // namespace photic::gui

// The side panel: tools, line types, shading/geometry/export settings.
// Lights are in panels_lights.cpp. Every widget shows history.current() and
// hands a change to an AppState command (one undo step per gesture).
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstdio>
#include <sstream>

#include "photic/core/error.h"
#include "photic/lines/extract.h"
#include "photic/lines/strength.h"
#include "ui.h"

namespace photic::gui {

namespace {

void colorFromHex(const std::string& hex, float out[3]) {
  Rgb c{0, 0, 0};
  try {
    c = parseColor(hex);
  } catch (...) {
  }
  out[0] = float(c.r);
  out[1] = float(c.g);
  out[2] = float(c.b);
}

std::string hexFromColor(const float c[3]) {
  char buf[8];
  auto byte = [](float v) { return int(v < 0 ? 0 : v > 1 ? 255 : v * 255 + 0.5f); };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c[0]), byte(c[1]), byte(c[2]));
  return buf;
}

std::string levelsText(const std::vector<double>& levels) {
  std::ostringstream out;
  for (std::size_t i = 0; i < levels.size(); ++i) out << (i ? "," : "") << levels[i];
  return levels.empty() ? "0.25,0.5,0.75" : out.str();
}

std::vector<double> parseLevels(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (...) {
      used = 0;
    }
    if (used == 0 || (used < item.size() && item.find_first_not_of(' ', used) != std::string::npos))
      throw ParameterError("isophote levels: '" + item + "' is not a number");
    if (v < -1 || v > 1) throw ParameterError("isophote levels must lie in [-1, 1] (got " + item + ")");
    out.push_back(v);
  }
  if (out.empty()) throw ParameterError("isophote levels: give at least one level");
  return out;
}

// The type's counts in the last view render: of the edited surface in a volume scene.
const LineTypeStats* statsOf(const AppState& state, LineType type) {
  const auto& result = state.view.render.result;
  if (!result) return nullptr;
  const int surface = editedSurface(state.document.scene(), state.tools);
  const auto& lines = surface >= 0 && std::size_t(surface) < result->surfaces.size()
                          ? result->surfaces[std::size_t(surface)].lines
                          : result->lines;
  for (const auto& s : lines)
    if (s.type == type) return &s;
  return nullptr;
}

// The colour of a type's visible (or hidden) lines as a swatch that opens the picker.
void colourSwatch(Ui& ui, AppState& state, LineType type, bool hidden, const char* label = "##colour") {
  const LineTypeSettings& settings = editedLineType(state.document.scene(), state.tools, type);
  const LineStyle& style = hidden ? settings.hidden : settings.visible;
  const std::string what = toString(type) + (hidden ? " hidden" : "");
  float color[3];
  colorFromHex(style.color, color);
  const bool recolored = ImGui::ColorEdit3(label, color, ImGuiColorEditFlags_NoInputs);
  const std::string colorKey = gestureKey(ui, what + " colour");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s: %s (click to change)", what.c_str(), style.color.c_str());
  if (recolored)
    guard(state.feedback, [&] {
      Scene next = state.document.scene();
      (hidden ? editedLineType(next, state.tools, type).hidden : editedLineType(next, state.tools, type).visible).color = hexFromColor(color);
      commit(state, "Colour of " + what, next, colorKey);
    });
}

void lineStyleWidgets(Ui& ui, AppState& state, LineType type, bool hidden) {
  const LineTypeSettings& settings = editedLineType(state.document.scene(), state.tools, type);
  const LineStyle& style = hidden ? settings.hidden : settings.visible;
  const std::string what = toString(type) + (hidden ? " hidden" : "");
  colourSwatch(ui, state, type, hidden, hidden ? "hidden colour" : "colour");
  float width = float(style.width);
  ImGui::SetNextItemWidth(120);
  const bool changed = ImGui::DragFloat(hidden ? "hidden width" : "width", &width, 0.05f, 0.0f, 20.0f, "%.2f px");
  const std::string key = gestureKey(ui, what + " width");
  if (changed)
    guard(state.feedback, [&] {
      Scene next = state.document.scene();
      (hidden ? editedLineType(next, state.tools, type).hidden : editedLineType(next, state.tools, type).visible).width = width;
      commit(state, "Width of " + what, next, key);
    });
}

// One row of the line list: the colour swatch (click: the colour picker), the
// toggle, the visible pieces and a button for the type's other settings.
void lineTypeRow(Ui& ui, AppState& state, LineType type) {
  const int index = int(type);
  const LineTypeSettings& settings = editedLineType(state.document.scene(), state.tools, type);
  ImGui::PushID(index);
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  colourSwatch(ui, state, type, false);
  ImGui::TableNextColumn();
  bool on = settings.enabled;
  // The label for people, the scene-file name as the widget's id (scripts and tooltips use the name).
  const std::string checkbox = std::string(lineTypeInfo(type).label) + "##" + toString(type);
  if (ImGui::Checkbox(checkbox.c_str(), &on)) guard(state.feedback, [&] { setLineEnabled(state, type, on); });
  ImGui::TableNextColumn();
  if (const LineTypeStats* s = statsOf(state, type)) {
    ImGui::TextDisabled("%zu", s->visiblePieces);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%zu polylines of %zu candidates; %zu visible and %zu hidden pieces; threshold %.4g",
                        s->polylines, s->candidates, s->visiblePieces, s->hiddenPieces, s->threshold);
  }
  ImGui::TableNextColumn();
  if (ImGui::SmallButton("...") || ui.openLineSettings == index) ImGui::OpenPopup("settings");
  if (ui.openLineSettings == index) ui.openLineSettings = -1;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s: width, threshold and more", toString(type).c_str());
  if (ImGui::BeginPopup("settings")) {
    ImGui::TextUnformatted(lineTypeInfo(type).label);
    ImGui::Separator();
    lineStyleWidgets(ui, state, type, false);
    if (state.document.scene().output.hiddenLines) lineStyleWidgets(ui, state, type, true);

    // Threshold as text: an absolute strength "0.3" or a percentile "p60" (strength.h).
    std::string& text = ui.thresholdText[index];
    if (ui.editingThreshold != index) text = toString(settings.threshold);
    ImGui::SetNextItemWidth(120);
    ImGui::InputText("threshold (value or pNN)", &text);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("strength threshold: an absolute value (0.3) or a percentile (p60)");
    if (ImGui::IsItemActive()) ui.editingThreshold = index;
    if (ImGui::IsItemDeactivated()) {
      ui.editingThreshold = -1;
      if (text != toString(settings.threshold)) guard(state.feedback, [&] { setThreshold(state, type, text); });
    }

    bool fade = settings.fadeByStrength;
    if (ImGui::Checkbox("fade by strength", &fade))
      guard(state.feedback, [&] {
        Scene next = state.document.scene();
        editedLineType(next, state.tools, type).fadeByStrength = fade;
        commit(state, std::string(fade ? "Fade " : "Unfade ") + toString(type), next);
      });
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("weak lines (just over the threshold) faint, strong ones solid");

    if (hasTrim(type)) {
      float trim = float(settings.trim);
      ImGui::SetNextItemWidth(120);
      // Scale-free (a curvature measure times the feature size h), degrees for creases.
      const std::string label = std::string("trim (") + lineTypeInfo(type).trimUnit + ")";
      const bool changed = ImGui::DragFloat(label.c_str(), &trim, float(std::max(1e-5, defaultTrim(type) * 0.02)), 0.0f,
                                            1e6f, "%.5g");
      const std::string key = gestureKey(ui, toString(type) + " trim");
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (default %g)", trimMeaning(type), defaultTrim(type));
      if (changed) guard(state.feedback, [&] { setTrim(state, type, trim, key); });
    }
    if (lineTypeInfo(type).hasOnCreases) {
      bool onCreases = settings.onCreases;
      if (ImGui::Checkbox("on creases", &onCreases))
        guard(state.feedback, [&] { setContoursOnCreases(state, onCreases); });
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("also draw the creases seen edge-on (one face toward the viewer, one away): the outline "
                          "where the surface folds sharply, which the vertex normals average away");
    }
    if (lineTypeInfo(type).hasResolution) {
      int n = settings.resolution;
      ImGui::SetNextItemWidth(120);
      ImGui::InputInt("grid N (0 auto)", &n, 64, 256);
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the geometry image's texels add up to about N x N (0: 3 sqrt(vertices), 128..2048)");
      if (ImGui::IsItemDeactivatedAfterEdit())
        runBusy(ui, state.feedback, "Building the geometry image ...",
                [&state, type, n] { setGridResolution(state, type, n); });
    }
    if (lineTypeInfo(type).hasLevels) {
      std::string& levels = ui.levelsText[index];
      if (ui.editingLevels != index) levels = levelsText(settings.levels);
      ImGui::SetNextItemWidth(160);
      ImGui::InputText("levels", &levels);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("values of f = n.l in [-1, 1], comma-separated");
      if (ImGui::IsItemActive()) ui.editingLevels = index;
      if (ImGui::IsItemDeactivated()) {
        ui.editingLevels = -1;
        if (levels != levelsText(settings.levels))
          guard(state.feedback, [&] {
            Scene next = state.document.scene();
            editedLineType(next, state.tools, type).levels = parseLevels(levels);
            commit(state, "Isophote levels", next);
          });
      }
    }
    ImGui::EndPopup();
  }
  ImGui::PopID();
}

}  // namespace

void drawSidePanel(Ui& ui, AppState& state, double x, double y, double width, double height) {
  ImGui::SetNextWindowPos(ImVec2(float(x), float(y)));
  ImGui::SetNextWindowSize(ImVec2(float(width), float(height)));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoBringToFrontOnFocus;
  ImGui::Begin("side panel", nullptr, flags);
  Ui::Layout& layout = ui.layout;
  layout.panelTop = y;
  layout.panelHeight = ImGui::GetWindowHeight();
  layout.sections.clear();
  if (!state.document.open) {
    ImGui::TextWrapped("No model open. Open a mesh or scene with File > Open (Ctrl+O), or drop a file on the window.");
    ImGui::End();
    return;
  }
  // Each section collapses, and the panel scrolls when the open ones are
  // taller than the window (docs/gui.md); the layout records where each
  // header is, so a script can check that every one can be scrolled to.
  using Section = void (*)(Ui&, AppState&);
  const auto tools = [](Ui&, AppState& s) { drawToolsSection(s.document, s.view, s.tools, s.feedback); };
  const std::pair<const char*, Section> sections[] = {{"Tools", tools},
                                                      {"Volume", drawVolumeSection},
                                                      {"Lines", drawLinesSection},
                                                      {"Strokes", drawStrokesSection},
                                                      {"Style", drawStyleSection},
                                                      {"Lights", drawLightsSection},
                                                      {"Shading, geometry, export", drawSceneSection}};
  if (ui.scrollTo == "top") ImGui::SetScrollY(0);
  for (const auto& [name, draw] : sections) {
    if (draw == drawVolumeSection && !state.document.scene().volume.enabled()) continue;
    const float top = ImGui::GetCursorPosY();
    if (ui.scrollTo == name) ImGui::SetScrollHereY(0);
    const bool open = ImGui::CollapsingHeader(name, ImGuiTreeNodeFlags_DefaultOpen);
    layout.sections.push_back({name, top, ImGui::GetItemRectSize().y});
    if (open) draw(ui, state);
  }
  if (ui.scrollTo == "bottom") ImGui::SetScrollHereY(1);
  ui.scrollTo.clear();
  layout.panelScrollMax = ImGui::GetScrollMaxY();
  ImGui::End();
}

void drawToolsSection(const Document& document, ViewState& view, Tools& tools, Feedback& feedback) {
  int tool = int(tools.tool);
  ImGui::RadioButton("orbit (O)", &tool, int(Tool::Orbit));
  ImGui::SameLine(130);
  ImGui::RadioButton("brush (B)", &tool, int(Tool::Brush));
  ImGui::RadioButton("light (L)", &tool, int(Tool::Light));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("click the model: an optimised light for the disc around the point");
  ImGui::SameLine(130);
  ImGui::RadioButton("erase (E)", &tool, int(Tool::Erase));
  tools.tool = Tool(tool);
  if (tools.tool == Tool::Brush || tools.tool == Tool::Erase) {
    float r = float(tools.brushRadiusPixels);
    ImGui::SetNextItemWidth(160);
    if (ImGui::SliderFloat("brush radius", &r, 1, 200, "%.0f px")) tools.brushRadiusPixels = r;
  }
  if (tools.tool == Tool::Light) {
    float r = float(lightDiscRadius(document, tools));
    const float b = float(boundingRadius(document));
    ImGui::SetNextItemWidth(110);
    if (ImGui::DragFloat("disc radius (model units)", &r, b * 0.002f, b * 0.001f, b, "%.4g"))
      tools.lightRadiusModel = r;
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("geodesic radius of the region a click lights, in model units (bounding radius %.4g)", b);
  }
  ImGui::Text("selection: %zu vertices", tools.selection.size());
  ImGui::BeginDisabled(tools.selection.empty());
  if (ImGui::Button("grow ring")) guard(feedback, [&] { growSelection(document, tools, feedback, 1); });
  ImGui::SameLine();
  if (ImGui::Button("shrink ring")) guard(feedback, [&] { growSelection(document, tools, feedback, -1); });
  ImGui::SameLine();
  if (ImGui::Button("clear")) clearSelection(tools);
  ImGui::EndDisabled();

  ImGui::Separator();
  int projection = int(view.camera.projection);
  bool projectionChanged = ImGui::RadioButton("persp.", &projection, int(Camera::Projection::Perspective));
  ImGui::SameLine();
  projectionChanged |= ImGui::RadioButton("ortho (P)", &projection, int(Camera::Projection::Orthographic));
  if (projectionChanged) setProjection(document, view, Camera::Projection(projection));
  ImGui::SameLine();
  if (ImGui::SmallButton("reset (R)")) resetView(view);
  if (view.camera.projection == Camera::Projection::Perspective) {
    float fov = float(view.camera.fovYDegrees);
    ImGui::SetNextItemWidth(160);
    if (ImGui::SliderFloat("field of view", &fov, 5, 120, "%.1f\u00b0")) {
      SceneCamera c = view.camera;
      c.fovYDegrees = fov;
      setView(view, c);
    }
  }
  ImGui::Checkbox("pale shading when unshaded", &view.ghostShading);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("view only: the drawing has no shading, the model is shown pale so it can be seen and painted");
  if (ImGui::Checkbox("light markers and regions", &view.showGizmos)) ++view.regionRevision;
}

void drawLinesSection(Ui& ui, AppState& state) {
  if (ImGui::BeginTable("line types", 4, ImGuiTableFlags_SizingFixedFit)) {
    ImGui::TableSetupColumn("colour");
    ImGui::TableSetupColumn("type", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("pieces");
    ImGui::TableSetupColumn("settings");
    for (LineType type : sceneLineTypes()) lineTypeRow(ui, state, type);
    ImGui::EndTable();
  }
  bool hidden = state.document.scene().output.hiddenLines;
  if (ImGui::Checkbox("hidden lines (dashed, below)", &hidden))
    guard(state.feedback, [&] { setHiddenLines(state, hidden); });
}

}  // namespace photic::gui

// Shading, main light, geometry and export settings of the scene.
#include <imgui.h>

#include <variant>

#include "ui.h"

namespace photic::gui {

void exportSettingsWidgets(AppState& state, float width) {
  const SceneOutput& out = state.document.scene().output;
  int size[2] = {out.width, out.height};
  ImGui::SetNextItemWidth(width);
  ImGui::InputInt2("export size (pixels)", size);
  if (ImGui::IsItemDeactivatedAfterEdit()) guard(state.feedback, [&] { setExportSize(state, size[0], size[1]); });
  bool white = out.background == Background::White;
  if (ImGui::Checkbox("white background (PNG)", &white))
    guard(state.feedback, [&] {
      Scene next = state.document.scene();
      next.output.background = white ? Background::White : Background::Transparent;
      commit(state, white ? "White background" : "Transparent background", next);
    });
}

namespace {
// Welding renumbers the vertices, so it stays as it is while a light's
// region is a painted vertex set (that set would then name other vertices).
void meshCleaningWidgets(Ui& ui, AppState& state) {
  const Scene& scene = state.document.scene();
  bool painted = false;
  for (const SceneLight& l : scene.lights.auxiliary)
    painted = painted || std::holds_alternative<VertexRegion>(l.region);
  bool weld = scene.mesh.weldVertices;
  ImGui::BeginDisabled(painted);
  if (ImGui::Checkbox("weld coincident vertices", &weld))
    runBusy(ui, state.feedback, "Reloading the mesh ...", [&state, weld] { setWeldVertices(state, weld); });
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(painted ? "a light's region is painted on these vertices: remove it to change this"
                              : "off: patches that only share positions stay apart, their seams drawn as boundaries");
}
}  // namespace

void drawSceneSection(Ui& ui, AppState& state) {
  const Scene& scene = state.document.scene();

  // Shading: exported as the drawing's underlay, shown in the view with OpenGL.
  const char* styles[] = {"none", "lambert", "toon", "gooch", "hemisphere", "flat"};
  int current = scene.shading.enabled ? 1 + int(scene.shading.style) : 0;
  ImGui::SetNextItemWidth(140);
  if (ImGui::Combo("shading", &current, styles, IM_ARRAYSIZE(styles)))
    guard(state.feedback, [&] { setShading(state, styles[current]); });
  if (scene.shading.enabled && scene.shading.style == ShadingStyle::Toon) {
    int bands = scene.shading.toonBands;
    ImGui::SetNextItemWidth(140);
    const bool changed = ImGui::SliderInt("toon bands", &bands, 1, 16);
    const std::string key = gestureKey(ui, "toon bands");
    if (changed)
      guard(state.feedback, [&] {
        Scene next = state.document.scene();
        next.shading.toonBands = bands;
        commit(state, "Toon bands", next, key);
      });
  }
  if (scene.shading.enabled &&
      (scene.shading.style == ShadingStyle::Lambert || scene.shading.style == ShadingStyle::Toon)) {
    float ambient = float(scene.shading.ambient);
    ImGui::SetNextItemWidth(140);
    const bool changed = ImGui::SliderFloat("ambient", &ambient, 0, 1, "%.2f");
    const std::string key = gestureKey(ui, "ambient");
    if (changed)
      guard(state.feedback, [&] {
        Scene next = state.document.scene();
        next.shading.ambient = ambient;
        commit(state, "Ambient", next, key);
      });
  }

  drawExampleWidgets(ui, state);

  // The main light the PELs (and the shading) use outside every light's region.
  int main = int(scene.lights.main);
  const char* mains[] = {"headlight", "eye point"};
  ImGui::SetNextItemWidth(140);
  if (ImGui::Combo("main light", &main, mains, 2))
    guard(state.feedback, [&] {
      Scene next = state.document.scene();
      next.lights.main = MainLight(main);
      commit(state, std::string("Main light ") + mains[main], next);
    });
  float mainIntensity = float(scene.lights.mainIntensity);
  ImGui::SetNextItemWidth(140);
  const bool intensityChanged = ImGui::DragFloat("main intensity", &mainIntensity, 0.01f, 0.0f, 10.0f, "%.3f");
  const std::string intensityKey = gestureKey(ui, "main intensity");
  if (intensityChanged)
    guard(state.feedback, [&] {
      Scene next = state.document.scene();
      next.lights.mainIntensity = mainIntensity;
      commit(state, "Main light intensity", next, intensityKey);
    });

  ImGui::Separator();
  meshCleaningWidgets(ui, state);
  // Normal smoothing rebuilds the geometry (seconds on large meshes): the
  // window shows a busy frame first.
  bool smooth = scene.geometry.smoothNormals;
  if (ImGui::Checkbox("smooth normals", &smooth))
    runBusy(ui, state.feedback, smooth ? "Smoothing normals ..." : "Rebuilding geometry ...", [&state, smooth] {
      Scene next = state.document.scene();
      next.geometry.smoothNormals = smooth;
      commit(state, smooth ? "Smooth normals" : "Unsmoothed normals", next);
    });
  if (scene.geometry.smoothNormals) {
    float radius = float(scene.geometry.smoothingRadius);
    ImGui::SetNextItemWidth(140);
    ImGui::InputFloat("smoothing radius (model units)", &radius, 0, 0, "%.4g");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("0 = automatic (2 x mean edge length)");
    if (ImGui::IsItemDeactivatedAfterEdit())
      runBusy(ui, state.feedback, "Smoothing normals ...", [&state, radius] {
        Scene next = state.document.scene();
        next.geometry.smoothingRadius = radius;
        commit(state, "Smoothing radius", next);
      });
  }

  ImGui::Separator();
  exportSettingsWidgets(state, 140);
  if (ImGui::Button("Export ... (Ctrl+E)")) showExportDialog(ui, state);
}

}  // namespace photic::gui

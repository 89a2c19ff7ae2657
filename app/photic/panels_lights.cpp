// The Lights section: the auxiliary lights of the scene and "Add light".
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>

#include "gizmos.h"
#include "photic/lighting/illumination.h"
#include "ui.h"

namespace photic::gui {

namespace {

const char* kTypes[] = {"spot", "point", "directional"};

// One undoable edit of light `index`.
template <class F>
void editLight(AppState& state, int index, const std::string& name, const std::string& key, F change) {
  guard(state.feedback, [&] {
    Scene next = state.document.scene();
    change(next.lights.auxiliary.at(index));
    commit(state, name, next, key);
  });
}

// The half-angle an automatic spot cut-off resolves to (prepareLights), cached per scene revision.
double resolvedCutoff(Ui& ui, const Document& document, const ViewState& view, int index) {
  auto& cache = ui.resolvedCutoff;
  if (cache.revision == view.revision && cache.light == index) return cache.degrees;
  cache = {view.revision, index, 0};
  try {
    SceneLights one;
    one.auxiliary.push_back(document.scene().lights.auxiliary.at(index));
    const LoadedMesh& mesh = document.session->mesh();
    const LightRig rig = resolveLights(one, mesh.mesh, mesh.transform);
    cache.degrees = prepareLights(document.session->geometry(), rig).rig.auxiliary.at(0).cutoffDegrees;
  } catch (const std::exception&) {
    // A region that fits no vertex: the render reports it; 0 shows here.
  }
  return cache.degrees;
}

bool dragDouble(const char* label, double* v, float speed, double lo, double hi, const char* format) {
  ImGui::SetNextItemWidth(140);
  return ImGui::DragScalar(label, ImGuiDataType_Double, v, speed, &lo, &hi, format);
}

void lightDetails(Ui& ui, AppState& state, int index) {
  const SceneLight light = state.document.scene().lights.auxiliary[index];  // a copy: edits below replace the scene
  const std::string id = "light " + std::to_string(index);
  const std::string label = light.name.empty() ? "light " + std::to_string(index + 1) : light.name;

  std::string name = light.name;
  ImGui::SetNextItemWidth(180);
  ImGui::InputText("name", &name);
  if (ImGui::IsItemDeactivatedAfterEdit() && name != light.name)
    editLight(state, index, "Rename " + label, "", [&](SceneLight& l) { l.name = name; });

  bool enabled = light.enabled;
  if (ImGui::Checkbox("enabled", &enabled))
    editLight(state, index, std::string(enabled ? "Enable " : "Disable ") + label, "",
              [&](SceneLight& l) { l.enabled = enabled; });
  ImGui::SameLine();
  int type = int(light.type);
  ImGui::SetNextItemWidth(110);
  if (ImGui::Combo("type", &type, kTypes, 3))
    editLight(state, index, "Type of " + label, "", [&](SceneLight& l) {
      l.type = AuxiliaryLight::Type(type);
      // A directional light needs a direction: toward the region from where the light was.
      if (l.type == AuxiliaryLight::Type::Directional && squaredNorm(l.direction) == 0) {
        for (const auto& m : lightMarkers(state.document))
          if (m.index == index)
            l.direction = normalized(m.centroid - state.document.session->mesh().transform.toNormalized(l.position));
        if (squaredNorm(l.direction) == 0) l.direction = {0, 0, -1};
      }
    });

  double intensity = light.intensity;
  bool changed = dragDouble("intensity", &intensity, 0.01f, 0.0, 100.0, "%.3f");
  std::string key = gestureKey(ui, id + " intensity");
  if (changed) editLight(state, index, "Intensity of " + label, key, [&](SceneLight& l) { l.intensity = intensity; });

  // Attenuation 1 / (kc + kl d + kq d^2), each coefficient in its own labelled field.
  const char* attenuation[][2] = {{"kc (constant)", "constant term of 1 / (kc + kl d + kq d^2)"},
                                  {"kl (linear)", "linear term, d = distance in bounding radii"},
                                  {"kq (quadratic)", "quadratic term, d = distance in bounding radii"}};
  double SceneLight::*coefficient[] = {&SceneLight::kc, &SceneLight::kl, &SceneLight::kq};
  for (int k = 0; k < 3; ++k) {
    double value = light.*coefficient[k];
    changed = dragDouble(attenuation[k][0], &value, 0.01f, 0.0, 100.0, "%.3f");
    key = gestureKey(ui, id + " " + attenuation[k][0]);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("attenuation: %s", attenuation[k][1]);
    if (changed)
      editLight(state, index, "Attenuation of " + label, key, [&](SceneLight& l) { l.*coefficient[k] = value; });
  }

  if (light.type == AuxiliaryLight::Type::Spot) {
    // 0 = automatic: just wide enough to cover the region (lights.h); shown with the angle it resolves to.
    bool automatic = light.cutoffDegrees <= 0;
    if (ImGui::Checkbox("automatic cut-off", &automatic))
      editLight(state, index, "Cut-off of " + label, "", [&](SceneLight& l) {
        l.cutoffDegrees = automatic ? 0 : std::max(1.0, resolvedCutoff(ui, state.document, state.view, index));
      });
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the spot's half-angle just covers its region");
    if (automatic) {
      ImGui::SameLine();
      ImGui::TextDisabled("%.1f\u00b0", resolvedCutoff(ui, state.document, state.view, index));
    } else {
      double cutoff = light.cutoffDegrees;
      changed = dragDouble("cut-off (half-angle)", &cutoff, 0.2f, 0.1, 179.0, "%.1f\u00b0");
      key = gestureKey(ui, id + " cutoff");
      if (changed) editLight(state, index, "Cut-off of " + label, key, [&](SceneLight& l) { l.cutoffDegrees = cutoff; });
    }
  }
  const double speed = 0.005 * boundingRadius(state.document);
  if (light.type != AuxiliaryLight::Type::Directional) {
    double p[3] = {light.position.x, light.position.y, light.position.z};
    ImGui::SetNextItemWidth(170);
    changed = ImGui::DragScalarN("position (model)", ImGuiDataType_Double, p, 3, float(speed), nullptr, nullptr, "%.4g");
    key = gestureKey(ui, id + " position");
    if (changed) editLight(state, index, "Move " + label, key, [&](SceneLight& l) { l.position = {p[0], p[1], p[2]}; });
  } else {
    double d[3] = {light.direction.x, light.direction.y, light.direction.z};
    ImGui::SetNextItemWidth(170);
    changed = ImGui::DragScalarN("direction", ImGuiDataType_Double, d, 3, 0.005f, nullptr, nullptr, "%.3f");
    key = gestureKey(ui, id + " direction");
    if (changed && (d[0] != 0 || d[1] != 0 || d[2] != 0))
      editLight(state, index, "Aim " + label, key, [&](SceneLight& l) { l.direction = {d[0], d[1], d[2]}; });
  }
  if (const auto* v = std::get_if<VertexRegion>(&light.region))
    ImGui::TextDisabled("region: %zu vertices", v->size());
  else
    ImGui::TextDisabled("region: sphere of radius %.4g", std::get<SphereRegion>(light.region).radius);
  if (ImGui::Button("delete (Del)")) guard(state.feedback, [&] { deleteLight(state, index); });
}

void addLightWidgets(const Document& document, Tools& tools, Feedback& feedback) {
  int type = int(tools.newLightType);
  ImGui::SetNextItemWidth(110);
  ImGui::Combo("new light type", &type, kTypes, 3);
  tools.newLightType = AuxiliaryLight::Type(type);
  int goal = int(tools.newLightGoal);
  ImGui::RadioButton("add detail", &goal, int(LightGoal::AddDetail));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("maximise the region's contrast: more lines");
  ImGui::SameLine();
  ImGui::RadioButton("remove lines", &goal, int(LightGoal::RemoveLines));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("minimise the region's contrast: fewer lines");
  tools.newLightGoal = LightGoal(goal);

  if (tools.lightTool.running()) {
    ImGui::ProgressBar(float(tools.lightTool.progress()), ImVec2(160, 0), "optimising ...");
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) tools.lightTool.cancel();
    return;
  }
  ImGui::BeginDisabled(tools.selection.empty());
  const std::string label = "Add light for selection (" + std::to_string(tools.selection.size()) + " vertices)";
  if (ImGui::Button(label.c_str())) guard(feedback, [&] { addLightForSelection(document, tools); });
  ImGui::EndDisabled();
  if (tools.selection.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("paint a region (B), or click the model with the light tool (L)");
    ImGui::PopStyleColor();
  }
}

}  // namespace

void drawLightsSection(Ui& ui, AppState& state) {
  const auto& lights = state.document.scene().lights.auxiliary;
  if (lights.empty()) ImGui::TextDisabled("no auxiliary lights");
  for (std::size_t i = 0; i < lights.size(); ++i) {
    ImGui::PushID(int(i));
    const Vec3 c = lightColor(int(i));
    ImGui::ColorButton("##swatch", ImVec4(float(c.x), float(c.y), float(c.z), 1),
                       ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoPicker, ImVec2(12, 12));
    ImGui::SameLine();
    const std::string label = (lights[i].name.empty() ? "light " + std::to_string(i + 1) : lights[i].name) + " (" +
                              toString(lights[i].type) + (lights[i].enabled ? "" : ", off") + ")";
    const int selected = state.tools.selectedLight;
    if (ImGui::Selectable(label.c_str(), selected == int(i)))
      selectLight(state.tools, selected == int(i) ? -1 : int(i));
    ImGui::PopID();
  }
  const int selected = state.tools.selectedLight;
  if (selected >= 0 && selected < int(lights.size())) {
    ImGui::PushID("details");
    ImGui::Indent();
    lightDetails(ui, state, selected);
    ImGui::Unindent();
    ImGui::PopID();
  }
  ImGui::Separator();
  addLightWidgets(state.document, state.tools, state.feedback);
}

}  // namespace photic::gui

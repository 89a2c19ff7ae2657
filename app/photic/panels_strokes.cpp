// The Strokes section: the strokes stage's parameters (docs/strokes.md), each
// edit one undoable command, the worker's progress with a cancel button, and
// what the last run made.
#include <imgui.h>

#include <cstdio>
#include <sstream>

#include "photic/core/error.h"
#include "enum_combo.h"
#include "ui.h"

namespace photic::gui {

namespace {

std::string levelsText(const std::vector<int>& levels) {
  std::string s;
  for (int K : levels) {
    if (!s.empty()) s += ',';
    s += std::to_string(K);
  }
  return s;
}

std::vector<int> parseLevels(const std::string& text) {
  std::vector<int> out;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    std::size_t used = 0;
    int K = 0;
    try {
      K = std::stoi(part, &used);
    } catch (...) {
      used = 0;
    }
    if (used == 0 || used != part.size()) throw ParameterError("strokes: levels must be whole numbers K1,K2,... (got '" + text + "')");
    out.push_back(K);
  }
  return out;  // validated (K >= 1, not empty) by the commit's render
}

}  // namespace

void drawStrokesSection(Ui& ui, AppState& state) {
  const SceneStrokes current = state.document.scene().strokes;
  SceneStrokes next = current;
  StrokeParameters& p = next.parameters;
  std::string name, key;
  // Each widget: edit `next`, name the command; sliders merge one drag.
  auto slider = [&](const char* label, double& value, float lo, float hi, const char* format) {
    float v = float(value);
    ImGui::SetNextItemWidth(150);
    const bool changed = ImGui::SliderFloat(label, &v, lo, hi, format);
    const std::string k = gestureKey(ui, label);
    if (changed) value = v, name = std::string("Strokes ") + label, key = k;
  };
  if (ImGui::Checkbox("sketchy strokes", &p.enabled)) name = p.enabled ? "Strokes on" : "Strokes off";
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the visible lines cut into perceptual strokes (normalized cuts), fitted with overshoot");
  if (current.parameters.enabled) {
    if (enumCombo<Segmentation>("segmentation", p.segmentation, {Segmentation::NormalizedCuts, Segmentation::CurvatureBreaks}))
      name = "Strokes segmentation";
    if (p.segmentation == Segmentation::NormalizedCuts) {
      if (enumCombo<AffinityMeasure>("affinity", p.affinity.measure, {AffinityMeasure::CircularArc, AffinityMeasure::Figure8}))
        name = "Strokes affinity";
      slider("sigma (px)", p.affinity.sigma, 2, 32, "%.1f");
      if (p.affinity.measure == AffinityMeasure::Figure8) slider("alpha", p.affinity.alpha, 0, 8, "%.2f");
      slider("radius (px)", p.affinity.radius, 4, 96, "%.0f");
      if (enumCombo<Discretization>("discretization", p.discretization, {Discretization::Rotation, Discretization::KMeans}))
        name = "Strokes discretization";
      static char levels[128];
      const std::string shown = levelsText(p.levels);
      if (!ImGui::IsItemActive()) std::snprintf(levels, sizeof levels, "%s", shown.c_str());
      ImGui::SetNextItemWidth(150);
      ImGui::InputText("levels K", levels, sizeof levels);
      if (ImGui::IsItemDeactivatedAfterEdit())
        guard(state.feedback, [&] {
          p.levels = parseLevels(levels);
          name = "Strokes levels";
        });
    } else {
      slider("break angle", p.breakAngleDegrees, 5, 120, "%.0f deg");
    }
    slider("spacing (px)", p.spacing, 1, 8, "%.1f");
    slider("lambda", p.lambda, 0, 50, "%.1f");
    slider("overshoot (px)", p.overshoot, 0, 30, "%.1f");
    slider("perturbation (px)", p.perturbation, 0, 4, "%.2f");
    slider("min length (px)", p.minLength, 0, 60, "%.0f");
    slider("opacity", p.opacity, 0, 1, "%.2f");
    int rounds = p.sketchyRounds;
    ImGui::SetNextItemWidth(150);
    if (ImGui::SliderInt("sketchy rounds", &rounds, 1, 6)) p.sketchyRounds = rounds, name = "Sketchy rounds", key = gestureKey(ui, "rounds");
    int seed = int(p.seed);
    ImGui::SetNextItemWidth(150);
    if (ImGui::InputInt("seed", &seed) && seed >= 0) p.seed = std::uint64_t(seed), name = "Strokes seed";
    if (enumCombo<StrokeOrder>("order", p.order, {StrokeOrder::Segmentation, StrokeOrder::Depth, StrokeOrder::Length}))
      name = "Stroke order";
    if (ImGui::Checkbox("colour strokes", &p.colorByStroke)) name = "Colour strokes";
    if (ImGui::Checkbox("a layer per line type", &next.layerPerType)) name = "Stroke layers per type";
    // Each level shown or hidden (its strokes stay computed).
    const auto& K = state.view.strokes.set ? state.view.strokes.set->levelK : std::vector<int>{};
    for (std::size_t l = 0; l < K.size(); ++l) {
      auto& hidden = next.hiddenLevels;
      bool shownLevel = std::find(hidden.begin(), hidden.end(), int(l)) == hidden.end();
      std::string label = "breaks";
      if (K[l] > 0) label = std::string("K=").append(std::to_string(K[l]));
      if (l > 0) ImGui::SameLine();
      if (ImGui::Checkbox(label.c_str(), &shownLevel)) {
        if (shownLevel) hidden.erase(std::remove(hidden.begin(), hidden.end(), int(l)), hidden.end());
        else hidden.push_back(int(l));
        name = "Stroke levels shown";
      }
    }
    // The worker's state and what the last run made.
    StrokesJob& job = state.tools.strokes;
    if (job.running()) {
      ImGui::ProgressBar(float(job.progress()), ImVec2(150, 0), "strokes ...");
      ImGui::SameLine();
      if (ImGui::Button("cancel")) job.cancel();
    } else if (state.view.strokes.set) {
      const StrokeStats& st = state.view.strokes.stats;
      ImGui::Text("%zu samples, %zu strokes; %.0f ms", st.samples, st.strokes,
                  st.samplingMs + st.affinityMs + st.eigensolveMs + st.discretizationMs + st.fitMs);
      for (const std::string& w : st.warnings) ImGui::TextWrapped("%s", w.c_str());
    }
  }
  if (!name.empty()) guard(state.feedback, [&] { setStrokes(state, next, name, key); });
}

}  // namespace photic::gui

// Shading from an example (docs/gui.md, "Shading from an example"): the
// example drawing (a bundled pair or any file), the method and its
// parameters, each edit one undoable command; the view's preview and the
// full size on demand, with progress and cancel.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "enum_combo.h"
#include "photic/photo/photograph.h"
#include "ui.h"

namespace photic::gui {

namespace fs = std::filesystem;

std::string bundledAssetFolder(const std::string& name) {
  std::error_code ec;
  for (const fs::path& folder : {fs::current_path(ec) / "assets" / name, fs::path(PHOTIC_SOURCE_DIR) / "assets" / name})
    if (fs::is_directory(folder, ec)) return folder.string();
  return "";
}

std::vector<BundledExample> bundledExamples() {
  std::vector<BundledExample> out;
  const std::string folder = bundledAssetFolder("styles");
  if (folder.empty()) return out;
  std::error_code ec;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder, ec)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  // X-…-style.png pairs with the X-…-source.png of the same first word.
  for (const fs::path& f : files) {
    const std::string name = f.filename().string();
    const std::string suffix = "-style.png";
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    BundledExample e;
    e.name = name.substr(0, name.size() - suffix.size());
    e.style = f.string();
    const std::string word = name.substr(0, name.find('-'));
    for (const fs::path& g : files) {
      const std::string other = g.filename().string();
      if (other.rfind(word + "-", 0) == 0 && other.size() > 11 && other.compare(other.size() - 11, 11, "-source.png") == 0)
        e.source = g.string();
    }
    out.push_back(e);
  }
  return out;
}

void setExample(AppState& state, const SceneShadingExample& example, const std::string& name, const std::string& mergeKey) {
  Scene next = state.document.scene();
  if (example.enabled() && !next.shading.enabled) next.shading.enabled = true;  // the example restyles the shading
  next.shading.example = example;
  commit(state, name, next, mergeKey);
}

void setExampleFile(AppState& state, const std::string& style, const std::string& source) {
  (void)readPhotograph(style);  // a file that is no image fails here, nothing changed
  if (!source.empty()) (void)readPhotograph(source);
  SceneShadingExample e = state.document.scene().shading.example;
  e.style = style;
  e.source = source;
  setExample(state, e, "Shading example " + fs::path(style).stem().string());
}

namespace {

void showExampleDialog(Ui& ui, AppState& state) {
  const SceneShadingExample& e = state.document.scene().shading.example;
  const std::string start = !e.style.empty() ? e.style : bundledAssetFolder("styles");
  ui.dialog.show(FileDialog::Mode::OpenImage, start, [&state](const std::string& path) {
    guard(state.feedback, [&] { setExampleFile(state, path, ""); });
  });
}

}  // namespace

void drawExampleWidgets(Ui& ui, AppState& state) {
  const SceneShadingExample current = state.document.scene().shading.example;
  SceneShadingExample next = current;
  std::string name, key;
  static const std::vector<BundledExample> bundled = bundledExamples();
  const std::string shown = current.enabled() ? fs::path(current.style).stem().string() : "none";
  ImGui::SetNextItemWidth(140);
  if (ImGui::BeginCombo("example", shown.c_str())) {
    if (ImGui::Selectable("none", !current.enabled())) next.style.clear(), next.source.clear(), name = "No shading example";
    for (const BundledExample& b : bundled)
      if (ImGui::Selectable(b.name.c_str(), current.style == b.style))
        guard(state.feedback, [&] { setExampleFile(state, b.style, b.source); });
    if (ImGui::Selectable("file ...")) showExampleDialog(ui, state);
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("shade the model as an example drawing shows (image analogies, docs/synthesis.md)");
  if (current.enabled()) {
    auto slider = [&](const char* label, double& value, float lo, float hi, const char* format) {
      float v = float(value);
      ImGui::SetNextItemWidth(140);
      if (ImGui::SliderFloat(label, &v, lo, hi, format)) value = v, name = std::string("Example ") + label, key = gestureKey(ui, label);
    };
    if (enumCombo<ExampleMethod>("method", next.method,
                                 {ExampleMethod::FeatureGuided, ExampleMethod::Analogy, ExampleMethod::Quilting}))
      name = "Example method";
    if (next.method == ExampleMethod::FeatureGuided) {
      if (enumCombo<ExampleFeatures>("features", next.features,
                                     {ExampleFeatures::LinesAndEdges, ExampleFeatures::Lines, ExampleFeatures::Edges}))
        name = "Example features";
      slider("kappa near", next.kappaNear, 0, 5, "%.2f");
      slider("kappa far", next.kappaFar, 0, 100, "%.1f");
      if (next.kappaNear > next.kappaFar) next.kappaNear = next.kappaFar;
      slider("feature w", next.w, 0.05f, 1, "%.2f");
      slider("feature sigma", next.sigma, 1, 20, "%.1f");
    } else if (next.method == ExampleMethod::Analogy) {
      slider("kappa", next.kappa, 0, 20, "%.2f");
    } else {
      int patch = next.patch;
      ImGui::SetNextItemWidth(140);
      if (ImGui::SliderInt("patch (px)", &patch, 8, 64)) next.patch = patch, name = "Example patch", key = gestureKey(ui, "patch");
    }
    if (ImGui::Checkbox("example colours", &next.colour)) name = next.colour ? "Example colours" : "Example luminance";
    // The view's state: the worker, the preview or the full size.
    ExampleJob& job = state.tools.example;
    const ViewState::Example& view = state.view.example;
    if (job.running()) {
      ImGui::ProgressBar(float(job.progress()), ImVec2(140, 0), "example ...");
      ImGui::SameLine();
      if (ImGui::SmallButton("cancel##example")) job.cancel();
    } else if (view.key && view.image) {
      const bool full = view.key->width == state.view.viewport.width && view.key->height == state.view.viewport.height;
      const ExampleStats& s = view.stats;
      const std::size_t chosen = std::max<std::size_t>(1, s.coherent + s.approximate);
      ImGui::TextDisabled("%s %d x %d: %.2f s, %d levels, %.0f %% coherent", full ? "full" : "preview", view.key->width,
                          view.key->height, (s.featuresMs + s.synthesisMs) / 1000, s.levels,
                          100.0 * double(s.coherent) / double(chosen));
      if (!full && ImGui::SmallButton("full size")) requestFullExample(state);
    }
  }
  if (!name.empty()) guard(state.feedback, [&] { setExample(state, next, name, key); });
}

}  // namespace photic::gui

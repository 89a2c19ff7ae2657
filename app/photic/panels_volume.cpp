// The Volume section (docs/gui.md, docs/volumes.md): the volume's histogram
// with a mark at each isovalue, one row per isosurface (the surface whose
// line types the Lines panel edits, its isovalue and smoothing), adding and
// removing surfaces, and the sampling step. Every change is one undoable
// scene edit; a new isovalue is extracted when the slider is let go.
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <filesystem>

#include "photic/volume/isovalue.h"
#include "ui.h"

namespace photic::gui {

namespace {

// The histogram as the plot draws it: log(1 + count) per bin, so the few
// bins of bone or skin still show beside the huge background bin. Kept per
// volume, which it holds, so a volume read later cannot take the address it
// is keyed by.
struct HistogramPlot {
  std::shared_ptr<const Volume> volume;
  std::vector<float> heights;
  ValueRange range;
};

const HistogramPlot& histogramOf(const std::shared_ptr<const Volume>& volume) {
  static HistogramPlot plot;
  if (plot.volume != volume) {
    plot.volume = volume;
    plot.range = valueRange(*volume);
    plot.heights.clear();
    for (std::size_t count : valueHistogram(*volume, 128)) plot.heights.push_back(std::log1p(float(count)));
  }
  return plot;
}

// A new surface is extracted before the view shows it: a busy frame first.
void busy(Ui& ui, AppState& state, std::function<void()> edit) {
  runBusy(ui, state.feedback, "Extracting the isosurface ...", std::move(edit));
}

void surfaceRow(Ui& ui, AppState& state, const HistogramPlot& plot, std::size_t i) {
  const Scene& scene = state.document.scene();
  const SceneSurface& surface = scene.volume.surfaces[i];
  ImGui::PushID(int(i));
  if (ImGui::RadioButton("##edited", editedSurface(scene, state.tools) == int(i))) editSurface(state, int(i));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the Lines section edits this surface's line types");
  ImGui::SameLine();
  float iso = float(surface.isovalue);
  ImGui::SetNextItemWidth(150);
  ImGui::SliderFloat("##iso", &iso, plot.range.min, plot.range.max, "%.4g");
  const std::string isoKey = gestureKey(ui, "isovalue " + std::to_string(i));
  if (ImGui::IsItemDeactivatedAfterEdit())
    busy(ui, state, [&state, i, iso, isoKey] { setIsovalue(state, int(i), double(iso), isoKey); });
  ImGui::SameLine();
  ImGui::TextUnformatted(surface.label().c_str());
  int smoothing = surface.smoothing;
  ImGui::SetNextItemWidth(150);
  ImGui::SliderInt("smoothing", &smoothing, 0, 50, "%d passes");
  const std::string smoothKey = gestureKey(ui, "smoothing " + std::to_string(i));
  if (ImGui::IsItemDeactivatedAfterEdit())
    busy(ui, state, [&state, i, smoothing, smoothKey] { setSurfaceSmoothing(state, int(i), smoothing, smoothKey); });
  if (scene.volume.surfaces.size() > 1) {
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) busy(ui, state, [&state, i] { removeSurface(state, int(i)); });
  }
  ImGui::PopID();
}

}  // namespace

void drawVolumeSection(Ui& ui, AppState& state) {
  const Scene& scene = state.document.scene();
  const std::shared_ptr<const Volume> volume = state.document.session->volume();
  if (!volume) return;
  const HistogramPlot& plot = histogramOf(volume);
  ImGui::Text("%s", std::filesystem::path(volume->path).filename().string().c_str());
  ImGui::Text("%d x %d x %d %s, voxel %.3g x %.3g x %.3g", volume->dims[0], volume->dims[1], volume->dims[2],
              volume->sampleType.c_str(), volume->spacing.x, volume->spacing.y, volume->spacing.z);
  const auto& result = state.view.render.result;
  if (result && !result->surfaces.empty() && result->surfaces.front().step > scene.volume.step)
    ImGui::TextWrapped("the view samples one voxel in %d along each axis for speed; exports use the voxel step below",
                       result->surfaces.front().step);
  const float width = std::max(120.f, ImGui::GetContentRegionAvail().x);
  ImGui::PlotHistogram("##histogram", plot.heights.data(), int(plot.heights.size()), 0, nullptr, 0, FLT_MAX,
                       ImVec2(width, 56));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("values %.4g to %.4g (log counts)", plot.range.min, plot.range.max);
  // The isovalues on the histogram: the edited surface's mark the brighter.
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  const double span = double(plot.range.max) - double(plot.range.min);
  for (std::size_t i = 0; i < scene.volume.surfaces.size() && span > 0; ++i) {
    const float x = lo.x + float((scene.volume.surfaces[i].isovalue - plot.range.min) / span) * (hi.x - lo.x);
    const bool edited = editedSurface(scene, state.tools) == int(i);
    ImGui::GetWindowDrawList()->AddLine(ImVec2(x, lo.y), ImVec2(x, hi.y),
                                        edited ? IM_COL32(255, 80, 40, 255) : IM_COL32(255, 200, 120, 160),
                                        edited ? 2.5f : 1.5f);
  }
  for (std::size_t i = 0; i < scene.volume.surfaces.size(); ++i) surfaceRow(ui, state, plot, i);
  if (ImGui::Button("add surface")) {
    // Halfway from the last surface to the top of the data: usually the
    // denser structure inside it.
    const double iso = 0.5 * (scene.volume.surfaces.back().isovalue + double(plot.range.max));
    busy(ui, state, [&state, iso] { addSurface(state, iso); });
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("a new surface drawn on top, the focus (lights, shading and style apply to it)");
  int step = scene.volume.step;
  ImGui::SetNextItemWidth(150);
  ImGui::SliderInt("voxel step", &step, 1, 8);
  const std::string stepKey = gestureKey(ui, "voxel step");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("sample every step-th voxel: coarser, faster surfaces");
  if (ImGui::IsItemDeactivatedAfterEdit())
    busy(ui, state, [&state, step, stepKey] { setVoxelStep(state, step, stepKey); });
}

}  // namespace photic::gui

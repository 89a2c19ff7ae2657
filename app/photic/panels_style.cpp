// The Style section (docs/style.md): lines and strokes as disk B-spline
// bodies in a medium — medium, grade and pressure, paper, width, thickness
// schemes, modifiers and caps — each edit one undoable command, a swatch of
// the current brush (one sample stroke through the same thickness, fit and
// medium as the drawing), and the worker's state.
#include <imgui.h>

#include <cmath>
#include <cstdio>

#include <filesystem>

#include "photic/dbsc/fit.h"
#include "photic/photo/photograph.h"
#include "photic/scene/styled.h"
#include "enum_combo.h"
#include "ui.h"

namespace photic::gui {

namespace fs = std::filesystem;

namespace {

std::vector<Medium> allMedia() {
  return {Medium::Ink, Medium::DryBrush, Medium::WetBrush, Medium::ThickBrush, Medium::Charcoal, Medium::Pencil};
}

std::vector<PencilGrade> allGrades() {
  std::vector<PencilGrade> g;
  for (int i = 0; i < kPencilGradeCount; ++i) g.push_back(PencilGrade(i));
  return g;
}

// The swatch: an S-shaped sample stroke 220 × 56 pixels, through the style's
// modifiers, thickness, fit and medium, as the drawing renders its bodies
// (at the scale of a 1024-pixel drawing). Kept while the style is unchanged.
struct Swatch {
  std::optional<SceneStyle> key;
  RasterImage image;
  std::string error;
};

void refreshSwatch(Swatch& swatch, const SceneStyle& style) {
  if (swatch.key == style) return;
  swatch.key = style;
  swatch.error.clear();
  try {
    ThicknessInput in;
    for (int k = 0; k <= 60; ++k) {
      const double t = k / 60.0;
      in.points.push_back({14 + 192 * t, 28 + 14 * std::sin(2 * M_PI * t)});
    }
    const std::vector<StrokeBody> bodies = strokeBodies({in}, style.thickness, style.modifiers, ThicknessContext{});
    const Paper paper = proceduralPaper(style.paper.image.empty() ? style.paper.kind : "medium", style.paper.seed);
    std::vector<MediaStroke> strokes;
    for (const StrokeBody& b : bodies) {
      MediaStroke m;
      m.curve = fitDiskBSpline(b.points, b.radii, b.closed, style.tolerance);
      m.medium = style.medium;
      m.grade = style.grade;
      m.pressure = style.pressure;
      strokes.push_back(std::move(m));
    }
    MediaOptions options;
    options.width = 220;
    options.height = 56;
    options.paper = &paper;
    options.seed = style.seed;
    options.jitter = style.jitter;
    options.tolerance = style.tolerance;
    swatch.image = renderMedia(strokes, options);
  } catch (const std::exception& e) {
    swatch.error = e.what();
    swatch.image = {};
  }
}

// Drawn with the window's draw list in 2 × 2 pixel cells (ImGui 1.86 has no
// texture path here without the GL loader): enough to judge the texture.
void drawSwatch(const Swatch& swatch) {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const RasterImage& im = swatch.image;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(origin, ImVec2(origin.x + 220, origin.y + 56), IM_COL32(247, 245, 238, 255));
  for (int y = 0; y + 1 < im.height; y += 2)
    for (int x = 0; x + 1 < im.width; x += 2) {
      double r = 0, g = 0, b = 0, a = 0;
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const std::uint8_t* p = &im.rgba[4 * (std::size_t(y + dy) * std::size_t(im.width) + std::size_t(x + dx))];
          r += p[0] * p[3], g += p[1] * p[3], b += p[2] * p[3], a += p[3];
        }
      if (a <= 0) continue;
      draw->AddRectFilled(ImVec2(origin.x + x, origin.y + y), ImVec2(origin.x + x + 2, origin.y + y + 2),
                          IM_COL32(int(r / a), int(g / a), int(b / a), int(a / 4)));
    }
  ImGui::Dummy(ImVec2(220, 56));
}

}  // namespace

void setPaperImage(AppState& state, const std::string& path) {
  (void)paperFromImage(readPhotograph(path), 1);  // a file that is no image fails here, nothing changed
  SceneStyle next = state.document.scene().style;
  next.paper.image = path;
  setStyle(state, next, "Paper image");
}

// Begins at the paper in use, else at the bundled papers (assets/papers,
// under the current folder or the source tree), else the current folder.
void showPaperDialog(Ui& ui, AppState& state) {
  const SceneStyle& style = state.document.scene().style;
  const std::string start = !style.paper.image.empty() ? style.paper.image : bundledAssetFolder("papers");
  ui.dialog.show(FileDialog::Mode::OpenImage, start, [&state](const std::string& path) {
    guard(state.feedback, [&] { setPaperImage(state, path); });
  });
}

void drawStyleSection(Ui& ui, AppState& state) {
  const SceneStyle current = state.document.scene().style;
  SceneStyle next = current;
  std::string name, key;
  auto slider = [&](const char* label, double& value, float lo, float hi, const char* format) {
    float v = float(value);
    ImGui::SetNextItemWidth(150);
    const bool changed = ImGui::SliderFloat(label, &v, lo, hi, format);
    if (changed) value = v, name = std::string("Style ") + label, key = gestureKey(ui, label);
  };
  if (ImGui::Checkbox("disk B-spline bodies", &next.enabled)) name = next.enabled ? "Style on" : "Style off";
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("lines and strokes drawn as DBSC bodies with exact outlines, in ink or a medium");
  if (current.enabled) {
    if (enumCombo("medium", next.medium, allMedia())) name = "Style medium";
    if (next.medium == Medium::Pencil && enumCombo("grade", next.grade, allGrades())) name = "Pencil grade";
    if (next.medium != Medium::Ink) {
      slider("pressure", next.pressure, 0, 1, "%.2f");
      static const std::vector<std::string> kinds{"smooth", "medium", "rough"};
      ImGui::SetNextItemWidth(150);
      const std::string shown = next.paper.image.empty() ? next.paper.kind : fs::path(next.paper.image).filename().string();
      if (ImGui::BeginCombo("paper", shown.c_str())) {
        for (const std::string& k : kinds)
          if (ImGui::Selectable(k.c_str(), next.paper.image.empty() && k == next.paper.kind))
            next.paper.kind = k, next.paper.image.clear(), name = "Paper";
        if (ImGui::Selectable("image ...", !next.paper.image.empty())) showPaperDialog(ui, state);
        ImGui::EndCombo();
      }
      if (!next.paper.image.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", next.paper.image.c_str());
      if (!next.paper.image.empty()) slider("paper roughness", next.paper.roughness, 0, 1, "%.2f");
      if (ImGui::Checkbox("show paper", &next.paper.visible)) name = "Paper shown";
      slider("jitter (px)", next.jitter, 0, 4, "%.2f");
    }
    slider("width (px)", next.thickness.constant.width, 0.2f, 16, "%.1f");
    slider("tolerance (px)", next.tolerance, 0.05f, 2, "%.2f");
    ImGui::TextUnformatted("thickness");
    int column = 0;
    for (ThicknessScheme s : allThicknessSchemes()) {
      bool on = isEnabled(next.thickness, s);
      if (column++ % 3) ImGui::SameLine();
      if (ImGui::Checkbox(toString(s).c_str(), &on)) setEnabled(next.thickness, s, on), name = "Thickness " + toString(s);
    }
    ThicknessParameters& t = next.thickness;
    if (t.taper.enabled) {
      slider("taper start (px)", t.taper.startLength, 0, 60, "%.0f");
      slider("taper end (px)", t.taper.endLength, 0, 60, "%.0f");
      if (enumCombo<TaperShape>("taper shape", t.taper.shape, {TaperShape::Linear, TaperShape::Smooth, TaperShape::Power}))
        name = "Taper shape";
    }
    if (t.depth.enabled) slider("near factor", t.depth.maxFactor, 0, 4, "%.2f"), slider("far factor", t.depth.minFactor, 0, 4, "%.2f");
    if (t.random.enabled) slider("random", t.random.strokeAmplitude, 0, 1, "%.2f");
    if (t.curvature.enabled) slider("bend factor", t.curvature.bendFactor, 0, 3, "%.2f");
    if (t.strength.enabled) slider("weak factor", t.strength.minFactor, 0, 2, "%.2f"), slider("strong factor", t.strength.maxFactor, 0, 4, "%.2f");
    if (t.isophote.enabled) slider("isophote level", t.isophote.threshold, 0.05f, 0.95f, "%.2f");
    if (t.calligraphy.enabled) slider("pen angle", t.calligraphy.penAngle, -90, 90, "%.0f deg");
    if (t.noise.enabled) slider("noise (px)", t.noise.amplitude, 0, 4, "%.2f");
    ImGui::TextUnformatted("modifiers");
    column = 0;
    for (StrokeModifierKind k : allStrokeModifiers()) {
      bool on = isEnabled(next.modifiers, k);
      if (column++ % 3) ImGui::SameLine();
      if (ImGui::Checkbox(toString(k).c_str(), &on)) setEnabled(next.modifiers, k, on), name = "Modifier " + toString(k);
    }
    if (next.modifiers.dash.enabled && !next.modifiers.dash.pattern.empty()) {
      slider("dash (px)", next.modifiers.dash.pattern[0].dash, 0.5f, 40, "%.1f");
      slider("gap (px)", next.modifiers.dash.pattern[0].gap, 0.5f, 40, "%.1f");
    }
    if (enumCombo<CapStyle>("caps", next.modifiers.cap, {CapStyle::Round, CapStyle::Butt, CapStyle::Square})) name = "Caps";
    if (ImGui::Checkbox("media in SVG", &next.mediaInSvg)) name = "Media in SVG";
    int seed = int(next.seed);
    ImGui::SetNextItemWidth(150);
    if (ImGui::InputInt("style seed", &seed) && seed >= 0) next.seed = std::uint64_t(seed), name = "Style seed";

    static Swatch swatch;
    refreshSwatch(swatch, current);
    if (swatch.error.empty()) drawSwatch(swatch);
    else ImGui::TextWrapped("%s", swatch.error.c_str());

    if (state.tools.style.running()) {
      ImGui::TextUnformatted("style: drawing the bodies ...");
    } else if (state.view.style.result.styled) {
      const StyleStats& st = state.view.style.result.stats;
      ImGui::Text("%zu bodies, %zu control disks; %.0f ms", st.bodies, st.controlDisks,
                  st.bodiesMs + st.fitMs + st.outlineMs + st.mediaMs);
    }
  }
  if (!name.empty()) guard(state.feedback, [&] { setStyle(state, next, name, key); });
}

}  // namespace photic::gui

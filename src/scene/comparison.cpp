#include "photic/scene/comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "photic/core/error.h"
#include "photic/lines/extract.h"
#include "photic/output/writers.h"
#include "photic/render/shading.h"

namespace photic {

namespace {

constexpr int kMaxPanelSide = 16384;  // the raster writers' limit

RasterImage blank(int width, int height) {
  RasterImage img;
  img.width = width;
  img.height = height;
  img.rgba.assign(static_cast<std::size_t>(width) * height * 4, 255);
  return img;
}

// The shaded image faded toward white: c' = 255 - s (255 - c). Opaque, so it
// hides nothing of the white background it replaces.
RasterImage fadeTowardWhite(const RasterImage& shaded, double strength) {
  RasterImage out = shaded;
  for (std::size_t i = 0; i < out.rgba.size(); i += 4) {
    const double a = shaded.rgba[i + 3] / 255.0;
    for (int c = 0; c < 3; ++c) {
      // Straight alpha: composite over white first, then fade.
      const double onWhite = 255 - a * (255 - shaded.rgba[i + c]);
      out.rgba[i + c] = static_cast<std::uint8_t>(std::lround(255 - strength * (255 - onWhite)));
    }
    out.rgba[i + 3] = 255;
  }
  return out;
}

void checkOptions(const ComparisonSheetOptions& o) {
  const auto side = [](int v, const char* name) {
    if (v < 1 || v > kMaxPanelSide)
      throw ParameterError(std::string("comparison sheet: panel ") + name + " must be in 1.." +
                           std::to_string(kMaxPanelSide) + " (got " + std::to_string(v) + ")");
  };
  side(o.panelWidth, "width");
  side(o.panelHeight, "height");
  if (o.columns < 0)
    throw ParameterError("comparison sheet: columns must be >= 0 (0 = automatic; got " + std::to_string(o.columns) +
                         ")");
  if (!std::isfinite(o.backdropStrength) || o.backdropStrength < 0 || o.backdropStrength > 1)
    throw ParameterError("comparison sheet: backdrop strength must be in 0..1");
  for (std::size_t i = 0; i < o.lineTypes.size(); ++i) {
    const LineType t = o.lineTypes[i];
    if (!isAvailable(t))
      throw ParameterError("comparison sheet: line type " + toString(t) + " is not available");
    if (std::find(o.lineTypes.begin(), o.lineTypes.begin() + static_cast<std::ptrdiff_t>(i), t) !=
        o.lineTypes.begin() + static_cast<std::ptrdiff_t>(i))
      throw ParameterError("comparison sheet: line type " + toString(t) + " is asked for twice");
  }
}

bool drewNothing(const RenderResult& r, bool hiddenLines) {
  for (const LineTypeStats& s : r.lines)
    if (s.visiblePieces > 0 || (hiddenLines && s.hiddenPieces > 0)) return false;
  return true;
}

}  // namespace

std::vector<LineType> comparisonLineTypes() {
  // The sheet's reading order (the table's sheetOrder): the dissertation's
  // own lines first, then the view-dependent classic lines, then the
  // view-independent ones (SPEC 2).
  std::vector<const LineTypeInfo*> rows;
  for (const LineTypeInfo& info : lineTypeTable())
    if (info.sheetOrder >= 0) rows.push_back(&info);
  std::stable_sort(rows.begin(), rows.end(),
                   [](const LineTypeInfo* a, const LineTypeInfo* b) { return a->sheetOrder < b->sheetOrder; });
  std::vector<LineType> types;
  for (const LineTypeInfo* info : rows) types.push_back(info->type);
  return types;
}

std::string comparisonLabel(LineType type) { return lineTypeInfo(type).label; }

std::vector<SheetPanel> renderComparisonPanels(RenderSession& session, const Scene& scene,
                                               const ComparisonSheetOptions& options) {
  checkOptions(options);
  const std::vector<LineType> types = options.lineTypes.empty() ? comparisonLineTypes() : options.lineTypes;

  // What every panel shares is checked once, so a bad scene or a missing mesh
  // fails the sheet instead of turning every panel into the same failure.
  Scene base = scene;
  base.output.width = options.panelWidth;
  base.output.height = options.panelHeight;
  base.output.background = Background::White;
  base.shading.enabled = false;  // the backdrop below replaces the pipeline's underlay
  validateScene(base);
  session.prepare(base);
  resolveLights(base.lights, session.mesh().mesh, session.mesh().transform);
  const Camera camera = resolveCamera(base.camera, session.mesh().transform);

  std::vector<SheetPanel> panels;
  SheetPanel shaded;
  shaded.label = "shaded (" + toString(scene.shading.style) + ")";
  std::optional<RasterImage> backdrop;
  try {
    ShadingParameters p;
    p.style = scene.shading.style;
    p.toonBands = scene.shading.toonBands;
    p.ambient = scene.shading.ambient;
    p.light = scene.lights.main;  // the PEL main light, as the pipeline's underlay uses
    p.background = Background::White;
    shaded.image = renderShaded(session.geometry(), camera, options.panelWidth, options.panelHeight, p);
    if (options.backdropStrength > 0) backdrop = fadeTowardWhite(shaded.image, options.backdropStrength);
  } catch (const ParameterError& e) {
    shaded.image = blank(options.panelWidth, options.panelHeight);
    shaded.note = std::string("failed: ") + e.what();
  }
  panels.push_back(std::move(shaded));

  for (LineType type : types) {
    SheetPanel panel;
    panel.label = comparisonLabel(type);
    Scene only = base;
    for (LineType t : sceneLineTypes()) only.lineType(t).enabled = t == type;
    try {
      RenderResult result = session.render(only);
      if (backdrop) result.drawing.underlay = *backdrop;
      panel.image = rasterize(result.drawing, Background::White);
      if (drewNothing(result, only.output.hiddenLines)) panel.note = "no lines in this view";
    } catch (const ParameterError& e) {
      panel.image = blank(options.panelWidth, options.panelHeight);
      panel.note = std::string("failed: ") + e.what();
    }
    panels.push_back(std::move(panel));
  }
  return panels;
}

RasterImage renderComparisonSheet(RenderSession& session, const Scene& scene, const ComparisonSheetOptions& options) {
  return composeSheet(renderComparisonPanels(session, scene, options), options.columns, options.style);
}

}  // namespace photic

// The line-type table (extract.h: LineTypeInfo) and the one extraction
// function per type it points to.
#include "photic/lines/extract.h"

#include <algorithm>
#include <array>
#include <string>

#include "photic/core/error.h"
#include "photic/lines/apparent_ridges.h"
#include "photic/lines/contours.h"
#include "photic/lines/isophotes.h"
#include "photic/geometry/Geometry.h"
#include "photic/lines/mesh_features.h"
#include "photic/lines/pel_geometry_image.h"
#include "photic/lines/ridges.h"
#include "photic/lines/suggestive.h"

namespace photic {

namespace {

// The threshold every type but the PELs applies after extraction (the PEL
// stage thresholds while tracing, so weak lines are never built).
LineSet thresholded(LineSet out, const LineParameters& params) {
  out.candidates = out.lines.size();
  out.threshold = applyThreshold(out.lines, params.threshold);
  return out;
}

LineSet extractPel(const Geometry& g, const PreparedLights& lights, const Camera& camera, const LineParameters& params,
                   LineWorkspace* workspace) {
  PelParameters p;
  p.threshold = params.threshold;
  return photicExtremumLines(g, lights, camera, p, workspace ? &workspace->pel : nullptr);
}

LineSet extractPelOnGeometryImage(const Geometry& g, const PreparedLights& lights, const Camera& camera,
                                  const LineParameters& params, LineWorkspace*) {
  PelParameters p;
  p.threshold = params.threshold;
  LineSet out = photicExtremumLinesOnGeometryImage(g, g.geometryImage(params.resolution), lights, camera, p);
  out.type = LineType::PelGeometryImage;
  return out;
}

LineSet extractContours(const Geometry& g, const PreparedLights&, const Camera& camera, const LineParameters& params,
                        LineWorkspace* workspace) {
  return thresholded(smoothContours(g, camera, params.contours, workspace), params);
}

LineSet extractMeshContours(const Geometry& g, const PreparedLights&, const Camera& camera,
                            const LineParameters& params, LineWorkspace*) {
  return thresholded(meshContours(g, camera), params);
}

// Suggestive contours and highlights and principal highlights share their
// parameters: the trim is the derivative (or highlight) threshold.
SuggestiveParameters suggestiveParameters(const LineParameters& params) {
  SuggestiveParameters p;
  p.derivativeThreshold = p.highlightThreshold = params.trim;
  return p;
}
template <LineSet (*F)(const Geometry&, const Camera&, const SuggestiveParameters&, LineWorkspace*)>
LineSet extractSuggestive(const Geometry& g, const PreparedLights&, const Camera& camera,
                          const LineParameters& params, LineWorkspace* workspace) {
  return thresholded(F(g, camera, suggestiveParameters(params), workspace), params);
}
LineSet extractPrincipalHighlights(const Geometry& g, const PreparedLights&, const Camera& camera,
                                   const LineParameters& params, LineWorkspace*) {
  return thresholded(principalHighlights(g, camera, suggestiveParameters(params)), params);
}

LineSet extractApparentRidges(const Geometry& g, const PreparedLights&, const Camera& camera,
                              const LineParameters& params, LineWorkspace*) {
  ApparentRidgeParameters p;
  p.curvatureThreshold = params.trim;
  return thresholded(apparentRidges(g, camera, p), params);
}

LineSet extractBoundaries(const Geometry& g, const PreparedLights&, const Camera&, const LineParameters& params,
                          LineWorkspace*) {
  return thresholded(boundaries(g), params);
}

LineSet extractCreases(const Geometry& g, const PreparedLights&, const Camera&, const LineParameters& params,
                       LineWorkspace*) {
  return thresholded(creases(g, params.trim), params);
}

template <LineSet (*F)(const Geometry&, const RidgeParameters&)>
LineSet extractRidges(const Geometry& g, const PreparedLights&, const Camera&, const LineParameters& params,
                      LineWorkspace*) {
  RidgeParameters p;
  p.trim = params.trim;
  return thresholded(F(g, p), params);
}

template <LineSet (*F)(const Geometry&)>
LineSet extractCurvatureZeros(const Geometry& g, const PreparedLights&, const Camera&, const LineParameters& params,
                              LineWorkspace*) {
  return thresholded(F(g), params);
}

LineSet extractIsophotes(const Geometry& g, const PreparedLights& lights, const Camera& camera,
                         const LineParameters& params, LineWorkspace*) {
  return thresholded(
      isophotes(g, camera, lights.rig.main, params.levels.empty() ? defaultIsophoteLevels() : params.levels), params);
}

// Trims are rtsc's thresholds, with rtsc's feature size h (Geometry::featureSize,
// docs/feature-lines.md): the defaults are rtsc's own rv_thresh, sug_thresh,
// sh_thresh and ar_thresh.
constexpr double kDefaultRidgeTrim = 0.1;
constexpr double kDefaultSuggestiveTrim = 0.01;
constexpr double kDefaultSuggestiveHighlightTrim = 0.02;
constexpr const char* kPerH = "x feature size h";
constexpr StrengthThreshold kUpperQuarter{StrengthThreshold::Mode::Percentile, 75};

std::vector<LineTypeInfo> buildTable() {
  using T = LineType;
  // Colours follow the dissertation's comparison figures: PELs black,
  // contours blue, suggestive contours red, ridges cyan; valleys magenta,
  // the opposite sign of curvature in the opposite printing ink. Ridges,
  // valleys, suggestive contours and apparent ridges keep every line their
  // trim passes, as rtsc draws them (docs/feature-lines.md, "Defaults"); the
  // highlights, which rtsc leaves off, keep their stronger quarter.
  std::vector<LineTypeInfo> t;
  t.push_back({.type = T::Isophote, .name = "isophotes", .label = "isophotes", .color = "#6a6a6a", .width = 1.0,
               .readsLights = true, .hasLevels = true, .sheetOrder = 6, .extract = extractIsophotes});
  t.push_back({.type = T::MeanCurvatureZero, .name = "mean-curvature-zeros", .label = "mean curvature zeros",
               .color = "#2f8f2f", .width = 1.0, .readsCamera = false, .sheetOrder = 9,
               .extract = extractCurvatureZeros<meanCurvatureZeros>});
  t.push_back({.type = T::GaussianCurvatureZero, .name = "gaussian-curvature-zeros", .label = "parabolic lines",
               .color = "#8f8f2f", .width = 1.0, .readsCamera = false, .sheetOrder = 10,
               .extract = extractCurvatureZeros<gaussianCurvatureZeros>});
  t.push_back({.type = T::Ridge, .name = "ridges", .label = "ridges", .color = "#00a8c0",
               .trimMeaning = "minimum k_max x h (rtsc's rv_thresh; h = rtsc's feature size)", .trimUnit = kPerH,
               .trim = kDefaultRidgeTrim, .readsCamera = false, .eitherSide = true, .cullBackFaces = true,
               .sheetOrder = 7, .extract = extractRidges<ridges>});
  t.push_back({.type = T::Valley, .name = "valleys", .label = "valleys", .color = "#c8289a",
               .trimMeaning = "minimum -k_min x h (rtsc's rv_thresh; h = rtsc's feature size)", .trimUnit = kPerH,
               .trim = kDefaultRidgeTrim, .readsCamera = false, .eitherSide = true, .cullBackFaces = true,
               .sheetOrder = 8, .extract = extractRidges<valleys>});
  t.push_back({.type = T::Crease, .name = "creases", .label = "creases", .color = "#5c4326",
               .trimMeaning = "minimum dihedral angle between the faces, degrees (0..180)",
               .trimUnit = "dihedral, \u00b0", .trim = kDefaultCreaseDegrees, .readsCamera = false,
               .eitherSide = true, .alongEdges = true, .sheetOrder = 11, .extract = extractCreases});
  t.push_back({.type = T::SuggestiveHighlight, .name = "suggestive-highlights", .label = "suggestive highlights",
               .color = "#e08a00", .threshold = kUpperQuarter,
               .trimMeaning = "minimum -D_w k_r tan(theta) x h^2 (rtsc's sh_thresh; h = rtsc's feature size)",
               .trimUnit = kPerH, .trim = kDefaultSuggestiveHighlightTrim, .sheetOrder = 3,
               .extract = extractSuggestive<suggestiveHighlights>});
  t.push_back({.type = T::PrincipalHighlight, .name = "principal-highlights", .label = "principal highlights",
               .color = "#8a5a00", .threshold = kUpperQuarter,
               .trimMeaning = "minimum -D_w'D_w'(n.v) x h^2 (h = rtsc's feature size)", .trimUnit = kPerH,
               .trim = SuggestiveParameters{}.highlightThreshold, .sheetOrder = 4,
               .extract = extractPrincipalHighlights});
  t.push_back({.type = T::ApparentRidge, .name = "apparent-ridges", .label = "apparent ridges", .color = "#7a1fa2",
               .width = 1.4,
               .trimMeaning = "minimum (q1 x h)^2, q1 the view-dependent curvature (rtsc's ar_thresh; h = rtsc's "
                              "feature size)",
               .trimUnit = kPerH, .trim = ApparentRidgeParameters{}.curvatureThreshold, .eitherSide = true,
               .sheetOrder = 5, .extract = extractApparentRidges});
  t.push_back({.type = T::SuggestiveContour, .name = "suggestive-contours", .label = "suggestive contours",
               .color = "#d02020", .width = 1.4,
               .trimMeaning = "minimum D_w k_r tan(theta) x h^2 (rtsc's sug_thresh; h = rtsc's feature size)",
               .trimUnit = kPerH, .trim = kDefaultSuggestiveTrim, .sheetOrder = 2,
               .extract = extractSuggestive<suggestiveContours>});
  t.push_back({.type = T::Pel, .name = "pel", .label = "PEL", .color = "#000000", .enabledByDefault = true,
               .threshold = kDefaultPelThreshold, .readsLights = true, .sheetOrder = 0, .extract = extractPel});
  // The same lines from a geometry image (docs/geometry-images.md): off by
  // default, drawn in grey so both can be compared on one drawing.
  t.push_back({.type = T::PelGeometryImage, .name = "pel-gim", .label = "PEL (geometry image)", .color = "#505050",
               .threshold = kDefaultPelThreshold, .readsLights = true, .hasResolution = true, .sheetOrder = 13,
               .extract = extractPelOnGeometryImage});
  // A flat or open model always shows its outline.
  t.push_back({.type = T::Boundary, .name = "boundaries", .label = "boundaries", .color = "#3a3f58", .width = 1.6,
               .enabledByDefault = true, .readsCamera = false, .eitherSide = true, .alongEdges = true,
               .sheetOrder = 12, .extract = extractBoundaries});
  t.push_back({.type = T::MeshContour, .name = "mesh-contours", .label = "mesh contours", .color = "#4f7fdf",
               .width = 1.8, .onVisibilityBoundary = true, .eitherSide = true, .alongEdges = true,
               .extract = extractMeshContours});
  t.push_back({.type = T::Contour, .name = "contours", .label = "contours", .color = "#1f3fbf", .width = 1.8,
               .enabledByDefault = true, .hasOnCreases = true, .onVisibilityBoundary = true, .contourLift = true,
               .eitherSide = true, .sheetOrder = 1, .extract = extractContours});
  return t;
}

struct Registry {
  std::vector<LineTypeInfo> table = buildTable();
  std::vector<LineType> types;
  std::array<const LineTypeInfo*, kLineTypeCount> byType{};
  Registry() {
    for (const LineTypeInfo& info : table) {
      types.push_back(info.type);
      byType[std::size_t(info.type)] = &info;
    }
  }
};

const Registry& registry() {
  static const Registry r;  // built on first use: no static initialisation order to mind
  return r;
}

const LineTypeInfo* find(LineType type) {
  const std::size_t i = std::size_t(type);
  return i < std::size_t(kLineTypeCount) ? registry().byType[i] : nullptr;
}

}  // namespace

std::span<const LineTypeInfo> lineTypeTable() { return registry().table; }

const LineTypeInfo& lineTypeInfo(LineType type) {
  if (const LineTypeInfo* info = find(type)) return *info;
  throw ParameterError("line type " + std::to_string(int(type)) + " cannot be drawn yet");
}

bool hasTrim(LineType type) {
  const LineTypeInfo* info = find(type);
  return info && info->trimMeaning;
}
double defaultTrim(LineType type) { return hasTrim(type) ? find(type)->trim : 0.0; }
const char* trimMeaning(LineType type) { return hasTrim(type) ? find(type)->trimMeaning : ""; }

std::span<const LineType> availableLineTypes() { return registry().types; }
bool isAvailable(LineType type) { return find(type) != nullptr; }

// A type outside the table reads everything (the safe answer for a cache).
bool liesOnVisibilityBoundary(LineType type) {
  const LineTypeInfo* info = find(type);
  return info && info->onVisibilityBoundary;
}
bool readsCamera(LineType type) {
  const LineTypeInfo* info = find(type);
  return !info || info->readsCamera;
}
bool readsLights(LineType type) {
  const LineTypeInfo* info = find(type);
  return !info || info->readsLights;
}

LineSet extractLines(LineType type, const Geometry& geometry, const PreparedLights& lights, const Camera& camera,
                     const LineParameters& params, LineWorkspace* workspace) {
  return lineTypeInfo(type).extract(geometry, lights, camera, params, workspace);
}

}  // namespace photic

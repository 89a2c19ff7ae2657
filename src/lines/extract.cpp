#include "photic/lines/extract.h"

#include <algorithm>
#include <string>

#include "photic/core/error.h"
#include "photic/lines/apparent_ridges.h"
#include "photic/lines/contours.h"
#include "photic/lines/isophotes.h"
#include "photic/lines/mesh_features.h"
#include "photic/lines/ridges.h"
#include "photic/lines/suggestive.h"

namespace photic {

namespace {
// Trims are rtsc's thresholds, with rtsc's feature size h (Geometry::featureSize,
// docs/feature-lines.md): the defaults are rtsc's own rv_thresh and sug_thresh.
constexpr double kDefaultRidgeTrim = 0.1;
constexpr double kDefaultSuggestiveTrim = 0.01;
constexpr double kDefaultSuggestiveHighlightTrim = 0.02;  // rtsc's sh_thresh

constexpr LineType kAvailable[] = {
    LineType::Isophote,      LineType::MeanCurvatureZero,   LineType::GaussianCurvatureZero,
    LineType::Ridge,         LineType::Valley,              LineType::Crease,
    LineType::SuggestiveHighlight, LineType::PrincipalHighlight, LineType::ApparentRidge,
    LineType::SuggestiveContour,   LineType::Pel,           LineType::Boundary,
    LineType::MeshContour,   LineType::Contour};

struct TrimInfo {
  LineType type;
  double value;
  const char* meaning;
};
// Defaults as the line functions define them (their headers explain the units).
constexpr TrimInfo kTrims[] = {
    {LineType::SuggestiveContour, kDefaultSuggestiveTrim,
     "minimum D_w k_r tan(theta) x h^2 (rtsc's sug_thresh; h = rtsc's feature size)"},
    {LineType::SuggestiveHighlight, kDefaultSuggestiveHighlightTrim,
     "minimum -D_w k_r tan(theta) x h^2 (rtsc's sh_thresh; h = rtsc's feature size)"},
    {LineType::PrincipalHighlight, SuggestiveParameters{}.highlightThreshold,
     "minimum -D_w'D_w'(n.v) x h^2 (h = rtsc's feature size)"},
    {LineType::ApparentRidge, ApparentRidgeParameters{}.curvatureThreshold,
     "minimum (q1 x h)^2, q1 the view-dependent curvature (rtsc's ar_thresh; h = rtsc's feature size)"},
    {LineType::Ridge, kDefaultRidgeTrim, "minimum k_max x h (rtsc's rv_thresh; h = rtsc's feature size)"},
    {LineType::Valley, kDefaultRidgeTrim, "minimum -k_min x h (rtsc's rv_thresh; h = rtsc's feature size)"},
    {LineType::Crease, kDefaultCreaseDegrees, "minimum dihedral angle between the faces, degrees (0..180)"},
};

const TrimInfo* trimInfo(LineType type) {
  for (const auto& t : kTrims)
    if (t.type == type) return &t;
  return nullptr;
}
}  // namespace

bool hasTrim(LineType type) { return trimInfo(type) != nullptr; }
double defaultTrim(LineType type) { return hasTrim(type) ? trimInfo(type)->value : 0.0; }
const char* trimMeaning(LineType type) { return hasTrim(type) ? trimInfo(type)->meaning : ""; }

std::span<const LineType> availableLineTypes() { return kAvailable; }

bool isAvailable(LineType type) { return std::find(std::begin(kAvailable), std::end(kAvailable), type) != std::end(kAvailable); }

bool liesOnVisibilityBoundary(LineType type) { return type == LineType::Contour || type == LineType::MeshContour; }

bool readsCamera(LineType type) {
  switch (type) {
    case LineType::Boundary:
    case LineType::Crease:
    case LineType::Ridge:
    case LineType::Valley:
    case LineType::MeanCurvatureZero:
    case LineType::GaussianCurvatureZero: return false;
    default: return true;
  }
}

bool readsLights(LineType type) { return type == LineType::Pel || type == LineType::Isophote; }

LineSet extractLines(LineType type, const Geometry& geometry, const PreparedLights& lights, const Camera& camera,
                     const LineParameters& params, PelWorkspace* pel) {
  LineSet out;
  switch (type) {
    case LineType::Pel: {
      // The PEL stage thresholds while tracing: weak lines are never built.
      PelParameters p;
      p.threshold = params.threshold;
      return photicExtremumLines(geometry, lights, camera, p, pel);
    }
    case LineType::Contour: out = smoothContours(geometry, camera, params.contours); break;
    case LineType::MeshContour: out = meshContours(geometry, camera); break;
    case LineType::SuggestiveContour:
    case LineType::SuggestiveHighlight:
    case LineType::PrincipalHighlight: {
      SuggestiveParameters p;
      p.derivativeThreshold = p.highlightThreshold = params.trim;
      out = type == LineType::SuggestiveContour     ? suggestiveContours(geometry, camera, p)
            : type == LineType::SuggestiveHighlight ? suggestiveHighlights(geometry, camera, p)
                                                    : principalHighlights(geometry, camera, p);
      break;
    }
    case LineType::ApparentRidge: {
      ApparentRidgeParameters p;
      p.curvatureThreshold = params.trim;
      out = apparentRidges(geometry, camera, p);
      break;
    }
    case LineType::Boundary: out = boundaries(geometry); break;
    case LineType::Crease: out = creases(geometry, params.trim); break;
    case LineType::Ridge:
    case LineType::Valley: {
      RidgeParameters p;
      p.trim = params.trim;
      out = type == LineType::Ridge ? ridges(geometry, p) : valleys(geometry, p);
      break;
    }
    case LineType::MeanCurvatureZero: out = meanCurvatureZeros(geometry); break;
    case LineType::GaussianCurvatureZero: out = gaussianCurvatureZeros(geometry); break;
    case LineType::Isophote:
      out = isophotes(geometry, camera, lights.rig.main, params.levels.empty() ? defaultIsophoteLevels() : params.levels);
      break;
    default: throw ParameterError("line type '" + toString(type) + "' cannot be drawn yet");
  }
  out.candidates = out.lines.size();
  out.threshold = applyThreshold(out.lines, params.threshold);
  return out;
}

}  // namespace photic

// One entry point for every line type the pipeline can draw, so shells and
// the scene never switch over line types themselves.
#pragma once
#include <span>
#include <vector>

#include "photic/core/Camera.h"
#include "photic/lighting/illumination.h"
#include "photic/lines/LineSet.h"
#include "photic/lines/contours.h"
#include "photic/lines/pel.h"
#include "photic/lines/strength.h"
#include "photic/lines/workspace.h"

namespace photic {

class Geometry;

// Parameters of one extraction. `threshold` (on strength) applies to every
// type; `trim` is the one type-specific trim a type has (hasTrim), with the
// meaning trimMeaning gives (docs/feature-lines.md); `levels` are the
// isophote levels; `contours` the smooth contours' own settings.
struct LineParameters {
  StrengthThreshold threshold{StrengthThreshold::Mode::Absolute, 0.0};
  double trim = 0;
  std::vector<double> levels;
  ContourParameters contours;
  int resolution = 0;  // geometry-image PELs: N (GeometryImageOptions::resolution; 0 automatic)
};

// The PEL threshold a new scene starts with. Strength is dimensionless
// (docs/pel.md), so one absolute value fits every model; 0.3 was chosen by
// looking at the bundled meshes: below ~0.1 scan noise shows as short
// fragments, above ~0.6 defining lines of smooth models start to go.
inline constexpr StrengthThreshold kDefaultPelThreshold{StrengthThreshold::Mode::Absolute, 0.3};

// Extracts one line type (the row's function; extractLines calls it).
using ExtractFunction = LineSet (*)(const Geometry& geometry, const PreparedLights& lights, const Camera& camera,
                                    const LineParameters& params, LineWorkspace* workspace);

// Everything a line type is, in one row of one table (src/lines/extract.cpp),
// read by the registry functions below, the scene defaults and JSON, the
// CLI's --help, the GUI's line panels, visibility and the comparison sheet.
// Adding a line type is one row and one extraction function
// (docs/architecture.md, "How to add a line type").
struct LineTypeInfo {
  LineType type = LineType::Pel;
  const char* name = "";   // scene file, command line, SVG layer: "suggestive-contours"
  const char* label = "";  // for people (GUI, comparison sheet): "suggestive contours"
  const char* color = "#000000";  // default visible style
  double width = 1.2;             // pixels
  bool enabledByDefault = false;
  StrengthThreshold threshold{StrengthThreshold::Mode::Absolute, 0.0};  // default strength threshold
  // The type's one trim (docs/feature-lines.md); trimMeaning null: none.
  const char* trimMeaning = nullptr;  // one line for --help and tooltips
  const char* trimUnit = nullptr;     // short, for a field label: "x feature size h"
  double trim = 0;                    // default
  // What extraction reads besides the geometry and parameters (so a caller
  // may keep the lines while neither changes): the camera (view-dependent
  // types, and lit ones whose main light follows the view), the lights.
  bool readsCamera = true;
  bool readsLights = false;
  // Its extra parameters: isophote levels; the contours' "on creases"; the
  // geometry image's resolution N.
  bool hasLevels = false;
  bool hasOnCreases = false;
  bool hasResolution = false;
  // How visibility tests its samples (visibility.h, SurfaceTest): lies on
  // the visibility boundary (contours); the contours' own lift; seen from
  // either side of the surface; lies along mesh edges; ridges' back-face cull.
  bool onVisibilityBoundary = false;
  bool contourLift = false;
  bool eitherSide = false;
  bool alongEdges = false;
  bool cullBackFaces = false;
  int sheetOrder = -1;  // position in the comparison sheet; -1: no panel
  ExtractFunction extract = nullptr;
};

// The available types in drawing order (later types are drawn on top): only
// these are offered on the command line and in scenes.
std::span<const LineTypeInfo> lineTypeTable();
// The row of `type`; throws ParameterError for a type the table lacks.
const LineTypeInfo& lineTypeInfo(LineType type);

bool hasTrim(LineType type);
double defaultTrim(LineType type);
const char* trimMeaning(LineType type);  // one line for --help and the docs

std::span<const LineType> availableLineTypes();
bool isAvailable(LineType type);

// Lines that lie on the visibility boundary (contours), which need the larger
// visibility offset (SPEC 3).
bool liesOnVisibilityBoundary(LineType type);

bool readsCamera(LineType type);
bool readsLights(LineType type);

// Extracts one line type for one frame and applies the threshold.
// `workspace` holds the per-frame types' reusable buffers (may be null).
LineSet extractLines(LineType type, const Geometry& geometry, const PreparedLights& lights, const Camera& camera,
                     const LineParameters& params, LineWorkspace* workspace = nullptr);

}  // namespace photic

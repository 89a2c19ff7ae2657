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
};

bool hasTrim(LineType type);
double defaultTrim(LineType type);
const char* trimMeaning(LineType type);  // one line for --help and the docs

// The line types that can be extracted, in drawing order (later types are
// drawn on top). Only these are offered on the command line and in scenes.
std::span<const LineType> availableLineTypes();
bool isAvailable(LineType type);

// Lines that lie on the visibility boundary (contours), which need the larger
// visibility offset (SPEC 3).
bool liesOnVisibilityBoundary(LineType type);

// Extracts one line type for one frame and applies the threshold. `pel` is the
// PEL stage's reusable workspace (may be null).
LineSet extractLines(LineType type, const Geometry& geometry, const PreparedLights& lights, const Camera& camera,
                     const LineParameters& params, PelWorkspace* pel = nullptr);

}  // namespace photic

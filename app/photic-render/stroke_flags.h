// photic-render's strokes flags (docs/cli.md, "Strokes"): their values as
// given, and how they land in the scene's strokes section.
#pragma once
#include <functional>
#include <string>

#include "photic/scene/Scene.h"

namespace photic::cli {

struct StrokeFlags {
  bool strokes = false, colorStrokes = false, layersPerType = false;
  std::string segmentation, affinity, sigma, alpha, radius, discretization, levels, spacing, overshoot, lambda,
      perturbation, seed, minLength, order, sketchyRounds, types, opacity, continuation;
};

// The flag names, with the help text of each, in --help order: what
// registers them and what checks "given" share one list.
struct StrokeFlagInfo {
  const char* name;
  std::string StrokeFlags::*value;
  const char* help;
};
const std::vector<StrokeFlagInfo>& strokeFlagTable();

// Applies the given flags to scene.strokes; `given(name)` says whether a flag
// was on the command line. Throws UsageError naming the flag (a bad value,
// or a strokes parameter without --strokes and without strokes enabled in
// the scene).
void applyStrokeFlags(const StrokeFlags& f, const std::function<bool(const char*)>& given, SceneStrokes& strokes);

}  // namespace photic::cli

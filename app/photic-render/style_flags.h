// photic-render's style flags (docs/cli.md, "Style"): their values as given,
// and how they land in the scene's style section.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "photic/scene/Scene.h"

namespace photic::cli {

struct StyleFlags {
  bool style = false, noPaper = false, mediaInSvg = false;
  std::string medium, grade, pressure, paper, paperRoughness, jitter, seed, tolerance, width, thickness, taper, cap,
      dash, modifiers, mediumFor, overrides;
};

// The valued flags with their help text, in --help order (what registers
// them and what checks "given" share one list).
struct StyleFlagInfo {
  const char* name;
  std::string StyleFlags::*value;
  const char* help;
};
const std::vector<StyleFlagInfo>& styleFlagTable();

// Applies the given flags to scene.style; `given(name)` says whether a flag
// was on the command line. Throws UsageError naming the flag (a bad value,
// or a style flag without --style and without the style enabled in the scene).
void applyStyleFlags(const StyleFlags& f, const std::function<bool(const char*)>& given, SceneStyle& style);

}  // namespace photic::cli

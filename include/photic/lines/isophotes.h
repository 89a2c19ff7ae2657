// Isophotes (SPEC 2 table): level sets f = c of the main light's diffuse
// term f = n·l, the boundaries a toon shader draws between its bands.
#pragma once
#include <vector>

#include "photic/core/Camera.h"
#include "photic/lighting/lights.h"
#include "photic/lines/LineSet.h"

namespace photic {

class Geometry;

// Quarter steps: the band edges of a four-tone toon shade.
inline std::vector<double> defaultIsophoteLevels() { return {0.25, 0.5, 0.75}; }

// f = n·l with the main light's l (Headlight: -forward; EyePoint: v_p for a
// perspective camera, the headlight otherwise), unit intensity, unclamped, as
// for PELs (SPEC 1.2). One tracing pass per level; the lines of all levels are
// concatenated in the order of `levels`. Strength density = |∇f| (1/length),
// the shading contrast across the line, so a line's strength is dimensionless.
LineSet isophotes(const Geometry& geometry, const Camera& camera, MainLight light,
                  const std::vector<double>& levels = defaultIsophoteLevels());

}  // namespace photic

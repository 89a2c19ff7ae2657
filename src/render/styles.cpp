// The per-point colour of each shading style (docs/shading.md). Kept apart
// from the rasteriser so the formulas read as the documentation states them.
#include <algorithm>
#include <cmath>

#include "photic/core/error.h"
#include "photic/render/shading.h"

namespace photic {

namespace {
Vec3 mix(Vec3 a, Vec3 b, double t) { return a * (1 - t) + b * t; }
Vec3 times(Vec3 a, Vec3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
}  // namespace

std::string toString(ShadingStyle style) {
  switch (style) {
    case ShadingStyle::Lambert: return "lambert";
    case ShadingStyle::Toon: return "toon";
    case ShadingStyle::Gooch: return "gooch";
    case ShadingStyle::Hemisphere: return "hemisphere";
    case ShadingStyle::FlatWhite: return "flat";
  }
  return "lambert";
}

ShadingStyle shadingStyleFromString(const std::string& s) {
  for (const ShadingStyle style : {ShadingStyle::Lambert, ShadingStyle::Toon, ShadingStyle::Gooch,
                                   ShadingStyle::Hemisphere, ShadingStyle::FlatWhite})
    if (toString(style) == s) return style;
  throw ParameterError("shading style '" + s + "': expected lambert, toon, gooch, hemisphere or flat");
}

Vec3 shadeColor(const ShadingParameters& p, Vec3 n, Vec3 l, Vec3 up) {
  // n·l stays unclamped here: Gooch needs its negative half, and the other
  // styles clamp only where the value becomes a display intensity.
  const double nl = dot(n, l);
  switch (p.style) {
    case ShadingStyle::Lambert:
      return p.baseColor * (p.ambient + (1 - p.ambient) * std::max(0.0, nl));
    case ShadingStyle::Toon: {
      // Band k of N covers n·l in [k/N, (k+1)/N) and shows its upper end, so
      // the lit side reaches the full base colour and the shadow keeps 1/N.
      const int bands = p.toonBands;
      const double t = std::clamp(nl, 0.0, 1.0);
      const int k = std::min(bands - 1, static_cast<int>(std::floor(t * bands)));
      const double level = static_cast<double>(k + 1) / bands;
      return p.baseColor * (p.ambient + (1 - p.ambient) * level);
    }
    case ShadingStyle::Gooch: {
      const Vec3 cool = p.goochBlue + p.goochAlpha * p.baseColor;
      const Vec3 warm = p.goochYellow + p.goochBeta * p.baseColor;
      return mix(cool, warm, 0.5 * (1 + std::clamp(nl, -1.0, 1.0)));
    }
    case ShadingStyle::Hemisphere:
      return times(p.baseColor, mix(p.groundColor, p.skyColor, 0.5 * (1 + std::clamp(dot(n, up), -1.0, 1.0))));
    case ShadingStyle::FlatWhite:
      return {1, 1, 1};
  }
  return p.baseColor;
}

}  // namespace photic

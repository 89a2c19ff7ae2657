// The thickness schemes' parameters: names, enabled flags, checks
// (include/photic/style/thickness.h; SPEC 5.5).
#include "photic/style/thickness.h"

#include <cmath>

#include "thickness_checks.h"
#include "thickness_names.h"

namespace photic {

namespace {

const detail::EnumNames<ThicknessScheme>& schemeNames() {
  static const detail::EnumNames<ThicknessScheme> names(
      "thickness scheme", {{ThicknessScheme::Constant, "constant"},
                           {ThicknessScheme::Random, "random"},
                           {ThicknessScheme::Depth, "depth"},
                           {ThicknessScheme::Curvature, "curvature"},
                           {ThicknessScheme::Strength, "strength"},
                           {ThicknessScheme::Isophote, "isophote"},
                           {ThicknessScheme::Taper, "taper"},
                           {ThicknessScheme::AlongStroke, "along-stroke"},
                           {ThicknessScheme::Calligraphy, "calligraphy"},
                           {ThicknessScheme::Noise, "noise"}});
  return names;
}

const detail::EnumNames<TaperShape>& taperNames() {
  static const detail::EnumNames<TaperShape> names(
      "taper shape", {{TaperShape::Linear, "linear"}, {TaperShape::Smooth, "smooth"}, {TaperShape::Power, "power"}});
  return names;
}

const detail::EnumNames<DepthRange>& depthRangeNames() {
  static const detail::EnumNames<DepthRange> names(
      "depth range", {{DepthRange::Frame, "frame"}, {DepthRange::Strokes, "strokes"}});
  return names;
}

// The enabled flag of a scheme (one place maps the enumeration to fields).
template <class Params>
auto& enabledFlag(Params& p, ThicknessScheme scheme) {
  switch (scheme) {
    case ThicknessScheme::Constant: return p.constant.enabled;
    case ThicknessScheme::Random: return p.random.enabled;
    case ThicknessScheme::Depth: return p.depth.enabled;
    case ThicknessScheme::Curvature: return p.curvature.enabled;
    case ThicknessScheme::Strength: return p.strength.enabled;
    case ThicknessScheme::Isophote: return p.isophote.enabled;
    case ThicknessScheme::Taper: return p.taper.enabled;
    case ThicknessScheme::AlongStroke: return p.alongStroke.enabled;
    case ThicknessScheme::Calligraphy: return p.calligraphy.enabled;
    case ThicknessScheme::Noise: break;
  }
  return p.noise.enabled;
}

}  // namespace

std::string toString(ThicknessScheme scheme) { return schemeNames().name(scheme); }
std::string toString(TaperShape shape) { return taperNames().name(shape); }
std::string toString(DepthRange range) { return depthRangeNames().name(range); }
ThicknessScheme thicknessSchemeFromString(const std::string& s) { return schemeNames().parse(s); }
TaperShape taperShapeFromString(const std::string& s) { return taperNames().parse(s); }
DepthRange depthRangeFromString(const std::string& s) { return depthRangeNames().parse(s); }

const std::vector<ThicknessScheme>& allThicknessSchemes() {
  static const std::vector<ThicknessScheme> all = schemeNames().values();
  return all;
}

bool isEnabled(const ThicknessParameters& params, ThicknessScheme scheme) { return enabledFlag(params, scheme); }
void setEnabled(ThicknessParameters& params, ThicknessScheme scheme, bool enabled) {
  enabledFlag(params, scheme) = enabled;
}

void validateThicknessParameters(const ThicknessParameters& p) {
  const detail::FieldChecks check("thickness");
  check.positive("constant.width", p.constant.width);
  check.within("random.strokeAmplitude", p.random.strokeAmplitude, 0, 1);
  check.within("random.alongAmplitude", p.random.alongAmplitude, 0, 1);
  check.positive("random.period", p.random.period);
  check.factorRange("depth", p.depth.minFactor, p.depth.maxFactor);
  if (p.depth.range != DepthRange::Frame && p.depth.range != DepthRange::Strokes)
    check.fail("depth.range", "is not a depth range (" + std::to_string(int(p.depth.range)) + ")");
  check.nonNegative("curvature.bendFactor", p.curvature.bendFactor);
  check.positive("curvature.radius", p.curvature.radius);
  check.nonNegative("strength.reference", p.strength.reference);
  check.factorRange("strength", p.strength.minFactor, p.strength.maxFactor);
  check.within("isophote.threshold", p.isophote.threshold, 0, 1);
  check.positive("isophote.referenceDistance", p.isophote.referenceDistance);
  check.factorRange("isophote", p.isophote.minFactor, p.isophote.maxFactor);
  check.nonNegative("taper.startLength", p.taper.startLength);
  check.nonNegative("taper.endLength", p.taper.endLength);
  if (p.taper.shape != TaperShape::Linear && p.taper.shape != TaperShape::Smooth && p.taper.shape != TaperShape::Power)
    check.fail("taper.shape", "is not a taper shape (" + std::to_string(int(p.taper.shape)) + ")");
  check.positive("taper.exponent", p.taper.exponent);
  const auto& curve = p.alongStroke.curve;
  if (curve.size() < 2) check.fail("alongStroke.curve", "needs at least 2 points (got " + std::to_string(curve.size()) + ")");
  for (std::size_t k = 0; k < curve.size(); ++k) {
    const std::string at = "alongStroke.curve[" + std::to_string(k) + "]";
    check.within(at + ".t", curve[k].t, 0, 1);
    check.nonNegative(at + ".factor", curve[k].factor);
    if (k > 0 && !(curve[k].t > curve[k - 1].t))
      check.fail(at + ".t", "must be greater than the previous point's t (got " + detail::numberText(curve[k].t) +
                                " after " + detail::numberText(curve[k - 1].t) + ")");
  }
  check.finite("calligraphy.penAngle", p.calligraphy.penAngle);
  check.factorRange("calligraphy", p.calligraphy.minFactor, p.calligraphy.maxFactor);
  check.nonNegative("noise.amplitude", p.noise.amplitude);
  check.positive("noise.period", p.noise.period);
  check.positive("window", p.window);
  check.nonNegative("minRadius", p.minRadius);
}

void validateThicknessContext(const ThicknessContext& c) {
  const detail::FieldChecks check("thickness context");
  check.positive("scale", c.scale);
  check.finite("nearDepth", c.nearDepth);
  check.finite("farDepth", c.farDepth);
}

std::vector<double> isophoteLevels(int count) {
  std::vector<double> levels;
  for (int k = 1; k <= count; ++k) levels.push_back(double(k) / (count + 1));
  return levels;
}

}  // namespace photic

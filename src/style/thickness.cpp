// The thickness schemes' parameters: names, enabled flags, checks
// (include/photic/style/thickness.h; SPEC 5.5).
#include "photic/style/thickness.h"

#include <cmath>

#include "thickness_checks.h"
#include "thickness_names.h"

namespace photic {

namespace {

using SchemeSwitches = detail::Switches<ThicknessScheme, ThicknessParameters>;
const SchemeSwitches& schemeNames() {
  using P = const ThicknessParameters&;
  static const SchemeSwitches names(
      "thickness scheme",
      {{ThicknessScheme::Constant, "constant", [](P p) -> const bool& { return p.constant.enabled; }},
       {ThicknessScheme::Random, "random", [](P p) -> const bool& { return p.random.enabled; }},
       {ThicknessScheme::Depth, "depth", [](P p) -> const bool& { return p.depth.enabled; }},
       {ThicknessScheme::Curvature, "curvature", [](P p) -> const bool& { return p.curvature.enabled; }},
       {ThicknessScheme::Strength, "strength", [](P p) -> const bool& { return p.strength.enabled; }},
       {ThicknessScheme::Isophote, "isophote", [](P p) -> const bool& { return p.isophote.enabled; }},
       {ThicknessScheme::Taper, "taper", [](P p) -> const bool& { return p.taper.enabled; }},
       {ThicknessScheme::AlongStroke, "along-stroke", [](P p) -> const bool& { return p.alongStroke.enabled; }},
       {ThicknessScheme::Calligraphy, "calligraphy", [](P p) -> const bool& { return p.calligraphy.enabled; }},
       {ThicknessScheme::Noise, "noise", [](P p) -> const bool& { return p.noise.enabled; }}});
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

}  // namespace

std::string toString(ThicknessScheme scheme) { return schemeNames().name(scheme); }
std::string toString(TaperShape shape) { return taperNames().name(shape); }
std::string toString(DepthRange range) { return depthRangeNames().name(range); }
ThicknessScheme thicknessSchemeFromString(const std::string& s) { return schemeNames().parse(s); }
TaperShape taperShapeFromString(const std::string& s) { return taperNames().parse(s); }
DepthRange depthRangeFromString(const std::string& s) { return depthRangeNames().parse(s); }

const std::vector<ThicknessScheme>& allThicknessSchemes() { return schemeNames().values(); }
bool isEnabled(const ThicknessParameters& p, ThicknessScheme scheme) { return schemeNames().enabled(p, scheme); }
void setEnabled(ThicknessParameters& p, ThicknessScheme scheme, bool on) { schemeNames().set(p, scheme, on); }

void validateThicknessParameters(const ThicknessParameters& p) {
  const detail::FieldChecks check("thickness");
  check.positive("constant.width", p.constant.width);
  check.within("random.strokeAmplitude", p.random.strokeAmplitude, 0, 1);
  check.within("random.alongAmplitude", p.random.alongAmplitude, 0, 1);
  check.positive("random.period", p.random.period);
  check.factorRange("depth", p.depth.minFactor, p.depth.maxFactor);
  if (!depthRangeNames().contains(p.depth.range))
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
  if (!taperNames().contains(p.taper.shape))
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

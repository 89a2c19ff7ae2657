// Parameter checks and names of the thickness schemes and stroke modifiers:
// every bad value gives one ParameterError line naming its field, and every
// name reads back to its value.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "photic/core/error.h"
#include "thickness_fixtures.h"

using namespace photic;
using namespace photic::test;

namespace {

// The message of the ParameterError `f` throws ("" when none).
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

template <class Params>
struct BadValue {
  std::string field;
  std::function<void(Params&)> spoil;
};

// Each case spoils a default Params; `check` must then throw one line that
// starts "<prefix>: <field> ". Returns the messages.
template <class Params>
std::vector<std::string> expectEachNamesItsField(const std::vector<BadValue<Params>>& cases, const std::string& prefix,
                                                 void (*check)(const Params&)) {
  std::vector<std::string> messages;
  for (const auto& c : cases) {
    Params p;
    c.spoil(p);
    const std::string message = errorOf([&] { check(p); });
    EXPECT_EQ(message.rfind(prefix + ": " + c.field + " ", 0), 0u) << c.field << ": " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    messages.push_back(message);
  }
  return messages;
}

}  // namespace

TEST(ThicknessParameters, DefaultsAreValid) {
  EXPECT_NO_THROW(validateThicknessParameters(ThicknessParameters{}));
  EXPECT_NO_THROW(validateStrokeModifiers(StrokeModifiers{}));
  EXPECT_NO_THROW(validateThicknessContext(ThicknessContext{}));
}

TEST(ThicknessParameters, EveryBadValueNamesItsField) {
  const std::vector<BadValue<ThicknessParameters>> cases{
      {"constant.width", [](auto& p) { p.constant.width = 0; }},
      {"random.strokeAmplitude", [](auto& p) { p.random.strokeAmplitude = 1.5; }},
      {"random.alongAmplitude", [](auto& p) { p.random.alongAmplitude = -0.1; }},
      {"random.period", [](auto& p) { p.random.period = NAN; }},
      {"depth.minFactor", [](auto& p) { p.depth.minFactor = -1; }},
      {"depth.maxFactor", [](auto& p) { p.depth.maxFactor = 0.2; }},
      {"depth.range", [](auto& p) { p.depth.range = DepthRange(7); }},
      {"curvature.bendFactor", [](auto& p) { p.curvature.bendFactor = INFINITY; }},
      {"curvature.radius", [](auto& p) { p.curvature.radius = 0; }},
      {"strength.reference", [](auto& p) { p.strength.reference = -2; }},
      {"strength.maxFactor", [](auto& p) { p.strength.maxFactor = NAN; }},
      {"isophote.threshold", [](auto& p) { p.isophote.threshold = 1.2; }},
      {"isophote.referenceDistance", [](auto& p) { p.isophote.referenceDistance = -4; }},
      {"isophote.minFactor", [](auto& p) { p.isophote.minFactor = -0.5; }},
      {"taper.startLength", [](auto& p) { p.taper.startLength = -1; }},
      {"taper.endLength", [](auto& p) { p.taper.endLength = INFINITY; }},
      {"taper.shape", [](auto& p) { p.taper.shape = TaperShape(9); }},
      {"taper.exponent", [](auto& p) { p.taper.exponent = 0; }},
      {"alongStroke.curve", [](auto& p) { p.alongStroke.curve = {{0, 1}}; }},
      {"alongStroke.curve[1].t", [](auto& p) { p.alongStroke.curve = {{0.5, 1}, {0.5, 2}}; }},
      {"alongStroke.curve[0].t", [](auto& p) { p.alongStroke.curve = {{-0.1, 1}, {1, 2}}; }},
      {"alongStroke.curve[1].factor", [](auto& p) { p.alongStroke.curve = {{0, 1}, {1, -2}}; }},
      {"calligraphy.penAngle", [](auto& p) { p.calligraphy.penAngle = NAN; }},
      {"calligraphy.maxFactor", [](auto& p) { p.calligraphy.maxFactor = 0.1; }},
      {"noise.amplitude", [](auto& p) { p.noise.amplitude = -0.5; }},
      {"noise.period", [](auto& p) { p.noise.period = 0; }},
      {"window", [](auto& p) { p.window = 0; }},
      {"minRadius", [](auto& p) { p.minRadius = -0.05; }},
  };
  const std::vector<std::string> messages = expectEachNamesItsField(cases, "thickness", validateThicknessParameters);
  for (std::size_t k = 0; k < cases.size(); ++k) {  // the entry point checks them too
    ThicknessParameters p;
    cases[k].spoil(p);
    EXPECT_EQ(errorOf([&] { strokeBodies({}, p, StrokeModifiers{}, {}); }), messages[k]);
  }
  ThicknessParameters p;
  p.taper.startLength = -1;
  EXPECT_EQ(errorOf([&] { validateThicknessParameters(p); }),
            "thickness: taper.startLength must be finite and >= 0 (got -1)");
}

TEST(ThicknessParameters, EveryBadModifierNamesItsField) {
  const std::vector<BadValue<StrokeModifiers>> cases{
      {"tipRemove.length", [](auto& m) { m.tipRemove.length = -1; }},
      {"stretch.length", [](auto& m) { m.stretch.length = NAN; }},
      {"smooth.iterations", [](auto& m) { m.smooth.iterations = -1; }},
      {"smooth.iterations", [](auto& m) { m.smooth.iterations = 5000; }},
      {"smooth.strength", [](auto& m) { m.smooth.strength = 0; }},
      {"smooth.strength", [](auto& m) { m.smooth.strength = 1.5; }},
      {"spacing", [](auto& m) { m.spacing = 0.01; }},
      {"displace.amplitude", [](auto& m) { m.displace.amplitude = -1; }},
      {"displace.period", [](auto& m) { m.displace.period = 0; }},
      {"dash.pattern", [](auto& m) { m.dash.pattern.clear(); }},
      {"dash.pattern", [](auto& m) { m.dash.pattern.assign(4, DashGap{}); }},
      {"dash.pattern[0].dash", [](auto& m) { m.dash.pattern[0].dash = 0; }},
      {"dash.pattern[1].gap", [](auto& m) { m.dash.pattern = {{1, 1}, {2, 0}}; }},
      {"cap", [](auto& m) { m.cap = CapStyle(5); }},
  };
  const std::vector<std::string> messages = expectEachNamesItsField(cases, "modifiers", validateStrokeModifiers);
  for (std::size_t k = 0; k < cases.size(); ++k) {  // the entry point checks them too
    StrokeModifiers m;
    cases[k].spoil(m);
    EXPECT_EQ(errorOf([&] { strokeBodies({}, ThicknessParameters{}, m, {}); }), messages[k]);
  }
  ThicknessContext bad;
  bad.scale = 0;
  EXPECT_EQ(errorOf([&] { validateThicknessContext(bad); }), "thickness context: scale must be finite and > 0 (got 0)");
  bad.scale = 1;
  bad.farDepth = NAN;
  EXPECT_EQ(errorOf([&] { strokeBodies({}, ThicknessParameters{}, StrokeModifiers{}, bad); }).rfind(
                "thickness context: farDepth", 0),
            0u);
}

TEST(ThicknessNames, EveryNameReadsBack) {
  for (ThicknessScheme s : allThicknessSchemes()) EXPECT_EQ(thicknessSchemeFromString(toString(s)), s);
  for (StrokeModifierKind k : allStrokeModifiers()) EXPECT_EQ(strokeModifierFromString(toString(k)), k);
  for (TaperShape t : {TaperShape::Linear, TaperShape::Smooth, TaperShape::Power})
    EXPECT_EQ(taperShapeFromString(toString(t)), t);
  for (DepthRange r : {DepthRange::Frame, DepthRange::Strokes}) EXPECT_EQ(depthRangeFromString(toString(r)), r);
  for (CapStyle c : {CapStyle::Round, CapStyle::Butt, CapStyle::Square}) EXPECT_EQ(capStyleFromString(toString(c)), c);
  EXPECT_EQ(allThicknessSchemes().size(), 10u);
  EXPECT_EQ(toString(ThicknessScheme::AlongStroke), "along-stroke");
  EXPECT_EQ(toString(StrokeModifierKind::TipRemove), "tip-remove");
  EXPECT_EQ(toString(CapStyle::Square), "square");
}

TEST(ThicknessNames, UnknownNamesListTheAcceptedOnes) {
  EXPECT_EQ(errorOf([] { thicknessSchemeFromString("thick"); }),
            "unknown thickness scheme 'thick' (accepted: constant, random, depth, curvature, strength, isophote, "
            "taper, along-stroke, calligraphy, noise)");
  EXPECT_EQ(errorOf([] { strokeModifierFromString("wiggle"); }),
            "unknown stroke modifier 'wiggle' (accepted: smooth, displace, stretch, tip-remove, dash)");
  EXPECT_EQ(errorOf([] { capStyleFromString("flat"); }), "unknown cap style 'flat' (accepted: round, butt, square)");
  EXPECT_NE(errorOf([] { taperShapeFromString("x"); }).find("linear, smooth, power"), std::string::npos);
  EXPECT_NE(errorOf([] { depthRangeFromString("x"); }).find("frame, strokes"), std::string::npos);
}

TEST(ThicknessNames, EnabledFlagsByName) {
  ThicknessParameters p;
  for (ThicknessScheme s : allThicknessSchemes()) {
    setEnabled(p, s, true);
    EXPECT_TRUE(isEnabled(p, s)) << toString(s);
    setEnabled(p, s, false);
    EXPECT_FALSE(isEnabled(p, s)) << toString(s);
  }
  EXPECT_FALSE(p.constant.enabled || p.taper.enabled || p.noise.enabled);
  StrokeModifiers m;
  for (StrokeModifierKind k : allStrokeModifiers()) {
    setEnabled(m, k, true);
    EXPECT_TRUE(isEnabled(m, k)) << toString(k);
  }
  EXPECT_TRUE(m.smooth.enabled && m.displace.enabled && m.stretch.enabled && m.tipRemove.enabled && m.dash.enabled);
}

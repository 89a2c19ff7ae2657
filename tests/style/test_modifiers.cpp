// The stroke modifiers and strokeBodies (include/photic/style/modifiers.h):
// smoothing, stretching, tip removal, displacement, dashes and caps on
// strokes of known length and shape. Each test prints the numbers it checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "photic/core/error.h"
#include "thickness_fixtures.h"

using namespace photic;
using namespace photic::test;

namespace {

double secondDifferenceEnergy(const std::vector<Vec2>& p) {
  double e = 0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Vec2 d = p[i - 1] - p[i] * 2.0 + p[i + 1];
    e += dot(d, d);
  }
  return e;
}

// A wobbly line along x: y jitters by ±1 px, the same every run.
std::vector<Vec2> wobbly(int n) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) p.push_back({double(i), std::sin(i * 2.3) + 0.5 * std::cos(i * 5.1)});
  return p;
}

std::vector<StrokeBody> bodies(const ThicknessInput& in, const StrokeModifiers& m,
                               const ThicknessParameters& p = onlyConstant(), const ThicknessContext& c = {}) {
  return strokeBodies({in}, p, m, c);
}

}  // namespace

TEST(Modifiers, SmoothingReducesSecondDifferencesAndKeepsTheEnds) {
  const ThicknessInput in = inputOf(wobbly(80));
  StrokeModifiers m = noModifiers();
  m.smooth.enabled = true;
  double previous = secondDifferenceEnergy(in.points);
  std::printf("second-difference energy: raw %.4f", previous);
  for (int iterations : {1, 2, 4, 16}) {
    m.smooth.iterations = iterations;
    const StrokeBody b = bodies(in, m).at(0);
    const double e = secondDifferenceEnergy(b.points);
    std::printf(", %d steps %.4f", iterations, e);
    EXPECT_LT(e, previous);
    previous = e;
    EXPECT_EQ(b.points.front(), in.points.front());
    EXPECT_EQ(b.points.back(), in.points.back());
    EXPECT_EQ(b.points.size(), in.points.size());
  }
  std::printf("\n");
  // A closed loop moves everywhere and smooths too.
  std::vector<Vec2> loop = circle({0, 0}, 20, 90);
  for (std::size_t i = 0; i < loop.size(); ++i) loop[i] = loop[i] * (1 + 0.05 * std::sin(7.0 * i));
  const StrokeBody closed = bodies(inputOf(loop, true), m).at(0);
  EXPECT_TRUE(closed.closed);
  EXPECT_LT(secondDifferenceEnergy(closed.points), secondDifferenceEnergy(loop));
}

TEST(Modifiers, StretcherExtendsAStraightLineByTwiceItsLength) {
  const ThicknessInput in = inputOf(segment({10, 5}, {10 + 30 * 0.6, 5 + 30 * 0.8}, 1));  // length 30
  StrokeModifiers m = noModifiers();
  m.stretch.enabled = true;
  m.stretch.length = 4;
  ThicknessContext c;
  c.scale = 1.5;  // 6 px at this output
  const StrokeBody b = bodies(in, m, onlyConstant(), c).at(0);
  const double L = polylineLength(b.points);
  double offLine = 0;
  for (Vec2 p : b.points) offLine = std::max(offLine, std::abs((p.x - 10) * 0.8 - (p.y - 5) * 0.6));
  std::printf("stretch 4 px at scale 1.5: length %.12f (want 42), off the line %.2e\n", L, offLine);
  EXPECT_NEAR(L, 30 + 2 * 6, 1e-9);
  EXPECT_LT(offLine, 1e-9);
  EXPECT_NEAR(b.points.front().x, 10 - 6 * 0.6, 1e-9);
}

TEST(Modifiers, TipRemoverShortensByTwiceItsLengthOrDropsTheStroke) {
  StrokeModifiers m = noModifiers();
  m.tipRemove.enabled = true;
  m.tipRemove.length = 7.25;
  const StrokeBody b = bodies(inputOf(segment({0, 0}, {50, 0}, 1)), m).at(0);
  const double L = polylineLength(b.points);
  std::printf("tip remove 7.25: length %.12f (want 35.5), ends %.12f %.12f\n", L, b.points.front().x, b.points.back().x);
  EXPECT_NEAR(L, 50 - 2 * 7.25, 1e-9);
  EXPECT_NEAR(b.points.front().x, 7.25, 1e-12);
  EXPECT_NEAR(b.points.back().x, 42.75, 1e-12);
  EXPECT_TRUE(bodies(inputOf(segment({0, 0}, {14.5, 0}, 1)), m).empty());  // exactly 2 L
  EXPECT_TRUE(bodies(inputOf(segment({0, 0}, {10, 0}, 1)), m).empty());
  EXPECT_EQ(bodies(inputOf(circle({0, 0}, 2, 12), true), m).size(), 1u);  // loops have no tips
}

TEST(Modifiers, DisplacementIsBoundedByItsAmplitude) {
  const ThicknessInput in = inputOf(segment({0, 0}, {300, 0}, 10));
  StrokeModifiers m = noModifiers();
  m.spacing = 1;
  const StrokeBody straight = bodies(in, m).at(0);
  m.displace.enabled = true;
  m.displace.amplitude = 1.5;
  m.displace.period = 25;
  ThicknessContext c;
  c.seed = 3;
  const StrokeBody a = bodies(in, m, onlyConstant(), c).at(0), again = bodies(in, m, onlyConstant(), c).at(0);
  c.seed = 4;
  const StrokeBody other = bodies(in, m, onlyConstant(), c).at(0);
  ASSERT_EQ(a.points.size(), straight.points.size());
  double most = 0, step = 0;
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    most = std::max(most, std::abs(a.points[i].y));
    EXPECT_EQ(a.points[i].x, straight.points[i].x);  // a straight line moves along its normal only
    if (i > 0)
      step = std::max(step, std::abs(a.points[i].y - a.points[i - 1].y) / (a.points[i].x - a.points[i - 1].x));
  }
  std::printf("displacement 1.5 px: %zu points, largest offset %.4f, largest slope %.4f\n", a.points.size(), most, step);
  EXPECT_LE(most, 1.5);
  EXPECT_GT(most, 0.3);
  EXPECT_LT(step, 1.5 * 2 * (1 + 1.875) / 25);  // smooth: the noise's slope bound
  EXPECT_EQ(a.points[17], again.points[17]);
  EXPECT_FALSE(a.points[17] == other.points[17]);
}

TEST(Modifiers, DashesOnAStraightLineHaveTheirExactLengths) {
  ThicknessParameters p = onlyConstant();
  p.alongStroke.enabled = true;
  p.alongStroke.curve = {{0, 0.5}, {1, 1.5}};  // r = 0.5 + s / 100: each dash keeps its own radii
  StrokeModifiers m = noModifiers();
  m.dash.enabled = true;
  m.dash.pattern = {{8, 4}};
  m.cap = CapStyle::Butt;
  const std::vector<StrokeBody> dashes = bodies(inputOf(segment({0, 0}, {100, 0}, 1)), m, p);
  std::printf("dash 8 gap 4 on 100 px: %zu dashes, lengths", dashes.size());
  ASSERT_EQ(dashes.size(), 9u);  // at 0, 12, ..., 96; the last cut to 4 px
  double radiusError = 0;
  for (std::size_t k = 0; k < dashes.size(); ++k) {
    const StrokeBody& d = dashes[k];
    const double L = polylineLength(d.points);
    std::printf(" %.3f", L);
    EXPECT_NEAR(L, k < 8 ? 8 : 4, 1e-9) << k;
    EXPECT_NEAR(d.points.front().x, 12.0 * k, 1e-9);
    EXPECT_FALSE(d.closed);
    EXPECT_EQ(d.cap, CapStyle::Butt);
    EXPECT_EQ(d.source, 0);
    for (std::size_t i = 0; i < d.points.size(); ++i)
      radiusError = std::max(radiusError, std::abs(d.radii[i] - (0.5 + d.points[i].x / 100)));
  }
  std::printf("; radius error %.2e\n", radiusError);
  EXPECT_LT(radiusError, 1e-12);
  // Three pairs: 5 on, 1 off, 3 on, 2 off, 1 on, 3 off (period 15) on 45 px: 9 dashes.
  m.dash.pattern = {{5, 1}, {3, 2}, {1, 3}};
  const std::vector<StrokeBody> three = bodies(inputOf(segment({0, 0}, {45, 0}, 1)), m, p);
  ASSERT_EQ(three.size(), 9u);
  const double want[3] = {5, 3, 1}, start[3] = {0, 6, 11};
  for (std::size_t k = 0; k < three.size(); ++k) {
    EXPECT_NEAR(polylineLength(three[k].points), want[k % 3], 1e-9) << k;
    EXPECT_NEAR(three[k].points.front().x, 15.0 * (k / 3) + start[k % 3], 1e-9) << k;
  }
}

TEST(Modifiers, DashesGoRoundALoop) {
  StrokeModifiers m = noModifiers();
  m.dash.enabled = true;
  m.dash.pattern = {{8, 4}};
  // A square of side 24 (perimeter 96 = 8 periods): 8 dashes of 8.
  std::vector<Vec2> square;
  for (Vec2 corner : {Vec2{0, 0}, Vec2{24, 0}, Vec2{24, 24}, Vec2{0, 24}}) square.push_back(corner);
  const std::vector<StrokeBody> even = bodies(inputOf(square, true), m);
  ASSERT_EQ(even.size(), 8u);
  for (const StrokeBody& d : even) EXPECT_NEAR(polylineLength(d.points), 8, 1e-9);
  // Side 25 (perimeter 100): the dash at 96 reaches the start and joins the first: 8 dashes, one of 4 + 8.
  for (Vec2& q : square) q = q * (25.0 / 24);
  const std::vector<StrokeBody> joined = bodies(inputOf(square, true), m);
  std::printf("loop of 100 px, dash 8 gap 4: %zu dashes, first %.6f long, starting at (%g, %g)\n", joined.size(),
              polylineLength(joined.front().points), joined.front().points.front().x, joined.front().points.front().y);
  ASSERT_EQ(joined.size(), 8u);
  double total = 0;
  for (const StrokeBody& d : joined) total += polylineLength(d.points);
  EXPECT_NEAR(total, 7 * 8 + 12, 1e-9);
  const auto longest = std::max_element(joined.begin(), joined.end(), [](const StrokeBody& a, const StrokeBody& b) {
    return polylineLength(a.points) < polylineLength(b.points);
  });
  EXPECT_NEAR(polylineLength(longest->points), 12, 1e-9);
  EXPECT_NEAR(longest->points.front().y, 4, 1e-9);  // 96 px round: 4 px up the last side from (0, 25)
  EXPECT_NEAR(longest->points.back().x, 8, 1e-9);
  // A loop shorter than the first dash stays one closed body.
  const std::vector<StrokeBody> whole = bodies(inputOf(circle({0, 0}, 1, 12), true), m);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_TRUE(whole[0].closed);
}

TEST(Modifiers, EveryBodyCarriesTheCapAndTheInputsLabels) {
  std::vector<ThicknessInput> inputs{inputOf(segment({0, 0}, {20, 0}, 1)), inputOf(circle({50, 50}, 10, 40), true)};
  inputs[0].type = LineType::Contour;
  inputs[0].level = 2;
  inputs[1].type = LineType::Ridge;
  StrokeModifiers m = noModifiers();
  for (CapStyle cap : {CapStyle::Round, CapStyle::Butt, CapStyle::Square}) {
    m.cap = cap;
    const std::vector<StrokeBody> out = strokeBodies(inputs, onlyConstant(), m, {});
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].cap, cap);
    EXPECT_EQ(out[0].type, LineType::Contour);
    EXPECT_EQ(out[0].level, 2);
    EXPECT_EQ(out[0].source, 0);
    EXPECT_FALSE(out[0].closed);
    EXPECT_EQ(out[1].source, 1);
    EXPECT_EQ(out[1].type, LineType::Ridge);
    EXPECT_TRUE(out[1].closed);
    EXPECT_EQ(out[1].points.size(), 40u);
  }
}

TEST(Modifiers, EmptyOnePointAndDegenerateStrokesGiveNoBody) {
  StrokeModifiers m;  // defaults: subdivision, taper
  ThicknessParameters p;
  std::vector<ThicknessInput> inputs{inputOf({}), inputOf({{3, 4}}), inputOf({{3, 4}, {3, 4}, {3, 4}}),
                                     inputOf({{1, 1}, {NAN, 2}, {INFINITY, 0}}), inputOf({{0, 0}, {5, 0}}, true)};
  std::vector<StrokeBody> out;
  ASSERT_NO_THROW(out = strokeBodies(inputs, p, m, {}));
  ASSERT_EQ(out.size(), 1u);  // the two-point "loop", read as open
  EXPECT_EQ(out[0].source, 4);
  EXPECT_FALSE(out[0].closed);
  for (double r : out[0].radii) {
    EXPECT_TRUE(std::isfinite(r));
    EXPECT_GE(r, 0.05);
  }
  // Repeated and non-finite points are dropped with their attributes.
  ThicknessInput messy = inputOf({{0, 0}, {0, 0}, {NAN, 1}, {10, 0}});
  messy.depth = {1, 2, 3, 4};
  const std::vector<StrokeBody> clean = strokeBodies({messy}, onlyConstant(), noModifiers(), {});
  ASSERT_EQ(clean.size(), 1u);
  EXPECT_EQ(clean[0].points.size(), 2u);
  EXPECT_TRUE(strokeBodies({}, p, m, {}).empty());
}

TEST(Modifiers, AttributeOfTheWrongSizeIsAnError) {
  ThicknessInput in = inputOf(segment({0, 0}, {10, 0}, 1));
  in.strength = {1, 2, 3};
  try {
    strokeBodies({inputOf({{0, 0}, {1, 1}}), in}, onlyConstant(), noModifiers(), {});
    ADD_FAILURE() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_STREQ(e.what(), "thickness input 1: strength has 3 values for 11 points");
  }
}

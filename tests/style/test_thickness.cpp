// The thickness schemes (SPEC 5.5, include/photic/style/thickness.h), each
// on a synthetic stroke whose answer is known from the scheme's formula.
// Each test prints the numbers it checks.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "thickness_fixtures.h"

using namespace photic;
using namespace photic::test;

namespace {

// Arc length at each point of an open polyline.
std::vector<double> arcOf(const std::vector<Vec2>& p) {
  std::vector<double> s{0};
  for (std::size_t i = 1; i < p.size(); ++i) s.push_back(s.back() + norm(p[i] - p[i - 1]));
  return s;
}

double maxOf(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }
double minOf(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

}  // namespace

TEST(Thickness, ConstantIsHalfTheWidthScaledByTheOutput) {
  const ThicknessInput in = inputOf(segment({0, 0}, {50, 0}, 1));
  ThicknessParameters p = onlyConstant();
  p.constant.width = 3;
  ThicknessContext c;
  c.scale = 2;  // a 2048 px drawing
  const StrokeBody b = bodyOf(in, p, noModifiers(), c);
  ASSERT_EQ(b.radii.size(), in.points.size());
  std::printf("width 3 at scale 2: radii %g..%g (want 3)\n", minOf(b.radii), maxOf(b.radii));
  for (double r : b.radii) EXPECT_DOUBLE_EQ(r, 3.0);
  p.constant.enabled = false;  // the base is then 1 px
  for (double r : bodyOf(in, p, noModifiers(), c).radii) EXPECT_DOUBLE_EQ(r, 1.0);
}

TEST(Thickness, DepthFromNearToFarFallsFromMaxToMinFactor) {
  ThicknessInput in = inputOf(segment({0, 0}, {100, 0}, 1));
  for (std::size_t i = 0; i < in.points.size(); ++i) in.depth.push_back(2 + 3.0 * i / (in.points.size() - 1));
  ThicknessParameters p = onlyConstant();
  p.depth.enabled = true;
  p.depth.minFactor = 0.4;
  p.depth.maxFactor = 1.6;
  ThicknessContext c;
  c.nearDepth = 2;
  c.farDepth = 5;
  for (DepthRange range : {DepthRange::Frame, DepthRange::Strokes}) {
    p.depth.range = range;
    const StrokeBody b = bodyOf(in, p, noModifiers(), c);
    std::printf("depth range %s: first %.12g (want 1.6), last %.12g (want 0.4)\n", toString(range).c_str(),
                b.radii.front(), b.radii.back());
    EXPECT_NEAR(b.radii.front(), 1.6, 1e-12);
    EXPECT_NEAR(b.radii.back(), 0.4, 1e-12);
    for (std::size_t i = 1; i < b.radii.size(); ++i) EXPECT_LT(b.radii[i], b.radii[i - 1]) << i;
    const std::size_t mid = b.radii.size() / 2;  // depth 3.5, t = 0.5
    EXPECT_NEAR(b.radii[mid], 1.0, 1e-12);
  }
  // A flat range gives the mean factor; a stroke without depth factor 1.
  c.farDepth = c.nearDepth;
  p.depth.range = DepthRange::Frame;
  EXPECT_NEAR(bodyOf(in, p, noModifiers(), c).radii[3], 1.0, 1e-12);
  in.depth.clear();
  c.farDepth = 5;
  for (double r : bodyOf(in, p, noModifiers(), c).radii) EXPECT_DOUBLE_EQ(r, 1.0);
}

TEST(Thickness, TaperReachesZeroAtTheTipsAndTheBaseAfterItsLength) {
  const ThicknessInput in = inputOf(segment({0, 0}, {100, 0}, 0.5));
  const std::vector<double> s = arcOf(in.points);
  ThicknessParameters p = onlyConstant();
  p.taper.enabled = true;
  p.taper.startLength = 10;
  p.taper.endLength = 20;
  struct Shape {
    TaperShape shape;
    double exponent, at025, at05;  // the shape's value at u = 1/4, 1/2
  };
  for (const Shape& sh : {Shape{TaperShape::Linear, 1, 0.25, 0.5}, Shape{TaperShape::Smooth, 1, 0.15625, 0.5},
                          Shape{TaperShape::Power, 2, 0.0625, 0.25}}) {
    p.taper.shape = sh.shape;
    p.taper.exponent = sh.exponent;
    const StrokeBody b = bodyOf(in, p);
    ASSERT_EQ(b.radii.size(), s.size());
    double plateauError = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s[i] >= 10 && s[i] <= 80) plateauError = std::max(plateauError, std::abs(b.radii[i] - 1));
    // s = 2.5 and 5 are u = 1/4 and 1/2 of the start; s = 90 is u = 1/2 of the end.
    const auto at = [&](double x) { return b.radii[std::size_t(std::lround(x / 0.5))]; };
    std::printf("taper %s: tips %g %g, u=1/4 %.6f (want %.6f), u=1/2 %.6f %.6f (want %.6f), plateau error %.2e\n",
                toString(sh.shape).c_str(), b.radii.front(), b.radii.back(), at(2.5), sh.at025, at(5), at(90),
                sh.at05, plateauError);
    EXPECT_EQ(b.radii.front(), 0.0);
    EXPECT_EQ(b.radii.back(), 0.0);
    EXPECT_NEAR(at(2.5), sh.at025, 1e-12);
    EXPECT_NEAR(at(5), sh.at05, 1e-12);
    EXPECT_NEAR(at(90), sh.at05, 1e-12);
    EXPECT_LT(plateauError, 1e-12);
  }
  // With the floor, the tips are the floor.
  p.minRadius = 0.05;
  const StrokeBody floored = bodyOf(in, p);
  EXPECT_DOUBLE_EQ(floored.radii.front(), 0.05);
  EXPECT_DOUBLE_EQ(floored.radii.back(), 0.05);
}

TEST(Thickness, TaperLongerThanTheStrokeShrinksToFitAndSkipsLoops) {
  ThicknessParameters p = onlyConstant();
  p.taper.enabled = true;
  p.taper.shape = TaperShape::Linear;
  p.taper.startLength = 10;
  p.taper.endLength = 30;  // 40 > 20: both shrink by 1/2, to 5 and 15
  const ThicknessInput in = inputOf(segment({0, 0}, {20, 0}, 0.5));
  const StrokeBody b = bodyOf(in, p);
  std::printf("short taper: r(5) = %.12g (want 1), r(2.5) = %.12g (want 0.5), r(12.5) = %.12g (want 0.5)\n",
              b.radii[10], b.radii[5], b.radii[25]);
  EXPECT_NEAR(b.radii[10], 1, 1e-12);
  EXPECT_NEAR(b.radii[5], 0.5, 1e-12);
  EXPECT_NEAR(b.radii[25], 0.5, 1e-12);
  const StrokeBody loop = bodyOf(inputOf(circle({0, 0}, 20, 100), true), p);
  EXPECT_TRUE(loop.closed);
  for (double r : loop.radii) EXPECT_DOUBLE_EQ(r, 1.0);
}

TEST(Thickness, CalligraphyIsMinAlongThePenAndMaxAcrossIt) {
  ThicknessParameters p = onlyConstant();
  p.calligraphy.enabled = true;
  p.calligraphy.minFactor = 0.3;
  p.calligraphy.maxFactor = 1.7;
  p.calligraphy.penAngle = 0;
  const StrokeBody horizontal = bodyOf(inputOf(segment({0, 0}, {30, 0}, 1)), p);
  const StrokeBody vertical = bodyOf(inputOf(segment({0, 0}, {0, 30}, 1)), p);
  std::printf("pen 0: horizontal %g..%g (want 0.3), vertical %g..%g (want 1.7)\n", minOf(horizontal.radii),
              maxOf(horizontal.radii), minOf(vertical.radii), maxOf(vertical.radii));
  for (double r : horizontal.radii) EXPECT_DOUBLE_EQ(r, 0.3);
  for (double r : vertical.radii) EXPECT_DOUBLE_EQ(r, 1.7);
  // Pen at 30° counter-clockwise on screen: with y down, the direction (cos 30°, -sin 30°).
  p.calligraphy.penAngle = 30;
  const double a = 30 * M_PI / 180;
  const StrokeBody along = bodyOf(inputOf(segment({0, 0}, {30 * std::cos(a), -30 * std::sin(a)}, 1)), p);
  const StrokeBody across = bodyOf(inputOf(segment({0, 0}, {30 * std::sin(a), 30 * std::cos(a)}, 1)), p);
  const StrokeBody flat = bodyOf(inputOf(segment({0, 0}, {30, 0}, 1)), p);
  std::printf("pen 30: along %.15g, across %.15g, horizontal %.15g (want 0.3, 1.7, %.15g)\n", along.radii[5],
              across.radii[5], flat.radii[5], 0.3 + 1.4 * 0.5);
  for (double r : along.radii) EXPECT_NEAR(r, 0.3, 1e-12);
  for (double r : across.radii) EXPECT_NEAR(r, 1.7, 1e-12);
  for (double r : flat.radii) EXPECT_NEAR(r, 0.3 + 1.4 * 0.5, 1e-12);
}

TEST(Thickness, StrengthIsProportionalWithinTheClamp) {
  ThicknessInput in = inputOf(segment({0, 0}, {40, 0}, 1));
  for (std::size_t i = 0; i < in.points.size(); ++i) in.strength.push_back(0.05 * double(i));  // 0 .. 2
  ThicknessParameters p = onlyConstant();
  p.strength.enabled = true;
  p.strength.reference = 1;
  p.strength.minFactor = 0.5;
  p.strength.maxFactor = 1.5;
  const StrokeBody b = bodyOf(in, p);
  double worst = 0;
  for (std::size_t i = 0; i < b.radii.size(); ++i)
    worst = std::max(worst, std::abs(b.radii[i] - std::clamp(in.strength[i], 0.5, 1.5)));
  std::printf("strength / 1 clamped to [0.5, 1.5]: max error %.2e over %zu points\n", worst, b.radii.size());
  EXPECT_LT(worst, 1e-12);
  // Reference 0: the median strength of all inputs (here 1.0) is factor 1.
  p.strength.reference = 0;
  const StrokeBody median = bodyOf(in, p);
  EXPECT_NEAR(median.radii[20], 1.0, 1e-12);
  EXPECT_NEAR(median.radii[16], 0.8, 1e-12);
}

TEST(Thickness, CurvatureOfACircleOfRadiusR) {
  ThicknessParameters p = onlyConstant();
  p.curvature.enabled = true;
  p.curvature.bendFactor = 0.5;
  p.curvature.radius = 8;
  for (double R : {16.0, 40.0, 200.0}) {
    const double want = 1 + (0.5 - 1) * std::min(8 / R, 1.0);  // f at κ = 1/R
    const StrokeBody loop = bodyOf(inputOf(circle({0, 0}, R, int(2 * M_PI * R)), true), p);
    const StrokeBody arc = bodyOf(inputOf(circle({0, 0}, R, int(R), 1.0, false)), p);
    std::printf("circle R = %g: loop radii %.12f..%.12f, arc %.12f..%.12f (want %.12f)\n", R, minOf(loop.radii),
                maxOf(loop.radii), minOf(arc.radii), maxOf(arc.radii), want);
    for (double r : loop.radii) EXPECT_NEAR(r, want, 1e-9);
    for (double r : arc.radii) EXPECT_NEAR(r, want, 1e-9);
  }
  const StrokeBody tight = bodyOf(inputOf(circle({0, 0}, 4, 25), true), p);  // R < ρ: bendFactor
  for (double r : tight.radii) EXPECT_NEAR(r, 0.5, 1e-9);
  const StrokeBody straight = bodyOf(inputOf(segment({0, 0}, {30, 10}, 1)), p);
  for (double r : straight.radii) EXPECT_NEAR(r, 1.0, 1e-9);
}

TEST(Thickness, IsophoteDistanceThinsLinesInBrightAreas) {
  ThicknessInput in = inputOf(segment({0, 0}, {10, 0}, 1));  // 11 points
  const std::size_t n = in.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    in.isophoteDistance.push_back(double(i));  // 0 .. 10 px
    in.brightness.push_back(i % 2 ? 0.8 : 0.2);
  }
  ThicknessParameters p = onlyConstant();
  p.isophote.enabled = true;
  p.isophote.threshold = 0.5;
  p.isophote.referenceDistance = 4;
  p.isophote.minFactor = 0.25;
  p.isophote.maxFactor = 2;
  const StrokeBody b = bodyOf(in, p);
  for (std::size_t i = 0; i < n; ++i) {
    const double want = i % 2 ? 0.25 : std::clamp(double(i) / 4, 0.25, 2.0);
    EXPECT_NEAR(b.radii[i], want, 1e-12) << i;
  }
  std::printf("isophote: dark d=4 -> %g, bright d=5 -> %g, dark d=6 -> %g, dark d=10 -> %g\n", b.radii[4],
              b.radii[5], b.radii[6], b.radii[10]);
  EXPECT_LT(b.radii[5], b.radii[4]);  // brighter and farther, yet thinner
  // Without brightness every point is read as dark: the distance alone.
  in.brightness.clear();
  const StrokeBody noLight = bodyOf(in, p);
  EXPECT_NEAR(noLight.radii[5], 1.25, 1e-12);
}

TEST(Thickness, AlongStrokeFollowsThePiecewiseLinearCurve) {
  ThicknessParameters p = onlyConstant();
  p.alongStroke.enabled = true;
  p.alongStroke.curve = {{0.2, 1}, {0.5, 2}, {1, 0}};
  const StrokeBody b = bodyOf(inputOf(segment({0, 0}, {100, 0}, 1)), p);
  std::printf("along stroke: t=0 %g (1), 0.35 %g (1.5), 0.5 %g (2), 0.75 %g (1), 1 %g (0)\n", b.radii[0],
              b.radii[35], b.radii[50], b.radii[75], b.radii[100]);
  EXPECT_NEAR(b.radii[0], 1, 1e-12);
  EXPECT_NEAR(b.radii[35], 1.5, 1e-12);
  EXPECT_NEAR(b.radii[50], 2, 1e-12);
  EXPECT_NEAR(b.radii[75], 1, 1e-12);
  EXPECT_NEAR(b.radii[100], 0, 1e-12);
}

TEST(Thickness, RandomIsSeededPerStrokeAndWithinItsAmplitude) {
  const ThicknessInput in = inputOf(segment({0, 0}, {300, 0}, 1));
  ThicknessParameters p = onlyConstant();
  p.random.enabled = true;
  p.random.strokeAmplitude = 0.3;
  p.random.alongAmplitude = 0;
  ThicknessContext c;
  std::vector<double> perStroke;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    c.seed = seed;
    const StrokeBody b = bodyOf(in, p, noModifiers(), c);
    for (double r : b.radii) EXPECT_EQ(r, b.radii[0]);  // one factor per stroke
    perStroke.push_back(b.radii[0]);
  }
  std::printf("per-stroke factor over 40 seeds: %.4f..%.4f (within [0.7, 1.3])\n", minOf(perStroke), maxOf(perStroke));
  EXPECT_GE(minOf(perStroke), 0.7);
  EXPECT_LE(maxOf(perStroke), 1.3);
  EXPECT_GT(maxOf(perStroke) - minOf(perStroke), 0.2);  // seeds differ
  p.random.strokeAmplitude = 0;
  p.random.alongAmplitude = 0.2;
  c.seed = 5;
  const StrokeBody a = bodyOf(in, p, noModifiers(), c), again = bodyOf(in, p, noModifiers(), c);
  c.seed = 6;
  const StrokeBody other = bodyOf(in, p, noModifiers(), c);
  ThicknessInput renamed = in;
  renamed.id = 8;
  c.seed = 5;
  const StrokeBody otherId = bodyOf(renamed, p, noModifiers(), c);
  std::printf("along-stroke factor: %.4f..%.4f (within [0.8, 1.2])\n", minOf(a.radii), maxOf(a.radii));
  EXPECT_EQ(a.radii, again.radii);
  EXPECT_NE(a.radii, other.radii);
  EXPECT_NE(a.radii, otherId.radii);
  EXPECT_GE(minOf(a.radii), 0.8);
  EXPECT_LE(maxOf(a.radii), 1.2);
  EXPECT_GT(maxOf(a.radii) - minOf(a.radii), 0.05);  // it varies along the stroke
  for (std::size_t i = 1; i < a.radii.size(); ++i) EXPECT_LT(std::abs(a.radii[i] - a.radii[i - 1]), 0.05);
}

TEST(Thickness, NoiseIsSeededSmoothAndWithinItsAmplitude) {
  const ThicknessInput in = inputOf(segment({0, 0}, {400, 0}, 1));
  ThicknessParameters p = onlyConstant();  // W = 2
  p.noise.enabled = true;
  p.noise.amplitude = 0.6;  // ±0.6 px of width: factor in [0.7, 1.3]
  p.noise.period = 20;
  ThicknessContext c;
  c.seed = 11;
  const StrokeBody a = bodyOf(in, p, noModifiers(), c), again = bodyOf(in, p, noModifiers(), c);
  c.seed = 12;
  const StrokeBody other = bodyOf(in, p, noModifiers(), c);
  double step = 0;
  for (std::size_t i = 1; i < a.radii.size(); ++i) step = std::max(step, std::abs(a.radii[i] - a.radii[i - 1]));
  std::printf("noise: radii %.4f..%.4f (within [0.7, 1.3]), largest step per px %.4f\n", minOf(a.radii),
              maxOf(a.radii), step);
  EXPECT_EQ(a.radii, again.radii);
  EXPECT_NE(a.radii, other.radii);
  EXPECT_GE(minOf(a.radii), 0.7);
  EXPECT_LE(maxOf(a.radii), 1.3);
  EXPECT_GT(maxOf(a.radii) - minOf(a.radii), 0.1);
  // |f'| <= a · |n'| / period, |n'| <= 2 (1 + max fade slope 1.875).
  EXPECT_LT(step, 0.3 * 2 * (1 + 1.875) / 20);
}

TEST(Thickness, SchemesCombineAsTheProduct) {
  ThicknessInput in = inputOf(circle({0, 0}, 30, 60, M_PI, false));
  for (std::size_t i = 0; i < in.points.size(); ++i) in.depth.push_back(double(i) / (in.points.size() - 1));
  ThicknessParameters base = onlyConstant();
  base.constant.width = 3;
  auto with = [&](ThicknessScheme s) {
    ThicknessParameters q = base;
    setEnabled(q, s, true);
    return q;
  };
  const std::vector<ThicknessScheme> schemes{ThicknessScheme::Depth, ThicknessScheme::Calligraphy,
                                             ThicknessScheme::AlongStroke, ThicknessScheme::Curvature,
                                             ThicknessScheme::Taper, ThicknessScheme::Noise};
  ThicknessParameters all = base;
  for (ThicknessScheme s : schemes) setEnabled(all, s, true);
  const StrokeBody combined = bodyOf(in, all);
  std::vector<double> product(in.points.size(), 1.5);
  for (ThicknessScheme s : schemes) {
    const StrokeBody single = bodyOf(in, with(s));
    for (std::size_t i = 0; i < product.size(); ++i) product[i] *= single.radii[i] / 1.5;
  }
  double worst = 0;
  for (std::size_t i = 0; i < product.size(); ++i) worst = std::max(worst, std::abs(combined.radii[i] - product[i]));
  std::printf("six schemes together vs the product of each alone: max difference %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(Thickness, RadiiAreFiniteAndFlooredWhateverTheAttributes) {
  ThicknessInput in = inputOf(segment({0, 0}, {60, 20}, 1));
  const std::size_t n = in.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double bad = i % 3 == 0 ? NAN : (i % 3 == 1 ? INFINITY : -1.0);
    in.depth.push_back(i % 2 ? bad : 1.0);
    in.strength.push_back(bad);
    in.isophoteDistance.push_back(bad);
    in.brightness.push_back(bad);
  }
  ThicknessParameters p;
  for (ThicknessScheme s : allThicknessSchemes()) setEnabled(p, s, true);
  p.alongStroke.curve = {{0, 0}, {1, 0}};  // zero factor everywhere: the floor
  const StrokeBody b = bodyOf(in, p);
  for (double r : b.radii) EXPECT_DOUBLE_EQ(r, 0.05);
  p.alongStroke.curve = {{0, 1}, {1, 1}};
  const StrokeBody c = bodyOf(in, p);
  for (double r : c.radii) {
    EXPECT_TRUE(std::isfinite(r));
    EXPECT_GE(r, 0.05);
  }
  std::printf("bad attributes, every scheme on: radii %.4f..%.4f\n", minOf(c.radii), maxOf(c.radii));
}

TEST(Thickness, ResultsDoNotDependOnTheThreadCount) {
  std::vector<ThicknessInput> inputs;
  for (int k = 0; k < 300; ++k)
    inputs.push_back(inputOf(circle({10.0 * k, 0}, 5 + k % 17, 40, 2.5, false), false, std::uint64_t(k)));
  ThicknessParameters p;
  p.random.enabled = p.noise.enabled = true;
  StrokeModifiers m;
  m.displace.enabled = true;
  m.dash.enabled = true;
  const std::vector<StrokeBody> many = strokeBodies(inputs, p, m, {});
  std::vector<StrokeBody> one;
  {
    tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = strokeBodies(inputs, p, m, {});
  }
  ASSERT_EQ(many.size(), one.size());
  for (std::size_t i = 0; i < many.size(); ++i) {
    EXPECT_EQ(many[i].radii, one[i].radii);
    ASSERT_EQ(many[i].points.size(), one[i].points.size());
    for (std::size_t k = 0; k < many[i].points.size(); ++k) EXPECT_EQ(many[i].points[k], one[i].points[k]);
  }
  std::printf("%zu inputs -> %zu bodies, equal on 1 thread and on all\n", inputs.size(), many.size());
}

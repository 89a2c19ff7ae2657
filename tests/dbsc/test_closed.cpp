// Closed (periodic) disk B-spline curves (SPEC §5.1, §5.4): validation,
// periodic evaluation and continuity across the seam, the envelope on a
// loop, closed interpolation and approximation, periodic knot insertion,
// local support modulo the period, and sub-curves of open and closed curves.
// Each test prints the numbers it checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "curves.h"
#include "photic/dbsc/bspline.h"
#include "photic/dbsc/envelope.h"

using namespace photic;
using namespace photic::test;

namespace {

double difference(const DiskPoint& a, const DiskPoint& b) {
  return std::max(norm(a.centre - b.centre), std::abs(a.radius - b.radius));
}


// An uneven loop of data disks (an ellipse with a wobble), radii varying.
void loopData(int count, std::vector<Vec2>& points, std::vector<double>& radii) {
  for (int k = 0; k < count; ++k) {
    const double a = 2 * kPi * (k + 0.3 * std::sin(0.7 * k)) / count;
    points.push_back({8 * std::cos(a) + 0.5 * std::cos(3 * a), 5 * std::sin(a)});
    radii.push_back(0.6 + 0.2 * std::sin(2 * a));
  }
}

// The closed data's parameters as bspline.h defines them: chord steps (or
// their square roots) round the loop, the closing one included, period 1.
std::vector<double> loopParameters(const std::vector<Vec2>& points, Parameterization kind) {
  std::vector<double> steps;
  double total = 0;
  for (std::size_t k = 1; k <= points.size(); ++k) {
    const double d = norm(points[k % points.size()] - points[k - 1]);
    steps.push_back(kind == Parameterization::Centripetal ? std::sqrt(d) : d);
    total += steps.back();
  }
  std::vector<double> u{0};
  for (std::size_t k = 1; k < points.size(); ++k) u.push_back(u.back() + steps[k - 1] / total);
  return u;
}

double dataError(const DiskBSpline& c, const std::vector<Vec2>& points, const std::vector<double>& radii,
                 Parameterization kind) {
  const std::vector<double> u = loopParameters(points, kind);
  double worst = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const DiskPoint q = evaluate(c, u[k]);
    worst = std::max({worst, norm(q.centre - points[k]), std::abs(q.radius - radii[k])});
  }
  return worst;
}

}  // namespace

TEST(DbscClosed, ValidateNamesTheProblem) {
  EXPECT_NO_THROW(validate(closedCurve()));
  // Each case: the message, and the change to the good closed curve.
  struct Case {
    std::string expected;
    void (*change)(DiskBSpline&);
  };
  const std::vector<Case> cases = {
      {"disk B-spline: needs at least degree+1 = 4 control disks, got 3",
       [](DiskBSpline& c) { c.disks.resize(3), c.knots = {0, 1, 2, 3}; }},
      {"disk B-spline: a closed curve needs control disks + 1 = 9 knots, got 8", [](DiskBSpline& c) { c.knots.pop_back(); }},
      {"disk B-spline: closed curve: knot 7 must be below the period's end 6 (repeat the first knot for a multiple seam "
       "knot)", [](DiskBSpline& c) { c.knots[7] = 6.0; }},
      {"disk B-spline: knot 1 repeated more than degree = 3 times",
       [](DiskBSpline& c) { c.knots = {0, 1, 1, 1, 1, 2, 3, 4, 5}; }},
      {"disk B-spline: knots must be non-decreasing, knot 3 = 1 < 1.5", [](DiskBSpline& c) { c.knots[3] = 1.0; }},
      {"disk B-spline: negative radius -0.1 at control disk 5", [](DiskBSpline& c) { c.disks[5].radius = -0.1; }},
  };
  for (const Case& k : cases) {
    DiskBSpline c = closedCurve();
    k.change(c);
    const std::string got = errorOf([&] { validate(c); });
    std::printf("validate closed: %s\n", got.c_str());
    EXPECT_EQ(got, k.expected);
  }
}

TEST(DbscClosed, EvaluationIsPeriodicAndSmoothAcrossTheSeam) {
  const DiskBSpline c = closedCurve();
  const double a = startParameter(c), b = endParameter(c), T = b - a;
  double periodic = 0;
  for (double t : samples(a, b, 301))
    for (int k : {-2, -1, 1, 3}) periodic = std::max(periodic, difference(evaluate(c, t), evaluate(c, t + k * T)));
  std::printf("closed curve: max |D(t + kT) - D(t)|, k = -2, -1, 1, 3: %.2e\n", periodic);
  EXPECT_LT(periodic, 1e-12);
  // One-sided derivatives at the seam, from the last span (left) and the
  // first (right); the seam is a simple knot here, so C² and a jump in c'''.
  // With the first knot repeated (multiplicity 2) the seam is C¹ only.
  for (int multiplicity : {1, 2}) {
    DiskBSpline m = c;
    if (multiplicity == 2) m.knots = {0, 0, 1.5, 2.1, 3.0, 3.4, 4.5, 5.2, 6.0};
    const std::vector<Vec2> left = sideDerivatives(m, b, 5.6, 5.8), right = sideDerivatives(m, a, 0.4, 0.3);
    const int jumping = m.degree - multiplicity + 1;
    std::printf("seam of multiplicity %d, jumps of derivatives 0..3:", multiplicity);
    for (int d = 0; d <= 3; ++d) {
      const double jump = norm(right[d] - left[d]);
      std::printf(" %.2e", jump);
      if (d < jumping) EXPECT_LT(jump, 1e-12) << "derivative " << d;
      if (d == jumping) EXPECT_GT(jump, 1e-2) << "derivative " << d;
    }
    std::printf("  (derivative %d must jump)\n", jumping);
    // The radius too: r and r' from the left (Taylor from the last span, exact
    // for cubics) against the values at u_0 (the right limit).
    const DiskPoint p0 = evaluate(m, 5.6), p1 = evaluate(m, 5.8), at = evaluate(m, a);
    const double r3 = (p1.ddradius - p0.ddradius) / 0.2, h = b - 5.6;
    const double rLeft = p0.radius + h * p0.dradius + h * h / 2 * p0.ddradius + h * h * h / 6 * r3;
    const double drLeft = p0.dradius + h * p0.ddradius + h * h / 2 * r3;
    std::printf("  radius at the seam: jumps of r, r' %.2e %.2e\n", std::abs(rLeft - at.radius),
                std::abs(drLeft - at.dradius));
    EXPECT_LT(std::abs(rLeft - at.radius), 1e-12);
    EXPECT_LT(std::abs(drLeft - at.dradius), 1e-12);
  }
}

TEST(DbscClosed, EnvelopeConditionsRoundTheLoop) {
  const DiskBSpline c = closedCurve();
  const EnvelopeConditions e = envelopeConditions(c, 2001);
  double interior = 0;
  for (double t : samples(-3, 9, 101)) interior = std::max(interior, norm(interiorPoint(c, t, 1) - envelopeAt(c, t).left));
  std::printf("closed curve, %d valid of 2001 t: max ||x - c| - r| = %.2e, max |(x - c).c' + r r'| = %.2e, max "
              "|interiorPoint(t, 1) - left| = %.2e\n", e.valid, e.distance, e.tangency, interior);
  EXPECT_EQ(e.valid, 2001);
  EXPECT_LT(e.distance, 1e-9);
  EXPECT_LT(e.tangency, 1e-9);
  EXPECT_LT(interior, 1e-12);
}

TEST(DbscClosed, InterpolationReproducesItsData) {
  std::vector<Vec2> points;
  std::vector<double> radii;
  loopData(14, points, radii);
  for (Parameterization kind : {Parameterization::ChordLength, Parameterization::Centripetal})
    for (int p : {1, 2, 3, 5}) {
      const DiskBSpline c = interpolateDisks(points, radii, p, kind, true);
      const double worst = dataError(c, points, radii, kind);
      std::printf("closed interpolation, %s, degree %d: %zu control disks, period %.3f, max error at the data = %.2e\n",
                  kind == Parameterization::ChordLength ? "chord length" : "centripetal ", p, c.disks.size(),
                  endParameter(c) - startParameter(c), worst);
      EXPECT_TRUE(c.closed);
      EXPECT_EQ(c.disks.size(), points.size());
      EXPECT_NEAR(endParameter(c) - startParameter(c), 1.0, 1e-15);
      EXPECT_LT(worst, 1e-10);
    }
  // A repeated first point at the end is the same loop.
  std::vector<Vec2> repeated = points;
  std::vector<double> repeatedRadii = radii;
  repeated.push_back(points.front());
  repeatedRadii.push_back(radii.front());
  const DiskBSpline a = interpolateDisks(points, radii, 3, Parameterization::ChordLength, true),
                    b = interpolateDisks(repeated, repeatedRadii, 3, Parameterization::ChordLength, true);
  ASSERT_EQ(a.disks.size(), b.disks.size());
  for (std::size_t i = 0; i < a.disks.size(); ++i) EXPECT_EQ(a.disks[i].centre, b.disks[i].centre);
}

TEST(DbscClosed, ApproximationErrorFallsWithMoreControlDisks) {
  std::vector<Vec2> points;
  std::vector<double> radii;
  loopData(300, points, radii);
  double previous = 1e9;
  std::printf("closed approximation of 300 disks, degree 3, max error at the data:");
  for (int n : {6, 10, 16, 30, 60}) {
    const DiskBSpline c = approximateDisks(points, radii, 3, n, Parameterization::ChordLength, true);
    const double worst = dataError(c, points, radii, Parameterization::ChordLength);
    std::printf("  %d: %.2e", n, worst);
    EXPECT_TRUE(c.closed);
    EXPECT_EQ(int(c.disks.size()), n);
    EXPECT_LT(worst, previous) << n;
    previous = worst;
  }
  std::printf("\n");
  EXPECT_LT(previous, 1e-3);
}

TEST(DbscClosed, KnotInsertionLeavesTheCurveUnchanged) {
  const DiskBSpline c = closedCurve();
  struct Case {
    const char* name;
    double t;
    int times;
  };
  for (const Case& k : {Case{"interior 2.5", 2.5, 1}, Case{"interior 2.5 x3", 2.5, 3}, Case{"first span 0.2 x2", 0.2, 2},
                        Case{"at the seam 0", 0.0, 2}, Case{"at knot 3.4 x2", 3.4, 2}, Case{"wrapped 6.3", 6.3, 1},
                        Case{"last span 5.9 x3", 5.9, 3}}) {
    const DiskBSpline d = insertKnot(c, k.t, k.times);
    ASSERT_NO_THROW(validate(d)) << k.name;
    double worst = 0;
    for (double t : samples(-1, 7, 1601)) worst = std::max(worst, difference(evaluate(c, t), evaluate(d, t)));
    std::printf("closed insert %-18s %zu -> %zu control disks: max change = %.2e\n", k.name, c.disks.size(),
                d.disks.size(), worst);
    EXPECT_TRUE(d.closed);
    EXPECT_EQ(d.disks.size(), c.disks.size() + std::size_t(k.times));
    EXPECT_LT(worst, 1e-12) << k.name;
  }
  EXPECT_THROW(insertKnot(c, 2.5, 4), ParameterError);
  EXPECT_THROW(insertKnot(insertKnot(c, 3.4, 2), 3.4, 1), ParameterError);
  const std::string elevation = errorOf([&] { elevateDegree(c); });
  std::printf("elevate closed: %s\n", elevation.c_str());
  EXPECT_EQ(elevation,
            "disk B-spline: degree elevation of a closed curve is not supported (elevate subCurve(curve, a, b))");
}

TEST(DbscClosed, MovingOneDiskChangesOnlyItsSupportModuloThePeriod) {
  const DiskBSpline base = closedCurve();
  const int p = base.degree, n = int(base.disks.size());
  const double a = startParameter(base), T = endParameter(base) - a;
  double outside = 0, insideMin = 1e9;
  for (int i = 0; i < n; ++i) {
    DiskBSpline moved = base;
    moved.disks[std::size_t(i)].centre = moved.disks[std::size_t(i)].centre + Vec2{0.8, -0.5};
    // Support [u_i, u_{i+p+1}) of the periodic knots, wrapped.
    auto knot = [&](int j) { return base.knots[std::size_t(j % n)] + (j / n) * T; };
    const double lo = knot(i), hi = knot(i + p + 1);
    double inside = 0;
    for (double t : samples(a, a + T, 1201)) {
      const double w = t - a < lo - a ? t + T : t;  // t's copy at or after lo
      const bool inSupport = w >= lo && w < hi;
      const double d = difference(evaluate(base, t), evaluate(moved, t));
      if (inSupport) inside = std::max(inside, d);
      else outside = std::max(outside, d);
    }
    insideMin = std::min(insideMin, inside);
  }
  std::printf("closed local support: max change outside [u_i, u_{i+p+1}) mod T = %.2e, smallest max change inside = "
              "%.3f\n", outside, insideMin);
  EXPECT_EQ(outside, 0.0);
  EXPECT_GT(insideMin, 0.1);
}

TEST(DbscSubCurve, EqualsTheCurveOnItsInterval) {
  struct Case {
    const char* name;
    DiskBSpline curve;
    double t0, t1, from, to;  // requested and expected range
  };
  const DiskBSpline open = sampleCurve(), closed = closedCurve();
  for (const Case& k : {Case{"open interior", open, 0.9, 2.3, 0.9, 2.3}, Case{"open at knots", open, 0.7, 2.9, 0.7, 2.9},
                        Case{"open to the end", open, 1.1, 4.0, 1.1, 4.0}, Case{"open clamped", open, -1, 9, 0, 4},
                        Case{"open in one span", open, 1.6, 1.7, 1.6, 1.7},
                        Case{"closed interior", closed, 1.0, 3.2, 1.0, 3.2},
                        Case{"closed wrapping t1 < t0", closed, 5.0, 1.0, 5.0, 7.0},
                        Case{"closed past the end", closed, 5.5, 6.5, 5.5, 6.5},
                        Case{"closed whole loop", closed, 2.1, 2.1, 2.1, 8.1},
                        Case{"closed shifted period", closed, 13.0, 14.0, 1.0, 2.0}}) {
    const DiskBSpline s = subCurve(k.curve, k.t0, k.t1);
    ASSERT_NO_THROW(validate(s)) << k.name;
    double worst = 0;
    for (double t : samples(k.from, k.to, 801)) worst = std::max(worst, difference(evaluate(s, t), evaluate(k.curve, t)));
    std::printf("sub-curve %-24s [%g, %g]: %zu control disks, range [%g, %g], max difference = %.2e\n", k.name, k.t0,
                k.t1, s.disks.size(), startParameter(s), endParameter(s), worst);
    EXPECT_FALSE(s.closed);
    EXPECT_NEAR(startParameter(s), k.from, 1e-12) << k.name;
    EXPECT_NEAR(endParameter(s), k.to, 1e-12) << k.name;
    EXPECT_LT(worst, 1e-12) << k.name;
  }
  for (const std::string& e : {errorOf([&] { subCurve(open, 2, 2); }), errorOf([&] { subCurve(open, 5, 6); }),
                               errorOf([&] { subCurve(open, std::nan(""), 1); }),
                               errorOf([&] { subCurve(closed, 1, 8); })}) {
    std::printf("error: %s\n", e.c_str());
    EXPECT_FALSE(e.empty());
    EXPECT_EQ(e.find('\n'), std::string::npos);
  }
}

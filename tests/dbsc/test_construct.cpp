// Construction of disk B-spline curves (SPEC §5.4): interpolation through
// data disks, least-squares approximation, and every ParameterError the
// library reports. Each test prints the numbers it checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "curves.h"
#include "photic/dbsc/bspline.h"
#include "photic/dbsc/envelope.h"

using namespace photic;
using photic::test::errorOf;

namespace {

// The data parameters as interpolateDisks computes them (NURBS Book 9.5/9.6).
std::vector<double> parameters(const std::vector<Vec2>& q, Parameterization kind) {
  std::vector<double> u{0};
  double total = 0;
  for (std::size_t k = 1; k < q.size(); ++k) {
    const double d = norm(q[k] - q[k - 1]);
    u.push_back(u.back() + (kind == Parameterization::Centripetal ? std::sqrt(d) : d));
  }
  total = u.back();
  for (double& v : u) v /= total;
  return u;
}

struct Data {
  std::vector<Vec2> points;
  std::vector<double> radii;
};

// A spiral arc with unevenly spaced points and a slowly varying radius.
Data spiral(int count) {
  Data d;
  for (int k = 0; k < count; ++k) {
    const double s = double(k) / (count - 1), a = 4.0 * s + 0.6 * s * s;
    d.points.push_back({(3 + 2 * s) * std::cos(a), (3 + 2 * s) * std::sin(a)});
    d.radii.push_back(0.4 + 0.2 * std::sin(3 * a));
  }
  return d;
}

double dataError(const DiskBSpline& c, const Data& d, Parameterization kind) {
  const std::vector<double> u = parameters(d.points, kind);
  double worst = 0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    const DiskPoint p = evaluate(c, u[k]);
    worst = std::max({worst, norm(p.centre - d.points[k]), std::abs(p.radius - d.radii[k])});
  }
  return worst;
}


}  // namespace

TEST(DbscConstruct, InterpolationReproducesTheData) {
  // Radii growing smoothly (an oscillating radius can need a negative control
  // radius to interpolate at high degree, which interpolateDisks refuses).
  Data d = spiral(12);
  for (std::size_t k = 0; k < d.radii.size(); ++k) d.radii[k] = 0.3 + 0.05 * double(k * k) / 11;
  for (Parameterization kind : {Parameterization::ChordLength, Parameterization::Centripetal})
    for (int p : {1, 2, 3, 5}) {
      const DiskBSpline c = interpolateDisks(d.points, d.radii, p, kind);
      const double error = dataError(c, d, kind);
      std::printf("interpolation, %s, degree %d: %zu control disks, max error at the data = %.2e\n",
                  kind == Parameterization::ChordLength ? "chord length" : "centripetal ", p, c.disks.size(), error);
      EXPECT_EQ(c.disks.size(), d.points.size());
      EXPECT_LT(error, 1e-10);
    }
}

TEST(DbscConstruct, ApproximationErrorFallsWithMoreControlDisks) {
  const Data d = spiral(200);
  for (Parameterization kind : {Parameterization::ChordLength, Parameterization::Centripetal}) {
    double previous = 1e9;
    std::printf("approximation of 200 disks, %s, degree 3, max error at the data:",
                kind == Parameterization::ChordLength ? "chord length" : "centripetal");
    for (int n : {5, 8, 12, 20, 40}) {
      const DiskBSpline c = approximateDisks(d.points, d.radii, 3, n, kind);
      const double error = dataError(c, d, kind);
      std::printf("  %d: %.2e", n, error);
      EXPECT_LT(error, previous) << n;
      // The end disks are interpolated.
      EXPECT_LT(norm(evaluate(c, 0).centre - d.points.front()), 1e-12);
      EXPECT_LT(norm(evaluate(c, 1).centre - d.points.back()), 1e-12);
      EXPECT_NEAR(evaluate(c, 1).radius, d.radii.back(), 1e-12);
      previous = error;
    }
    std::printf("\n");
    EXPECT_LT(previous, 1e-4);
  }
}

TEST(DbscConstruct, BadInputGivesOneClearLine) {
  struct Case {
    std::string expected;
    DiskBSpline curve;
  };
  const DiskBSpline good = test::sampleCurve();
  std::vector<Case> cases;
  DiskBSpline c = good;
  c.degree = 0;
  cases.push_back({"disk B-spline: degree must be at least 1, got 0", c});
  c = good;
  c.disks.resize(2);
  c.knots = {0, 0, 0, 0, 1, 1};
  cases.push_back({"disk B-spline: needs at least degree+1 = 4 control disks, got 2", c});
  c = good;
  c.disks[3].radius = -1;
  cases.push_back({"disk B-spline: negative radius -1 at control disk 3", c});
  c = good;
  c.knots.pop_back();
  cases.push_back({"disk B-spline: needs control disks + degree + 1 = 11 knots, got 10", c});
  c = good;
  c.knots[5] = 0.5;
  cases.push_back({"disk B-spline: knots must be non-decreasing, knot 5 = 0.5 < 0.7", c});
  c = good;
  c.knots[0] = -1;
  cases.push_back({"disk B-spline: knots must be clamped: the first and last degree+1 = 4 knots equal", c});
  c = good;
  c.knots = {0, 0, 0, 0, 2, 2, 2, 2, 4, 4, 4};
  cases.push_back({"disk B-spline: knots must be clamped: the first and last degree+1 = 4 knots equal", c});
  c = good;
  c.knots = {0, 0, 0, 0, 1, 2, 2, 2, 2, 4, 4, 4, 4};
  c.disks.push_back({{15, 5}, 0.3});
  c.disks.push_back({{16, 5}, 0.3});
  cases.push_back({"disk B-spline: interior knot 2 repeated more than degree = 3 times", c});
  c = good;
  c.disks[2].centre.x = std::nan("");
  cases.push_back({"disk B-spline: non-finite value at control disk 2", c});
  c = good;
  c.knots[4] = std::nan("");
  cases.push_back({"disk B-spline: non-finite knot at index 4", c});
  for (const Case& k : cases) {
    const std::string got = errorOf([&] { validate(k.curve); });
    std::printf("validate: %s\n", got.c_str());
    EXPECT_EQ(got, k.expected);
    EXPECT_EQ(errorOf([&] { evaluate(k.curve, 0.5); }), k.expected);
  }

  std::vector<std::string> others = {
      errorOf([&] { insertKnot(good, 0.0); }),
      errorOf([&] { insertKnot(good, 1.5, 3); }),
      errorOf([&] { elevateDegree(good, -1); }),
      errorOf([&] { scaleRadii(good, -2); }),
  };
  const Data d = spiral(10);
  Data nan = d, negative = d, same = d;
  nan.points[4].y = std::nan("");
  negative.radii[6] = -0.5;
  same.points[3] = same.points[2];
  const auto chord = Parameterization::ChordLength;
  others.push_back(errorOf([&] { interpolateDisks(d.points, {1, 2}, 3, chord); }));
  others.push_back(errorOf([&] { interpolateDisks({{0, 0}, {1, 0}}, {1, 1}, 3, chord); }));
  others.push_back(errorOf([&] { interpolateDisks(d.points, d.radii, 0, chord); }));
  others.push_back(errorOf([&] { interpolateDisks(nan.points, nan.radii, 3, chord); }));
  others.push_back(errorOf([&] { interpolateDisks(negative.points, negative.radii, 3, chord); }));
  others.push_back(errorOf([&] { interpolateDisks(same.points, same.radii, 3, chord); }));
  const std::vector<Vec2> row{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}};
  others.push_back(errorOf([&] { interpolateDisks(row, {0, 0, 3, 0, 0}, 3, chord); }));
  others.push_back(errorOf([&] { approximateDisks(d.points, d.radii, 3, 3, chord); }));
  others.push_back(errorOf([&] { approximateDisks(d.points, d.radii, 3, 11, chord); }));
  others.push_back(errorOf([&] { approximateDisks(nan.points, nan.radii, 3, 5, chord); }));
  for (const std::string& e : others) {
    std::printf("error: %s\n", e.c_str());
    EXPECT_FALSE(e.empty());
    EXPECT_EQ(e.find('\n'), std::string::npos);
  }
}

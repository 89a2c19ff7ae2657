// fitDiskBSpline (SPEC §5.4): every data disk within the tolerance at its
// parameter, fewer control disks for looser tolerances, an exactly
// representable stroke recovered with the fewest disks, small and
// degenerate data, a closed circle of 500 points, a long stroke, and the
// errors it reports. Each test prints the numbers it checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "curves.h"
#include "measure.h"
#include "photic/dbsc/fit.h"
#include "photic/dbsc/outline.h"

using namespace photic;
using namespace photic::test;

namespace {

// Chord-length parameters as fit.h defines them (open: [0, 1]; closed:
// round the loop, period 1).
std::vector<double> chordParameters(const std::vector<Vec2>& q, bool closed) {
  std::vector<double> steps;
  double total = 0;
  const std::size_t last = closed ? q.size() : q.size() - 1;
  for (std::size_t k = 1; k <= last; ++k) {
    steps.push_back(norm(q[k % q.size()] - q[k - 1]));
    total += steps.back();
  }
  std::vector<double> u{0};
  for (std::size_t k = 1; k < q.size(); ++k) u.push_back(u.back() + steps[k - 1] / total);
  return u;
}

// Largest centre and radius errors at the data parameters.
struct Errors {
  double centre = 0, radius = 0;
};
Errors dataErrors(const DiskBSpline& c, const std::vector<Vec2>& points, const std::vector<double>& radii) {
  const std::vector<double> u = chordParameters(points, c.closed);
  Errors e;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const DiskPoint p = evaluate(c, u[k]);
    e.centre = std::max(e.centre, norm(p.centre - points[k]));
    e.radius = std::max(e.radius, std::abs(p.radius - radii[k]));
  }
  return e;
}

// A pen stroke: a wandering path of unit steps with ±0.3 px noise and a
// pressure-like radius (strokes_fit's drawing, bench/random_strokes.h).
void penStroke(int n, unsigned seed, std::vector<Vec2>& points, std::vector<double>& radii) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Vec2 p{0, 0};
  for (int i = 0; i < n; ++i) {
    const double heading = 0.5 * std::sin(0.05 * i) + 0.3 * std::sin(0.13 * i);
    p = p + Vec2{std::cos(heading), std::sin(heading)};
    points.push_back(p + Vec2{0.6 * u(rng) - 0.3, 0.6 * u(rng) - 0.3});
    radii.push_back(0.3 + 1.2 * std::sin(kPi * i / (n - 1)) + 0.05 * u(rng));
  }
}


}  // namespace

TEST(DbscFit, EveryDataDiskWithinToleranceFewerDisksWhenLooser) {
  std::vector<Vec2> points;
  std::vector<double> radii;
  penStroke(400, 11, points, radii);
  // The stroke's ±0.3 px noise needs every datum below a tolerance of about
  // 0.3 (a curve through each, no wiggle between: see below), so the counts
  // fall from 0.05 to 0.5 and on.
  std::size_t previous = 0;
  for (double tol : {0.05, 0.5, 1.0, 4.0}) {
    const DiskBSpline c = fitDiskBSpline(points, radii, false, tol);
    const Errors e = dataErrors(c, points, radii);
    std::printf("pen stroke of 400 points, tolerance %.2f: degree %d, %zu control disks, max centre error %.3f, max "
                "radius error %.3f\n", tol, c.degree, c.disks.size(), e.centre, e.radius);
    EXPECT_EQ(c.degree, 3);
    EXPECT_LE(e.centre, tol);
    EXPECT_LE(e.radius, tol);
    if (previous) EXPECT_LT(c.disks.size(), previous);
    previous = c.disks.size();
  }
}

TEST(DbscFit, RecoversAnExactlyRepresentableStroke) {
  // A straight stroke, uniform samples, linear radius: one cubic Bézier
  // (the fewest disks, degree + 1 = 4) reproduces it.
  std::vector<Vec2> points;
  std::vector<double> radii;
  for (int k = 0; k <= 200; ++k) {
    points.push_back({3 + 0.5 * k, -2 + 0.25 * k});
    radii.push_back(1.0 + 0.01 * k);
  }
  const DiskBSpline line = fitDiskBSpline(points, radii, false, 1e-9);
  const Errors e = dataErrors(line, points, radii);
  std::printf("straight stroke of 201 points, tolerance 1e-9: %zu control disks, errors %.2e, %.2e\n",
              line.disks.size(), e.centre, e.radius);
  EXPECT_EQ(line.disks.size(), 4u);
  EXPECT_LT(std::max(e.centre, e.radius), 1e-9);
  // A smooth cubic DBSC sampled densely: far fewer disks than points.
  const DiskBSpline c = sampleCurve();
  points.clear();
  radii.clear();
  for (double t : samples(0, 4, 2000)) {
    const DiskPoint p = evaluate(c, t);
    points.push_back(p.centre);
    radii.push_back(p.radius);
  }
  const DiskBSpline fit = fitDiskBSpline(points, radii, false, 1e-3);
  const Errors f = dataErrors(fit, points, radii);
  std::printf("sample curve at 2000 points, tolerance 1e-3: %zu control disks, errors %.2e, %.2e\n", fit.disks.size(),
              f.centre, f.radius);
  EXPECT_LT(fit.disks.size(), 60u);
  EXPECT_LE(std::max(f.centre, f.radius), 1e-3);
}

TEST(DbscFit, SmallAndDegenerateData) {
  // One point: two equal disks of degree 1, outlined as the disk.
  const DiskBSpline one = fitDiskBSpline({{5, 5}}, {2}, false, 0.1);
  const double area = pathArea(outlineContours(one, 1e-4)[0]);
  std::printf("1 point: degree %d, %zu disks, outline area %.5f (pi r^2 = %.5f)\n", one.degree, one.disks.size(), area,
              4 * kPi);
  EXPECT_EQ(one.degree, 1);
  EXPECT_EQ(one.disks.size(), 2u);
  EXPECT_NEAR(area, 4 * kPi, 1e-3);
  // Repeats of one point (and a closed request) are one point too.
  EXPECT_EQ(fitDiskBSpline({{5, 5}, {5, 5}, {5, 5}}, {1, 2, 1.5}, true, 0.1).disks[0].radius, 2.0);
  // Two and three points: the degree drops to m - 1, the data are met.
  const std::vector<Vec2> three{{0, 0}, {4, 1}, {7, 5}};
  const std::vector<double> threeRadii{1, 1.5, 0.5};
  for (std::size_t m : {2u, 3u}) {
    const std::vector<Vec2> q(three.begin(), three.begin() + std::ptrdiff_t(m));
    const std::vector<double> r(threeRadii.begin(), threeRadii.begin() + std::ptrdiff_t(m));
    const DiskBSpline c = fitDiskBSpline(q, r, false, 1e-6);
    const Errors e = dataErrors(c, q, r);
    std::printf("%zu points: degree %d, %zu disks, errors %.1e %.1e\n", m, c.degree, c.disks.size(), e.centre, e.radius);
    EXPECT_EQ(c.degree, int(m) - 1);
    EXPECT_LE(std::max(e.centre, e.radius), 1e-6);
  }
  // Consecutive duplicates (a pen resting) are merged; the rest is met.
  std::vector<Vec2> points;
  std::vector<double> radii;
  penStroke(120, 5, points, radii);
  std::vector<Vec2> doubled;
  std::vector<double> doubledRadii;
  for (std::size_t k = 0; k < points.size(); ++k)
    for (int copy = 0; copy < (k % 7 == 0 ? 3 : 1); ++copy) doubled.push_back(points[k]), doubledRadii.push_back(radii[k]);
  const DiskBSpline c = fitDiskBSpline(doubled, doubledRadii, false, 0.25);
  const Errors e = dataErrors(c, points, radii);
  std::printf("pen stroke of %zu points with %zu duplicates: %zu disks, errors %.3f %.3f\n", points.size(),
              doubled.size() - points.size(), c.disks.size(), e.centre, e.radius);
  EXPECT_LE(std::max(e.centre, e.radius), 0.25);
  // Two distinct points, closed: fitted open.
  EXPECT_FALSE(fitDiskBSpline({{0, 0}, {3, 0}}, {1, 1}, true, 0.1).closed);
}

TEST(DbscFit, ClosedCircleOf500Points) {
  std::vector<Vec2> points;
  std::vector<double> radii;
  circleData(50, 1.5, 500, points, radii, 0.3);
  for (double tol : {0.25, 0.01}) {
    const DiskBSpline c = fitDiskBSpline(points, radii, true, tol);
    const Errors e = dataErrors(c, points, radii);
    const std::vector<BezierContour> contours = outlineContours(c, 0.01);
    const double area = pathArea(contours[0]) + (contours.size() > 1 ? pathArea(contours[1]) : 0);
    std::printf("closed circle of 500 points, tolerance %.2f: %zu control disks, errors %.2e %.2e, %zu contours, ring "
                "area %.3f (4 pi R r = %.3f)\n", tol, c.disks.size(), e.centre, e.radius, contours.size(), area,
                4 * kPi * 50 * 1.5);
    EXPECT_TRUE(c.closed);
    EXPECT_LE(std::max(e.centre, e.radius), tol);
    EXPECT_LT(c.disks.size(), 40u);
    ASSERT_EQ(contours.size(), 2u);
    EXPECT_NEAR(area, 4 * kPi * 50 * 1.5, 4 * kPi * 50 * (tol + 0.01));
  }
}

TEST(DbscFit, LongStrokeOfThousandsOfPoints) {
  std::vector<Vec2> points;
  std::vector<double> radii;
  penStroke(5000, 3, points, radii);
  for (double tol : {1.0, 0.5}) {
    const DiskBSpline c = fitDiskBSpline(points, radii, false, tol);
    const Errors e = dataErrors(c, points, radii);
    std::printf("pen stroke of 5000 points, tolerance %.2f: %zu control disks, errors %.3f %.3f\n", tol, c.disks.size(),
                e.centre, e.radius);
    EXPECT_LE(std::max(e.centre, e.radius), tol);
    EXPECT_LT(c.disks.size(), points.size());
  }
}

TEST(DbscFit, BadInputGivesOneClearLine) {
  const std::vector<Vec2> q{{0, 0}, {1, 0}, {2, 1}};
  const std::vector<double> r{1, 1, 1};
  struct Case {
    std::string expected, got;
  };
  const std::vector<Case> cases = {
      {"disk B-spline fit to tolerance: non-finite value at data point 1",
       errorOf([&] { fitDiskBSpline({{0, 0}, {std::nan(""), 0}}, {1, 1}, false, 0.1); })},
      {"disk B-spline fit to tolerance: non-finite value at data point 2",
       errorOf([&] { fitDiskBSpline(q, {1, 1, INFINITY}, false, 0.1); })},
      {"disk B-spline fit to tolerance: negative radius -0.5 at data point 0",
       errorOf([&] { fitDiskBSpline(q, {-0.5, 1, 1}, false, 0.1); })},
      {"disk B-spline fit to tolerance: tolerance must be positive and finite, got 0",
       errorOf([&] { fitDiskBSpline(q, r, false, 0); })},
      {"disk B-spline fit to tolerance: tolerance must be positive and finite, got nan",
       errorOf([&] { fitDiskBSpline(q, r, false, std::nan("")); })},
      {"disk B-spline fit to tolerance: 3 points but 2 radii", errorOf([&] { fitDiskBSpline(q, {1, 1}, false, 0.1); })},
      {"disk B-spline fit to tolerance: no data points", errorOf([&] { fitDiskBSpline({}, {}, true, 0.1); })},
      {"disk B-spline fit to tolerance: degree must be at least 1, got 0",
       errorOf([&] { fitDiskBSpline(q, r, false, 0.1, 0); })},
  };
  for (const Case& c : cases) {
    std::printf("fit error: %s\n", c.got.c_str());
    EXPECT_EQ(c.got, c.expected);
  }
}

// Near-duplicate data (a stroke's tip, a subdivided corner: points 1e-3 px
// apart) made the interpolation system nearly singular, and least squares
// with nearly as many control disks as data oscillates the same way (a pen
// stroke with 300 disks for 400 data: within 0.25 px at every datum, 55 px
// off between two): the curve passed every datum check and flew far off
// between them. The fit now merges data closer than tolerance / 4 and checks
// between data, so the whole curve stays by the data polyline.
TEST(DbscFit, NearDuplicateDataDoNotThrowTheCurveOff) {
  std::vector<Vec2> q;
  std::vector<double> r;
  for (int k = 0; k < 80; ++k) {
    const double t = k * 0.025;
    q.push_back({100 + 60 * std::cos(t), 100 + 60 * std::sin(t) + (k % 2 ? 0.3 : -0.3)});
    r.push_back(1.25 + 0.3 * std::sin(5 * t));
    if (k == 0 || k == 40) q.push_back(q.back() + Vec2{1e-3, 0}), r.push_back(r.back());
  }
  const double tolerance = 0.25;
  const DiskBSpline c = fitDiskBSpline(q, r, false, tolerance);
  double worst = 0;
  const double a = startParameter(c), b = endParameter(c);
  for (int s = 0; s <= 4000; ++s) {
    const DiskPoint p = evaluate(c, a + (b - a) * s / 4000.0);
    double nearest = 1e300;
    for (std::size_t k = 0; k + 1 < q.size(); ++k) {
      const Vec2 d = q[k + 1] - q[k];
      const double l2 = dot(d, d);
      const double t = l2 > 0 ? std::clamp(dot(p.centre - q[k], d) / l2, 0.0, 1.0) : 0.0;
      nearest = std::min(nearest, norm(p.centre - (q[k] + d * t)));
    }
    worst = std::max(worst, nearest);
  }
  std::printf("%zu data, %zu control disks, farthest centre from the data polyline %.4f px\n", q.size(),
              c.disks.size(), worst);
  EXPECT_LT(worst, tolerance + 0.5);
}

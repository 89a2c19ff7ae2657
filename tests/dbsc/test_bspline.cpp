// B-spline properties of disk B-spline curves (SPEC §5.1): partition of
// unity, local support, C^{p-k} at a knot of multiplicity k, convex hull,
// affine invariance, and the exactness of knot insertion and degree
// elevation. Each test prints the numbers it checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "curves.h"
#include "photic/dbsc/bspline.h"

using namespace photic;
using photic::test::samples;
using photic::test::sideDerivatives;

namespace {

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// The change of the curve (centre and radius) between two curves at t.
double difference(const DiskBSpline& a, const DiskBSpline& b, double t) {
  const DiskPoint pa = evaluate(a, t), pb = evaluate(b, t);
  return std::max(norm(pa.centre - pb.centre), std::abs(pa.radius - pb.radius));
}

}  // namespace

TEST(DbscBasis, PartitionOfUnityAndDerivativesSumToZero) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> gap(0.1, 2.0);
  double worstSum = 0, worstDer = 0, minValue = 1;
  for (int p = 1; p <= 5; ++p) {
    std::vector<double> U(p + 1, 0.0);
    for (int i = 0; i < 6; ++i) U.push_back(U.back() + gap(rng));
    const double b = U.back() + gap(rng);
    for (int i = 0; i <= p; ++i) U.push_back(b);
    for (double t : samples(0, b, 997)) {
      const BasisDerivatives d = basisDerivatives(U, p, t, 2);
      const BasisValues v = basisFunctions(U, p, t);
      double sum = 0, sum1 = 0, sum2 = 0;
      for (int j = 0; j <= p; ++j) {
        sum += v.values[j];
        sum1 += d.derivatives[1][j];
        sum2 += d.derivatives[2][j];
        minValue = std::min(minValue, v.values[j]);
        EXPECT_NEAR(v.values[j], d.derivatives[0][j], 1e-14);
      }
      EXPECT_EQ(v.span, d.span);
      worstSum = std::max(worstSum, std::abs(sum - 1));
      worstDer = std::max({worstDer, std::abs(sum1), std::abs(sum2)});
    }
  }
  std::printf("partition of unity, p = 1..5, 997 t each: max |sum - 1| = %.2e, max |sum of derivatives| = %.2e, "
              "min value = %.2e\n", worstSum, worstDer, minValue);
  EXPECT_LT(worstSum, 1e-14);
  EXPECT_LT(worstDer, 1e-11);
  EXPECT_GE(minValue, 0.0);
}

TEST(DbscCurve, MovingOneDiskChangesOnlyItsSupport) {
  const DiskBSpline base = test::sampleCurve();
  const int p = base.degree;
  double outside = 0, insideMin = 1e9;
  for (std::size_t i = 0; i < base.disks.size(); ++i) {
    DiskBSpline moved = base;
    moved.disks[i].centre = moved.disks[i].centre + Vec2{1.0, -0.7};
    moved.disks[i].radius += 0.3;
    const double lo = base.knots[i], hi = base.knots[i + p + 1];
    double inside = 0;
    for (double t : samples(0, 4, 801)) {
      const double d = difference(base, moved, t);
      const bool inSupport = (t >= lo && t < hi) || (t == hi && hi == endParameter(base));
      if (inSupport) inside = std::max(inside, d);
      else outside = std::max(outside, d);
    }
    insideMin = std::min(insideMin, inside);
  }
  std::printf("local support: max change outside [u_i, u_{i+p+1}) = %.2e, smallest max change inside = %.3f\n",
              outside, insideMin);
  EXPECT_EQ(outside, 0.0);
  EXPECT_GT(insideMin, 0.1);
}

TEST(DbscCurve, ContinuityAtAKnotOfMultiplicityK) {
  for (int k = 1; k <= 3; ++k) {
    const DiskBSpline c = test::curveWithKnot(k);
    const std::vector<Vec2> left = sideDerivatives(c, 2.0, 1.5, 1.75);
    const std::vector<Vec2> right = sideDerivatives(c, 2.0, 2.5, 2.25);
    const int jumping = c.degree - k + 1;  // C^{p-k}: derivative p-k+1 jumps
    std::printf("knot of multiplicity %d, jumps of derivatives 0..3:", k);
    for (int d = 0; d <= 3; ++d) {
      const double jump = norm(right[d] - left[d]);
      std::printf(" %.2e", jump);
      if (d < jumping) EXPECT_LT(jump, 1e-9) << "derivative " << d << ", k = " << k;
      if (d == jumping) EXPECT_GT(jump, 1e-2) << "derivative " << d << ", k = " << k;
    }
    std::printf("  (derivative %d must jump)\n", jumping);
  }
}

TEST(DbscCurve, ConvexHullOfControlDisks) {
  const DiskBSpline c = test::sampleCurve();
  // Hull of the control centres (monotone chain, counter-clockwise).
  std::vector<Vec2> pts;
  double rmin = 1e9, rmax = 0;
  for (const Disk& d : c.disks) {
    pts.push_back(d.centre);
    rmin = std::min(rmin, d.radius);
    rmax = std::max(rmax, d.radius);
  }
  std::sort(pts.begin(), pts.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<Vec2> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (Vec2 q : pts) {
      while (hull.size() >= start + 2 && cross(hull.back() - hull[hull.size() - 2], q - hull.back()) <= 0)
        hull.pop_back();
      hull.push_back(q);
    }
    hull.pop_back();
    std::reverse(pts.begin(), pts.end());
  }
  double worstOutside = -1e9, worstRadius = 0;
  for (double t : samples(0, 4, 2001)) {
    const DiskPoint p = evaluate(c, t);
    double outside = -1e9;  // largest signed distance outside a hull edge
    for (std::size_t e = 0; e < hull.size(); ++e) {
      const Vec2 a = hull[e], b = hull[(e + 1) % hull.size()];
      outside = std::max(outside, -cross(b - a, p.centre - a) / norm(b - a));
    }
    worstOutside = std::max(worstOutside, outside);
    worstRadius = std::max({worstRadius, rmin - p.radius, p.radius - rmax});
  }
  std::printf("convex hull: %zu hull vertices, max signed distance outside = %.3e, max radius outside "
              "[min r_i, max r_i] = %.3e\n", hull.size(), worstOutside, worstRadius);
  EXPECT_LE(worstOutside, 1e-12);
  EXPECT_LE(worstRadius, 1e-12);
}

TEST(DbscCurve, AffineInvariance) {
  const DiskBSpline c = test::sampleCurve();
  auto map = [](Vec2 v) { return Vec2{1.3 * v.x + 0.4 * v.y + 3.0, -0.2 * v.x + 0.8 * v.y - 1.0}; };
  DiskBSpline mapped = c;
  for (Disk& d : mapped.disks) d.centre = map(d.centre);
  double worst = 0;
  for (double t : samples(0, 4, 1001)) {
    const DiskPoint p = evaluate(c, t), q = evaluate(mapped, t);
    worst = std::max({worst, norm(q.centre - map(p.centre)), std::abs(q.radius - p.radius)});
  }
  std::printf("affine invariance: max |c_mapped(t) - A c(t) - b| = %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(DbscCurve, KnotInsertionAndDegreeElevationKeepTheCurve) {
  struct Case {
    std::string name;
    DiskBSpline before, after;
  };
  std::vector<Case> cases;
  const DiskBSpline base = test::sampleCurve();
  cases.push_back({"insert 1.3", base, insertKnot(base, 1.3)});
  cases.push_back({"insert 1.3 x3", base, insertKnot(base, 1.3, 3)});
  cases.push_back({"insert knot 1.5 x2", base, insertKnot(base, 1.5, 2)});
  for (int k = 1; k <= 3; ++k)
    for (int by = 1; by <= 2; ++by) {
      const DiskBSpline c = test::curveWithKnot(k);
      cases.push_back({"elevate k=" + std::to_string(k) + " by " + std::to_string(by), c, elevateDegree(c, by)});
    }
  cases.push_back({"elevate sample by 3", base, elevateDegree(base, 3)});
  const DiskBSpline line{1, {0, 0, 1, 2, 2}, {{{0, 0}, 1}, {{1, 1}, 2}, {{3, 0}, 0.5}}};
  cases.push_back({"elevate degree 1 by 2", line, elevateDegree(line, 2)});
  for (const Case& c : cases) {
    ASSERT_NO_THROW(validate(c.after)) << c.name;
    double worst = 0;
    for (double t : samples(startParameter(c.before), endParameter(c.before), 1001))
      worst = std::max(worst, difference(c.before, c.after, t));
    std::printf("%-24s degree %d -> %d, %zu -> %zu control disks: max change = %.2e\n", c.name.c_str(),
                c.before.degree, c.after.degree, c.before.disks.size(), c.after.disks.size(), worst);
    EXPECT_LT(worst, 1e-12) << c.name;
  }
  // A5.9's counts: each distinct knot gains `by`, e.g. k = 2 by 1.
  const DiskBSpline e = elevateDegree(test::curveWithKnot(2));
  EXPECT_EQ(e.degree, 4);
  EXPECT_EQ(std::count(e.knots.begin(), e.knots.end(), 2.0), 3);
  EXPECT_EQ(std::count(e.knots.begin(), e.knots.end(), 0.0), 5);
}

TEST(DbscCurve, ScaleRadiiScalesTheRadiusFunction) {
  const DiskBSpline c = test::sampleCurve(), s = scaleRadii(c, 2.5);
  for (double t : samples(0, 4, 101)) {
    EXPECT_NEAR(evaluate(s, t).radius, 2.5 * evaluate(c, t).radius, 1e-12);
    EXPECT_EQ(evaluate(s, t).centre, evaluate(c, t).centre);
  }
}

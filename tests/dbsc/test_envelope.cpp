// The envelope, the (t, u) interior and the outline of disk B-spline curves
// (SPEC §5.2, §5.3). Each test prints the numbers it checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "curves.h"
#include "photic/dbsc/envelope.h"

using namespace photic;
using namespace photic::test;

namespace {

double area(const std::vector<Vec2>& poly) {
  double a = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) a += cross(poly[i], poly[(i + 1) % poly.size()]);
  return 0.5 * a;
}

bool segmentsMeet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0) || d1 == 0 || d2 == 0) && ((d3 > 0) != (d4 > 0) || d3 == 0 || d4 == 0) &&
         std::min(a.x, b.x) <= std::max(c.x, d.x) && std::min(c.x, d.x) <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= std::max(c.y, d.y) && std::min(c.y, d.y) <= std::max(a.y, b.y);
}

// Pairs of non-adjacent edges that touch or cross: 0 for a simple polygon.
int selfIntersections(const std::vector<Vec2>& poly) {
  const std::size_t n = poly.size();
  int count = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (segmentsMeet(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n])) ++count;
    }
  return count;
}

}  // namespace

TEST(DbscEnvelope, FormulaOnHandValues) {
  // c' = (3, 4), s = 25, r = 2, r' = 3: sqrt(s - F²) = 4.
  DiskPoint p;
  p.centre = {1, 2};
  p.dcentre = {3, 4};
  p.radius = 2;
  p.dradius = 3;
  const EnvelopePoint e = envelopeAt(p);
  ASSERT_TRUE(e.valid);
  std::printf("hand values: left (%.6f, %.6f) [1.56, 0.08], right (%.6f, %.6f) [-1, 2]\n", e.left.x, e.left.y,
              e.right.x, e.right.y);
  EXPECT_NEAR(e.left.x, 1.56, 1e-15);
  EXPECT_NEAR(e.left.y, 0.08, 1e-15);
  EXPECT_NEAR(e.right.x, -1.0, 1e-15);
  EXPECT_NEAR(e.right.y, 2.0, 1e-15);
  // s <= F²: no envelope point; the centre stands in.
  for (double f : {5.0, -5.0, 6.0}) {
    p.dradius = f;
    EXPECT_FALSE(envelopeAt(p).valid) << f;
    EXPECT_EQ(envelopeAt(p).left, p.centre);
  }
  p.dcentre = {0, 0};
  p.dradius = 0;
  EXPECT_FALSE(envelopeAt(p).valid);
}

TEST(DbscEnvelope, ConstantRadiusIsTheOffsetCurve) {
  DiskBSpline c = test::sampleCurve();
  for (Disk& d : c.disks) d.radius = 0.5;
  double worst = 0;
  for (double t : samples(0, 4, 1001)) {
    const DiskPoint p = evaluate(c, t);
    const EnvelopePoint e = envelopeAt(p);
    ASSERT_TRUE(e.valid);
    const Vec2 normal = (1.0 / norm(p.dcentre)) * Vec2{p.dcentre.y, -p.dcentre.x};  // tangent turned by -90°
    worst = std::max({worst, norm(e.left - (p.centre + 0.5 * normal)), norm(e.right - (p.centre - 0.5 * normal))});
  }
  std::printf("constant radius 0.5: max distance of the envelope from c(t) ± r n(t) = %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(DbscEnvelope, EnvelopeConditionsOnAVariableRadius) {
  const EnvelopeConditions e = envelopeConditions(test::sampleCurve(), 2001);
  std::printf("variable radius, %d valid of 2001 t: max ||x - c| - r| = %.2e, max |(x - c).c' + r r'| = %.2e\n",
              e.valid, e.distance, e.tangency);
  EXPECT_EQ(e.valid, 2001);
  EXPECT_LT(e.distance, 1e-9);
  EXPECT_LT(e.tangency, 1e-9);
}

TEST(DbscEnvelope, InteriorPointsRunFromCentreToEnvelope) {
  const DiskBSpline c = test::sampleCurve();
  for (double t : {0.0, 0.3, 1.5, 3.99, 4.0}) {
    const DiskPoint p = evaluate(c, t);
    const EnvelopePoint e = envelopeAt(p);
    EXPECT_LT(norm(interiorPoint(c, t, 1) - e.left), 1e-14);
    EXPECT_LT(norm(interiorPoint(c, t, -1) - e.right), 1e-14);
    EXPECT_LT(norm(interiorPoint(c, t, 0) - p.centre), 1e-14);
    EXPECT_LT(norm(interiorPoint(c, t, 0.25) - (0.75 * p.centre + 0.25 * e.left)), 1e-12);
    EXPECT_LT(norm(interiorPoint(c, t, 2) - e.left), 1e-14);  // clamped
  }
}

TEST(DbscOutline, StraightTubeAreaConverges) {
  const double r = 0.75, L = 10;
  const DiskBSpline c = straight(L, {r, r, r, r, r, r});
  const double exact = 2 * r * L + kPi * r * r;
  double previous = 1e9;
  for (double tol : {1e-1, 1e-2, 1e-3}) {
    const std::vector<Vec2> poly = outline(c, tol);
    const double error = std::abs(std::abs(area(poly)) - exact);
    std::printf("straight tube r = %.2f L = %.0f, tolerance %.0e: %zu vertices, area error %.3e (bound 2 pi r tol = "
                "%.3e)\n", r, L, tol, poly.size(), error, 2 * kPi * r * tol);
    EXPECT_LT(error, previous);
    EXPECT_LT(error, 2 * kPi * r * tol);
    EXPECT_EQ(selfIntersections(poly), 0);
    previous = error;
  }
}

TEST(DbscOutline, VerticesLieOnTheBoundaryWithinTolerance) {
  const DiskBSpline c = test::sampleCurve();
  const double tol = 1e-3;
  const std::vector<Vec2> poly = outline(c, tol);
  const std::vector<double> ts = samples(0, 4, 4001);
  std::vector<DiskPoint> disks;
  for (double t : ts) disks.push_back(evaluate(c, t));
  double worst = 0;
  for (Vec2 x : poly) {
    double gap = 1e9;  // signed distance to the union of the sampled disks
    for (const DiskPoint& p : disks) gap = std::min(gap, norm(x - p.centre) - p.radius);
    worst = std::max(worst, std::abs(gap));
  }
  std::printf("sample curve outline at tolerance %.0e: %zu vertices, max |distance to the union boundary| = %.2e, "
              "self-intersections %d\n", tol, poly.size(), worst, selfIntersections(poly));
  EXPECT_LT(worst, tol);
  EXPECT_EQ(selfIntersections(poly), 0);
  EXPECT_GT(area(poly), 0);  // counter-clockwise in y-up axes: left (−90°) side first
}

TEST(DbscOutline, FastRadiusChangeLeavesGapsButASimplePolygon) {
  // Radius 0.5 -> 4 (growing) and 4 -> 0.5 (shrinking) over a short stretch.
  for (const std::vector<double>& radii :
       {std::vector<double>{0.5, 0.5, 0.5, 4, 4, 4, 4}, std::vector<double>{4, 4, 4, 0.5, 0.5, 0.5, 0.5}}) {
    const DiskBSpline c = straight(6, radii);
    int invalid = 0;
    for (double t : samples(0, 1, 1001)) invalid += envelopeAt(c, t).valid ? 0 : 1;
    const std::vector<Vec2> poly = outline(c, 1e-3);
    bool finite = true;
    for (Vec2 x : poly) finite = finite && std::isfinite(x.x) && std::isfinite(x.y);
    const int crossings = selfIntersections(poly);
    std::printf("radii %.1f -> %.1f: %d of 1001 t without envelope point, outline %zu vertices, area %.4f, "
                "self-intersections %d\n", radii.front(), radii.back(), invalid, poly.size(), std::abs(area(poly)),
                crossings);
    EXPECT_GT(invalid, 0);
    EXPECT_TRUE(finite);
    EXPECT_GE(poly.size(), 3u);
    EXPECT_EQ(crossings, 0);
  }
}

TEST(DbscOutline, DeterministicAndBadTolerance) {
  const DiskBSpline c = test::sampleCurve();
  const std::vector<Vec2> a = outline(c, 1e-2), b = outline(c, 1e-2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);
  EXPECT_THROW(outline(c, 0), ParameterError);
  EXPECT_THROW(outline(c, std::nan("")), ParameterError);
}

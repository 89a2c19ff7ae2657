// The Bézier outline and the triangulation of disk B-spline curves (SPEC
// §5.2, §5.3). Each test prints the numbers it checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <cstdio>
#include <vector>

#include "curves.h"
#include "measure.h"
#include "photic/dbsc/envelope.h"
#include "photic/dbsc/outline.h"

using namespace photic;
using namespace photic::test;

namespace {

double distanceToSegment(Vec2 x, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  const double f = len2 > 0 ? std::clamp(dot(x - a, ab) / len2, 0.0, 1.0) : 0.0;
  return norm(x - (a + f * ab));
}

// Distance to the true boundary: the two envelope sides (dense polylines
// from envelopeAt) and the outer halves of the end circles.
struct Boundary {
  std::vector<Vec2> left, right;
  DiskPoint start, end;
  explicit Boundary(const DiskBSpline& c, int count) {
    const double a = startParameter(c), b = endParameter(c);
    for (double t : samples(a, b, count)) {
      const EnvelopePoint e = envelopeAt(c, t);
      left.push_back(e.left);
      right.push_back(e.right);
    }
    start = evaluate(c, a);
    end = evaluate(c, b);
  }
  double distance(Vec2 x) const {
    double d = 1e300;
    for (const std::vector<Vec2>* side : {&left, &right})
      for (std::size_t i = 0; i + 1 < side->size(); ++i)
        d = std::min(d, distanceToSegment(x, (*side)[i], (*side)[i + 1]));
    if (dot(x - end.centre, end.dcentre) >= 0) d = std::min(d, std::abs(norm(x - end.centre) - end.radius));
    if (dot(x - start.centre, start.dcentre) <= 0) d = std::min(d, std::abs(norm(x - start.centre) - start.radius));
    return d;
  }
};

DiskBSpline uShape() {
  DiskBSpline c;
  c.degree = 3;
  c.knots = {0, 0, 0, 0, 1.0 / 3, 2.0 / 3, 1, 1, 1, 1};
  c.disks = {{{0, 0}, 0.8}, {{0, 8}, 0.8}, {{2, 11}, 1.0}, {{5, 11}, 0.6}, {{7, 8}, 0.9}, {{7, 0}, 0.7}};
  return c;
}

}  // namespace

TEST(DbscBezierOutline, PointsLieOnTheBoundaryAndCountsGrow) {
  const DiskBSpline c = test::sampleCurve();
  const Boundary boundary(c, 8001);
  std::size_t previous = 0;
  for (double tol : {1e-1, 1e-2, 1e-3}) {
    const std::vector<CubicBezier> path = outlineBeziers(c, tol);
    double worst = 0;
    for (const CubicBezier& b : path)
      for (int k = 0; k <= 8; ++k) worst = std::max(worst, boundary.distance(bezierAt(b, k / 8.0)));
    std::printf("sample curve Bézier outline, tolerance %.0e: %zu segments, max distance of 9 points per segment to "
                "the boundary %.3e, closed %d\n", tol, path.size(), worst, int(closedAndContinuous(path)));
    EXPECT_LT(worst, tol);
    EXPECT_GT(path.size(), previous);
    EXPECT_TRUE(closedAndContinuous(path));
    EXPECT_GT(pathArea(path), 0);  // outline()'s turning sense
    previous = path.size();
  }
}

// A straight tube of radius r and length L: the area `areaAt(curve, tol)`
// measures approaches 2rL + πr² as the tolerance shrinks, its error
// decreasing and under 2πr·tol (the boundary within tol all round).
template <class AreaAt>
void expectTubeAreaConverges(const char* what, std::initializer_list<double> tolerances, AreaAt areaAt) {
  const double r = 0.75, L = 10;
  const DiskBSpline c = straight(L, {r, r, r, r, r, r});
  const double exact = 2 * r * L + kPi * r * r;
  double previous = 1e9;
  for (double tol : tolerances) {
    const double error = std::abs(areaAt(c, tol) - exact);
    std::printf("%s, straight tube r = %.2f L = %.0f, tolerance %.0e: area error %.3e (bound 2 pi r tol = %.3e)\n",
                what, r, L, tol, error, 2 * kPi * r * tol);
    EXPECT_LT(error, previous);
    EXPECT_LT(error, 2 * kPi * r * tol);
    previous = error;
  }
}

TEST(DbscBezierOutline, StraightTubeAreaConverges) {
  expectTubeAreaConverges("Bézier outline", {1e-3, 1e-4, 1e-5, 1e-6}, [](const DiskBSpline& c, double tol) {
    const std::vector<CubicBezier> path = outlineBeziers(c, tol);
    std::printf("  %zu Béziers\n", path.size());
    EXPECT_TRUE(closedAndContinuous(path));
    return pathArea(path);
  });
}

TEST(DbscBezierOutline, GapsAndDegenerateCurvesStayClosed) {
  for (const std::vector<double>& radii :
       {std::vector<double>{0.5, 0.5, 0.5, 4, 4, 4, 4}, std::vector<double>{4, 4, 4, 0.5, 0.5, 0.5, 0.5}}) {
    const std::vector<CubicBezier> path = outlineBeziers(straight(6, radii), 1e-3);
    bool finite = true;
    for (const CubicBezier& b : path)
      for (Vec2 p : {b.p0, b.p1, b.p2, b.p3}) finite = finite && std::isfinite(p.x) && std::isfinite(p.y);
    std::printf("radii %.1f -> %.1f: %zu Béziers, area %.4f, closed %d\n", radii.front(), radii.back(), path.size(),
                pathArea(path), int(closedAndContinuous(path)));
    EXPECT_TRUE(finite);
    EXPECT_TRUE(closedAndContinuous(path));
  }
  // A single point with radius 2: no envelope anywhere, the circle.
  DiskBSpline dot = straight(0, {2, 2, 2, 2});
  const std::vector<CubicBezier> circle = outlineBeziers(dot, 1e-4);
  std::printf("point disk r = 2: %zu Béziers, area error %.3e\n", circle.size(), std::abs(pathArea(circle) - 4 * kPi));
  EXPECT_TRUE(closedAndContinuous(circle));
  EXPECT_NEAR(pathArea(circle), 4 * kPi, 1e-3);
  const std::vector<CubicBezier> a = outlineBeziers(test::sampleCurve(), 1e-2),
                                 b = outlineBeziers(test::sampleCurve(), 1e-2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].p1 == b[i].p1 && a[i].p2 == b[i].p2);
  EXPECT_THROW(outlineBeziers(test::sampleCurve(), 0), ParameterError);
}

TEST(DbscTriangulate, StraightTubeAreaConverges) {
  expectTubeAreaConverges("triangulation", {1e-1, 1e-2, 1e-3, 1e-4}, [](const DiskBSpline& c, double tol) {
    const StrokeMesh m = triangulate(c, tol);
    double smallest = 0;
    const double area = meshArea(m, &smallest);
    std::printf("  %zu vertices, %zu triangles, smallest signed triangle area %.2e\n", m.positions.size(),
                m.triangles.size() / 3, smallest);
    EXPECT_GT(smallest, 0);
    return area;
  });
}

TEST(DbscTriangulate, StripCoordinatesMapBack) {
  for (const DiskBSpline& c : {test::sampleCurve(), uShape()}) {
    const StrokeMesh m = triangulate(c, 1e-3);
    ASSERT_EQ(m.positions.size(), m.tu.size());
    double worst = 0, worstCap = 0;
    for (int i = 0; i < int(m.positions.size()); ++i) {
      const Vec2 tu = m.tu[std::size_t(i)], x = m.positions[std::size_t(i)];
      if (i < m.stripVertices) {
        worst = std::max(worst, norm(interiorPoint(c, tu.x, tu.y) - x));
      } else {  // cap vertex: on the end circle at t
        const DiskPoint p = evaluate(c, tu.x);
        worstCap = std::max(worstCap, std::abs(norm(x - p.centre) - p.radius));
      }
      EXPECT_LE(std::abs(tu.y), 1.0);
    }
    std::printf("(t, u) of %d strip vertices: max |interiorPoint(t, u) - position| = %.2e; %zu cap vertices: max "
                "||x - c| - r| = %.2e\n", m.stripVertices, worst, m.positions.size() - std::size_t(m.stripVertices),
                worstCap);
    EXPECT_LT(worst, 1e-9);
    EXPECT_LT(worstCap, 1e-9);
  }
}

TEST(DbscTriangulate, OneComponentNoHole) {
  struct Case {
    const char* name;
    DiskBSpline curve;
  };
  for (const Case& k : {Case{"sample curve", test::sampleCurve()}, Case{"U shape", uShape()},
                        Case{"straight tube", straight(10, {0.75, 0.75, 0.75, 0.75, 0.75, 0.75})}}) {
    const StrokeMesh m = triangulate(k.curve, 1e-3);
    double smallest = 0;
    const double area = meshArea(m, &smallest);
    const Topology top = rasterTopology(m, 400);
    std::printf("%-13s: %zu triangles, area %.4f, smallest signed triangle area %.2e, raster 400: %d filled cells, "
                "%d filled components, %d holes\n", k.name, m.triangles.size() / 3, area, smallest, top.filledCells,
                top.filledComponents, top.holes);
    EXPECT_EQ(top.filledComponents, 1);
    EXPECT_EQ(top.holes, 0);
    EXPECT_GT(smallest, 0);
  }
}

// Outline contours of open and closed disk B-spline curves (SPEC §5.1–5.3):
// cap styles against the areas of a straight tube, the ring of a closed
// curve (two loops of opposite orientation, area, genus 1 by every fill
// rule and in the triangulation), and the batch outline over threads.
// Each test prints the numbers it checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "curves.h"
#include "measure.h"
#include "photic/dbsc/envelope.h"
#include "photic/dbsc/outline.h"

using namespace photic;
using namespace photic::test;

namespace {

const char* capName(CapStyle cap) { return cap == CapStyle::Round ? "round" : cap == CapStyle::Butt ? "butt" : "square"; }

// Length of the centre curve by Simpson's rule on 20000 intervals.
double centreLength(const DiskBSpline& c) {
  const double a = startParameter(c), b = endParameter(c);
  const int n = 20000;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double w = i == 0 || i == n ? 1 : (i % 2 ? 4 : 2);
    sum += w * norm(evaluate(c, a + (b - a) * i / n).dcentre);
  }
  return sum * (b - a) / n / 3;
}

}  // namespace

TEST(DbscContours, CapStylesOfAStraightTube) {
  // Straight, constant radius r, length L: butt 2rL, square 2r(L + 2r),
  // round 2rL + πr², for the Bézier contour (exact area), the polygon
  // (shoelace) and the triangulation (sum of triangles).
  const double r = 0.75, L = 10, tol = 1e-4;
  const DiskBSpline c = straight(L, {r, r, r, r, r, r});
  for (CapStyle cap : {CapStyle::Round, CapStyle::Butt, CapStyle::Square}) {
    const double exact = cap == CapStyle::Round ? 2 * r * L + kPi * r * r
                         : cap == CapStyle::Butt ? 2 * r * L
                                                 : 2 * r * (L + 2 * r);
    const std::vector<BezierContour> contours = outlineContours(c, tol, cap);
    ASSERT_EQ(contours.size(), 1u);
    const double bezier = pathArea(contours[0]);
    const double polygon = polygonArea({outline(c, tol, cap)});
    const double mesh = meshArea(triangulate(c, tol, cap));
    std::printf("%-6s caps, tube r = %.2f L = %.0f: exact %.6f, Bézier %.6f (%zu segments), polygon %.6f, mesh %.6f\n",
                capName(cap), r, L, exact, bezier, contours[0].size(), polygon, mesh);
    EXPECT_TRUE(closedAndContinuous(contours[0]));
    EXPECT_NEAR(bezier, exact, 2 * kPi * r * tol);
    EXPECT_NEAR(polygon, exact, 2 * kPi * r * 1e-2 + 2 * (L + 2 * r) * tol);
    EXPECT_NEAR(mesh, exact, 2 * kPi * r * 1e-2 + 2 * (L + 2 * r) * tol);
    // Where the caps are: every contour point lies beyond x = 0 .. L by at
    // most r (round, square) or not at all (butt), and reaches it.
    double least = 1e9, most = -1e9;
    for (const CubicBezier& b : contours[0])
      for (int k = 0; k <= 8; ++k) {
        const Vec2 x = bezierAt(b, k / 8.0);
        least = std::min(least, x.x);
        most = std::max(most, x.x);
      }
    const double reach = cap == CapStyle::Butt ? 0 : r;
    EXPECT_NEAR(least, -reach, 1e-9);
    EXPECT_NEAR(most, L + reach, 1e-9);
  }
  // Butt: one straight segment across the end, from the left envelope point
  // (0 - r below the axis in y) to the right; square: three, via (L + r, ±r).
  const BezierContour butt = outlineContours(c, tol, CapStyle::Butt)[0];
  bool found = false;
  for (const CubicBezier& b : butt)
    found = found || (norm(b.p0 - Vec2{L, -r}) < 1e-9 && norm(b.p3 - Vec2{L, r}) < 1e-9);
  EXPECT_TRUE(found);
  const BezierContour square = outlineContours(c, tol, CapStyle::Square)[0];
  int corners = 0;
  for (const CubicBezier& b : square)
    for (Vec2 q : {Vec2{L + r, -r}, Vec2{L + r, r}, Vec2{-r, r}, Vec2{-r, -r}}) corners += norm(b.p3 - q) < 1e-9;
  EXPECT_EQ(corners, 4);
}

TEST(DbscContours, ClosedCurveGivesTwoLoopsBoundingTheRing) {
  const double R = 10, r = 1;
  const DiskBSpline c = circleOfDisks(R, r, 64);
  const double length = centreLength(c);
  for (double tol : {1e-2, 1e-4}) {
    const std::vector<BezierContour> contours = outlineContours(c, tol, CapStyle::Square);
    ASSERT_EQ(contours.size(), 2u);
    const double outer = pathArea(contours[0]), inner = pathArea(contours[1]);
    std::printf("ring R = %.0f r = %.0f, tolerance %.0e: loops of %zu and %zu segments, signed areas %.5f and %.5f, "
                "sum %.6f (2 r L(centre) = %.6f, 4 pi R r = %.6f)\n", R, r, tol, contours[0].size(), contours[1].size(),
                outer, inner, outer + inner, 2 * r * length, 4 * kPi * R * r);
    for (const BezierContour& loop : contours) EXPECT_TRUE(closedAndContinuous(loop));
    EXPECT_LT(outer * inner, 0);  // opposite orientations
    EXPECT_NEAR(outer + inner, 2 * r * length, 2 * length * tol);
    EXPECT_NEAR(outer + inner, 4 * kPi * R * r, 1e-4 * 4 * kPi * R * r);
  }
  // outlinePolygons: the same two loops as polygons; outline(): the keyhole.
  const std::vector<std::vector<Vec2>> loops = outlinePolygons(c, 1e-3);
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_NEAR(polygonArea(loops), 4 * kPi * R * r, 2 * 2 * kPi * R * 1e-3 * 2);
  EXPECT_NEAR(polygonArea({outline(c, 1e-3)}), polygonArea(loops), 1e-9);
  // The joined Bézier path fills the same.
  EXPECT_NEAR(pathArea(outlineBeziers(c, 1e-3)), pathArea(outlineContours(c, 1e-3)[0]) +
                                                     pathArea(outlineContours(c, 1e-3)[1]), 1e-9);
}

TEST(DbscContours, ClosedRegionHasGenusOneOpenGenusZero) {
  struct Case {
    const char* name;
    DiskBSpline curve;
    int holes;
  };
  for (const Case& k : {Case{"closed loop", closedCurve(), 1}, Case{"closed ring", circleOfDisks(10, 1, 32), 1},
                        Case{"open sample", sampleCurve(), 0}, Case{"open subcurve of the loop",
                                                                    subCurve(closedCurve(), 1.0, 5.5), 0}}) {
    const std::vector<BezierContour> contours = outlineContours(k.curve, 1e-3);
    const Topology nonzero = rasterTopology(flatten(contours), 300, false),
                   evenOdd = rasterTopology(flatten(contours), 300, true),
                   keyhole = rasterTopology({outline(k.curve, 1e-3)}, 300, false),
                   mesh = rasterTopology(triangulate(k.curve, 1e-3), 300);
    std::printf("%-26s %zu contours; raster 300 components/holes: nonzero %d/%d, even-odd %d/%d, outline() %d/%d, "
                "triangulation %d/%d\n", k.name, contours.size(), nonzero.filledComponents, nonzero.holes,
                evenOdd.filledComponents, evenOdd.holes, keyhole.filledComponents, keyhole.holes,
                mesh.filledComponents, mesh.holes);
    for (const Topology& t : {nonzero, evenOdd, keyhole, mesh}) {
      EXPECT_EQ(t.filledComponents, 1) << k.name;
      EXPECT_EQ(t.holes, k.holes) << k.name;
    }
  }
}

TEST(DbscContours, ClosedTriangulationIsOneStripRoundTheLoop) {
  const DiskBSpline c = closedCurve();
  const StrokeMesh m = triangulate(c, 1e-3, CapStyle::Round);
  double smallest = 0;
  meshArea(m, &smallest);
  const std::size_t rows = m.positions.size() / 5;
  double worst = 0;
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    worst = std::max(worst, norm(interiorPoint(c, m.tu[i].x, m.tu[i].y) - m.positions[i]));
  const double firstT = m.tu.front().x, lastT = m.tu.back().x;
  double seam = 0;
  for (std::size_t j = 0; j < 5; ++j) seam = std::max(seam, norm(m.positions[j] - m.positions[m.positions.size() - 5 + j]));
  std::printf("closed triangulation: %zu rows, %zu triangles, smallest signed area %.2e, first row t = %g, last row "
              "t = %g, seam rows apart by %.1e, max |interiorPoint(t, u) - position| = %.2e\n", rows,
              m.triangles.size() / 3, smallest, firstT, lastT, seam, worst);
  EXPECT_EQ(m.stripVertices, int(m.positions.size()));  // no caps
  EXPECT_EQ(m.triangles.size() / 3, (rows - 1) * 8);
  EXPECT_GT(smallest, 0);
  EXPECT_EQ(firstT, startParameter(c));
  EXPECT_EQ(lastT, endParameter(c));
  EXPECT_EQ(seam, 0.0);
  EXPECT_LT(worst, 1e-9);
}

TEST(DbscContours, SquareCapRowsArePushedOut) {
  const DiskBSpline c = sampleCurve();
  const StrokeMesh m = triangulate(c, 1e-3, CapStyle::Square), butt = triangulate(c, 1e-3, CapStyle::Butt);
  double smallest = 0;
  meshArea(m, &smallest);
  ASSERT_EQ(m.positions.size(), std::size_t(m.stripVertices) + 10);
  EXPECT_EQ(butt.positions.size(), std::size_t(butt.stripVertices));
  EXPECT_EQ(butt.triangles.size() + 2 * 8 * 3, m.triangles.size());
  double worst = 0;
  for (int end = 0; end < 2; ++end) {
    const double t = end == 0 ? endParameter(c) : startParameter(c);
    const DiskPoint p = evaluate(c, t);
    const Vec2 out = (p.radius / norm(p.dcentre) * (end == 0 ? 1.0 : -1.0)) * p.dcentre;
    for (int j = 0; j < 5; ++j) {
      const std::size_t v = std::size_t(m.stripVertices + 5 * end + j);
      worst = std::max(worst, norm(m.positions[v] - (interiorPoint(c, m.tu[v].x, m.tu[v].y) + out)));
      EXPECT_EQ(m.tu[v].x, t);
    }
  }
  std::printf("square cap rows: 10 vertices, max |position - (interiorPoint(t, u) + r c'/|c'|)| = %.2e, smallest "
              "signed triangle area %.2e\n", worst, smallest);
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(smallest, 0);
}

TEST(DbscContours, BatchEqualsOneByOne) {
  std::vector<DiskBSpline> curves;
  for (int i = 0; i < 64; ++i) {
    DiskBSpline c = i % 3 == 0 ? closedCurve() : sampleCurve();
    for (Disk& d : c.disks) d.centre = d.centre + Vec2{0.37 * i, -0.11 * i * (i % 5)};
    curves.push_back(c);
  }
  curves.push_back(straight(0, {2, 2, 2, 2}));  // no envelope: a circle
  for (CapStyle cap : {CapStyle::Round, CapStyle::Square}) {
    const std::vector<std::vector<BezierContour>> batch = outlineContours(curves, 1e-2, cap);
    ASSERT_EQ(batch.size(), curves.size());
    std::size_t segments = 0, differing = 0;
    for (std::size_t i = 0; i < curves.size(); ++i) {
      const std::vector<BezierContour> one = outlineContours(curves[i], 1e-2, cap);
      ASSERT_EQ(one.size(), batch[i].size());
      for (std::size_t k = 0; k < one.size(); ++k) {
        ASSERT_EQ(one[k].size(), batch[i][k].size());
        for (std::size_t s = 0; s < one[k].size(); ++s, ++segments) {
          const CubicBezier &a = one[k][s], &b = batch[i][k][s];
          differing += !(a.p0 == b.p0 && a.p1 == b.p1 && a.p2 == b.p2 && a.p3 == b.p3);
        }
      }
    }
    std::printf("batch of %zu curves, %s caps: %zu segments, %zu differ from one-by-one\n", curves.size(), capName(cap),
                segments, differing);
    EXPECT_EQ(differing, 0u);
  }
  // Two bad curves: the message is always the lower index's.
  curves[40].knots.pop_back();
  curves[5].disks[2].radius = -1;
  const std::string error = errorOf([&] { outlineContours(curves, 1e-2); });
  std::printf("batch with bad curves 5 and 40: %s\n", error.c_str());
  EXPECT_EQ(error, errorOf([&] { outlineContours(curves[5], 1e-2); }));
  EXPECT_FALSE(error.empty());
}

TEST(DbscContours, ClosedCurveWithGapsAcrossTheSeam) {
  // A loop whose radius peaks just before the seam (control disk 5, whose
  // basis function peaks at t = 7): after the peak the radius falls faster
  // than the centre moves, so some t have no envelope point, the seam
  // (t = 8 ≡ 0) among them.
  DiskBSpline c;
  c.degree = 3;
  c.closed = true;
  for (int i = 0; i < 8; ++i) {
    const double a = 2 * kPi * i / 8;
    c.disks.push_back({{6 * std::cos(a), 6 * std::sin(a)}, i == 5 ? 20.0 : 0.4});
    c.knots.push_back(i);
  }
  c.knots.push_back(8);
  int invalid = 0;
  for (double t : samples(0, 8, 801)) invalid += envelopeAt(c, t).valid ? 0 : 1;
  const bool seamInvalid = !envelopeAt(c, 0).valid;
  const std::vector<BezierContour> contours = outlineContours(c, 1e-3);
  bool finite = true;
  for (const BezierContour& loop : contours)
    for (const CubicBezier& b : loop)
      for (Vec2 p : {b.p0, b.p1, b.p2, b.p3}) finite = finite && std::isfinite(p.x) && std::isfinite(p.y);
  const StrokeMesh m = triangulate(c, 1e-3);
  double smallest = 0;
  meshArea(m, &smallest);
  std::printf("loop with a radius jump at the seam: %d of 801 t without envelope point (seam %s), %zu contours of %zu "
              "and %zu segments, finite %d; triangulation %zu triangles, smallest signed area %.2e\n", invalid,
              seamInvalid ? "without" : "with", contours.size(), contours[0].size(),
              contours.size() > 1 ? contours[1].size() : 0, int(finite), m.triangles.size() / 3, smallest);
  EXPECT_GT(invalid, 0);
  EXPECT_TRUE(seamInvalid);
  ASSERT_EQ(contours.size(), 2u);
  for (const BezierContour& loop : contours) EXPECT_TRUE(closedAndContinuous(loop));
  EXPECT_TRUE(finite);
  EXPECT_EQ(m.stripVertices, int(m.positions.size()));
  EXPECT_GT(m.triangles.size(), 0u);
}

// Smooth contours along creases seen edge-on (ContourParameters::onCreases):
// on a piecewise smooth surface the contour generator (SPEC 2, n·v = 0)
// includes the crease points where one side faces the viewer and the other
// away, which the zero crossings of the averaged vertex normals miss.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "photic/core/error.h"
#include "photic/geometry/Geometry.h"
#include "photic/lines/contours.h"
#include "support/analytic_meshes.h"
#include "support/cameras.h"

using namespace photic;

namespace {

Camera perspective(Vec3 eye) { return photic::testing::lookingAtOrigin(Camera::Projection::Perspective, eye); }

// The pieces of `s` that run along mesh edges (the crease contours).
std::vector<Polyline> alongEdges(const LineSet& s) {
  std::vector<Polyline> out;
  for (const Polyline& l : s.lines)
    if (!l.vertices.empty() && l.vertices.front().alongEdge) out.push_back(l);
  return out;
}

// Whether the box face with outward normal ±e_axis faces the eye.
bool boxFaceFront(Vec3 half, int axis, double side, Vec3 eye) { return side * (eye[axis] - side * half[axis]) > 0; }

// The total length of the box's twelve edges whose two faces face opposite
// ways: the outline of a convex box.
double outlineLength(Vec3 half, Vec3 eye) {
  double total = 0;
  for (int axis = 0; axis < 3; ++axis) {  // edges parallel to e_axis
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    for (double sa : {-1.0, 1.0})
      for (double sb : {-1.0, 1.0})
        if (boxFaceFront(half, a, sa, eye) != boxFaceFront(half, b, sb, eye)) total += 2 * half[axis];
  }
  return total;
}

// On the box's edge between the faces ±e_a and ±e_b: which two faces hold p.
void checkOnOutlineEdge(Vec3 p, Vec3 half, Vec3 eye) {
  std::vector<std::pair<int, double>> faces;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0})
      if (std::abs(p[axis] - side * half[axis]) < 1e-9) faces.push_back({axis, side});
  ASSERT_GE(faces.size(), 2u) << "a crease contour vertex lies on a box edge";
  bool front = false, back = false;
  for (const auto& [axis, side] : faces) (boxFaceFront(half, axis, side, eye) ? front : back) = true;
  EXPECT_TRUE(front && back) << "on an edge with one face toward the eye and one away, at " << p.x << " " << p.y
                             << " " << p.z;
}

}  // namespace

// A cube seen from a corner direction: its outline is the hexagon of the six
// edges between the three faces toward the eye and the three away. The zero
// crossings of the averaged normals miss it; the contours on creases are
// exactly that hexagon, one closed loop, and none of it lies on an edge whose
// two faces both face the eye.
TEST(ContoursOnCreases, CubeOutlineIsTheHexagon) {
  for (int n : {1, 3}) {
    const Geometry G(photic::testing::box(n));
    const Vec3 eye{4, 3, 5};
    const LineSet s = smoothContours(G, perspective(eye));
    const std::vector<Polyline> creased = alongEdges(s);
    ASSERT_EQ(creased.size(), 1u) << "n = " << n;
    EXPECT_TRUE(creased[0].closed);
    EXPECT_NEAR(totalLength(creased), outlineLength({1, 1, 1}, eye), 1e-9);
    EXPECT_NEAR(totalLength(creased), 12.0, 1e-9);  // six edges of length 2
    for (const Polyline& l : creased)
      for (const LineVertex& v : l.vertices) {
        EXPECT_TRUE(v.alongEdge);
        checkOnOutlineEdge(v.position, {1, 1, 1}, eye);
      }
    // The zero crossings' vertices lie inside faces' edges, never marked.
    for (const Polyline& l : s.lines)
      if (!l.vertices.front().alongEdge)
        for (const LineVertex& v : l.vertices) EXPECT_FALSE(v.alongEdge);
    ContourParameters off;
    off.onCreases = false;
    EXPECT_EQ(smoothContours(G, perspective(eye), off).lines.size(), s.lines.size() - creased.size());
  }
}

// A box of three different sizes seen at an angle from which only two of
// its faces face the eye: the outline is the six edges around those two.
TEST(ContoursOnCreases, BoxSeenAtAnAngle) {
  const Vec3 half{2, 1, 0.5};
  for (const Vec3 eye : {Vec3{0.5, 6, 4}, Vec3{-7, 0.3, -3}, Vec3{3, -4, 5}}) {
    const Geometry G(photic::testing::box(2, half));
    const std::vector<Polyline> creased = alongEdges(smoothContours(G, perspective(eye)));
    EXPECT_NEAR(totalLength(creased), outlineLength(half, eye), 1e-9) << eye.x << " " << eye.y << " " << eye.z;
    EXPECT_GT(totalLength(creased), 0);
    for (const Polyline& l : creased)
      for (const LineVertex& v : l.vertices) checkOnOutlineEdge(v.position, half, eye);
  }
}

// A smooth sphere has no creases: the contours are the zero crossings alone.
TEST(ContoursOnCreases, SmoothSphereHasNone) {
  const Geometry G(photic::testing::icosphere(3));
  const Camera c = perspective({0.3, 0.5, 4});
  ContourParameters off;
  off.onCreases = false;
  const LineSet on = smoothContours(G, c), plain = smoothContours(G, c, off);
  EXPECT_TRUE(alongEdges(on).empty());
  ASSERT_EQ(on.lines.size(), plain.lines.size());
  EXPECT_DOUBLE_EQ(on.totalLength(), plain.totalLength());
}

TEST(ContoursOnCreases, RejectsCreaseAngleOutsideTheRange) {
  const Geometry G(photic::testing::box(1));
  ContourParameters p;
  p.creaseDegrees = 0;
  EXPECT_THROW(smoothContours(G, perspective({4, 3, 5}), p), ParameterError);
  p.onCreases = false;  // not used then
  EXPECT_NO_THROW(smoothContours(G, perspective({4, 3, 5}), p));
}

// A cylinder with sharp rims seen from above at 30° (orthographic): the
// contour generator is the far half of the top rim, the near half of the
// bottom rim (where the caps and the side face opposite ways) and the two
// side lines at u = ±90°. With nz = 1 (the side one ring of tall quads) the
// zero crossings of the averaged normals run round the middle and miss both
// rims; with the contours on creases the rims are drawn, and every point of
// the contour generator is within a distance of the lines that shrinks with
// the tessellation (the side lines come from the zero crossings, whose
// error near a rim is one ring).
TEST(ContoursOnCreases, CylinderWithSharpCapsConverges) {
  const double a = 30 * M_PI / 180;
  Camera c;
  c.projection = Camera::Projection::Orthographic;
  c.eye = {8 * std::sin(a), 0, 8 * std::cos(a)};
  c.target = {0, 0, 0};
  // Samples of the exact contour generator (height 2: z in [-1, 1]).
  std::vector<Vec3> generator;
  for (int i = 0; i <= 200; ++i) {
    const double u = M_PI / 2 + M_PI * i / 200;  // x <= 0
    generator.push_back({std::cos(u), std::sin(u), 1});
    generator.push_back({-std::cos(u), -std::sin(u), -1});
    generator.push_back({0, 1, -1 + 2.0 * i / 200});
    generator.push_back({0, -1, -1 + 2.0 * i / 200});
  }
  auto worstDistance = [&](const LineSet& s, bool rimsOnly) {
    double worst = 0;
    for (const Vec3& g : generator) {
      if (rimsOnly && std::abs(std::abs(g.z) - 1) > 1e-12) continue;
      double best = std::numeric_limits<double>::infinity();
      for (const Polyline& l : s.lines) {
        const std::size_t n = l.vertices.size(), segments = l.closed ? n : n - 1;
        for (std::size_t i = 0; i < segments; ++i) {
          const Vec3 p = l.vertices[i].position, q = l.vertices[(i + 1) % n].position;
          const double t = std::clamp(dot(g - p, q - p) / std::max(1e-300, squaredNorm(q - p)), 0.0, 1.0);
          best = std::min(best, norm(g - (p + t * (q - p))));
        }
      }
      worst = std::max(worst, best);
    }
    return worst;
  };
  ContourParameters off;
  off.onCreases = false;
  {
    const Geometry prism(photic::testing::cappedCylinder(64, 1));
    const double without = worstDistance(smoothContours(prism, c, off), true);
    const double with = worstDistance(smoothContours(prism, c), true);
    std::printf("cylinder nu 64 nz 1: rims missed by %.3f without the contours on creases, %.4f with\n", without, with);
    EXPECT_GT(without, 0.5);
    EXPECT_LT(with, 0.05);
  }
  double previous = std::numeric_limits<double>::infinity();
  for (int nu : {32, 64, 128, 256}) {
    const Geometry G(photic::testing::cappedCylinder(nu, nu / 8));
    const LineSet s = smoothContours(G, c);
    const double rims = worstDistance(s, true), all = worstDistance(s, false);
    const double segment = 2 * M_PI / nu;
    std::printf("cylinder nu %3d nz %2d: worst distance of the contour generator to the lines %.4f (rims %.4f), "
                "segment %.4f\n", nu, nu / 8, all, rims, segment);
    EXPECT_LT(rims, segment) << nu;       // the rims are polygon edges: ends within a segment
    EXPECT_LT(all, 2 * 2.0 / (nu / 8)) << nu;  // within two rings (ring height 2 / nz)
    EXPECT_LT(all, previous) << nu;
    previous = all;
  }
}

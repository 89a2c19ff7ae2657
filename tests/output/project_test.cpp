// Projection of 3D polylines to pixels, with the near-plane cut.
#include <gtest/gtest.h>

#include "photic/output/Drawing.h"

using namespace photic;

namespace {

Polyline line(std::vector<Vec3> points, bool closed = false) {
  Polyline p;
  p.closed = closed;
  for (const Vec3 v : points) p.vertices.push_back(LineVertex{v, {0, 0, 1}, 1, -1});
  return p;
}

void expectPixel(Vec2 actual, Vec2 expected) {
  EXPECT_NEAR(actual.x, expected.x, 1e-9);
  EXPECT_NEAR(actual.y, expected.y, 1e-9);
}

Camera perspective() {
  Camera c;  // eye (0,0,3) looking at the origin
  return c;
}

Camera orthographic() {
  Camera c;
  c.projection = Camera::Projection::Orthographic;
  return c;
}

}  // namespace

TEST(Project, MapsEveryVertexWhenNothingIsBehindTheEye) {
  const Projector proj(perspective(), 200, 100);
  const auto out = projectPolylines({line({{0, 0, 0}, {0.5, 0.25, 0}, {-0.5, 0.3, 1}}, true)}, proj);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].closed);
  ASSERT_EQ(out[0].points.size(), 3u);
  expectPixel(out[0].points[0], {100, 50});
  expectPixel(out[0].points[1], proj.toPixel({0.5, 0.25, 0}));
  expectPixel(out[0].points[2], proj.toPixel({-0.5, 0.3, 1}));
  EXPECT_GT(out[0].points[1].x, 100);  // +x is to the right
  EXPECT_LT(out[0].points[1].y, 50);   // +y is up, pixel y grows down
}

TEST(Project, OrthographicKeepsPointsBehindTheEye) {
  const Projector proj(orthographic(), 100, 100);
  const auto out = projectPolylines({line({{0.1, 0, 0}, {0.2, 0, 5}, {0.3, 0, 9}}, true)}, proj);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].closed);
  ASSERT_EQ(out[0].points.size(), 3u);
  expectPixel(out[0].points[1], proj.toPixel({0.2, 0, 5}));
}

TEST(Project, PerspectiveCutsAtTheNearPlane) {
  const Projector proj(perspective(), 100, 100);
  // From depth 3 to depth -3: the far end is behind the eye.
  const auto out = projectPolylines({line({{0.5, 0, 0}, {0.5, 0, 6}})}, proj);
  ASSERT_EQ(out.size(), 1u);
  ASSERT_EQ(out[0].points.size(), 2u);
  expectPixel(out[0].points[0], proj.toPixel({0.5, 0, 0}));
  // The cut end lies on the same image ray, just in front of the eye: far to the right.
  EXPECT_TRUE(std::isfinite(out[0].points[1].x));
  EXPECT_GT(out[0].points[1].x, 1000);
  EXPECT_NEAR(out[0].points[1].y, 50, 1e-6);
}

TEST(Project, ALineThroughTheEyePlaneSplitsInTwo) {
  const Projector proj(perspective(), 100, 100);
  const Vec3 a{-1, 0, 0}, behind{0, 0, 5}, c{1, 0, 0}, d{1, 1, 0};
  const auto out = projectPolylines({line({a, behind, c, d})}, proj);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FALSE(out[0].closed);
  EXPECT_FALSE(out[1].closed);
  ASSERT_EQ(out[0].points.size(), 2u);
  ASSERT_EQ(out[1].points.size(), 3u);
  expectPixel(out[0].points[0], proj.toPixel(a));
  expectPixel(out[1].points[1], proj.toPixel(c));
  expectPixel(out[1].points[2], proj.toPixel(d));
  EXPECT_LT(out[0].points[1].x, -1000);  // a's end heads off to the left
  EXPECT_GT(out[1].points[0].x, 1000);
}

TEST(Project, ACutLoopBecomesOneOpenLineThroughItsFirstVertex) {
  const Projector proj(perspective(), 100, 100);
  const Vec3 v0{-1, -1, 0}, v1{1, -1, 9}, v2{1, 1, 0}, v3{-1, 1, 0};
  const auto out = projectPolylines({line({v0, v1, v2, v3}, true)}, proj);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_FALSE(out[0].closed);
  ASSERT_EQ(out[0].points.size(), 5u);  // cut, v2, v3, v0, cut
  expectPixel(out[0].points[1], proj.toPixel(v2));
  expectPixel(out[0].points[2], proj.toPixel(v3));
  expectPixel(out[0].points[3], proj.toPixel(v0));
}

TEST(Project, LinesEntirelyBehindTheEyeDisappear) {
  const Projector proj(perspective(), 100, 100);
  const auto out = projectPolylines({line({{0, 0, 4}, {1, 0, 5}}), line({}), line({{0, 0, 0}})}, proj);
  ASSERT_EQ(out.size(), 1u);  // only the single visible point
  EXPECT_EQ(out[0].points.size(), 1u);
}

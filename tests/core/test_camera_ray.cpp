// Projector::rayThrough is the inverse of toPixel: every point on the ray of a
// pixel projects back onto that pixel, for both projections; Projector::camera()
// hands back the camera it was built from.
#include <gtest/gtest.h>

#include "photic/core/Camera.h"

using namespace photic;

namespace {
void expectInverse(const Camera& camera) {
  const Projector projector(camera, 640, 480);
  for (Vec2 pixel : {Vec2{0, 0}, Vec2{320, 240}, Vec2{639.5, 12.25}, Vec2{100, 470}}) {
    const Projector::Ray ray = projector.rayThrough(pixel);
    EXPECT_NEAR(norm(ray.direction), 1.0, 1e-12);
    for (double t : {0.5, 2.0, 7.0}) {
      const Vec2 back = projector.toPixel(ray.origin + t * ray.direction);
      EXPECT_NEAR(back.x, pixel.x, 1e-9);
      EXPECT_NEAR(back.y, pixel.y, 1e-9);
    }
  }
}
}  // namespace

TEST(CameraRay, PerspectiveRaysStartAtTheEyeAndProjectBackOntoTheirPixel) {
  const Camera c = orbitCamera({0.1, -0.2, 0.3}, 35, 20, 4.0, 40);
  expectInverse(c);
  const Projector p(c, 640, 480);
  EXPECT_EQ(p.rayThrough({1, 2}).origin, c.eye);
  // The centre pixel looks straight ahead.
  EXPECT_NEAR(dot(p.rayThrough({320, 240}).direction, c.forward()), 1.0, 1e-12);
}

TEST(CameraRay, OrthographicRaysAreParallelToTheViewAxis) {
  Camera c = orbitCamera({0, 0, 0}, -60, 45, 3.0);
  c.projection = Camera::Projection::Orthographic;
  c.orthoHeight = 2.5;
  expectInverse(c);
  const Projector p(c, 640, 480);
  EXPECT_NEAR(dot(p.rayThrough({5, 400}).direction, c.forward()), 1.0, 1e-12);
}

// output/ decides the near-plane cut by the projection it reads back here.
TEST(CameraRay, ProjectorHandsBackItsCamera) {
  Camera c = orbitCamera({0.5, 0, 0}, 10, 5, 2.0, 25);
  EXPECT_TRUE(Projector(c, 64, 32).camera().isPerspective());
  c.projection = Camera::Projection::Orthographic;
  const Projector p(c, 64, 32);
  EXPECT_FALSE(p.camera().isPerspective());
  EXPECT_EQ(p.camera().eye, c.eye);
  EXPECT_EQ(p.camera().target, c.target);
  EXPECT_EQ(p.camera().orthoHeight, c.orthoHeight);
}

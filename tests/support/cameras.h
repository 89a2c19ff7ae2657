// Cameras as the tests set them up: looking from an eye point at the origin,
// +Y up, the projection's default field of view or height.
#pragma once
#include "photic/core/Camera.h"

namespace photic::testing {

inline Camera lookingAtOrigin(Camera::Projection projection, Vec3 eye) {
  Camera c;
  c.projection = projection;
  c.eye = eye;
  c.target = {0, 0, 0};
  return c;
}

}  // namespace photic::testing

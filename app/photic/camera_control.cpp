#include "camera_control.h"

#include <algorithm>
#include <cmath>

namespace photic::gui {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Rodrigues: v rotated by `angle` about the unit axis k.
Vec3 rotate(Vec3 v, Vec3 k, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + cross(k, v) * s + k * (dot(k, v) * (1 - c));
}

// The arcball's sphere (Shoemake's virtual trackball) in camera coordinates:
// x right, y up, z toward the viewer; the ball fills the smaller side.
Vec3 ballPoint(Vec2 p, Viewport v) {
  const double s = std::max(1, std::min(v.width, v.height));
  const double x = (2 * p.x - v.width) / s, y = (v.height - 2 * p.y) / s;
  const double r2 = x * x + y * y;
  if (r2 <= 1) return {x, y, std::sqrt(1 - r2)};
  const double r = std::sqrt(r2);
  return {x / r, y / r, 0};
}

// World units one pixel spans at the target's depth (working space).
double unitsPerPixel(const Camera& c, int height) {
  if (!c.isPerspective()) return c.orthoHeight / std::max(1, height);
  const double depth = std::max(1e-6, dot(c.target - c.eye, c.forward()));
  return depth * 2 * std::tan(0.5 * c.fovYDegrees * kPi / 180) / std::max(1, height);
}

SceneCamera withLookAt(SceneCamera view, const Camera& working, const MeshTransform& t) {
  LookAtView l;
  l.eye = t.toModel(working.eye);
  l.target = t.toModel(working.target);
  l.up = working.up;
  view.view = l;
  return view;
}

}  // namespace

Camera workingCamera(const Document& document, const ViewState& view) {
  const MeshTransform t = document.open ? document.session->mesh().transform : MeshTransform{};
  return resolveCamera(view.camera, t);
}

void CameraDrag::begin(const Document& document, const ViewState& view, Mode mode, Vec2 pixel) {
  if (!document.open) return;
  active_ = true;
  mode_ = mode;
  start_ = pixel;
  startView_ = view.camera;
  startCamera_ = workingCamera(document, view);
  transform_ = document.session->mesh().transform;
  viewport_ = view.viewport;
}

SceneCamera CameraDrag::at(Vec2 pixel) const {
  Camera c = startCamera_;
  const Vec3 f = c.forward(), r = c.right(), u = c.trueUp();
  if (mode_ == Mode::Orbit) {
    const Vec3 a = ballPoint(start_, viewport_), b = ballPoint(pixel, viewport_);
    const Vec3 axisCamera = cross(a, b);
    const double s = norm(axisCamera);
    if (s < 1e-12) return startView_;
    const double angle = std::atan2(s, dot(a, b));
    const Vec3 axis = normalized(axisCamera.x * r + axisCamera.y * u - axisCamera.z * f);
    // The model turns with the pointer, so the camera turns the other way
    // about the target; up turns with it (the arcball may roll the view).
    c.eye = c.target + rotate(c.eye - c.target, axis, -angle);
    c.up = rotate(u, axis, -angle);
  } else {
    const double k = unitsPerPixel(c, viewport_.height);
    const Vec3 shift = -(pixel.x - start_.x) * k * r + (pixel.y - start_.y) * k * u;
    c.eye += shift;
    c.target += shift;
    c.up = u;
  }
  return withLookAt(startView_, c, transform_);
}

SceneCamera zoomedView(const Document& document, const ViewState& current, double ticks) {
  SceneCamera view = current.camera;
  if (!document.open) return view;
  const MeshTransform& t = document.session->mesh().transform;
  const double factor = std::pow(0.85, ticks);
  if (view.projection == Camera::Projection::Orthographic) {
    const double h = view.orthoHeight > 0 ? view.orthoHeight : t.lengthToModel(2.2);
    view.orthoHeight = std::max(h * factor, t.lengthToModel(1e-3));
    return view;
  }
  if (auto* o = std::get_if<OrbitView>(&view.view)) {
    const double d = o->distance > 0 ? o->distance : framingDistance(1.0, view.fovYDegrees);
    o->distance = std::max(d * factor, 0.02);
    return view;
  }
  auto& l = std::get<LookAtView>(view.view);
  const Vec3 offset = l.eye - l.target;
  const double d = norm(offset);
  const double minimum = t.lengthToModel(0.02);
  if (d > 0) l.eye = l.target + offset * (std::max(d * factor, minimum) / d);
  return view;
}

}  // namespace photic::gui

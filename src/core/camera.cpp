#include <algorithm>
#include <cmath>

#include "photic/core/Camera.h"

namespace photic {

namespace {
constexpr double kDegree = M_PI / 180.0;

// A unit vector perpendicular to f, as close to `up` as possible; falls back to
// another axis when up is parallel to the view (looking straight up or down).
Vec3 orthogonalUp(Vec3 f, Vec3 up) {
  Vec3 r = cross(f, up);
  if (squaredNorm(r) < 1e-20) r = cross(f, std::abs(f.y) < 0.9 ? Vec3{0, 1, 0} : Vec3{0, 0, -1});
  return normalized(cross(normalized(r), f));
}
}  // namespace

Vec3 Camera::trueUp() const { return orthogonalUp(forward(), up); }
Vec3 Camera::right() const { return normalized(cross(forward(), trueUp())); }


Camera orbitCamera(Vec3 center, double azimuthDegrees, double elevationDegrees, double distance,
                   double fovYDegrees) {
  const double az = azimuthDegrees * kDegree, el = elevationDegrees * kDegree;
  Camera c;
  c.projection = Camera::Projection::Perspective;
  c.target = center;
  c.eye = center + distance * Vec3{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
  c.up = {0, 1, 0};
  c.fovYDegrees = fovYDegrees;
  return c;
}

double framingDistance(double radius, double fovYDegrees, double margin) {
  return margin * radius / std::sin(0.5 * fovYDegrees * kDegree);
}

Projector::Projector(const Camera& camera, int width, int height)
    : camera_(camera), f_(camera.forward()), r_(camera.right()), u_(camera.trueUp()),
      width_(width), height_(height) {
  if (camera.isPerspective())
    pixelsPerUnit_ = 0.5 * height / std::tan(0.5 * camera.fovYDegrees * kDegree);
  else
    pixelsPerUnit_ = height / camera.orthoHeight;
}

Vec2 Projector::toPixel(Vec3 p) const {
  const Vec3 d = p - camera_.eye;
  double s = pixelsPerUnit_;
  if (camera_.isPerspective()) s /= dot(d, f_);
  return {0.5 * width_ + s * dot(d, r_), 0.5 * height_ - s * dot(d, u_)};
}

double Projector::depth(Vec3 p) const { return dot(p - camera_.eye, f_); }

Projector::Ray Projector::rayThrough(Vec2 pixel) const {
  // toPixel solved for the image-plane offsets at unit depth (perspective) or
  // at the eye's plane (orthographic).
  const double x = (pixel.x - 0.5 * width_) / pixelsPerUnit_, y = (0.5 * height_ - pixel.y) / pixelsPerUnit_;
  if (camera_.isPerspective()) return {camera_.eye, normalized(f_ + x * r_ + y * u_)};
  return {camera_.eye + x * r_ + y * u_, f_};
}

}  // namespace photic

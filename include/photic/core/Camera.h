// Pinhole (perspective) or orthographic camera, and its projection to pixels.
// Pixel (0,0) is the top-left corner of the image; x grows right, y grows down.
#pragma once
#include "photic/core/vec.h"

namespace photic {

struct Camera {
  enum class Projection { Perspective, Orthographic };
  Projection projection = Projection::Perspective;
  Vec3 eye{0, 0, 3};
  Vec3 target{0, 0, 0};
  Vec3 up{0, 1, 0};
  double fovYDegrees = 30;   // perspective: vertical field of view
  double orthoHeight = 2.2;  // orthographic: world height the image spans

  // Unit viewing axis, from the eye toward the target.
  Vec3 forward() const { return normalized(target - eye); }
  // Unit right and true-up vectors of the image plane.
  Vec3 right() const;
  Vec3 trueUp() const;
  // v_p: unit vector from p toward the viewer (perspective: toward the eye;
  // orthographic: -forward()). Inline: line passes call it per vertex.
  Vec3 toViewer(Vec3 p) const { return isPerspective() ? normalized(eye - p) : -forward(); }
  bool isPerspective() const { return projection == Projection::Perspective; }
};

// Orbit parameters around a centre: azimuth about +Y (0° looks from +Z toward
// -Z, 90° from +X), elevation above the XZ plane, distance from the centre.
Camera orbitCamera(Vec3 center, double azimuthDegrees, double elevationDegrees, double distance,
                   double fovYDegrees = 30);
// The distance at which a sphere of `radius` fills the vertical field of view
// with a margin of `margin` (1.1 = 10 % free space).
double framingDistance(double radius, double fovYDegrees, double margin = 1.1);

// World → pixel mapping for an image of width × height pixels. The vertical
// extent of the view maps onto the image height; the horizontal extent follows
// the aspect ratio.
class Projector {
 public:
  Projector(const Camera& camera, int width, int height);
  // Pixel coordinates of p (perspective divide applied).
  Vec2 toPixel(Vec3 p) const;
  // Distance of p in front of the eye along the viewing axis (> 0 in front).
  double depth(Vec3 p) const;
  // The inverse of toPixel: the ray of world points that land on `pixel`
  // (perspective: from the eye; orthographic: from the image plane through
  // the eye, along forward). `direction` is unit length.
  struct Ray {
    Vec3 origin, direction;
  };
  Ray rayThrough(Vec2 pixel) const;
  int width() const { return width_; }
  int height() const { return height_; }
  // The camera the mapping was built from (its projection decides, e.g.,
  // whether output/ cuts lines at the near plane).
  const Camera& camera() const { return camera_; }

 private:
  Camera camera_;
  Vec3 f_, r_, u_;
  int width_, height_;
  double pixelsPerUnit_;  // orthographic scale, or focal length in pixels
};

}  // namespace photic

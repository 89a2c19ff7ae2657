// Internal: a DBSC stroke as triangles with texture coordinates, and their
// rasterisation into a tile with 16 coverage samples per pixel (SPEC §5.3,
// §5.6).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "photic/core/vec.h"
#include "photic/dbsc/bspline.h"

namespace photic::style_detail {

// The coordinates a texture reads, per vertex and (interpolated) per pixel:
//   s: arc length along the centre curve from its start, in pixels (on the
//      strip the row's cumulative centre-polyline length; in a cap the row's
//      plus the offset from the end disk's centre along the end tangent, so
//      s < 0 in the start cap and s > length in the end cap);
//   u: across, in [−1, 1], the strip's u (SPEC §5.3), in a cap the offset's
//      component along the left normal over the end radius;
//   e: in a cap the offset's component along the outward tangent over the
//      end radius (0 on the strip), so ρ = √(u² + e²) is the fraction of the
//      way from the centre line to the boundary everywhere.
// In a cap these are linear in the position, so interpolating them over the
// fan's triangles is exact.
struct TextureCoords {
  float s = 0, u = 0, e = 0;
};

struct PreparedStroke {
  std::vector<Vec2> positions;
  std::vector<TextureCoords> coords;
  std::vector<int> triangles;  // index triples
  double length = 0;           // the centre polyline's length, pixels
  double radius = 0;           // the mean radius over the strip's rows (or the disk's), pixels
  double minX = 0, minY = 0, maxX = -1, maxY = -1;  // the triangles' bounding box
};

// triangulate(curve, tolerance) with the coordinates above.
PreparedStroke prepareStroke(const DiskBSpline& curve, double tolerance);

// One stroke rasterised over a region of pixels (a tile and its margin):
// per pixel the 16-bit mask of covered samples (sample i of pixel (x, y) at
// (x + (i + 0.5) / 16, y + (kSampleRow[i] + 0.5) / 16), bit i), the union of
// every triangle drawn into it, and the coordinates at the pixel centre.
// The pattern has one sample in each row and column of a 16 × 16 sub-grid
// (16 coverage levels for horizontal and vertical edges, unlike a 4 × 4
// grid's 4), the permutation chosen by a search for the smallest area error
// of straight bands 2–5 px wide at angles 0°–90° (at most 1.6 %; a regular
// 4 × 4 grid errs by 6 % at 45°).
inline constexpr int kSampleRow[16] = {13, 10, 11, 8, 3, 6, 5, 7, 12, 15, 4, 1, 2, 9, 0, 14};
class StrokeTile {
 public:
  StrokeTile(int x0, int y0, int width, int height);
  void draw(const PreparedStroke& stroke, int triangle);
  // Forget everything drawn since the last clear (only the touched pixels).
  void clear();

  bool empty() const { return touchedMaxX_ < touchedMinX_; }
  // The touched region, in pixels of the drawing, inclusive.
  int minX() const { return x0_ + touchedMinX_; }
  int maxX() const { return x0_ + touchedMaxX_; }
  int minY() const { return y0_ + touchedMinY_; }
  int maxY() const { return y0_ + touchedMaxY_; }
  // Pixels of the drawing; outside the region: nothing covered.
  bool inside(int x, int y) const { return x >= x0_ && y >= y0_ && x < x0_ + width_ && y < y0_ + height_; }
  std::uint16_t mask(int x, int y) const { return inside(x, y) ? mask_[index(x, y)] : 0; }
  double coverage(int x, int y) const;
  const TextureCoords& coords(int x, int y) const { return coords_[index(x, y)]; }

 private:
  std::size_t index(int x, int y) const { return std::size_t(y - y0_) * std::size_t(width_) + std::size_t(x - x0_); }
  int x0_, y0_, width_, height_;
  std::vector<std::uint16_t> mask_;
  std::vector<TextureCoords> coords_;
  // Where a pixel's coordinates came from: 0 none, 1 a triangle that covers
  // some of its samples (extrapolated to the centre, clamped into the
  // triangle), 2 a triangle holding the centre. A higher source replaces a
  // lower one; among equals the first drawn stays (deterministic).
  std::vector<std::uint8_t> source_;
  int touchedMinX_, touchedMinY_, touchedMaxX_, touchedMaxY_;
};

}  // namespace photic::style_detail

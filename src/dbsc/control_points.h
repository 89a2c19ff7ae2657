// Control disks as points (x, y, r) of R³ (SPEC §5.1): every algorithm of the
// NURBS Book then applies to the centre and the radius at once.
#pragma once
#include <vector>

#include "photic/core/vec.h"
#include "photic/dbsc/bspline.h"

namespace photic::dbsc_detail {

// evaluate() without validate(), for callers that validated once and then
// evaluate many times (the outline).
DiskPoint evaluateValid(const DiskBSpline& curve, double t);

inline Vec3 lift(const Disk& d) { return {d.centre.x, d.centre.y, d.radius}; }
inline Disk drop(Vec3 v) { return {{v.x, v.y}, v.z}; }

inline std::vector<Vec3> lift(const std::vector<Disk>& disks) {
  std::vector<Vec3> out;
  out.reserve(disks.size());
  for (const Disk& d : disks) out.push_back(lift(d));
  return out;
}
inline std::vector<Disk> drop(const std::vector<Vec3>& points) {
  std::vector<Disk> out;
  out.reserve(points.size());
  for (Vec3 v : points) out.push_back(drop(v));
  return out;
}

}  // namespace photic::dbsc_detail

// The unit-bounding-sphere normalisation that loadMesh applies, so that all
// tolerances and default radii downstream can be stated in normalised units.
#include <algorithm>
#include <cmath>

#include "photic/mesh/load.h"

namespace photic {

MeshTransform unitSphereTransform(const TriMesh& mesh) {
  MeshTransform t;
  if (mesh.positions.empty()) return t;
  Vec3 lo = mesh.positions.front(), hi = lo;
  for (const Vec3& p : mesh.positions) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  t.center = (lo + hi) * 0.5;
  double r2 = 0;
  for (const Vec3& p : mesh.positions) r2 = std::max(r2, squaredNorm(p - t.center));
  // A single point (or all points equal) has no extent: keep scale 1 rather
  // than divide by zero; cleaning never produces such a mesh.
  t.scale = r2 > 0 ? 1.0 / std::sqrt(r2) : 1.0;
  return t;
}

void applyTransform(TriMesh& mesh, const MeshTransform& t) {
  for (Vec3& p : mesh.positions) p = t.toNormalized(p);
}

}  // namespace photic

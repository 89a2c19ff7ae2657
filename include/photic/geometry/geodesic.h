// Surface regions for auxiliary lights (SPEC 1.2: each light is bound to a
// region S̄ of vertices): geodesic discs and ring growth. Distances run along
// mesh edges (Dijkstra), seeded exactly from a point inside a face, which
// overestimates the true geodesic distance by at most a few per cent on
// regular meshes — enough for choosing a region by a radius.
#pragma once
#include <vector>

#include "photic/core/vec.h"

namespace photic {

class Geometry;

// A point on the surface: face index and barycentric weights of its corners.
struct SurfacePoint {
  int face = -1;
  Vec3 barycentric{1.0 / 3, 1.0 / 3, 1.0 / 3};
};

// Edge-path distance from `source` to every vertex (working-space units),
// +infinity beyond maxDistance (the search stops there). Throws
// ParameterError for a face index out of range.
std::vector<double> geodesicDistances(const Geometry& geometry, const SurfacePoint& source, double maxDistance);

// The vertices within `radius` of `center`, sorted by index. Never empty for
// a valid face: the nearest corner is always included.
std::vector<int> geodesicDisc(const Geometry& geometry, const SurfacePoint& center, double radius);

// Adds (rings > 0) or removes (rings < 0) |rings| one-rings at the border of
// a vertex set; the result is sorted and unique. A region narrower than the
// rings removed comes back empty (callers say so). Throws ParameterError for
// vertex ids out of range.
std::vector<int> growRegion(const Geometry& geometry, const std::vector<int>& region, int rings);

}  // namespace photic

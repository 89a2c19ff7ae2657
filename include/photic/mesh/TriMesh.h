// The triangle mesh every later stage reads: an indexed face set, nothing else.
// Connectivity and geometric quantities live in geometry::Geometry, computed on
// demand, so this struct stays a plain value that tests can build by hand.
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "photic/core/vec.h"

namespace photic {

struct TriMesh {
  std::vector<Vec3> positions;
  // Counter-clockwise corners seen from outside (right-hand rule gives N_T).
  std::vector<std::array<int, 3>> faces;

  std::size_t vertexCount() const { return positions.size(); }
  std::size_t faceCount() const { return faces.size(); }
};

// Maps model coordinates (as in the file) to the normalised working space in
// which the mesh fits the unit bounding sphere: normalised = (model - center) * scale.
struct MeshTransform {
  Vec3 center{0, 0, 0};
  double scale = 1.0;

  Vec3 toNormalized(Vec3 model) const { return (model - center) * scale; }
  Vec3 toModel(Vec3 normalized) const { return normalized / scale + center; }
  // Lengths: normalised length / scale = model length.
  double lengthToModel(double normalizedLength) const { return normalizedLength / scale; }
  double lengthToNormalized(double modelLength) const { return modelLength * scale; }
};

}  // namespace photic

// Builders behind Geometry's caches; internal to src/geometry.
#pragma once
#include <array>
#include <vector>

#include "photic/geometry/Geometry.h"

namespace photic::detail {

MeshTopology buildTopology(const TriMesh& mesh);

// Meyer et al. 2003 mixed Voronoi split of one triangle's area among its corners.
std::array<double, 3> mixedVoronoiCornerAreas(Vec3 p0, Vec3 p1, Vec3 p2);

// Rotates v (a vector in the plane with normal `from`) into the plane with
// normal `to`, about the axis from × to (Rusinkiewicz 2004's change of frame).
Vec3 rotateIntoPlane(Vec3 v, Vec3 from, Vec3 to);

VertexGradientOperator buildVertexGradientOperator(const TriMesh& mesh, const MeshTopology& topo,
                                                   const std::vector<Vec3>& faceNormals,
                                                   const std::vector<double>& faceAreas,
                                                   const std::vector<Vec3>& vertexNormals,
                                                   const TangentFrames& frames,
                                                   const std::vector<std::array<double, 3>>& cornerAreas,
                                                   const std::vector<double>& vertexAreas);

// Rusinkiewicz 2004 per-vertex shape operator (curvature.h).
Curvatures estimateCurvatures(const TriMesh& mesh, const MeshTopology& topo, const std::vector<Vec3>& faceNormals,
                              const std::vector<Vec3>& vertexNormals, const TangentFrames& frames,
                              const std::vector<std::array<double, 3>>& cornerAreas,
                              const std::vector<double>& vertexAreas);

// Rusinkiewicz 2004 per-vertex curvature derivative tensor of `curvatures`
// (given in `frames`), curvature.h.
CurvatureDerivatives estimateCurvatureDerivatives(const TriMesh& mesh, const MeshTopology& topo,
                                                  const std::vector<Vec3>& faceNormals,
                                                  const std::vector<Vec3>& vertexNormals, const TangentFrames& frames,
                                                  const std::vector<std::array<double, 3>>& cornerAreas,
                                                  const std::vector<double>& vertexAreas,
                                                  const Curvatures& curvatures);

// SPEC 1.5 bilateral filter of the normal field over Euclidean balls of `radius`
// grown through mesh neighbours.
std::vector<Vec3> bilateralSmoothNormals(const TriMesh& mesh, const MeshTopology& topo,
                                         const std::vector<Vec3>& normals, double radius);

}  // namespace photic::detail

// Internal to src/geometry: the pieces the geometry image is built from
// (SPEC §1.6, docs/geometry-images.md): a face set grown so it stays a
// topological disk (charts and their margins), and the least-squares
// conformal map of a submesh in local vertex numbering.
#pragma once
#include <array>
#include <cstdint>
#include <cstddef>
#include <vector>

#include "photic/geometry/Geometry.h"

namespace photic::detail {

// A face set that grows one face at a time and stays a topological disk.
// A face may join when it shares exactly one edge with the set and its third
// vertex is not yet a vertex of the set (a triangle glued along one boundary
// edge), or when it shares two edges and fills the last gap around their
// common vertex (that vertex becomes interior). A face sharing three edges
// would close the surface and never joins. Each step keeps one boundary loop
// and Euler characteristic 1, so the set is a disk on a surface of any genus.
// clear() resets only what the last set touched, so one grower serves many
// sets on a large mesh.
class DiskGrower {
 public:
  DiskGrower(const TriMesh& mesh, const MeshTopology& topology);

  void clear();
  bool empty() const { return faces_.empty(); }
  bool contains(int face) const { return inSet_[face] != 0; }
  // Whether `face` (not in the set) keeps the set a disk; any face may seed an empty set.
  bool canJoin(int face) const;
  // Adds `face` without a check (callers test canJoin, or add a set known to be a disk).
  void add(int face);
  // The faces in the order they were added.
  const std::vector<int>& faces() const { return faces_; }
  // The faces outside the set that share a vertex with it, ascending.
  std::vector<int> touchingFaces() const;
  // The face across edge `corner` (corner → corner+1) of `face`, -1 on the mesh boundary.
  int neighbour(int face, int corner) const;

 private:
  const TriMesh& mesh_;
  const MeshTopology& topology_;
  std::vector<std::uint8_t> inSet_;  // per face
  std::vector<int> vertexUse_;       // per vertex: faces of the set at it
  std::vector<int> faces_, vertices_;
};

// The region growing behind diskCharts: per face its chart, per chart its
// seed face (the axis of its normal cone, dot(n, axis) >= cosine). Charts
// under 0.1 % of the mesh's area are dissolved into their neighbours, which
// take those faces whatever their normals, so a few faces lie outside their
// chart's cone (charts.cpp says why).
struct ChartGrowth {
  std::vector<int> chart, seed;
};
ChartGrowth growCharts(const TriMesh& mesh, const MeshTopology& topology, const std::vector<Vec3>& faceNormals,
                       double cosine);

// A chart cut in two at the median of `key` (one value per face, in the
// order of `faces`), each half then cut into disks by the disk rule alone
// (seeds in face order); the pieces, each ascending.
std::vector<std::vector<int>> halveChart(DiskGrower& grower, const std::vector<int>& faces,
                                         const std::vector<double>& key);

// A submesh in its own vertex numbering.
struct LocalMesh {
  std::vector<int> vertices;                  // local → mesh vertex, ascending
  std::vector<std::array<int, 3>> triangles;  // local corners, in the faces' order
};
LocalMesh localMesh(const TriMesh& mesh, const std::vector<int>& faces);

// Least-squares conformal map (Lévy et al. 2002) of a disk-topology submesh:
// per local vertex its (u, v). See leastSquaresConformalMap. The triangles
// from index `lightFrom` on weigh `lightWeight` in the energy (a chart's
// margin, so it follows the chart instead of bending it).
std::vector<Vec2> conformalMap(const std::vector<Vec3>& positions, const LocalMesh& local,
                               std::size_t lightFrom = SIZE_MAX, double lightWeight = 1);

}  // namespace photic::detail

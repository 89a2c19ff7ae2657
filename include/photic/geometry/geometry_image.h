// Geometry images (SPEC §1.6; Gu, Gortler & Hoppe 2002; Praun & Hoppe's
// charts): the surface cut into disk-topology charts, each flattened by a
// conformal map (least-squares conformal maps, Lévy et al. 2002) and
// resampled onto a regular grid of texels that store position and normal,
// so derivatives become finite differences on the grid (lines/
// pel_geometry_image.h).
#pragma once
#include <cstdint>
#include <vector>

#include "photic/core/vec.h"
#include "photic/mesh/TriMesh.h"

namespace photic {

struct MeshTopology;

// One chart's grid. Texels are row-major, t = y * width + x; texel (x, y)
// samples the flattened chart at its centre (x + 0.5, y + 0.5) in texel
// units. The chart is grown by a margin of neighbouring faces before it is
// flattened, so the grid's finite differences reach across the chart's
// boundary; `own` marks the texels of the chart's own faces, where lines
// are kept, so neighbouring charts' lines meet at their common boundary.
struct GeometryImageChart {
  int width = 0, height = 0;
  std::vector<Vec3> position;      // working space; on the mesh (barycentric in `face`)
  std::vector<Vec3> normal;        // unit, interpolated vertex normals
  // σ = sqrt(dA_3D / dA_2D): working-space length per texel length. Per
  // vertex over the flattened faces around it, interpolated barycentrically,
  // so it varies smoothly across edges (a per-face σ would jump at each).
  std::vector<float> scale;
  std::vector<int> face;           // the mesh face under the texel centre; -1: no face (invalid texel)
  std::vector<Vec3> barycentric;   // of the texel centre in `face`
  std::vector<std::uint8_t> own;   // 1: `face` belongs to this chart
  std::vector<int> faces;          // the chart's own faces

  bool valid(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height && face[std::size_t(y) * width + x] >= 0; }
};

struct GeometryImageOptions {
  // N: the charts' texels add up to about N² (each chart's grid in
  // proportion to its area); 0: automatic, N = 3 sqrt(#vertices) clamped
  // to [128, 2048] (SPEC §1.6: c sqrt(V), c in 2..5).
  int resolution = 0;
  // A chart grows while its faces' normals stay within this angle of the
  // seed's: low distortion for the conformal map.
  double maxNormalDeviationDegrees = 60;
  // Rings of neighbouring faces added around each chart (kept a disk).
  int marginRings = 2;
};

struct GeometryImage {
  int resolution = 0;             // the N used
  double texelSize = 0;           // mean working-space length of a texel edge
  // diskCharts' charts, those whose flattened map stretched some face's
  // area over 3 times the chart's mean cut further (src/geometry/
  // geometry_image.cpp), in the order of the charts they came from.
  std::vector<GeometryImageChart> charts;
  std::vector<int> faceChart;     // per mesh face, the chart that owns it
};

// The resolution an automatic option gives a mesh of `vertexCount` vertices.
int automaticGeometryImageResolution(std::size_t vertexCount);

// Charts: connected face sets, each a topological disk (grown face by face,
// a face joining only where it keeps the set a disk), covering every face
// once. Returns per face its chart index. Each chart grows from a seed (the
// first face no chart holds yet) while its faces' normals stay within the
// cone; charts under 0.1 % of the mesh's area are then dissolved into their
// neighbours whatever the normals (on scanned meshes they are faces with
// noisy normals), so a few faces lie outside their chart's cone.
std::vector<int> diskCharts(const TriMesh& mesh, const MeshTopology& topology, const std::vector<Vec3>& faceNormals,
                            double maxNormalDeviationDegrees);

// Least-squares conformal map of a disk-topology submesh (faces given as
// indices into mesh.faces): per mesh vertex its (u, v), for the vertices
// the faces use (others NaN). The two boundary vertices farthest apart are
// pinned at (0, 0) and (d, 0), d their 3D distance; faces come out
// counter-clockwise.
std::vector<Vec2> leastSquaresConformalMap(const TriMesh& mesh, const std::vector<int>& faces);

// The whole construction: charts, margins, maps, resampling. Margin faces
// weigh 0.1 in the conformal energy, so they follow the chart's own map.
GeometryImage geometryImage(const TriMesh& mesh, const MeshTopology& topology, const std::vector<Vec3>& faceNormals,
                            const std::vector<Vec3>& vertexNormals, const GeometryImageOptions& options = {});

}  // namespace photic

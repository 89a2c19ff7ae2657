// Geometric quantities of a triangle mesh, each computed on first use and
// cached (as trimesh2's need_*() / geometry-central's require*()), so callers
// never order precomputation by hand. SPEC 1.4, 1.5.
//
// Thread safety: the lazily computed caches are guarded by std::call_once, so a
// const Geometry may be shared between threads.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "photic/geometry/GradientOperator.h"
#include "photic/geometry/curvature.h"
#include "photic/geometry/geometry_image.h"
#include "photic/mesh/TriMesh.h"

namespace photic {

// Undirected edges and their incidences.
struct MeshTopology {
  // Edge e joins edgeVertices[e][0] < edgeVertices[e][1].
  std::vector<std::array<int, 2>> edgeVertices;
  // The one or two faces of edge e; edgeFaces[e][1] == -1 on the boundary.
  std::vector<std::array<int, 2>> edgeFaces;
  // faceEdges[f][i] is the edge from corner i to corner (i+1)%3.
  std::vector<std::array<int, 3>> faceEdges;
  // The wings of edge e: edgeWings[e][2s], [2s+1] are the other two edges of
  // face edgeFaces[e][s], in faceEdges order (-1 where there is no face). A
  // tracer that follows a curve from edge to edge reads them in edge order
  // instead of looking up faces scattered over the mesh.
  std::vector<std::array<int, 4>> edgeWings;
  // Faces around each vertex, CSR: vertexFaces[vertexFaceStart[v] .. vertexFaceStart[v+1]).
  std::vector<int> vertexFaceStart, vertexFaces;
  // Vertex one-ring neighbours, CSR like vertexFaces.
  std::vector<int> vertexNeighborStart, vertexNeighbors;
  std::vector<std::uint8_t> boundaryVertex;  // 1 when the vertex lies on a boundary edge

  std::size_t edgeCount() const { return edgeVertices.size(); }
};

// Orthonormal tangent basis (u_v, w_v) per vertex, perpendicular to n_v,
// with u × w = n (right-handed).
struct TangentFrames {
  std::vector<Vec3> u, w;
};

struct GeometryOptions {
  // Bilateral normal smoothing (SPEC 1.5). smoothNormals = false keeps the raw
  // area-angle vertex normals. smoothingRadius <= 0 picks the automatic radius
  // (2 × the mean edge length).
  bool smoothNormals = false;
  double smoothingRadius = 0;
  // Gaussian smoothing of the shape operator before any curvature line is
  // extracted (rtsc's option; curvature.h smoothCurvatures): σ in mean edge
  // lengths, 0 = off. curvatures() and curvatureDerivatives() then describe
  // the smoothed surface, so every curvature line type sees the same one.
  double curvatureSmoothing = 0;
};

class Geometry {
 public:
  explicit Geometry(TriMesh mesh, GeometryOptions options = {});
  ~Geometry();
  Geometry(const Geometry&) = delete;
  Geometry& operator=(const Geometry&) = delete;

  const TriMesh& mesh() const { return mesh_; }
  const GeometryOptions& options() const { return options_; }
  std::size_t vertexCount() const { return mesh_.positions.size(); }
  std::size_t faceCount() const { return mesh_.faces.size(); }

  const MeshTopology& topology() const;
  // Unit face normals N_T (right-hand rule over the corner order).
  const std::vector<Vec3>& faceNormals() const;
  // Face areas A_T.
  const std::vector<double>& faceAreas() const;
  // Vertex normals with Max's (1999) weights, cross(e1,e2)/(|e1|²|e2|²), exact on spheres;
  // bilaterally smoothed when options().smoothNormals.
  const std::vector<Vec3>& vertexNormals() const;
  // The unsmoothed normals, whatever the options.
  const std::vector<Vec3>& rawVertexNormals() const;
  const TangentFrames& tangentFrames() const;
  // Mixed Voronoi area of each corner (Meyer et al. 2003): cornerAreas()[f][i]
  // is the part of face f closest to its corner i; non-obtuse faces use the
  // Voronoi (cotangent) split, obtuse faces A/2 at the obtuse corner, A/4 at the others.
  const std::vector<std::array<double, 3>>& cornerAreas() const;
  // Mixed Voronoi vertex areas A_v = Σ of its corner areas.
  const std::vector<double>& vertexAreas() const;
  // The weights of the curvature averaging (curvatures(), curvatureDerivatives()):
  // Rusinkiewicz 2004 weights a face's tensor at a vertex by the part of the
  // face closest to that vertex, which on an obtuse face is the Voronoi cells
  // clipped to the face, not the A/2, A/4, A/4 of the mixed areas above (the
  // same on non-obtuse faces; docs/curvature.md). Vertex sums alongside.
  const std::vector<std::array<double, 3>>& curvatureCornerAreas() const;
  const std::vector<double>& curvatureVertexAreas() const;
  // The per-face → per-vertex gradient operator of SPEC 1.4, in vertex frames.
  const VertexGradientOperator& vertexGradient() const;
  // Shape operator, principal curvatures and directions per vertex
  // (curvature.h), smoothed when GeometryOptions::curvatureSmoothing > 0.
  const Curvatures& curvatures() const;
  // Derivative tensor of curvatures() per vertex (curvature.h).
  const CurvatureDerivatives& curvatureDerivatives() const;

  // The crease edges at a dihedral angle (degrees, in (0, 180)), ascending:
  // interior edges whose two faces' normals make an angle above it,
  // N0 · N1 < cos θ; faces with a zero normal (degenerate) make no crease.
  // View-independent, so cached per angle (a per-frame caller reads the list).
  const std::vector<int>& creaseEdges(double dihedralDegrees) const;

  // The geometry image of this mesh (SPEC §1.6, geometry_image.h) at N =
  // `resolution` texels per side (0: automatic, automaticGeometryImageResolution),
  // with the default charts and margin, from faceNormals() and vertexNormals().
  // Cached per N, as creaseEdges is per angle; 0 and the automatic N share one image.
  const GeometryImage& geometryImage(int resolution) const;

  double meanEdgeLength() const;
  // The length every line trim is scaled by (docs/feature-lines.md): rtsc's
  // feature size, rtscFeatureSize(curvatures(), boundingRadius()), so a trim
  // means what the same threshold means in rtsc.
  double featureSize() const;
  // Radius of the bounding sphere around the bounding-box centre.
  double boundingRadius() const;
  Vec3 boundingCenter() const;
  // The automatic bilateral smoothing radius (2 × mean edge length).
  double defaultSmoothingRadius() const;

 private:
  struct Cache;
  TriMesh mesh_;
  GeometryOptions options_;
  std::unique_ptr<Cache> cache_;
};

}  // namespace photic

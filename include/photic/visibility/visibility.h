// Hidden-line removal in object space (SPEC 3): visibility is decided per line
// sample by a ray from the sample toward the viewer against the mesh, and
// polylines are split where it changes, the split point located by bisection
// along the segment. The result is a vector result, independent of any image
// resolution.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "photic/core/Camera.h"
#include "photic/lines/LineSet.h"
#include "photic/mesh/TriMesh.h"

namespace photic {

// How a line sample is tested (SPEC 3; docs/visibility.md). A line lies on
// the smooth surface the line stages compute on (interpolated normals), not
// on the flat faces: near n·v = 0 the faces around a sample can stand
// between it and the viewer although the smooth surface faces the viewer
// there. So the ray starts `lift` × the local edge length off the surface
// along the sample's smooth normal, on the viewer's side (the sign of n·v);
// the faces stray from the smooth surface by less than that.
struct SurfaceTest {
  double lift = 0.05;
  // Contours, boundaries and creases, where n·v is 0 or the surface has two
  // sides or normals: on an open surface the sample is visible when it is
  // seen from either side.
  bool eitherSide = false;
  // Lines along mesh edges (creases, boundaries, mesh contours): a sample
  // lies on the edge's one or two faces, and the ray starts into the wedge
  // between them that the viewer looks through (one ray; on a closed solid
  // a sample seen through the inside is hidden). Samples that lie on no
  // edge of their face are tested as above. Samples marked
  // LineVertex::alongEdge are tested this way whatever this flag says (the
  // smooth contours' pieces on creases, docs/visibility.md).
  bool alongEdges = false;
  // The edge length for samples whose face is unknown (LineVertex::face out
  // of range).
  double fallbackEdgeLength = 0;
  // Ridges and valleys: on a closed, consistently oriented component, a
  // sample whose face turns away from the viewer at all three corners (n·v
  // <= 0 toward the outside, each corner with its own smooth normal from
  // vertexNormals and its own view direction) is hidden without a ray, as
  // rtsc's back-face culling of ridges hides it. The faces that straddle
  // the contour stay, so lines just past a rim are still tested by rays
  // (docs/visibility.md). Needs vertexNormals (per vertex of the tester's
  // mesh); without them nothing is culled.
  bool cullBackFaces = false;
  const std::vector<Vec3>* vertexNormals = nullptr;
};

// A ray-casting acceleration structure over the mesh (Embree BVH), built once
// per mesh and shared by every frame. Thread-safe for queries.
class OcclusionTester {
 public:
  explicit OcclusionTester(const TriMesh& mesh);
  ~OcclusionTester();
  OcclusionTester(const OcclusionTester&) = delete;
  OcclusionTester& operator=(const OcclusionTester&) = delete;

  // True when nothing of the mesh lies on the segment from p (excluding the
  // first `offset` of it) to the viewer: the eye for perspective cameras, to
  // infinity along -forward for orthographic ones.
  bool visible(Vec3 p, const Camera& camera, double offset) const;
  // The same test for many samples at once (result[i] = 1 when points[i] is
  // visible); neighbouring samples share traversal work. result.size() must be
  // at least points.size().
  void visible(std::span<const Vec3> points, const Camera& camera, double offset,
               std::span<std::uint8_t> result) const;

  // Line samples on the surface (position, smooth normal, face), tested as
  // SurfaceTest says. On a closed, consistently oriented component a sample
  // whose smooth normal faces away from the viewer looks into the solid and
  // is hidden without a ray (not with eitherSide).
  bool visible(const LineVertex& sample, const Camera& camera, const SurfaceTest& test) const;
  void visible(std::span<const LineVertex> samples, const Camera& camera, const SurfaceTest& test,
               std::span<std::uint8_t> result) const;

  // The longest edge of `face`: the local scale of the mesh.
  double localEdgeLength(int face) const;
  // +1 (-1) where `face` lies on a closed, consistently oriented component
  // whose normals point out of (into) the solid it bounds, 0 elsewhere.
  int closedOrientation(int face) const;

  // The first surface point along origin + t·direction, t > 0 (picking).
  struct Hit {
    int face = -1;
    Vec3 barycentric;  // weights of the face's corners 0, 1, 2
    Vec3 position;
    double t = 0;
  };
  std::optional<Hit> intersect(Vec3 origin, Vec3 direction) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct VisibilityParameters {
  // SurfaceTest::lift (× the local edge length) for every line type except
  // smooth contours, which lie on the visibility boundary (SPEC 3) and use
  // contourOffset. The outline check of docs/visibility.md chose the values.
  double offset = 0.05;
  double contourOffset = 0.05;
  // Bisection steps that place a visibility change along a segment
  // (each halves the uncertainty).
  int refinementSteps = 10;

  bool operator==(const VisibilityParameters&) const = default;
};

// Where a visible or hidden piece comes from, so that later stages (chaining,
// resampling, weighting strokes) need not go back to 3D: the index of its
// source polyline in the LineSet and the arc length along that source
// (working space, from the source's first vertex) at the piece's first
// vertex. Per-vertex arc lengths and depths follow exactly from these and the
// piece (pieceOrigin below); splitByVisibility does not store them, as
// filling two arrays per piece cost 40-70 % of its time (docs/performance.md).
struct PieceSource {
  std::size_t source = 0;
  double startArcLength = 0;
};

struct VisibleLines {
  LineType type = LineType::Pel;
  std::vector<Polyline> visible;
  std::vector<Polyline> hidden;
  // Parallel to visible and hidden: source[i] describes piece i.
  std::vector<PieceSource> visibleSource;
  std::vector<PieceSource> hiddenSource;
};

// A piece's per-vertex arc length along its source (increasing along the
// piece; on a closed source a piece that runs past the source's first vertex
// continues beyond the loop's length, so take it modulo that length for the
// position) and depth, the view distance (viewDepth).
struct PieceOrigin {
  std::size_t source = 0;
  std::vector<double> arcLength;
  std::vector<double> depth;
};
PieceOrigin pieceOrigin(const Polyline& piece, const PieceSource& source, const Camera& camera);

// The view distance of p (PieceOrigin::depth): perspective, to the eye;
// orthographic, along the viewing axis from the eye's plane.
double viewDepth(const Camera& camera, Vec3 p);

// Splits every polyline into maximal visible and hidden pieces. Pieces keep the
// per-vertex attributes (interpolated at split points), the source line's
// strength and their source (PieceSource). meanEdgeLength is the fallback edge length of samples without a
// face. Deterministic for any thread count.
// vertexNormals (the smooth per-vertex normals of the tester's mesh, when
// given) enable the back-face culling of ridges and valleys (SurfaceTest).
VisibleLines splitByVisibility(const LineSet& lines, const OcclusionTester& tester, const Camera& camera,
                               double meanEdgeLength, const VisibilityParameters& params = {},
                               const std::vector<Vec3>* vertexNormals = nullptr);

}  // namespace photic

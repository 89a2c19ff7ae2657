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

#include "photic/lighting/Camera.h"
#include "photic/lines/LineSet.h"
#include "photic/mesh/TriMesh.h"

namespace photic {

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
  // The ray starts this far (× the mesh's mean edge length) toward the viewer,
  // the epsilon offset that keeps a line from being hidden by the very
  // surface it lies on. Contours sit on the visibility boundary and use
  // contourOffset, which is larger.
  double offset = 0.5;
  double contourOffset = 1.0;
  // Bisection steps that place a visibility change along a segment
  // (each halves the uncertainty).
  int refinementSteps = 10;
};

struct VisibleLines {
  LineType type = LineType::Pel;
  std::vector<Polyline> visible;
  std::vector<Polyline> hidden;
};

// Splits every polyline into maximal visible and hidden pieces. Pieces keep the
// per-vertex attributes (interpolated at split points) and the source line's
// strength. Deterministic for any thread count.
VisibleLines splitByVisibility(const LineSet& lines, const OcclusionTester& tester, const Camera& camera,
                               double meanEdgeLength, const VisibilityParameters& params = {});

}  // namespace photic

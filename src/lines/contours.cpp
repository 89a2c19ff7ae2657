// Occluding contours (SPEC 2, first rows of the table).
#include "edge_pass.h"
#include "photic/lines/contours.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "photic/core/error.h"
#include "photic/geometry/Geometry.h"
#include "photic/lines/trace.h"
#include "edge_chains.h"
#include "zero_set_buffers.h"

namespace photic {

namespace {

// +1 when face f's normal faces the viewer at its centroid, -1 else
// (N_T · v_p, SPEC 2's test for contours on meshes).
struct FaceFacing {
  const std::vector<Vec3>& FN;
  const std::vector<Vec3>& P;
  const std::vector<std::array<int, 3>>& faces;
  const Camera& camera;

  FaceFacing(const Geometry& geometry, const Camera& camera)
      : FN(geometry.faceNormals()), P(geometry.mesh().positions), faces(geometry.mesh().faces), camera(camera) {}
  std::int8_t operator()(std::size_t f) const {
    const Vec3 c = (P[faces[f][0]] + P[faces[f][1]] + P[faces[f][2]]) / 3.0;
    return dot(FN[f], camera.toViewer(c)) > 0 ? 1 : -1;
  }
};

// FaceFacing of every face.
std::vector<std::int8_t> faceFacing(const Geometry& geometry, const Camera& camera) {
  const FaceFacing facing(geometry, camera);
  std::vector<std::int8_t> front(facing.faces.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, front.size(), 8192), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t f = r.begin(); f < r.end(); ++f) front[f] = facing(f);
  });
  return front;
}

// The part of the contour generator that runs along creases (SPEC 2: the
// contour of a piecewise smooth surface; ContourParameters::onCreases):
// crease edges (Geometry::creaseEdges, the crease lines' test) whose two faces face
// opposite ways, chained along the creases. They are polylines of their own
// rather than joined to the zero crossings: those form closed loops on a
// closed mesh (the zero set of a piecewise linear field), which pass the
// crease where the averaged normals put them and have no ends to join.
std::vector<Polyline> creaseContours(const Geometry& geometry, const Camera& camera, double degrees) {
  if (!(degrees > 0 && degrees < 180))
    throw ParameterError("contours: crease angle " + std::to_string(degrees) + " is outside (0, 180) degrees");
  const auto& topo = geometry.topology();
  // The crease edges are view-independent and cached by the geometry; per
  // frame only they are tested for facing: facing every face was a third to
  // a half of a contours frame, the crease test of every edge a tenth
  // (docs/performance.md, issue 8).
  const FaceFacing facing(geometry, camera);
  std::vector<int> edges;
  for (int e : geometry.creaseEdges(degrees))
    if (facing(topo.edgeFaces[e][0]) != facing(topo.edgeFaces[e][1])) edges.push_back(e);
  // Chains of marked edges carry alongEdge on every vertex (edge_chains.cpp).
  return detail::chainMarkedEdges(geometry, edges);
}

}  // namespace

LineSet smoothContours(const Geometry& geometry, const Camera& camera, const ContourParameters& params,
                       LineWorkspace* workspace) {
  LineWorkspace local;
  LineWorkspace::Buffers& ws = detail::zeroSetBuffers(workspace, local);
  const auto& P = geometry.mesh().positions;
  const auto& N = geometry.vertexNormals();
  const Curvatures* K = params.radialCurvatureTest ? &geometry.curvatures() : nullptr;
  const TangentFrames* frames = K ? &geometry.tangentFrames() : nullptr;
  auto& ndotv = ws.ndotv;
  auto& radial = ws.radial;
  auto& code = ws.code;
  ndotv.resize(P.size());
  radial.resize(K ? P.size() : 0);
  code.resize(P.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, P.size(), 4096), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v < r.end(); ++v) {
      const Vec3 view = camera.toViewer(P[v]);
      ndotv[v] = dot(N[v], view);
      code[v] = detail::signCode(ndotv[v], true);
      if (!K) continue;
      // II(w, w) = κ_r sin²θ: the sign of κ_r without dividing by |w|.
      const double a = dot(view, frames->u[v]), b = dot(view, frames->w[v]);
      radial[v] = K->e[v] * a * a + 2 * K->f[v] * a * b + K->g[v] * b * b;
    }
  });
  EdgeCrossings& x = ws.crossings;
  auto candidate = [&](int a, int b) { return detail::mayCross(code, a, b); };
  detail::crossCandidateEdges(geometry, x, candidate, [&](int a, int b, double& density) {
    density = 1;
    const float t = zeroCrossing(ndotv[a], ndotv[b]);
    if (t < 0 || !K) return t;
    return (1 - t) * radial[a] + t * radial[b] >= 0 ? t : -1.f;
  });
  LineSet out;
  out.type = LineType::Contour;
  out.lines = traceEdgeCrossings(geometry, x, std::nullopt, &ws.trace).lines;
  if (params.onCreases)
    for (Polyline& line : creaseContours(geometry, camera, params.creaseDegrees)) {
      line.strength = polylineLength(line);  // density 1, as for the zero crossings
      out.lines.push_back(std::move(line));
    }
  return out;
}

LineSet meshContours(const Geometry& geometry, const Camera& camera) {
  const auto& topo = geometry.topology();
  const std::vector<std::int8_t> front = faceFacing(geometry, camera);
  std::vector<std::uint8_t> marked(topo.edgeCount(), 0);
  for (std::size_t e = 0; e < topo.edgeCount(); ++e) {
    const auto& ef = topo.edgeFaces[e];
    marked[e] = ef[1] >= 0 && front[ef[0]] != front[ef[1]];
  }
  return detail::markedEdgeLines(geometry, detail::markedEdges(marked), LineType::MeshContour);
}

}  // namespace photic

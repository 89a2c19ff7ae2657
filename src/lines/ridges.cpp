// Ridges, valleys and curvature zero sets (SPEC 2; docs/curvature.md).
#include "edge_pass.h"
#include "photic/lines/ridges.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include "../core/parallel.h"
#include "photic/geometry/Geometry.h"
#include "photic/lines/trace.h"

namespace photic {

using detail::parallelFor;

namespace {
// Ridges of the surface oriented by `sign` (+1 as given, -1 with normals
// reversed, which turns valleys into ridges). Under reversal κ → -κ and
// C → -C, so the reversed κ_max is -κ_min with direction d2 and the reversed
// e_max is -C(d2, d2, d2).
LineSet extremalLines(const Geometry& geometry, const RidgeParameters& params, double sign, LineType type) {
  // Smoothing, when asked, is the geometry's (GeometryOptions::curvatureSmoothing).
  const Curvatures* K = &geometry.curvatures();
  const CurvatureDerivatives* C = &geometry.curvatureDerivatives();
  const auto& frames = geometry.tangentFrames();
  const auto& P = geometry.mesh().positions;
  const std::size_t V = P.size();

  // Per vertex: κ_max (of the oriented surface), whether a ridge may pass
  // (κ_max > |κ_min|), t_max and e_max = C(t_max, t_max, t_max).
  std::vector<double> kmax(V), emax(V);
  std::vector<Vec3> tmax(V);
  std::vector<std::uint8_t> possible(V);
  parallelFor(V, 2048, [&](std::size_t v) {
    const bool ridge = sign > 0;
    const double hi = ridge ? K->k1[v] : -K->k2[v], lo = ridge ? K->k2[v] : -K->k1[v];
    const Vec3 t = ridge ? K->d1[v] : K->d2[v];
    kmax[v] = hi;
    tmax[v] = t;
    possible[v] = hi > std::abs(lo);
    emax[v] = sign * C->cubic(v, dot(t, frames.u[v]), dot(t, frames.w[v]));
  });

  const double minCurvature = params.trim > 0 ? params.trim / geometry.featureSize() : 0.0;
  EdgeCrossings x;
  detail::crossEdgesTrimmedPerSegment(geometry, x, [&](int a, int b, double& density, bool& strong) {
    if (!(possible[a] && possible[b])) return -1.f;
    // t_max is a line field: its sign is arbitrary per vertex. Flip b's so
    // both ends agree before comparing e values (e is odd in t).
    Vec3 tb = tmax[b];
    double eb = emax[b];
    if (dot(tmax[a], tb) < 0) {
      tb = -tb;
      eb = -eb;
    }
    const double ea = emax[a];
    const float t = zeroCrossing(ea, eb);
    if (t < 0) return t;
    // A maximum, not a minimum, of κ_max along t: e t is the direction in
    // which κ_max rises, and at a maximum between a and b it points from an
    // end toward the other. rtsc's test (Ohtake et al.'s flavour check) asks
    // this of either end, not of both: at a and b t_max often turns across
    // the edge, and asking it of the mean direction (as before) lost 1 in 3
    // of rtsc's ridge pixels on hand, 1 in 15 on femur
    // (docs/rtsc-agreement.md).
    const Vec3 d = P[b] - P[a];
    if (!(ea * dot(tmax[a], d) > 0 || eb * dot(tb, d) < 0)) return -1.f;
    const double k = (1 - t) * kmax[a] + t * kmax[b];
    density = std::abs(k);
    strong = k >= minCurvature;
    return t;
  });
  return lineSetOf(type, traceEdgeCrossings(geometry, x, params.threshold));
}

// Zero set of a per-vertex scalar, strength = length.
LineSet zeroSet(const Geometry& geometry, const std::vector<double>& value, LineType type) {
  EdgeCrossings x;
  detail::crossEdges(geometry, x, [&](int a, int b, double& density) {
    density = 1;
    return zeroCrossing(value[a], value[b]);
  });
  return lineSetOf(type, traceEdgeCrossings(geometry, x));
}
}  // namespace

LineSet ridges(const Geometry& geometry, const RidgeParameters& params) {
  return extremalLines(geometry, params, +1, LineType::Ridge);
}

LineSet valleys(const Geometry& geometry, const RidgeParameters& params) {
  return extremalLines(geometry, params, -1, LineType::Valley);
}

LineSet meanCurvatureZeros(const Geometry& geometry) {
  const auto& K = geometry.curvatures();
  std::vector<double> H(geometry.vertexCount());
  parallelFor(H.size(), 4096, [&](std::size_t v) { H[v] = K.mean(v); });
  return zeroSet(geometry, H, LineType::MeanCurvatureZero);
}

LineSet gaussianCurvatureZeros(const Geometry& geometry) {
  const auto& K = geometry.curvatures();
  std::vector<double> G(geometry.vertexCount());
  parallelFor(G.size(), 4096, [&](std::size_t v) { G[v] = K.gaussian(v); });
  return zeroSet(geometry, G, LineType::GaussianCurvatureZero);
}

}  // namespace photic

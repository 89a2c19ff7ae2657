// Photic Extremum Lines per frame (SPEC 1.1, 1.2, 1.4).
#include "photic/lines/pel.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>

#include "photic/geometry/Geometry.h"
#include "photic/lines/trace.h"

namespace photic {

namespace {
// Runs body(v) for every v in `rows` (or 0..V when rows is null), in parallel.
template <class F>
void forRows(const std::vector<int>* rows, std::size_t V, F&& body) {
  const std::size_t n = rows ? rows->size() : V;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 2048), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) body(rows ? (*rows)[i] : int(i));
  });
}

void resize(PelFields& F, std::size_t V) {
  F.f.resize(V);
  F.g.resize(V);
  F.wu.resize(V);
  F.ww.resize(V);
  F.h.resize(V);
  F.k.resize(V);
  F.ghk.resize(V);
}

// g = |∇f| and w = ∇f/|∇f| on `rows`.
void gradientMagnitude(const VertexGradientOperator& op, PelFields& F, const std::vector<int>* rows, std::size_t V,
                       double minGradient) {
  forRows(rows, V, [&](int v) {
    double gu, gw;
    op.applyAt(F.f.data(), v, gu, gw);
    const double g = std::sqrt(gu * gu + gw * gw);
    F.g[v] = g;
    if (g > minGradient) {
      F.wu[v] = gu / g;
      F.ww[v] = gw / g;
    } else {
      F.wu[v] = F.ww[v] = 0;  // w undefined: this vertex takes part in no crossing
    }
  });
}

// out = D_w x = ∇x · w on `rows`.
void directionalDerivative(const VertexGradientOperator& op, const PelFields& F, const std::vector<double>& x,
                           std::vector<double>& out, const std::vector<int>* rows, std::size_t V) {
  forRows(rows, V, [&](int v) {
    double xu, xw;
    op.applyAt(x.data(), v, xu, xw);
    out[v] = xu * F.wu[v] + xw * F.ww[v];
  });
}

// The chain f → g, w → h → k. rows[d] lists where quantity d is needed
// (null: everywhere); each step reads its input one ring further out.
void chain(const Geometry& geometry, PelFields& F, const std::vector<int>* gRows, const std::vector<int>* hRows,
           const std::vector<int>* kRows, double minGradient) {
  const auto& op = geometry.vertexGradient();
  const std::size_t V = geometry.vertexCount();
  gradientMagnitude(op, F, gRows, V, minGradient);
  directionalDerivative(op, F, F.g, F.h, hRows, V);
  directionalDerivative(op, F, F.h, F.k, kRows, V);
  // The edge pass reads g, h, k at both ends of every edge: one record per vertex.
  forRows(kRows, V, [&](int v) { F.ghk[v] = {F.g[v], F.h[v], F.k[v]}; });
}
}  // namespace

void pelDerivativeChain(const Geometry& geometry, PelFields& fields, double minGradient) {
  resize(fields, geometry.vertexCount());
  chain(geometry, fields, nullptr, nullptr, nullptr, minGradient);
}

LineSet photicExtremumLines(const Geometry& geometry, const PreparedLights& lights, const Camera& camera,
                            const PelParameters& params, PelWorkspace* workspace) {
  PelWorkspace local;
  PelWorkspace& ws = workspace ? *workspace : local;
  const std::size_t V = geometry.vertexCount();
  const auto& P = geometry.mesh().positions;
  const auto& N = geometry.vertexNormals();
  const std::size_t nFunctions = 1 + lights.rig.auxiliary.size();
  ws.fields.resize(nFunctions);
  for (auto& F : ws.fields) resize(F, V);

  using Clock = std::chrono::steady_clock;
  auto lap = [last = Clock::now()](double& into) mutable {
    const auto now = Clock::now();
    into = std::chrono::duration<double, std::milli>(now - last).count();
    last = now;
  };
  ws.timings = {};
  double derivatives = 0;

  // Main light everywhere (it owns every vertex outside all regions).
  mainIllumination(camera, lights.rig.main, lights.rig.mainIntensity, P, N, ws.fields[0].f);
  lap(ws.timings.illumination);
  chain(geometry, ws.fields[0], nullptr, nullptr, nullptr, params.minGradient);
  lap(derivatives);
  ws.timings.derivatives += derivatives;

  // Each auxiliary light only where its function is read (SPEC 1.2: one
  // function per vertex neighbourhood and per edge).
  for (std::size_t L = 0; L < lights.rig.auxiliary.size(); ++L) {
    PelFields& F = ws.fields[1 + L];
    const auto& dom = lights.domain[L];
    const AuxiliaryLight& light = lights.rig.auxiliary[L];
    forRows(&dom[4], V, [&](int v) { F.f[v] = auxiliaryIllumination(light, P[v], N[v]); });
    chain(geometry, F, &dom[3], &dom[2], &dom[1], params.minGradient);
    lap(derivatives);
    ws.timings.derivatives += derivatives;
  }

  // Kept crossings: h changes sign and the interpolated k is negative (a
  // maximum of |∇f| along w), both ends evaluated with the edge's function.
  const auto& topo = geometry.topology();
  const std::size_t E = topo.edgeCount();
  ws.crossingT.resize(E);
  ws.crossingG.resize(E);
  const bool anyAux = nFunctions > 1;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, E, 8192), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t e = r.begin(); e < r.end(); ++e) {
      const int a = topo.edgeVertices[e][0], b = topo.edgeVertices[e][1];
      const auto& ghk = ws.fields[anyAux ? 1 + edgeRegion(lights, a, b) : 0].ghk;
      const auto &A = ghk[a], &B = ghk[b];
      float t = -1.f;
      if (A[0] > params.minGradient && B[0] > params.minGradient) {
        t = zeroCrossing(A[1], B[1]);
        if (t >= 0 && !((1 - t) * A[2] + t * B[2] < 0)) t = -1.f;
      }
      ws.crossingT[e] = t;
      ws.crossingG[e] = t >= 0 ? float((1 - t) * A[0] + t * B[0]) : 0.f;
    }
  });

  lap(ws.timings.crossings);
  EdgeCrossings crossings{std::move(ws.crossingT), std::move(ws.crossingG)};
  LineSet out;
  out.type = LineType::Pel;
  out.lines = traceEdgeCrossings(geometry, crossings, &params.threshold, &out.threshold, &out.candidates, &ws.trace);
  lap(ws.timings.tracing);
  ws.crossingT = std::move(crossings.t);
  ws.crossingG = std::move(crossings.gradientMagnitude);
  return out;
}

}  // namespace photic

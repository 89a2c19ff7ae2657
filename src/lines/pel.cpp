// Photic Extremum Lines per frame (SPEC 1.1, 1.2, 1.4).
#include "edge_pass.h"
#include "photic/lines/pel.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <array>
#include <chrono>
#include <cmath>

#include "photic/geometry/Geometry.h"
#include "photic/lines/trace.h"

namespace photic {

struct PelWorkspace::Buffers {
  // One per illumination function: [0] main light, [1 + L] auxiliary light L.
  struct Function {
    PelFields fields;
    // (g, h, k) together: the edge pass reads all three at both ends of every
    // edge, so one record per vertex is one load.
    std::vector<std::array<double, 3>> ghk;
    // detail::signCode of h where w is defined: the edge pass reads (g, h, k)
    // only where the codes say h changes sign.
    std::vector<std::uint8_t> code;
  };
  std::vector<Function> functions;
  EdgeCrossings crossings;
  TraceWorkspace trace;
};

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
// (null: everywhere); each step reads its input one ring further out. With
// `packed`, (g, h, k) and the sign code are also stored there for the edge pass.
void chain(const Geometry& geometry, PelFields& F, const std::vector<int>* gRows, const std::vector<int>* hRows,
           const std::vector<int>* kRows, double minGradient, PelWorkspace::Buffers::Function* packed = nullptr) {
  const auto& op = geometry.vertexGradient();
  const std::size_t V = geometry.vertexCount();
  gradientMagnitude(op, F, gRows, V, minGradient);
  directionalDerivative(op, F, F.g, F.h, hRows, V);
  directionalDerivative(op, F, F.h, F.k, kRows, V);
  if (packed)
    forRows(kRows, V, [&](int v) {
      packed->ghk[v] = {F.g[v], F.h[v], F.k[v]};
      packed->code[v] = detail::signCode(F.h[v], F.g[v] > minGradient);
    });
}
}  // namespace

void pelDerivativeChain(const Geometry& geometry, PelFields& fields, double minGradient) {
  resize(fields, geometry.vertexCount());
  chain(geometry, fields, nullptr, nullptr, nullptr, minGradient);
}

LineSet photicExtremumLines(const Geometry& geometry, const PreparedLights& lights, const Camera& camera,
                            const PelParameters& params, PelWorkspace* workspace) {
  PelWorkspace local;
  PelWorkspace& frame = workspace ? *workspace : local;
  PelWorkspace::Buffers& ws = frame.buffers.get();
  PelWorkspace::Timings& timings = frame.timings;
  const std::size_t V = geometry.vertexCount();
  const auto& P = geometry.mesh().positions;
  const auto& N = geometry.vertexNormals();
  const std::size_t nFunctions = 1 + lights.rig.auxiliary.size();
  ws.functions.resize(nFunctions);
  for (auto& F : ws.functions) {
    resize(F.fields, V);
    F.ghk.resize(V);
    F.code.resize(V);
  }

  using Clock = std::chrono::steady_clock;
  auto lap = [last = Clock::now()](double& into) mutable {
    const auto now = Clock::now();
    into = std::chrono::duration<double, std::milli>(now - last).count();
    last = now;
  };
  timings = {};
  double derivatives = 0;

  // Main light everywhere (it owns every vertex outside all regions).
  mainIllumination(camera, lights.rig.main, lights.rig.mainIntensity, P, N, ws.functions[0].fields.f);
  lap(timings.illumination);
  chain(geometry, ws.functions[0].fields, nullptr, nullptr, nullptr, params.minGradient, &ws.functions[0]);
  lap(derivatives);
  timings.derivatives += derivatives;

  // Each auxiliary light only where its function is read (SPEC 1.2: one
  // function per vertex neighbourhood and per edge).
  for (std::size_t L = 0; L < lights.rig.auxiliary.size(); ++L) {
    auto& F = ws.functions[1 + L];
    const auto& dom = lights.domain[L];
    const AuxiliaryLight& light = lights.rig.auxiliary[L];
    forRows(&dom[4], V, [&](int v) { F.fields.f[v] = auxiliaryIllumination(light, P[v], N[v]); });
    chain(geometry, F.fields, &dom[3], &dom[2], &dom[1], params.minGradient, &F);
    lap(derivatives);
    timings.derivatives += derivatives;
  }

  // Kept crossings: h changes sign and the interpolated k is negative (a
  // maximum of |∇f| along w), both ends evaluated with the edge's function;
  // the density stored is the interpolated |∇f| (SPEC 1.4 steps 5, 7).
  const bool anyAux = nFunctions > 1;
  auto function = [&](int a, int b) -> const PelWorkspace::Buffers::Function& {
    return ws.functions[anyAux ? 1 + edgeRegion(lights, a, b) : 0];
  };
  // Both w defined and h of opposite signs, or no crossing: the codes say so
  // without reading (g, h, k), which are far larger.
  auto candidate = [&](int a, int b) { return detail::mayCross(function(a, b).code, a, b); };
  detail::crossCandidateEdges(geometry, ws.crossings, candidate, [&](int a, int b, double& density) {
    const auto& F = function(a, b);
    const auto &A = F.ghk[a], &B = F.ghk[b];
    float t = zeroCrossing(A[1], B[1]);
    if (t >= 0 && !((1 - t) * A[2] + t * B[2] < 0)) t = -1.f;
    density = (1 - t) * A[0] + t * B[0];
    return t;
  });
  lap(timings.crossings);
  LineSet out = lineSetOf(LineType::Pel, traceEdgeCrossings(geometry, ws.crossings, params.threshold, &ws.trace));
  lap(timings.tracing);
  return out;
}

}  // namespace photic

// Suggestive contours, suggestive highlights and principal highlights
// (SPEC 2 table; definitions and trims in docs/feature-lines.md).
//
// Every directional derivative is the PEL recipe (SPEC 1.4, src/lines/pel.cpp):
// the gradient operator turns a per-vertex field into a 2-vector in each
// vertex frame, which is dotted with the direction expressed in the same frame.
// The field differentiated is the view-dependent one sampled at the vertices
// (κ_r computed with each vertex's own ŵ), so D_w κ_r is the total derivative
// along w, the variation of w included, which is DeCarlo et al.'s D_w κ_r.
// D_w κ_r itself comes by default from its closed form instead (analyticDwKr
// below; SuggestiveParameters::derivative chooses).
#include "edge_pass.h"
#include "photic/lines/suggestive.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "../core/parallel.h"
#include "photic/geometry/Geometry.h"
#include "photic/lines/trace.h"
#include "trace_chains.h"
#include "zero_set_buffers.h"

namespace photic {

namespace {
using detail::parallelFor;

// Per-vertex view quantities in the vertex frame (u_v, w_v).
struct ViewField {
  std::vector<double> ndotv;
  std::vector<double> sinTheta;       // |w| = sin θ
  std::vector<double> wu, ww;         // ŵ (0, 0 where undefined)
  std::vector<std::uint8_t> defined;  // ŵ exists: |w| > minSinTheta
};

// ViewField's quantities at one vertex.
struct ViewAt {
  double ndotv, sinTheta, wu, ww;
  bool defined;
};
// ViewAt per vertex, the geometry's arrays looked up once.
struct ViewSampler {
  const std::vector<Vec3>& P;
  const std::vector<Vec3>& N;
  const TangentFrames& frames;
  const Camera& camera;
  double minSinTheta;

  ViewSampler(const Geometry& geometry, const Camera& camera, double minSinTheta)
      : P(geometry.mesh().positions),
        N(geometry.vertexNormals()),
        frames(geometry.tangentFrames()),
        camera(camera),
        minSinTheta(minSinTheta) {}
  ViewAt operator()(std::size_t v) const {
    const Vec3 view = camera.toViewer(P[v]);
    ViewAt out;
    out.ndotv = dot(N[v], view);
    // The tangential part of v_p, in frame coordinates: w = v - (n·v) n.
    const double a = dot(view, frames.u[v]), b = dot(view, frames.w[v]);
    const double s = std::sqrt(a * a + b * b);
    out.defined = s > minSinTheta;
    out.sinTheta = s;
    out.wu = out.defined ? a / s : 0;
    out.ww = out.defined ? b / s : 0;
    return out;
  }
};

ViewField viewField(const Geometry& geometry, const Camera& camera, double minSinTheta) {
  const std::size_t V = geometry.vertexCount();
  const ViewSampler viewAt(geometry, camera, minSinTheta);
  ViewField F;
  F.ndotv.resize(V);
  F.sinTheta.resize(V);
  F.wu.resize(V);
  F.ww.resize(V);
  F.defined.resize(V);
  parallelFor(V, 4096, [&](std::size_t v) {
    const ViewAt at = viewAt(v);
    F.ndotv[v] = at.ndotv;
    F.sinTheta[v] = at.sinTheta;
    F.defined[v] = at.defined;
    F.wu[v] = at.wu;
    F.ww[v] = at.ww;
  });
  return F;
}

// A vertex's gradient reads its one ring, so a derivative at v is trusted
// only when every vertex of the ring carries a valid input value.
std::vector<std::uint8_t> ringValid(const Geometry& geometry, const std::vector<std::uint8_t>& valid) {
  const auto& topo = geometry.topology();
  std::vector<std::uint8_t> out(valid.size());
  parallelFor(valid.size(), 4096, [&](std::size_t v) {
    bool ok = valid[v] != 0;
    for (int k = topo.vertexNeighborStart[v]; ok && k < topo.vertexNeighborStart[v + 1]; ++k)
      ok = valid[topo.vertexNeighbors[k]] != 0;
    out[v] = ok;
  });
  return out;
}

// out[v] = ∇x_v · (du_v, dw_v) where valid[v]; 0 elsewhere.
void directional(const Geometry& geometry, const std::vector<double>& x, const std::vector<double>& du,
                 const std::vector<double>& dw, const std::vector<std::uint8_t>& valid, std::vector<double>& out) {
  const auto& op = geometry.vertexGradient();
  out.resize(x.size());
  parallelFor(x.size(), 2048, [&](std::size_t v) {
    if (!valid[v]) {
      out[v] = 0;
      return;
    }
    double gu, gw;
    op.applyAt(x.data(), int(v), gu, gw);
    out[v] = gu * du[v] + gw * dw[v];
  });
}

// The crossing test of principal highlights: an edge keeps the zero
// crossing of `zero` when both ends are valid and, at the crossing, the
// interpolated `test` exceeds `cut` and the interpolated n·v exceeds
// minNdotV. The stored density is the interpolated test × densityScale.
struct EdgeRule {
  const std::vector<double>& zero;
  const std::vector<double>& test;
  const std::vector<std::uint8_t>& valid;
  const std::vector<double>& ndotv;
  double cut, minNdotV, densityScale;
};

EdgeCrossings crossings(const Geometry& geometry, const EdgeRule& rule) {
  EdgeCrossings x;
  detail::crossEdgesTrimmedPerSegment(geometry, x, [&](int a, int b, double& density, bool& strong) {
    if (!(rule.valid[a] && rule.valid[b])) return -1.f;
    const float t = zeroCrossing(rule.zero[a], rule.zero[b]);
    if (t < 0) return t;
    const double q = (1 - t) * rule.test[a] + t * rule.test[b];
    const double nv = (1 - t) * rule.ndotv[a] + t * rule.ndotv[b];
    density = q * rule.densityScale;
    strong = q > rule.cut;
    return nv > rule.minNdotV ? t : -1.f;
  });
  return x;
}

LineSet trace(const Geometry& geometry, LineType type, const EdgeCrossings& x, const SuggestiveParameters& params) {
  return lineSetOf(type, traceEdgeCrossings(geometry, x, params.threshold));
}

// The suggestive-contour test along the zero set (SPEC 2; DeCarlo et al.
// 2003, 2004): a point of κ_r = 0 belongs to the line where it faces the viewer
// (n·v > 0) and passes the trim, num > 0 with num = ±D_w κ_r h² − t n·v
// (below). Both num and n·v are interpolated linearly from the vertices,
// along an edge to its crossing and then along the face's segment between its
// two crossings, as rtsc 1.6 interpolates sctest_num and sctest_den; so on
// each segment the test holds on one interval (both are linear there), and
// exactly that part of the segment is drawn. Applying the test per crossing
// instead (a crossing in or out, a line running on through every segment with
// a passing end) drew whole segments where only part passes and, on coarse
// meshes where a segment spans tens of pixels, strands that rtsc cuts (hand).
struct TestSample {
  double num = 0, den = 0;
};

// The interval [lo, hi] of u in [0, 1] where g0 + u (g1 − g0) > 0 for both
// pairs; denCutLo / denCutHi say which end the n·v constraint sets (where
// the density, ∝ 1 / n·v, is unbounded). False when empty.
struct PassInterval {
  double lo = 0, hi = 1;
  bool denCutLo = false, denCutHi = false;
};
bool passInterval(const TestSample& a, const TestSample& b, double minNdotV, PassInterval& out) {
  out = {};
  auto limit = [&](double g0, double g1, bool isDen) {
    if (g0 > 0 && g1 > 0) return true;
    if (g0 <= 0 && g1 <= 0) return false;
    const double u = g0 / (g0 - g1);
    if (g0 > 0) {
      if (u < out.hi) out.hi = u, out.denCutHi = isDen;
    } else if (u > out.lo) {
      out.lo = u, out.denCutLo = isDen;
    }
    return true;
  };
  if (!limit(a.num, b.num, false) || !limit(a.den - minNdotV, b.den - minNdotV, true)) return false;
  return out.lo < out.hi;
}

// Splits one traced polyline (vertices V, closed or not) into the pieces
// where the test holds, appended to `out`. S gives num and n·v at each
// vertex; `density` the strength density at a point from them.
// `scratch` is reused from line to line.
struct ClipScratch {
  std::vector<PassInterval> interval;
  std::vector<std::uint8_t> pass;
};
template <class Density>
void clipToTest(const std::vector<LineVertex>& V, bool closed, const std::vector<TestSample>& S, double minNdotV,
                Density&& density, ClipScratch& scratch, std::vector<Polyline>& out) {
  const std::size_t n = V.size(), segs = closed ? n : n - 1;
  auto& I = scratch.interval;
  auto& pass = scratch.pass;
  I.resize(segs);
  pass.resize(segs);
  std::size_t firstBreak = segs;
  for (std::size_t k = 0; k < segs; ++k) {
    pass[k] = passInterval(S[k], S[(k + 1) % n], minNdotV, I[k]);
    if (firstBreak == segs && !(pass[k] && I[k].lo == 0 && I[k].hi == 1)) firstBreak = k;
  }
  if (closed && firstBreak == segs) {
    Polyline& loop = out.emplace_back();
    loop.closed = true;
    loop.vertices = V;
    for (std::size_t k = 0; k < n; ++k) loop.vertices[k].gradientMagnitude = density(S[k]);
    return;
  }
  // Point at u on segment k; at a cut by n·v (tan θ → ∞) the density is
  // taken from the piece's other end so a line's strength stays finite.
  auto point = [&](std::size_t k, double u) {
    const LineVertex &a = V[k], &b = V[(k + 1) % n];
    const TestSample &sa = S[k], &sb = S[(k + 1) % n];
    // At u = 1 the point is b, on the edge shared with the next segment:
    // b's face (the next segment's) holds it; elsewhere segment k's face.
    LineVertex v = u == 1 ? b : a;
    if (u != 0 && u != 1) {
      v.position = a.position + u * (b.position - a.position);
      v.normal = normalized(a.normal + u * (b.normal - a.normal));
    }
    v.gradientMagnitude = density({sa.num + u * (sb.num - sa.num), sa.den + u * (sb.den - sa.den)});
    return v;
  };
  const std::size_t first = out.size();
  bool open = false, firstFromStart = false;
  const std::size_t start = closed ? (firstBreak + 1) % segs : 0;
  for (std::size_t j = 0; j < segs; ++j) {
    const std::size_t k = (start + j) % segs;
    if (!pass[k]) {
      open = false;
      continue;
    }
    const PassInterval& in = I[k];
    if (!open || in.lo > 0) {
      out.emplace_back();
      out.back().vertices.push_back(point(k, in.lo));
      if (j == 0 && in.lo == 0) firstFromStart = true;
      open = true;
    }
    auto& run = out.back().vertices;
    run.push_back(point(k, in.hi));
    if (in.denCutHi) run.back().gradientMagnitude = run[run.size() - 2].gradientMagnitude;
    if (in.denCutLo) run[run.size() - 2].gradientMagnitude = run.back().gradientMagnitude;
    if (in.hi < 1) open = false;
  }
  // A loop's last piece that runs into its first joins it.
  if (closed && open && firstFromStart && out.size() - first > 1) {
    auto& last = out.back().vertices;
    const auto& head = out[first].vertices;
    last.insert(last.end(), head.begin() + 1, head.end());
    out[first].vertices = std::move(last);
    out.pop_back();
  }
}

// κ_r = II(ŵ, ŵ) per vertex; where ŵ is undefined the mean curvature (the
// average of II over all directions) stands in, so the gradient rows of
// neighbouring vertices read a finite value; those rows are not trusted
// anyway (ringValid).
inline double radialCurvatureAt(const Curvatures& C, std::size_t v, double a, double b, bool defined) {
  return defined ? C.e[v] * a * a + 2 * C.f[v] * a * b + C.g[v] * b * b : 0.5 * (C.e[v] + C.g[v]);
}
std::vector<double> radialCurvature(const Curvatures& C, const ViewField& F) {
  std::vector<double> kr(F.ndotv.size());
  parallelFor(kr.size(), 4096,
              [&](std::size_t v) { kr[v] = radialCurvatureAt(C, v, F.wu[v], F.ww[v], F.defined[v] != 0); });
  return kr;
}

// D_w κ_r in closed form (DeCarlo, Finkelstein & Rusinkiewicz 2004,
// "Interactive rendering of suggestive contours with temporal coherence").
// Derivation, for a tangent x at p, with II(x, y) = ⟨D_x n, y⟩ (curvature.h:
// outward normals make convex surfaces positive) and C(x, y, z) = (D_x II)(y, z):
//   κ_r = II(ŵ, ŵ) with ŵ = w/|w| a field on the surface, so
//   D_x κ_r = C(x, ŵ, ŵ) + 2 II(ŵ, ∇_x ŵ).
//   |ŵ| = 1 makes ∇_x ŵ a multiple of w' = n × ŵ: ∇_x ŵ = (w' · ∇_x w / |w|) w'.
//   w = v − (n·v) n, so ∇_x w (the tangential part of D_x w) is
//   P D_x v − (n·v) D_x n. For a perspective eye c, v = (c − p)/|c − p| and
//   P D_x v = −(x − (v·x) w)/|c − p|, whose w' part −(x·w')/|c − p| vanishes
//   for x = w; for an orthographic camera D_x v = 0. Along w then
//   w' · ∇_w w = −(n·v) II(w, w') = −(n·v) |w| τ_r,  τ_r = II(ŵ, w'), and
//   D_w κ_r = C(w, ŵ, ŵ) + 2 τ_r · (−(n·v) |w| τ_r / |w|)
//           = C(w, w, w)/|w|² − 2 (n·v) τ_r²
//           = |w| C(ŵ, ŵ, ŵ) − 2 (n·v) τ_r²,
// exact for either projection. With principal curvatures κ1, κ2 and ŵ at
// angle φ from d1, τ_r = (κ2 − κ1) cos φ sin φ. rtsc 1.6 evaluates the same
// quantity (compute_perview's sctest_num, before its threshold term).
// Where ŵ is undefined the value is 0 and valid is 0.
inline double analyticDwKrAt(const Curvatures& C, const CurvatureDerivatives& D, std::size_t v, const ViewAt& at) {
  if (!at.defined) return 0;
  const double a = at.wu, b = at.ww;
  // II(ŵ, w') with w' = (-b, a) in the vertex frame (principalHighlights).
  const double tau = (C.g[v] - C.e[v]) * a * b + C.f[v] * (a * a - b * b);
  return at.sinTheta * D.cubic(v, a, b) - 2 * at.ndotv * tau * tau;
}
void analyticDwKr(const Geometry& geometry, const ViewField& F, std::vector<double>& out,
                  std::vector<std::uint8_t>& valid) {
  const auto& C = geometry.curvatures();
  const auto& D = geometry.curvatureDerivatives();
  out.resize(F.ndotv.size());
  valid = F.defined;
  parallelFor(out.size(), 4096, [&](std::size_t v) {
    out[v] = analyticDwKrAt(C, D, v, {F.ndotv[v], F.sinTheta[v], F.wu[v], F.ww[v], F.defined[v] != 0});
  });
}

// D_w κ_r = |w| D_ŵ κ_r, the sampled κ_r differentiated along ŵ; valid on
// vertices whose whole ring has ŵ.
void numericDwKr(const Geometry& geometry, const ViewField& F, std::vector<double>& out,
                 std::vector<std::uint8_t>& valid) {
  const auto kr = radialCurvature(geometry.curvatures(), F);
  valid = ringValid(geometry, F.defined);
  directional(geometry, kr, F.wu, F.ww, valid, out);
  for (std::size_t v = 0; v < out.size(); ++v) out[v] *= F.sinTheta[v];
}

void radialDerivative(const Geometry& geometry, const ViewField& F, const SuggestiveParameters& params,
                      std::vector<double>& out, std::vector<std::uint8_t>& valid) {
  if (params.derivative == SuggestiveParameters::DerivativeEstimate::Analytic)
    analyticDwKr(geometry, F, out, valid);
  else
    numericDwKr(geometry, F, out, valid);
}

// κ_r = 0 with sign · D_ŵ κ_r · tan θ · h² > derivativeThreshold; sign = +1
// gives suggestive contours, -1 suggestive highlights (SPEC 2).
// The zero set is found on II(w, w) = κ_r sin²θ, as rtsc finds it: the same
// zeros, but linear along an edge where sin θ changes fast (the parts that
// face the viewer), so the crossings fall where rtsc's do. The test
// D_ŵ κ_r tan θ h² > t is kept free of the division by n·v, which vanishes at
// the contour: per vertex num = sign D_w κ_r h² − t n·v, and the line is kept
// where the interpolated num and n·v are both positive (front-facing;
// clipToTest). A zero threshold still demands the strict sign of the
// definition.
// Fills ws.zero, ws.test, ws.ndotv and ws.code (signCode of the zero field
// where D_w κ_r is valid).
void radialFields(const Geometry& geometry, const Camera& camera, const SuggestiveParameters& params, double sign,
                  LineWorkspace::Buffers& R) {
  const std::size_t V = geometry.vertexCount();
  const double h = geometry.featureSize(), t = params.derivativeThreshold;
  R.zero.resize(V);
  R.test.resize(V);
  R.ndotv.resize(V);
  R.code.resize(V);
  auto set = [&](std::size_t v, double kr, double sinTheta, double dwkr, double ndotv, bool valid) {
    R.zero[v] = kr * sinTheta * sinTheta;
    R.test[v] = sign * dwkr * h * h - t * ndotv;
    R.ndotv[v] = ndotv;
    R.code[v] = detail::signCode(R.zero[v], valid);
  };
  if (params.derivative == SuggestiveParameters::DerivativeEstimate::Analytic) {
    // Every quantity is per vertex: one pass, no intermediate arrays.
    const auto& C = geometry.curvatures();
    const auto& D = geometry.curvatureDerivatives();
    const ViewSampler viewAt(geometry, camera, params.minSinTheta);
    parallelFor(V, 4096, [&](std::size_t v) {
      const ViewAt at = viewAt(v);
      set(v, radialCurvatureAt(C, v, at.wu, at.ww, at.defined), at.sinTheta, analyticDwKrAt(C, D, v, at), at.ndotv,
          at.defined);
    });
    return;
  }
  const ViewField F = viewField(geometry, camera, params.minSinTheta);
  const auto kr = radialCurvature(geometry.curvatures(), F);
  std::vector<double> dwkr;
  std::vector<std::uint8_t> valid;
  numericDwKr(geometry, F, dwkr, valid);
  parallelFor(V, 4096, [&](std::size_t v) { set(v, kr[v], F.sinTheta[v], dwkr[v], F.ndotv[v], valid[v] != 0); });
}

// κ_r = 0 with sign · D_ŵ κ_r · tan θ · h² > derivativeThreshold; sign = +1
// gives suggestive contours, -1 suggestive highlights (SPEC 2).
LineSet radialCurvatureZeros(const Geometry& geometry, const Camera& camera, const SuggestiveParameters& params,
                             double sign, LineType type, LineWorkspace* workspace) {
  LineWorkspace local;
  LineWorkspace::Buffers& R = detail::zeroSetBuffers(workspace, local);
  radialFields(geometry, camera, params, sign, R);
  // Every crossing of the zero set is traced (where D_w κ_r is valid at both
  // ends), and each chain is cut to the test as its polyline is made.
  EdgeCrossings& x = R.crossings;
  detail::crossCandidateEdges(
      geometry, x, [&](int a, int b) { return detail::mayCross(R.code, a, b); },
      [&](int a, int b, double&) { return zeroCrossing(R.zero[a], R.zero[b]); });
  const detail::CrossingChains chains = detail::traceChains(geometry, x, R.trace);
  // The density is the dimensionless test D_ŵ κ_r tan θ h² = num / n·v + t,
  // over h, as rtsc's fading reads it.
  const double h = geometry.featureSize(), t = params.derivativeThreshold;
  auto density = [&](const TestSample& s) { return s.den > 0 ? (s.num / s.den + t) / h : 0.0; };
  const auto& ev = geometry.topology().edgeVertices;
  LineSet out;
  out.type = type;
  std::vector<LineVertex>& vertices = R.vertices;
  std::vector<int>& entries = R.entries;
  std::vector<TestSample> samples;
  ClipScratch scratch;
  const double minNdotV = std::max(params.minNdotV, 0.0);
  std::vector<TestSample> raw;
  for (std::size_t c = 0; c < chains.size(); ++c) {
    // num and n·v at each crossing of the chain, interpolated along its edge.
    // A line vertex is its crossing's point, so this is the sample of the
    // nearest crossing on its face (what was searched for before) except
    // where distinct mesh vertices share a position and a crossing lies
    // exactly on them.
    const int first = chains.start[c], n = chains.start[c + 1] - first;
    raw.resize(n);
    bool anyNum = false, anyDen = false;
    for (int j = 0; j < n; ++j) {
      const int e = chains.edge[chains.node[first + j]];
      const double u = x.t[e];
      const int a = ev[e][0], b = ev[e][1];
      raw[j] = {(1 - u) * R.test[a] + u * R.test[b], (1 - u) * R.ndotv[a] + u * R.ndotv[b]};
      anyNum = anyNum || raw[j].num > 0;
      anyDen = anyDen || raw[j].den > minNdotV;
    }
    // A segment passes only where some end has num > 0 and some end n·v
    // above the bound (passInterval): a chain with neither anywhere draws
    // nothing, so its polyline is not made (most chains face away).
    if (!(anyNum && anyDen)) continue;
    vertices.clear();
    entries.clear();
    detail::chainVertices(chains, c, vertices, &entries);
    if (vertices.size() < 2) continue;
    samples.resize(entries.size());
    for (std::size_t j = 0; j < entries.size(); ++j) samples[j] = raw[entries[j] - first];
    clipToTest(vertices, chains.closed[c] != 0, samples, minNdotV, density, scratch, out.lines);
  }
  out.lines.erase(std::remove_if(out.lines.begin(), out.lines.end(),
                                 [](const Polyline& p) { return p.vertices.size() < 2; }),
                  out.lines.end());
  out.candidates = out.lines.size();
  computeStrengths(out.lines);
  out.threshold = applyThreshold(out.lines, params.threshold);
  return out;
}
}  // namespace

std::vector<double> radialCurvatureDerivatives(const Geometry& geometry, const Camera& camera,
                                               const SuggestiveParameters& params) {
  const ViewField F = viewField(geometry, camera, params.minSinTheta);
  std::vector<double> out;
  std::vector<std::uint8_t> valid;
  radialDerivative(geometry, F, params, out, valid);
  for (std::size_t v = 0; v < out.size(); ++v)
    if (!valid[v]) out[v] = std::numeric_limits<double>::quiet_NaN();
  return out;
}

LineSet suggestiveContours(const Geometry& geometry, const Camera& camera, const SuggestiveParameters& params,
                           LineWorkspace* workspace) {
  return radialCurvatureZeros(geometry, camera, params, +1.0, LineType::SuggestiveContour, workspace);
}

LineSet suggestiveHighlights(const Geometry& geometry, const Camera& camera, const SuggestiveParameters& params,
                             LineWorkspace* workspace) {
  return radialCurvatureZeros(geometry, camera, params, -1.0, LineType::SuggestiveHighlight, workspace);
}

LineSet principalHighlights(const Geometry& geometry, const Camera& camera, const SuggestiveParameters& params) {
  const std::size_t V = geometry.vertexCount();
  const ViewField F = viewField(geometry, camera, params.minSinTheta);
  // w' = n × ŵ in frame coordinates: with u × w = n, n × u = w and n × w = -u,
  // so ŵ = (a, b) maps to (-b, a). It is a smooth field wherever ŵ is, so no
  // per-edge sign fixing is needed (unlike t1 for apparent ridges).
  std::vector<double> pu(V), pw(V);
  parallelFor(V, 4096, [&](std::size_t v) {
    pu[v] = -F.ww[v];
    pw[v] = F.wu[v];
  });
  // n·v is defined everywhere; its derivative needs w' at the vertex, and the
  // second derivative needs the first on the whole ring.
  std::vector<double> d1, d2;
  directional(geometry, F.ndotv, pu, pw, F.defined, d1);
  const auto valid2 = ringValid(geometry, F.defined);
  directional(geometry, d1, pu, pw, valid2, d2);
  const double h = geometry.featureSize();
  std::vector<double> test(V);
  parallelFor(V, 4096, [&](std::size_t v) { test[v] = -d2[v] * h * h; });
  const EdgeRule rule{d1, test, valid2, F.ndotv, params.highlightThreshold, params.minNdotV, 1.0 / h};
  return trace(geometry, LineType::PrincipalHighlight, crossings(geometry, rule), params);
}

}  // namespace photic

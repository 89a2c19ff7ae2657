// Apparent ridges (Judd, Durand & Adelson 2007; SPEC 2 table). The
// view-dependent curvature q1 and its direction t1 are computed per vertex in
// the vertex frame; D_{t1} q1 is Judd et al.'s own one-ring estimate (a
// central difference along t1 per unit screen length, taken of q1², as their
// code takes it), and the maximum test is made across each edge, as for
// ridges. t1 is a line field (±t1 are the
// same direction), so wherever two vertices' values are combined the other
// vertex's t1 is first turned to agree with this one's.
#include "edge_pass.h"
#include "photic/lines/apparent_ridges.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include "../core/parallel.h"
#include "photic/geometry/Geometry.h"
#include "photic/lines/trace.h"

namespace photic {

namespace {
using detail::parallelFor;

struct ViewCurvature {
  std::vector<double> q1;              // max view-dependent curvature, >= 0
  std::vector<double> tu, tw;          // t1 = P⁻¹ s1 in the vertex frame (unit screen length)
  std::vector<Vec3> t3;                // t1 as a unit 3D vector, for orienting neighbours
  std::vector<double> normalCurvature; // II(t̂1, t̂1): > 0 ridge, < 0 valley
  std::vector<double> foreshortening;  // screen length per surface length along t1
  std::vector<std::uint8_t> defined;   // |n·v| > minNdotV
};

// Unit eigenvector of the symmetric [[a, b], [b, d]] for its eigenvalue l.
// Of the two equivalent row-derived candidates the longer one is the better
// conditioned; an isotropic matrix (both vanish) has every direction.
void eigenvector(double a, double b, double d, double l, double& x, double& y) {
  const double x1 = b, y1 = l - a, x2 = l - d, y2 = b;
  const double n1 = x1 * x1 + y1 * y1, n2 = x2 * x2 + y2 * y2;
  if (n1 >= n2 && n1 > 0) {
    const double s = 1 / std::sqrt(n1);
    x = x1 * s, y = y1 * s;
  } else if (n2 > 0) {
    const double s = 1 / std::sqrt(n2);
    x = x2 * s, y = y2 * s;
  } else {
    x = 1, y = 0;
  }
}

ViewCurvature viewCurvature(const Geometry& geometry, const Camera& camera, double minNdotV) {
  const auto& P = geometry.mesh().positions;
  const auto& N = geometry.vertexNormals();
  const auto& frames = geometry.tangentFrames();
  const auto& C = geometry.curvatures();
  const std::size_t V = P.size();
  ViewCurvature out;
  out.q1.resize(V);
  out.tu.resize(V);
  out.tw.resize(V);
  out.t3.resize(V);
  out.normalCurvature.resize(V);
  out.foreshortening.resize(V);
  out.defined.resize(V);
  parallelFor(V, 4096, [&](std::size_t v) {
    const Vec3 view = camera.toViewer(P[v]);
    // Back faces are evaluated as well, with the foreshortening |n·v|: q1
    // grows without bound toward the contour from both sides, so its maxima
    // along t1 run along the contour (Judd et al.: contours are apparent
    // ridges), and the back side is left to visibility.
    const double c = std::abs(dot(N[v], view));
    out.defined[v] = c > minNdotV;
    if (!out.defined[v]) {
      out.q1[v] = out.tu[v] = out.tw[v] = out.normalCurvature[v] = 0;
      out.t3[v] = {};
      return;
    }
    // ŵ in the frame; when v_p is along n, P is the identity and ŵ is moot.
    double a = dot(view, frames.u[v]), b = dot(view, frames.w[v]);
    const double s = std::sqrt(a * a + b * b);
    if (s > 1e-12) a /= s, b /= s;
    else a = 1, b = 0;
    const double m = 1 / c - 1;  // P⁻¹ = I + m ŵŵᵀ stretches ŵ by sec θ
    const double n11 = 1 + m * a * a, n12 = m * a * b, n22 = 1 + m * b * b;
    const double e = C.e[v], f = C.f[v], g = C.g[v];
    // Q = S P⁻¹ and the symmetric QᵀQ.
    const double q11 = e * n11 + f * n12, q12 = e * n12 + f * n22;
    const double q21 = f * n11 + g * n12, q22 = f * n12 + g * n22;
    const double A11 = q11 * q11 + q21 * q21, A12 = q11 * q12 + q21 * q22, A22 = q12 * q12 + q22 * q22;
    const double half = 0.5 * (A11 - A22);
    const double l1 = 0.5 * (A11 + A22) + std::sqrt(half * half + A12 * A12);
    out.q1[v] = std::sqrt(l1 > 0 ? l1 : 0);
    double sx, sy;
    eigenvector(A11, A12, A22, l1, sx, sy);
    // t1 = P⁻¹ s1: the surface direction whose screen image is s1.
    const double tu = n11 * sx + n12 * sy, tw = n12 * sx + n22 * sy;
    out.foreshortening[v] = 1 / std::sqrt(tu * tu + tw * tw);
    out.tu[v] = tu;
    out.tw[v] = tw;
    out.t3[v] = normalized(tu * frames.u[v] + tw * frames.w[v]);
    out.normalCurvature[v] = (e * tu * tu + 2 * f * tu * tw + g * tw * tw) / (tu * tu + tw * tw);
  });
  return out;
}

// Judd et al.'s estimate of D_{t1} q1 at v: the line through v along t1
// leaves v's one ring through (at most) two faces; in each, q1 is
// interpolated where that line meets the opposite edge, and the difference to
// q1_v is divided by the step's length on the screen (surface length along
// t1 over |t1|, as t1 = P⁻¹ s1 has unit screen length). The two one-sided
// differences are averaged (a central difference).
//
// The differences are of λ = q1² = λ_max(QᵀQ), the quantity Judd et al.'s
// implementation (rtsc's apparentridge.cc, by Judd) differentiates. Where the
// trim passes q1 > 0, so D λ = 2 q1 D q1: the zeros and the sign pattern the
// maximum test reads are those of D q1, and the definition is unchanged;
// only the discrete estimate differs (squaring does not commute with the
// ring's interpolation and averaging). On the analytic tests both converge
// at second order (crest within 8.7e-4, 2.0e-4, 3e-5 on 41, 81, 161 cells,
// against 4.6e-4, 1.2e-4, 2e-5), and against rtsc's drawings the published
// estimate puts crossings on rtsc's edges (docs/rtsc-agreement.md: hand 79.6 / 83.7 → 84.2 / 89.0).
double juddDerivative(const Geometry& geometry, const ViewCurvature& Q, int v) {
  const auto& topo = geometry.topology();
  const auto& P = geometry.mesh().positions;
  const auto& F = geometry.mesh().faces;
  const Vec3 t = Q.t3[v];
  const Vec3 across = cross(geometry.vertexNormals()[v], t);
  const double screenPerSurface = Q.foreshortening[v];
  // One difference per side of v (the faces are visited in no particular
  // order, and where the line runs through a ring vertex two faces meet it
  // there): forward and backward, averaged.
  double difference[2] = {0, 0};
  bool found[2] = {false, false};
  for (int k = topo.vertexFaceStart[v]; k < topo.vertexFaceStart[v + 1] && !(found[0] && found[1]); ++k) {
    const auto& f = F[topo.vertexFaces[k]];
    const int c = f[0] == v ? 0 : f[1] == v ? 1 : 2;
    const int i1 = f[(c + 1) % 3], i2 = f[(c + 2) % 3];
    const double s1 = dot(P[i1] - P[v], across), s2 = dot(P[i2] - P[v], across);
    if (!(Q.defined[i1] && Q.defined[i2]) || s1 == s2) continue;
    const double w1 = s2 / (s2 - s1);  // p = w1 p1 + (1 - w1) p2 lies on the line along t1
    if (!(w1 >= 0 && w1 <= 1)) continue;
    const double step = dot(w1 * P[i1] + (1 - w1) * P[i2] - P[v], t) * screenPerSurface;
    const int side = step > 0 ? 0 : 1;
    if (step == 0 || found[side]) continue;
    const double l1 = Q.q1[i1] * Q.q1[i1], l2 = Q.q1[i2] * Q.q1[i2], l0 = Q.q1[v] * Q.q1[v];
    difference[side] = (w1 * l1 + (1 - w1) * l2 - l0) / step;
    found[side] = true;
  }
  const int n = int(found[0]) + int(found[1]);
  return n ? (difference[0] + difference[1]) / n : 0.0;
}

}  // namespace

LineSet apparentRidges(const Geometry& geometry, const Camera& camera, const ApparentRidgeParameters& params) {
  const std::size_t V = geometry.vertexCount();
  const auto& P = geometry.mesh().positions;
  const ViewCurvature Q = viewCurvature(geometry, camera, params.minNdotV);

  // D_{t1} q1² per unit screen length, positive where q1 grows along +t1.
  std::vector<double> d1(V);
  parallelFor(V, 2048, [&](std::size_t v) { d1[v] = Q.defined[v] ? juddDerivative(geometry, Q, int(v)) : 0.0; });

  const double h = geometry.featureSize();
  EdgeCrossings x;
  detail::crossEdgesTrimmedPerSegment(geometry, x, [&](int a, int b, double& density, bool& strong) {
    if (!(Q.defined[a] && Q.defined[b])) return -1.f;
    // t1 is a line field: b's is turned toward a's, and D_{t1} q1 with it.
    const bool flip = dot(Q.t3[a], Q.t3[b]) < 0;
    const double db = flip ? -d1[b] : d1[b];
    const float t = zeroCrossing(d1[a], db);
    if (t < 0) return t;
    // A maximum: q1 rises at the end t1 points away from and falls at the
    // other, i.e. D_{t1} q1 decreases across the edge along the agreed t1
    // (Judd et al.'s test that both ends' gradients point at the line).
    const Vec3 along = Q.t3[a] + (flip ? -Q.t3[b] : Q.t3[b]);
    if (!((d1[a] - db) * dot(along, P[b] - P[a]) > 0)) return -1.f;
    const double q = (1 - t) * Q.q1[a] + t * Q.q1[b];
    const double kn = (1 - t) * Q.normalCurvature[a] + t * Q.normalCurvature[b];
    density = q;
    // rtsc's ar_thresh bounds λ = q1², and rtsc interpolates λ (not q1)
    // between the ends, as D above is of λ: the trim is that test.
    const double lambda = (1 - t) * Q.q1[a] * Q.q1[a] + t * Q.q1[b] * Q.q1[b];
    strong = lambda * h * h > params.curvatureThreshold;
    return params.includeValleys || kn > 0 ? t : -1.f;
  });

  return lineSetOf(LineType::ApparentRidge, traceEdgeCrossings(geometry, x, params.threshold));
}

}  // namespace photic

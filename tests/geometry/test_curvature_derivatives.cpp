// Curvature derivative tensor (Rusinkiewicz 2004, section 5) and curvature
// smoothing against closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "photic/geometry/Geometry.h"
#include "support/analytic_meshes.h"

using namespace photic;

namespace {
// Max |C_est - C_exact| over the four components in the vertex frame, with
// the exact tensor given as a function of three tangent vectors.
template <class Exact>
double tensorError(const Geometry& G, std::size_t v, const CurvatureDerivatives& D, Exact&& exact) {
  const Vec3 u = G.tangentFrames().u[v], w = G.tangentFrames().w[v];
  return std::max({std::abs(D.a[v] - exact(u, u, u)), std::abs(D.b[v] - exact(u, u, w)),
                   std::abs(D.c[v] - exact(u, w, w)), std::abs(D.d[v] - exact(w, w, w))});
}
}  // namespace

// Max's normals are exactly radial on an inscribed sphere, so every vertex
// shape operator is exactly I/r, it reads I/r in any rotated frame, and the
// differences along every edge vanish: C = 0 to rounding.
TEST(CurvatureDerivatives, SphereIsZero) {
  for (int level : {2, 3, 4}) {
    Geometry G(photic::testing::icosphere(level, 1.5));
    const auto& D = G.curvatureDerivatives();
    ASSERT_EQ(D.a.size(), G.vertexCount());
    double err = 0;
    for (std::size_t v = 0; v < G.vertexCount(); ++v)
      err = std::max({err, std::abs(D.a[v]), std::abs(D.b[v]), std::abs(D.c[v]), std::abs(D.d[v])});
    std::printf("[sphere] level %d max |C| = %.3e\n", level, err);
    EXPECT_LT(err, 1e-10);
  }
}

// Torus (R + r cos v)(cos u, sin u) + r sin v z: κ1 = 1/r around the tube
// (direction t_v = ∂p/∂v normalised), κ2 = cos v/(R + r cos v) along the big
// circle (t_u). Only κ2 varies, and only with v:
//   D_{t_v} κ2 = (1/r) dκ2/dv = -R sin v / (r (R + r cos v)²),
// and in the principal frame (t_v, t_u) the tensor is C(t_v, t_u, t_u) = that
// value with all other independent components zero (Codazzi: C(t_u, t_v, t_u)
// equals it too, the frame's rotation along the parallels times κ1 - κ2).
TEST(CurvatureDerivatives, TorusMatchesClosedFormAndConverges) {
  const double R = 1.0, r = 0.35;
  double previous = 0, previousAlong = 0;
  for (int n : {24, 48, 96}) {
    Geometry G(photic::testing::torus(2 * n, n, R, r));
    const auto& D = G.curvatureDerivatives();
    const auto& K = G.curvatures();
    const auto& F = G.tangentFrames();
    double err = 0, alongErr = 0, scale = 0;
    for (std::size_t v = 0; v < G.vertexCount(); ++v) {
      const Vec3 p = G.mesh().positions[v];
      const double rho = std::hypot(p.x, p.y), cosV = (rho - R) / r, sinV = p.z / r;
      const Vec3 radial{p.x / rho, p.y / rho, 0};
      const Vec3 tv = -sinV * radial + Vec3{0, 0, cosV}, tu{-p.y / rho, p.x / rho, 0};
      const double c = -R * sinV / (r * (R + r * cosV) * (R + r * cosV));
      scale = std::max(scale, std::abs(c));
      auto exact = [&](Vec3 x, Vec3 y, Vec3 z) {
        const double x1 = dot(x, tv), x2 = dot(x, tu), y1 = dot(y, tv), y2 = dot(y, tu), z1 = dot(z, tv),
                     z2 = dot(z, tu);
        return c * (x1 * y2 * z2 + x2 * y1 * z2 + x2 * y2 * z1);
      };
      err = std::max(err, tensorError(G, v, D, exact));
      // The directional derivative of κ2 along the estimated d1, from C.
      const Vec3 d1 = K.d1[v], d2 = K.d2[v];
      const double dk2 = D.apply(v, dot(d1, F.u[v]), dot(d1, F.w[v]), dot(d2, F.u[v]), dot(d2, F.w[v]),
                                 dot(d2, F.u[v]), dot(d2, F.w[v]));
      alongErr = std::max(alongErr, std::abs(dk2 - c * dot(d1, tv)));
    }
    std::printf("[torus] n=%d max tensor error %.3e, max |D_t1 k2 error| %.3e (max |dk2| = %.3f)\n", n, err,
                alongErr, scale);
    EXPECT_LT(err, 0.1 * scale);
    if (previous > 0) {
      EXPECT_LT(err, 0.35 * previous) << "second order: error / 4 per halving";
      EXPECT_LT(alongErr, 0.35 * previousAlong);
    }
    previous = err;
    previousAlong = alongErr;
    // The free function on the cached curvatures is the cached tensor.
    if (n == 24) EXPECT_EQ(curvatureDerivatives(G, K).c, D.c);
  }
}

// z = f(x, y) = (k1 x² + k2 y²)/2 + (α x³ + 3β x²y + 3γ xy² + δ y³)/6 at the
// origin: ∇f = 0 there, so the metric's first derivatives and the Christoffel
// symbols vanish and the covariant derivative of II is the third derivative of
// f. With the grid's +z normal II = -Hess f, hence C = -(α, β, γ, δ) in (x, y).
// Regular grids: the error at the origin falls at second order.
TEST(CurvatureDerivatives, HeightFieldThirdDerivativesAtOrigin) {
  const double k1 = 0.8, k2 = -0.3, al = 0.9, be = -0.4, ga = 0.25, de = 0.6;
  auto f = [&](double x, double y) {
    return 0.5 * (k1 * x * x + k2 * y * y) + (al * x * x * x + 3 * be * x * x * y + 3 * ga * x * y * y + de * y * y * y) / 6;
  };
  auto exact = [&](Vec3 x, Vec3 y, Vec3 z) {
    auto c = [&](int i, int j, int k) {
      const int ys = (i == 1) + (j == 1) + (k == 1);
      return ys == 0 ? al : ys == 1 ? be : ys == 2 ? ga : de;
    };
    double s = 0;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        for (int k = 0; k < 2; ++k) s += c(i, j, k) * x[i] * y[j] * z[k];
    return -s;
  };
  double previous = 0;
  for (int n : {20, 40, 80}) {
    Geometry G(photic::testing::heightField(n, n, -1, 1, -1, 1, f));
    const std::size_t origin = std::size_t(n / 2) * (n + 1) + n / 2;
    ASSERT_LT(norm(G.mesh().positions[origin]), 1e-12);
    const double err = tensorError(G, origin, G.curvatureDerivatives(), exact);
    std::printf("[height field] n=%d tensor error at the origin %.3e\n", n, err);
    EXPECT_LT(err, 0.1);
    if (previous > 0) EXPECT_LT(err, 0.35 * previous) << "second order: error / 4 per halving";
    previous = err;
  }
  // For the record (docs/curvature.md), not asserted: on an irregular mesh a
  // third-order estimate does not converge. Errors at the jittered origin
  // (interior vertices moved by up to 0.2 of a cell):
  for (int n : {20, 40, 80}) {
    Geometry G(photic::testing::heightField(n, n, -1, 1, -1, 1, f, 0.2, 7));
    const std::size_t origin = std::size_t(n / 2) * (n + 1) + n / 2;
    std::printf("[height field, jittered] n=%d tensor error %.3e (|p| = %.1e)\n", n,
                tensorError(G, origin, G.curvatureDerivatives(), exact), norm(G.mesh().positions[origin]));
  }
}

TEST(CurvatureSmoothing, ZeroSigmaIsIdentityAndSphereStaysExact) {
  Geometry G(photic::testing::icosphere(3, 2.0));
  const Curvatures same = smoothCurvatures(G, 0);
  EXPECT_EQ(same.k1, G.curvatures().k1);
  EXPECT_EQ(same.e, G.curvatures().e);
  const Curvatures s = smoothCurvatures(G, 2.0);
  double err = 0;
  for (std::size_t v = 0; v < G.vertexCount(); ++v)
    err = std::max({err, std::abs(s.k1[v] - 0.5), std::abs(s.k2[v] - 0.5)});
  EXPECT_LT(err, 1e-9) << "a constant shape operator must survive the blur";
}

// Positions perturbed along the normal by a few percent of an edge: curvature
// noise is large, and the blur must bring the estimate closer to the closed
// form of the underlying torus.
TEST(CurvatureSmoothing, ReducesNoiseOnPerturbedTorus) {
  const double R = 1.0, r = 0.35;
  TriMesh m = photic::testing::torus(160, 80, R, r);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const double h = 2 * M_PI * r / 80;
  for (auto& p : m.positions) {
    const double rho = std::hypot(p.x, p.y);
    const Vec3 centre{R * p.x / rho, R * p.y / rho, 0};
    p = p + (0.05 * h * u(rng)) * normalized(p - centre);
  }
  Geometry G(std::move(m));
  auto rms = [&](const Curvatures& C) {
    double s = 0;
    for (std::size_t v = 0; v < G.vertexCount(); ++v) {
      const Vec3 p = G.mesh().positions[v];
      const double rho = std::hypot(p.x, p.y), cosV = std::clamp((rho - R) / r, -1.0, 1.0);
      const double e1 = C.k1[v] - 1 / r, e2 = C.k2[v] - cosV / (R + r * cosV);
      s += e1 * e1 + e2 * e2;
    }
    return std::sqrt(s / G.vertexCount());
  };
  const double raw = rms(G.curvatures()), smooth = rms(smoothCurvatures(G, 1.5));
  std::printf("[noisy torus] rms curvature error raw %.3e, smoothed (sigma 1.5) %.3e\n", raw, smooth);
  EXPECT_LT(smooth, 0.5 * raw);
}

// GeometryOptions::curvatureSmoothing makes the cached curvatures the smoothed
// ones, so every curvature line type reads the same smoothed surface.
TEST(CurvatureSmoothing, GeometryOptionCachesTheSmoothedCurvatures) {
  const TriMesh m = photic::testing::torus(48, 24);
  Geometry raw(m);
  GeometryOptions o;
  o.curvatureSmoothing = 1.5;
  Geometry smooth(m, o);
  const Curvatures expected = smoothCurvatures(raw, 1.5);
  const Curvatures& got = smooth.curvatures();
  ASSERT_EQ(got.k1.size(), expected.k1.size());
  for (std::size_t v = 0; v < got.k1.size(); ++v) {
    EXPECT_DOUBLE_EQ(got.k1[v], expected.k1[v]);
    EXPECT_DOUBLE_EQ(got.k2[v], expected.k2[v]);
  }
  double differs = 0;
  for (std::size_t v = 0; v < got.k1.size(); ++v) differs = std::max(differs, std::abs(got.k1[v] - raw.curvatures().k1[v]));
  EXPECT_GT(differs, 1e-6);  // smoothing did something
}

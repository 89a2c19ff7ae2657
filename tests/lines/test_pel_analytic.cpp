// PEL position against a closed form (SPEC 1.1, 1.4).
//
// Surface: the extruded height field z = s(x) whose slope is a sum of two
// smooth steps,
//   p(x) = s'(x) = c1 T((x+d)/b) + c2 T((x-d)/b),   T(t) = (1 + tanh t)/2,
//   q(x) = s''(x) = c1/(2b) sech²((x+d)/b) + c2/(2b) sech²((x-d)/b),
// lit by the headlight of an orthographic camera looking down -z, so l = (0,0,1).
//
// Derivation of the 1D condition. The normal is n = (-p, 0, 1)/√(1+p²), so
// f = n·l = (1+p²)^(-1/2). Nothing varies along y, so ∇f points along x and
// its size is the derivative along the arc length σ, dσ = √(1+p²) dx:
//   df/dx = -p q (1+p²)^(-3/2),   |∇f| = |df/dσ| = p q / (1+p²)²   (p, q ≥ 0).
// w = ∇f/|∇f| is the unit tangent along ±x, so D_w|∇f| = ±d|∇f|/dσ and
// D_wD_w|∇f| = d²|∇f|/dσ². Since dσ/dx > 0, the PEL condition
// D_w|∇f| = 0, D_wD_w|∇f| < 0 is exactly: G(x) = p q/(1+p²)² has a local
// maximum at x. The PELs are the straight lines x = x*, one per local maximum
// of G; the local minimum of G between them (where G > 0) must give no line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "photic/geometry/Geometry.h"
#include "photic/lines/pel.h"
#include "support/analytic_meshes.h"

using namespace photic;

namespace {
constexpr double c1 = 0.6, c2 = 0.6, d = 0.35, b = 0.08;
double T(double t) { return 0.5 * (1 + std::tanh(t)); }
double slope(double x) { return c1 * T((x + d) / b) + c2 * T((x - d) / b); }
double sech2(double t) { return 1.0 / (std::cosh(t) * std::cosh(t)); }
double curvatureTerm(double x) { return c1 / (2 * b) * sech2((x + d) / b) + c2 / (2 * b) * sech2((x - d) / b); }
double height(double x) {
  // s(x) = ∫ p = c1 b/2 [(x+d)/b + ln cosh((x+d)/b)] + c2 b/2 [(x-d)/b + ln cosh((x-d)/b)]
  auto part = [](double c, double t) { return 0.5 * c * b * (t + std::log(std::cosh(t))); };
  return part(c1, (x + d) / b) + part(c2, (x - d) / b);
}
double G(double x) {
  const double p = slope(x), q = curvatureTerm(x);
  return p * q / ((1 + p * p) * (1 + p * p));
}

// Local extremum of G in [lo, hi] by golden-section search (sign = +1 max, -1 min).
double extremum(double lo, double hi, double sign) {
  const double r = (std::sqrt(5.0) - 1) / 2;
  double a = lo, c = hi;
  for (int i = 0; i < 200; ++i) {
    const double x1 = c - r * (c - a), x2 = a + r * (c - a);
    if (sign * G(x1) > sign * G(x2)) c = x2;
    else a = x1;
  }
  return 0.5 * (a + c);
}

struct Extrema {
  double leftMax, middleMin, rightMax;
};
Extrema analyticExtrema() { return {extremum(-0.6, -0.1, +1), extremum(-0.2, 0.2, -1), extremum(0.1, 0.6, +1)}; }

Camera topDownOrtho() {
  Camera c;
  c.projection = Camera::Projection::Orthographic;
  c.eye = {0, 0, 5};
  c.target = {0, 0, 0};
  c.up = {0, 1, 0};
  c.orthoHeight = 2.5;
  return c;
}

struct Measured {
  double h;
  double maxError[2];  // for each maximum, over line samples in the interior strip
  double lengthNear[2];
  double lengthNearMinimum;
};

Measured measure(int nx) {
  const double halfY = 0.25;
  Geometry G(photic::testing::heightField(nx, nx / 4, -1.0137, 1, -halfY, halfY, [](double x, double) { return height(x); }));
  const auto lights = prepareLights(G, LightRig{});
  PelParameters params;  // absolute threshold 0: every maximum is kept
  const LineSet pel = photicExtremumLines(G, lights, topDownOrtho(), params);
  const Extrema ex = analyticExtrema();
  const double roots[2] = {ex.leftMax, ex.rightMax};
  Measured m{2.0137 / nx, {0, 0}, {0, 0}, 0};
  for (const auto& line : pel.lines) {
    const auto& v = line.vertices;
    for (std::size_t i = 0; i + 1 < v.size(); ++i) {
      const Vec3 a = v[i].position, c = v[i + 1].position;
      const double segment = norm(c - a), xm = 0.5 * (a.x + c.x);
      for (int r = 0; r < 2; ++r)
        if (std::abs(xm - roots[r]) < 0.1) {
          m.lengthNear[r] += segment;
          if (std::abs(a.y) < 0.8 * halfY) m.maxError[r] = std::max(m.maxError[r], std::abs(a.x - roots[r]));
        }
      if (std::abs(xm - ex.middleMin) < 0.15) m.lengthNearMinimum += segment;
    }
  }
  return m;
}
}  // namespace

TEST(PelAnalytic, ExtrudedDoubleStepHasPelsAtTheMaximaOfGradientMagnitude) {
  const Extrema ex = analyticExtrema();
  std::printf("analytic: maxima of |grad f| at x = %.6f and %.6f, minimum at %.6f (G = %.3g)\n", ex.leftMax,
              ex.rightMax, ex.middleMin, G(ex.middleMin));
  ASSERT_GT(G(ex.middleMin), 0) << "the minimum between the maxima must have a defined w";
  double previous = 1e9, coarsest[2] = {0, 0};
  for (int nx : {50, 100, 200, 400}) {
    const Measured m = measure(nx);
    std::printf("nx=%d h=%.4f  error left=%.3e right=%.3e  (h-relative %.3f, %.3f)\n", nx, m.h, m.maxError[0],
                m.maxError[1], m.maxError[0] / m.h, m.maxError[1] / m.h);
    for (int r = 0; r < 2; ++r) {
      // Each maximum gives one line across the whole strip (its length is the strip width 0.5).
      EXPECT_NEAR(m.lengthNear[r], 0.5, 0.02) << "nx=" << nx << " root " << r;
      EXPECT_LT(m.maxError[r], 0.5 * m.h) << "nx=" << nx << " root " << r;
      if (nx == 50) coarsest[r] = m.maxError[r];
      if (nx == 400) EXPECT_LT(m.maxError[r], coarsest[r] / 4) << "root " << r << ": error must fall under refinement";
    }
    // A root may sit by chance on a grid line at one resolution, so the
    // refinement-by-refinement check is on the worse of the two roots.
    const double worst = std::max(m.maxError[0], m.maxError[1]);
    EXPECT_LT(worst, previous) << "nx=" << nx << ": error must fall under refinement";
    previous = worst;
  }
}

TEST(PelAnalytic, NoLineAtTheMinimumOfGradientMagnitude) {
  for (int nx : {50, 100, 200, 400}) {
    const Measured m = measure(nx);
    EXPECT_EQ(m.lengthNearMinimum, 0.0) << "nx=" << nx;
  }
  // The minimum is a real zero crossing of D_w|∇f| (so the maxima test is what
  // removes it): h changes sign across it on the mesh.
  Geometry Gm(photic::testing::heightField(200, 50, -1, 1, -0.25, 0.25, [](double x, double) { return height(x); }));
  PelFields fields;
  mainIllumination(topDownOrtho(), MainLight::Headlight, 1.0, Gm.mesh().positions, Gm.vertexNormals(), fields.f);
  pelDerivativeChain(Gm, fields, 1e-9);
  const double xmin = analyticExtrema().middleMin;
  int signChanges = 0;
  const auto& topo = Gm.topology();
  for (std::size_t e = 0; e < topo.edgeCount(); ++e) {
    const int a = topo.edgeVertices[e][0], c = topo.edgeVertices[e][1];
    const Vec3 pa = Gm.mesh().positions[a];
    if (std::abs(pa.x - xmin) < 0.05 && fields.h[a] * fields.h[c] < 0) {
      ++signChanges;
      EXPECT_GT(0.5 * (fields.k[a] + fields.k[c]), 0) << "a minimum: D_wD_w|grad f| > 0";
    }
  }
  EXPECT_GT(signChanges, 0);
}

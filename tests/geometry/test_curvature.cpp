// Curvature estimates (Rusinkiewicz 2004) against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "photic/geometry/Geometry.h"
#include "support/analytic_meshes.h"

using namespace photic;

namespace {
// Open cylinder of radius r around the z axis, height h, n × m quads split in two.
TriMesh cylinder(int n, int m, double r, double h) {
  TriMesh t;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      t.positions.push_back({r * std::cos(a), r * std::sin(a), -h / 2 + h * j / m});
    }
  auto id = [&](int i, int j) { return j * n + (i + n) % n; };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      t.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return t;
}
}  // namespace

// On a sphere (and around a cylinder) Max's vertex normals are exactly radial
// for any inscribed triangulation, so n_b - n_a = (p_b - p_a)/r holds exactly
// and the fitted form is exactly I/r: these must be exact to rounding, at any
// resolution. Convergence under refinement is shown on the torus below.
TEST(Curvature, SphereHasBothCurvaturesOneOverRadius) {
  for (int level : {2, 3, 4}) {
    const double r = 2.0;
    Geometry G(photic::testing::icosphere(level, r));
    const auto& C = G.curvatures();
    double err = 0;
    for (std::size_t v = 0; v < G.vertexCount(); ++v)
      err = std::max({err, std::abs(C.k1[v] - 1 / r), std::abs(C.k2[v] - 1 / r)});
    std::printf("[sphere] level %d max |k - 1/r| = %.3e\n", level, err);
    EXPECT_LT(err, 1e-12);
  }
}

TEST(Curvature, CylinderHasOneOverRadiusAroundAndZeroAlong) {
  const double r = 0.5;
  for (int n : {24, 48, 96}) {
    Geometry G(cylinder(n, n / 2, r, 2.0));
    const auto& C = G.curvatures();
    double err = 0, dirErr = 0;
    for (std::size_t v = 0; v < G.vertexCount(); ++v) {
      const Vec3 p = G.mesh().positions[v];
      if (std::abs(p.z) > 0.8) continue;  // boundary rows have one-sided stencils
      err = std::max({err, std::abs(C.k1[v] - 1 / r), std::abs(C.k2[v])});
      dirErr = std::max(dirErr, std::abs(C.d2[v].z) < 1 ? 1 - std::abs(C.d2[v].z) : 0.0);  // d2 along the axis
    }
    std::printf("[cylinder] n=%d max curvature error %.3e, direction error %.3e\n", n, err, dirErr);
    EXPECT_LT(err, 1e-12);
    EXPECT_LT(dirErr, 1e-12);
  }
}

TEST(Curvature, TorusPrincipalCurvaturesAndDirections) {
  const double R = 1.0, r = 0.35;
  double previous = 1e9;
  for (int n : {24, 48, 96}) {
    Geometry G(photic::testing::torus(2 * n, n, R, r));
    const auto& C = G.curvatures();
    double err = 0, dirErr = 0;
    for (std::size_t v = 0; v < G.vertexCount(); ++v) {
      const Vec3 p = G.mesh().positions[v];
      const double rho = std::hypot(p.x, p.y), cosV = (rho - R) / r;
      // Around the tube: 1/r. Along the big circle: cos v / (R + r cos v).
      const double k1 = 1 / r, k2 = cosV / (R + r * cosV);
      err = std::max({err, std::abs(C.k1[v] - k1), std::abs(C.k2[v] - k2)});
      // d2 runs along the big circle, the direction (-y, x, 0)/rho.
      const Vec3 along{-p.y / rho, p.x / rho, 0};
      dirErr = std::max(dirErr, 1 - std::abs(dot(C.d2[v], along)));
    }
    std::printf("[torus] n=%d max curvature error %.3e, direction error %.3e\n", n, err, dirErr);
    EXPECT_LT(err, 0.1 / r);
    EXPECT_LT(dirErr, 1e-3);
    if (previous < 1e9) EXPECT_LT(err, previous / 3) << "second order: error / 4 per halving";
    previous = err;
  }
}

TEST(Curvature, EllipsoidUmbilicsAreWherePrincipalCurvaturesMeet) {
  // x²/a² + y²/b² + z²/c² = 1, a > b > c: four umbilics in the xz plane at
  // x = ±a √((a²-b²)/(a²-c²)), z = ±c √((b²-c²)/(a²-c²)).
  const double a = 1.0, b = 0.7, c = 0.45;
  TriMesh m = photic::testing::icosphere(5);
  for (auto& p : m.positions) p = {a * p.x, b * p.y, c * p.z};
  Geometry G(std::move(m));
  const auto& C = G.curvatures();
  const double ux = a * std::sqrt((a * a - b * b) / (a * a - c * c)), uz = c * std::sqrt((b * b - c * c) / (a * a - c * c));
  for (double sx : {-1.0, 1.0})
    for (double sz : {-1.0, 1.0}) {
      const Vec3 umbilic{sx * ux, 0, sz * uz};
      // The vertex of this quadrant (x, z signs) where k1 - k2 is smallest.
      std::size_t best = 0;
      double bestGap = 1e9;
      for (std::size_t v = 0; v < G.vertexCount(); ++v) {
        const Vec3 p = G.mesh().positions[v];
        if (p.x * sx <= 0 || p.z * sz <= 0) continue;
        if (C.k1[v] - C.k2[v] < bestGap) {
          bestGap = C.k1[v] - C.k2[v];
          best = v;
        }
      }
      EXPECT_LT(norm(G.mesh().positions[best] - umbilic), 0.06) << "umbilic " << sx << "," << sz;
      EXPECT_LT(bestGap, 0.05);
    }
}

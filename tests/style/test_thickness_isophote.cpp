// The isophote distance field and the grid lookup (isophoteDistances,
// sampleGrid in include/photic/style/thickness.h) against images whose
// isophotes are known: linear ramps (straight lines at a known spacing) and
// a radial ramp (circles). Each test prints the errors it checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "photic/core/error.h"
#include "photic/style/thickness.h"

using namespace photic;

namespace {

struct Grid {
  int w, h;
  std::vector<float> v;
};

// Brightness b(x, y) = f(pixel centre).
template <class F>
Grid image(int w, int h, F f) {
  Grid g{w, h, std::vector<float>(std::size_t(w) * h)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) g.v[std::size_t(y) * w + x] = float(f(x + 0.5, y + 0.5));
  return g;
}

// The largest |field - exact| over the pixels.
template <class F>
double maxError(const Grid& g, const std::vector<float>& field, F exact) {
  double worst = 0;
  int wx = 0, wy = 0;
  for (int y = 0; y < g.h; ++y)
    for (int x = 0; x < g.w; ++x) {
      const double e = std::abs(double(field[std::size_t(y) * g.w + x]) - exact(x + 0.5, y + 0.5));
      if (e > worst) worst = e, wx = x, wy = y;
    }
  std::printf("worst at %d %d: field %g exact %g\n", wx, wy, field[std::size_t(wy) * g.w + wx], exact(wx + 0.5, wy + 0.5));
  return worst;
}

// The exact distance from q to the nearest isophote of the ramp
// b = slope · (q · n), n a unit vector: the lines q · n = level / slope,
// each clipped to the rectangle of pixel centres (where the grid has cells).
double nearestLine(Vec2 q, Vec2 n, double slope, const std::vector<double>& levels, const Grid& g) {
  double best = INFINITY;
  const Vec2 t{-n.y, n.x}, lo{0.5, 0.5}, hi{g.w - 0.5, g.h - 0.5};
  for (double tau : levels) {
    const Vec2 o = n * (tau / slope);  // the line o + λ t
    double a = -INFINITY, b = INFINITY;
    bool empty = false;
    for (int axis = 0; axis < 2; ++axis) {
      const double oc = axis ? o.y : o.x, tc = axis ? t.y : t.x, l = axis ? lo.y : lo.x, h = axis ? hi.y : hi.x;
      if (std::abs(tc) < 1e-15) {
        empty = empty || oc < l || oc > h;
        continue;
      }
      const double l0 = (l - oc) / tc, l1 = (h - oc) / tc;
      a = std::max(a, std::min(l0, l1));
      b = std::min(b, std::max(l0, l1));
    }
    if (empty || a > b) continue;
    const double lambda = std::clamp(dot(q - o, t), a, b);
    best = std::min(best, norm(o + t * lambda - q));
  }
  return best;
}

}  // namespace

TEST(IsophoteDistance, LevelsAreEvenlySpaced) {
  EXPECT_EQ(isophoteLevels(1), std::vector<double>{0.5});
  EXPECT_EQ(isophoteLevels(3), (std::vector<double>{0.25, 0.5, 0.75}));
}

TEST(IsophoteDistance, LinearRampGivesDistancesToStraightIsophotes) {
  // b = x / 200 on a 200 x 60 grid: isophotes of 3 levels at x = 50, 100, 150.
  const Grid g = image(200, 60, [](double x, double) { return x / 200; });
  const auto levels = isophoteLevels(3);
  const std::vector<float> d = isophoteDistances(g.v, g.w, g.h, 3);
  const double err =
      maxError(g, d, [&](double x, double y) { return nearestLine({x, y}, {1, 0}, 1.0 / 200, levels, g); });
  std::printf("ramp along x, 3 levels: max |d - exact| = %.3e px\n", err);
  EXPECT_LT(err, 1e-3);  // float storage; the segments lie on the isophotes exactly
}

TEST(IsophoteDistance, TiltedRampGivesDistancesToTiltedLines) {
  // b = (x cos θ + y sin θ) / 250, θ = 35°: lines perpendicular to (cos θ, sin θ).
  const double th = 35 * M_PI / 180, c = std::cos(th), s = std::sin(th);
  const Grid g = image(160, 120, [&](double x, double y) { return (x * c + y * s) / 250; });
  const auto levels = isophoteLevels(4);
  const std::vector<float> d = isophoteDistances(g.v, g.w, g.h, 4);
  const double err =
      maxError(g, d, [&](double x, double y) { return nearestLine({x, y}, {c, s}, 1.0 / 250, levels, g); });
  std::printf("ramp at 35 degrees, 4 levels: max |d - exact| = %.3e px\n", err);
  EXPECT_LT(err, 0.5);   // the brief's bound
  EXPECT_LT(err, 1e-3);  // straight isophotes: exact but for float storage
}

TEST(IsophoteDistance, RadialRampGivesDistancesToCircles) {
  // b = r / 100 round (80, 80): isophotes are circles of radius 100 τ_k,
  // 33.3 and 66.7, inside the 160 x 160 grid.
  const Grid g = image(160, 160, [](double x, double y) { return std::hypot(x - 80, y - 80) / 100; });
  const auto levels = isophoteLevels(2);
  const std::vector<float> d = isophoteDistances(g.v, g.w, g.h, 2);
  const double err = maxError(g, d, [&](double x, double y) {
    const double r = std::hypot(x - 80, y - 80);
    return std::min(std::abs(r - 100 * levels[0]), std::abs(r - 100 * levels[1]));
  });
  std::printf("radial ramp, 2 levels: max |d - exact| = %.3e px\n", err);
  EXPECT_LT(err, 0.5);
  EXPECT_LT(err, 0.05);  // the marching-squares chords' own error
}

TEST(IsophoteDistance, NoIsophoteAcrossTheSurfaceBoundary) {
  // A flat grey disk (0.2) on background (-1): the silhouette is no isophote.
  const Grid g = image(64, 48, [](double x, double y) { return std::hypot(x - 32, y - 24) < 15 ? 0.2 : -1.0; });
  const std::vector<float> d = isophoteDistances(g.v, g.w, g.h, 1);
  const float diagonal = float(std::hypot(64.0, 48.0));
  for (float v : d) EXPECT_EQ(v, diagonal);
  // A ramp inside the disk: its crossings count, the silhouette's do not.
  const Grid ramp = image(64, 48, [](double x, double y) { return std::hypot(x - 32, y - 24) < 15 ? x / 64 : -1.0; });
  const std::vector<float> dr = isophoteDistances(ramp.v, ramp.w, ramp.h, 1);
  const std::size_t centre = std::size_t(24) * 64 + 32, edge = std::size_t(24) * 64 + 20;  // x = 32.5, 20.5
  std::printf("ramp in a disk: d at x = 32.5: %g (want 0.5), at x = 20.5: %g (want 11.5)\n", dr[centre], dr[edge]);
  EXPECT_NEAR(dr[centre], 0.5, 1e-4);
  EXPECT_NEAR(dr[edge], 11.5, 1e-4);
}

TEST(IsophoteDistance, OnePixelHighGridUsesItsCrossings) {
  const Grid g = image(40, 1, [](double x, double) { return x / 40; });
  const std::vector<float> d = isophoteDistances(g.v, g.w, g.h, 1);
  const double err = maxError(g, d, [](double x, double) { return std::abs(x - 20); });
  EXPECT_LT(err, 1e-4);
}

TEST(IsophoteDistance, BadGridsThrowNamingTheField) {
  const std::vector<float> v(12, 0.5f);
  EXPECT_THROW(isophoteDistances(v, 4, 4, 1), ParameterError);
  EXPECT_THROW(isophoteDistances(v, 0, 12, 1), ParameterError);
  EXPECT_THROW(isophoteDistances(v, 4, 3, 0), ParameterError);
  std::vector<float> nan = v;
  nan[5] = NAN;
  try {
    isophoteDistances(nan, 4, 3, 1);
    ADD_FAILURE() << "no error for a NaN";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("brightness is not finite at (1, 1)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(sampleGrid(v, 5, 3, {{1, 1}}), ParameterError);
}

TEST(SampleGrid, BilinearBetweenCentresAndRenormalisedOffTheSurface) {
  const Grid g = image(10, 8, [](double x, double y) { return 0.1 * x + 0.05 * y; });
  const std::vector<Vec2> pts{{3.2, 4.7}, {0.5, 0.5}, {-3, 2}, {9.9, 7.9}};
  const std::vector<double> v = sampleGrid(g.v, g.w, g.h, pts);
  std::printf("bilinear: %.6f %.6f %.6f %.6f\n", v[0], v[1], v[2], v[3]);
  EXPECT_NEAR(v[0], 0.1 * 3.2 + 0.05 * 4.7, 1e-6);  // exact for a linear image
  EXPECT_NEAR(v[1], 0.1 * 0.5 + 0.05 * 0.5, 1e-6);
  EXPECT_NEAR(v[2], 0.1 * 0.5 + 0.05 * 2, 1e-6);    // clamped to the first column's centres
  EXPECT_NEAR(v[3], 0.1 * 9.5 + 0.05 * 7.5, 1e-6);
  // Corners without surface are left out.
  std::vector<float> masked = g.v;
  masked[std::size_t(4) * 10 + 3] = -1;  // the centre (3.5, 4.5)
  const double m = sampleGrid(masked, g.w, g.h, {{3.5, 4.75}})[0];
  EXPECT_NEAR(m, g.v[std::size_t(5) * 10 + 3], 1e-6);  // only (3.5, 5.5) has weight and surface
  EXPECT_EQ(sampleGrid(masked, g.w, g.h, {{3.5, 4.5}})[0], -1);
  EXPECT_EQ(sampleGrid(g.v, g.w, g.h, {{NAN, 1}})[0], -1);
}

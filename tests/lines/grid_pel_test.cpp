// PELs on geometry images (SPEC 1.6): convergence to the exact lines of a
// bump resampled through its exact conformal map, independence from the map
// on a spherical cap (and what ignoring σ costs), marching squares, the
// region rule, determinism. Figures are printed; docs/geometry-images-pel.md
// tabulates them.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstdio>

#include "../../src/lines/grid_zero_set.h"
#include "grid_pel_charts.h"
#include "photic/geometry/Geometry.h"
#include "photic/lines/pel_geometry_image.h"
#include "photic/lines/trace.h"
#include "support/analytic_meshes.h"

using namespace photic;
using photic::testing::GaussianBump;

namespace {
GeometryImage imageOf(std::vector<GeometryImageChart> charts) {
  GeometryImage image;
  image.charts = std::move(charts);
  image.resolution = image.charts.front().width;
  return image;
}

LineSet gridLines(const Geometry& G, const GeometryImageChart& chart, const PreparedLights& lights, Vec3 l) {
  return photicExtremumLinesOnGeometryImage(G, imageOf({chart}), lights, photic::testing::orthoToward(l), PelParameters{});
}

struct Stats {
  double max = 0, sum = 0;
  std::size_t n = 0;
  void add(double d) {
    max = std::max(max, d);
    sum += d;
    ++n;
  }
  double mean() const { return n ? sum / n : 0; }
};

// The exact zero set of the bump's h nearest (x, y), searched along ∇h in
// the height field's coordinates (an upper bound of the distance to the
// zero set), within `reach`; false when h keeps its sign there.
bool nearestRoot(const GaussianBump& bump, Vec3 l, double x, double y, double reach, Vec2& root) {
  const double e = 1e-6;
  Vec2 d{bump.h(x + e, y, l) - bump.h(x - e, y, l), bump.h(x, y + e, l) - bump.h(x, y - e, l)};
  d = d * (1 / norm(d));
  auto H = [&](double s) { return bump.h(x + s * d.x, y + s * d.y, l); };
  const double step = reach / 16;
  for (int i = 0; i < 16; ++i)
    for (double sign : {1.0, -1.0}) {
      double a = sign * i * step, b = sign * (i + 1) * step;
      if ((H(a) >= 0) == (H(b) >= 0)) continue;
      for (int it = 0; it < 80; ++it) {
        const double m = 0.5 * (a + b);
        ((H(m) >= 0) == (H(a) >= 0) ? a : b) = m;
      }
      root = {x + 0.5 * (a + b) * d.x, y + 0.5 * (a + b) * d.y};
      return true;
    }
  return false;
}

Vec3 onBump(const GaussianBump& bump, Vec2 p) { return {p.x, p.y, bump.height(p.x, p.y)}; }

// The distances of a line set's vertices (within 0.7 of the top, away from
// the one-sided stencils of the border) to the exact zero set, and how many
// lie nearest a minimum (D_w h ≥ 0) or find no exact zero within `reach`.
struct BumpErrors {
  Stats error, kScale;
  std::size_t minima = 0, misses = 0;
  double worstK = 0;  // the largest D_w h ≥ 0 at a nearest zero
};
BumpErrors bumpErrors(const GaussianBump& bump, Vec3 l, const LineSet& pel, double reach) {
  BumpErrors m;
  for (const Polyline& line : pel.lines)
    for (const LineVertex& v : line.vertices) {
      if (std::hypot(v.position.x, v.position.y) > 0.7) continue;
      Vec2 root;
      if (!nearestRoot(bump, l, v.position.x, v.position.y, reach, root)) {
        ++m.misses;
        continue;
      }
      m.error.add(norm(onBump(bump, root) - v.position));
      const double k = bump.k(root.x, root.y, l);
      m.kScale.add(std::abs(k));
      if (k >= 0) {
        ++m.minima;
        m.worstK = std::max(m.worstK, k);
      }
    }
  return m;
}
}  // namespace

TEST(GridPelConvergence, BumpThroughItsConformalMapConvergesToTheExactLines) {
  // A height field's own (x, y) map is not conformal, so σ = sqrt(dA_3D/dA_2D)
  // would make the grid gradient wrong by the anisotropy and the lines would
  // converge to a biased set; the bump is a surface of revolution, whose
  // isothermal coordinates are exact (grid_pel_charts.h), so the lines must
  // converge to the true PELs.
  const GaussianBump bump;
  const Vec3 l = normalized({0.35, 0.2, 1});
  const int meshN = 64;
  Geometry G(photic::testing::heightField(meshN, meshN, -1, 1, -1, 1,
                                          [&](double x, double y) { return bump.height(x, y); }));
  const PreparedLights lights = prepareLights(G, LightRig{});
  double previousMean = 0;
  for (int N : {64, 128, 256, 512}) {
    const double texel = 2.0 / N;  // plane texel; the surface texel is λ·texel ≤ texel
    const LineSet pel = gridLines(G, photic::testing::conformalBumpChart(bump, N, meshN), lights, l);
    const BumpErrors m = bumpErrors(bump, l, pel, 3 * texel);
    const Stats& error = m.error;
    // Coverage: the exact maxima found along rays from the top all have a grid line within a texel.
    Stats coverage;
    std::size_t far = 0;
    for (int j = 0; j < 360; ++j) {
      const double phi = 2 * M_PI * j / 360;
      const Vec2 dir{std::cos(phi), std::sin(phi)};
      for (double r = 0.05; r < 0.65; r += 0.002) {
        const double a = bump.h(r * dir.x, r * dir.y, l), b = bump.h((r + 0.002) * dir.x, (r + 0.002) * dir.y, l);
        if ((a >= 0) == (b >= 0)) continue;
        double lo = r, hi = r + 0.002;
        for (int it = 0; it < 60; ++it) {
          const double m = 0.5 * (lo + hi);
          ((bump.h(m * dir.x, m * dir.y, l) >= 0) == (a >= 0) ? lo : hi) = m;
        }
        const Vec2 p = dir * (0.5 * (lo + hi));
        if (bump.k(p.x, p.y, l) > -0.5) continue;  // near a line's end, where k changes sign
        const double d = photic::testing::distanceToLines(onBump(bump, p), pel.lines);
        coverage.add(d);
        far += d > texel;
      }
    }
    std::printf("[grid PEL] bump N=%d: %zu lines, %zu vertices measured: error max %.3g mean %.3g "
                "(%.4f / %.4f texel), %zu minima (largest D_w h %.3g, mean |D_w h| %.3g), %zu misses\n",
                N, pel.lines.size(), error.n, error.max, error.mean(), error.max / texel, error.mean() / texel,
                m.minima, m.worstK, m.kScale.mean(), m.misses);
    std::printf("[grid PEL]   exact maxima %zu, farther than a texel from a grid line %zu, max %.3g texel\n",
                coverage.n, far, coverage.max / texel);
    ASSERT_GT(error.n, 20u);
    EXPECT_EQ(m.misses, 0u);
    // A vertex whose nearest exact zero is a minimum lies where a line ends,
    // where the exact test changes sign: it is small there.
    EXPECT_LT(m.worstK, 0.25 * m.kScale.mean());
    EXPECT_LT(error.max, texel);
    EXPECT_GT(coverage.n, 100u);
    if (N >= 128) EXPECT_EQ(far, 0u);  // N = 64 leaves gaps a few texels long (printed)
    if (previousMean > 0) EXPECT_GT(previousMean / error.mean(), 1.8) << "N=" << N;
    previousMean = error.mean();
    if (N < 256) continue;
    // The height field's own map, with the area-ratio σ: biased, not convergent.
    const LineSet biased = gridLines(G, photic::testing::heightFieldBumpChart(bump, N, meshN), lights, l);
    const BumpErrors b = bumpErrors(bump, l, biased, 24 * texel);
    std::printf("[grid PEL]   through the (x, y) map instead: error max %.3g mean %.3g (%.2f / %.2f texel), %zu misses\n",
                b.error.max, b.error.mean(), b.error.max / texel, b.error.mean() / texel, b.misses);
    EXPECT_GT(b.error.mean(), 10 * error.mean());
  }
}

namespace {
// The spherical cap's exact PEL under the directional light l: f = n·l,
// |∇f| = sin α (α the angle from l), h = −cos α, D_w h = −sin α < 0, so the
// PEL is the great circle n·l = 0, a maximum everywhere.
double distanceToGreatCircle(Vec3 p, Vec3 l) {
  const Vec3 q = normalized(p - l * dot(p, l));
  return norm(p - q);
}

struct MapLines {
  LineSet compensated, uncompensated;
  double texel = 0;  // mean σ of the chart's texels
};

MapLines capLines(const photic::testing::PlaneMap& map, int N, const Geometry& G, const PreparedLights& lights,
                  Vec3 l) {
  MapLines out;
  const GeometryImageChart chart = photic::testing::sphereCapChart(map, N);
  double sum = 0;
  int n = 0;
  for (std::size_t t = 0; t < chart.face.size(); ++t)
    if (chart.face[t] >= 0) {
      sum += chart.scale[t];
      ++n;
    }
  out.texel = sum / n;
  out.compensated = gridLines(G, chart, lights, l);
  out.uncompensated = gridLines(G, photic::testing::sphereCapChart(map, N, false), lights, l);
  return out;
}

// Distances from every vertex of `a` to the lines of `b`.
Stats linesApart(const LineSet& a, const LineSet& b) {
  Stats s;
  for (const Polyline& line : a.lines)
    for (const LineVertex& v : line.vertices) s.add(photic::testing::distanceToLines(v.position, b.lines));
  return s;
}
}  // namespace

TEST(GridPelConformal, SphereCapLinesDoNotDependOnTheConformalMap) {
  const Vec3 l = normalized({1, 0, 0.5});  // the great circle crosses the cap 26.6° from the pole
  Geometry G(photic::testing::heightField(2, 2, -1, 1, -1, 1, [](double, double) { return 0.0; }));
  const PreparedLights lights = prepareLights(G, LightRig{});
  const double rho = std::tan(M_PI / 6);  // the cap's stereographic radius
  using C = std::complex<double>;
  photic::testing::PlaneMap stereographic{[](C z) { return z; }, [](C) { return 1.0; }, {-1.02 * rho, -1.02 * rho},
                                          2.04 * rho};
  // A Möbius map of the disc, w = (z + a)/(1 + a z): its stretch varies by
  // a factor of about 2 across the cap, unlike the stereographic one's.
  const double a = 0.5;
  const double z1 = (rho - a) / (1 - a * rho), z2 = (-rho - a) / (1 + a * rho);
  const double cx = 0.5 * (z1 + z2), rr = 0.5 * (z1 - z2);
  photic::testing::PlaneMap mobius{[a](C z) { return (z + a) / (1.0 + a * z); },
                                   [a](C z) { return (1 - a * a) / std::norm(1.0 + a * z); },
                                   {cx - 1.02 * rr, -1.02 * rr},
                                   2.04 * rr};
  const int N = 256;
  const MapLines A = capLines(stereographic, N, G, lights, l), B = capLines(mobius, N, G, lights, l);
  const double texel = std::min(A.texel, B.texel);
  auto truth = [&](const LineSet& s) {
    Stats e;
    for (const Polyline& line : s.lines)
      for (const LineVertex& v : line.vertices) e.add(distanceToGreatCircle(v.position, l));
    return e;
  };
  const Stats trueA = truth(A.compensated), trueB = truth(B.compensated);
  const Stats ab = linesApart(A.compensated, B.compensated), ba = linesApart(B.compensated, A.compensated);
  const Stats uab = linesApart(A.uncompensated, B.uncompensated), uba = linesApart(B.uncompensated, A.uncompensated);
  const Stats utrueA = truth(A.uncompensated), utrueB = truth(B.uncompensated);
  std::printf("[grid PEL] sphere cap N=%d, texel %.4g (stereographic) %.4g (Möbius)\n", N, A.texel, B.texel);
  std::printf("[grid PEL]   with σ:    to the true line max/mean  %.3g / %.3g (stereographic)  %.3g / %.3g (Möbius); "
              "between the maps max %.3g mean %.3g\n",
              trueA.max, trueA.mean(), trueB.max, trueB.mean(), std::max(ab.max, ba.max), 0.5 * (ab.mean() + ba.mean()));
  std::printf("[grid PEL]   σ = 1:     to the true line max/mean  %.3g / %.3g (stereographic)  %.3g / %.3g (Möbius); "
              "between the maps max %.3g mean %.3g\n",
              utrueA.max, utrueA.mean(), utrueB.max, utrueB.mean(), std::max(uab.max, uba.max),
              0.5 * (uab.mean() + uba.mean()));
  ASSERT_GT(trueA.n, 50u);
  ASSERT_GT(trueB.n, 50u);
  EXPECT_LT(trueA.max, texel);
  EXPECT_LT(trueB.max, texel);
  EXPECT_LT(std::max(ab.max, ba.max), texel);
  ASSERT_GT(uab.n, 50u);
  EXPECT_GT(0.5 * (uab.mean() + uba.mean()), 10 * 0.5 * (ab.mean() + ba.mean()));
  EXPECT_GT(std::max(uab.max, uba.max), 5 * texel);
}

// Geometry-image PELs (SPEC 1.6): marching squares on saddles and closed
// contours, lines kept only in a chart's own texels, the region rule of the
// light model on the grid (SPEC 1.2), and determinism across thread counts.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstdio>
#include <functional>

#include "../../src/lines/grid_zero_set.h"
#include "grid_pel_charts.h"
#include "photic/geometry/Geometry.h"
#include "photic/lines/pel_geometry_image.h"
#include "photic/lines/trace.h"
#include "support/analytic_meshes.h"

using namespace photic;

namespace {
// The zero set of h(x, y) sampled at integer texel coordinates, every crossing kept.
detail::GridZeroSet zeroSetOf(int W, int H, const std::function<double(double, double)>& h) {
  detail::GridZeroSet zs;
  zs.reset(W, H);
  auto value = [&](int t) { return h(t % W, t / W); };
  for (int e = 0; e < zs.edges.count(); ++e) {
    const auto [a, b] = zs.edges.ends(e);
    zs.t[e] = zeroCrossing(value(a), value(b));
    zs.kept[e] = zs.t[e] >= 0;
  }
  for (int y = 0; y + 1 < H; ++y)
    for (int x = 0; x + 1 < W; ++x)
      zs.cell[std::size_t(y) * (W - 1) + x] = detail::cellCode(h(x, y), h(x + 1, y), h(x + 1, y + 1), h(x, y + 1));
  return zs;
}

Vec2 crossingPoint(const detail::GridZeroSet& zs, int e) {
  const auto [a, b] = zs.edges.ends(e);
  const int W = zs.edges.width;
  const Vec2 pa(a % W, a / W), pb(b % W, b / W);
  return pa * (1 - zs.t[e]) + pb * zs.t[e];
}

bool onBorder(Vec2 p, int W, int H) {
  const double e = 1e-6;
  return p.x < e || p.y < e || p.x > W - 1 - e || p.y > H - 1 - e;
}

Camera topDown() { return photic::testing::orthoToward({0, 0, 1}); }

// A flat chart over [−1, 1]² (the identity map, conformal, σ = texel size)
// whose normals make the headlight's f equal F(x, y), faces from a flat
// heightField(meshN, meshN) mesh.
GeometryImageChart flatChart(int N, int meshN, const std::function<double(double, double)>& F) {
  GeometryImageChart c = photic::testing::emptyChart(N, N);
  const double tau = 2.0 / N;
  for (int y = 0; y < N; ++y)
    for (int x = 0; x < N; ++x) {
      const std::size_t t = std::size_t(y) * N + x;
      const double px = -1 + (x + 0.5) * tau, py = -1 + (y + 0.5) * tau, f = F(px, py);
      c.position[t] = {px, py, 0};
      c.normal[t] = {std::sqrt(1 - f * f), 0, f};
      c.scale[t] = float(tau);
      c.face[t] = photic::testing::heightFieldFace(meshN, meshN, -1, 1, -1, 1, px, py, c.barycentric[t]);
    }
  return c;
}

TriMesh flatMesh(int n) {
  return photic::testing::heightField(n, n, -1, 1, -1, 1, [](double, double) { return 0.0; });
}

LineSet linesOn(const Geometry& G, std::vector<GeometryImageChart> charts, const PreparedLights& lights,
                const Camera& camera) {
  GeometryImage image;
  image.charts = std::move(charts);
  return photicExtremumLinesOnGeometryImage(G, image, lights, camera, PelParameters{});
}

// f = 0.5 + 0.3 tanh(s/0.15), s the signed distance to the line
// x cos 30° + y sin 30° = 0.1: |∇f| peaks on that line, a PEL.
double edgeProfile(double x, double y) {
  return 0.5 + 0.3 * std::tanh((x * std::cos(M_PI / 6) + y * std::sin(M_PI / 6) - 0.1) / 0.15);
}
}  // namespace

TEST(GridPelMarchingSquares, SaddleCellsGiveNonCrossingSegments) {
  // h = (x − 3.5)(y − 3.5) + ε: the cell round (3.5, 3.5) has four crossings;
  // the zero set is the two branches of the hyperbola (x−3.5)(y−3.5) = −ε,
  // in the quadrants where that product has the sign of −ε.
  for (double eps : {0.05, -0.05}) {
    const auto zs = zeroSetOf(8, 8, [eps](double x, double y) { return (x - 3.5) * (y - 3.5) + eps; });
    const auto chains = detail::traceGridZeroSet(zs);
    ASSERT_EQ(chains.size(), 2u) << "eps " << eps;
    for (const auto& chain : chains) {
      EXPECT_FALSE(chain.closed);
      EXPECT_TRUE(onBorder(crossingPoint(zs, chain.edges.front()), 8, 8));
      EXPECT_TRUE(onBorder(crossingPoint(zs, chain.edges.back()), 8, 8));
      // One branch per chain: every point in the same quadrant, on the side −ε.
      const Vec2 first = crossingPoint(zs, chain.edges.front());
      for (int e : chain.edges) {
        const Vec2 p = crossingPoint(zs, e);
        EXPECT_EQ(p.x > 3.5, first.x > 3.5) << "eps " << eps;
        EXPECT_EQ(p.y > 3.5, first.y > 3.5) << "eps " << eps;
        EXPECT_LT((p.x - 3.5) * (p.y - 3.5) * eps, 0);
      }
    }
  }
}

TEST(GridPelMarchingSquares, ClosedContourIsOneClosedPolyline) {
  const double cx = 10.3, cy = 9.7, R = 6;
  const auto zs = zeroSetOf(24, 24, [&](double x, double y) { return std::hypot(x - cx, y - cy) - R; });
  const auto chains = detail::traceGridZeroSet(zs);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_TRUE(chains[0].closed);
  double worst = 0;
  for (int e : chains[0].edges) {
    const Vec2 p = crossingPoint(zs, e);
    worst = std::max(worst, std::abs(std::hypot(p.x - cx, p.y - cy) - R));
  }
  std::printf("[grid PEL] circle R=6 texels: %zu crossings, radius error max %.3g texel\n", chains[0].edges.size(),
              worst);
  EXPECT_GT(chains[0].edges.size(), 40u);
  EXPECT_LT(worst, 0.05);
}

TEST(GridPelMarchingSquares, NotOwnTexelsCarryNoLine) {
  const int N = 64, meshN = 16;
  const double tau = 2.0 / N;
  Geometry G(flatMesh(meshN));
  const PreparedLights lights = prepareLights(G, LightRig{});
  GeometryImageChart chart = flatChart(N, meshN, edgeProfile);
  auto span = [](const LineSet& s, double& lo, double& hi, double& offLine) {
    lo = 1e9, hi = -1e9, offLine = 0;
    for (const auto& l : s.lines)
      for (const auto& v : l.vertices) {
        lo = std::min(lo, v.position.y);
        hi = std::max(hi, v.position.y);
        offLine = std::max(offLine, std::abs(v.position.x * std::cos(M_PI / 6) + v.position.y * std::sin(M_PI / 6) - 0.1));
      }
  };
  double lo, hi, off;
  const LineSet all = linesOn(G, {chart}, lights, topDown());
  span(all, lo, hi, off);
  std::printf("[grid PEL] tanh edge, all texels own: %zu lines, y in [%.3f, %.3f], off the line %.3g texel\n",
              all.lines.size(), lo, hi, off / tau);
  ASSERT_EQ(all.lines.size(), 1u);
  EXPECT_GT(hi, 0.5);
  EXPECT_LT(off, 0.1 * tau);

  for (int y = N / 2; y < N; ++y)
    for (int x = 0; x < N; ++x) chart.own[std::size_t(y) * N + x] = 0;  // texel centres at y > 0
  const LineSet half = linesOn(G, {chart}, lights, topDown());
  span(half, lo, hi, off);
  std::printf("[grid PEL] tanh edge, texels y > 0 not own: %zu lines, y in [%.3f, %.3f]\n", half.lines.size(), lo, hi);
  ASSERT_EQ(half.lines.size(), 1u);
  EXPECT_LT(lo, -0.5);
  EXPECT_LE(hi, 0.5 * tau);  // a vertex takes its nearer texel, which is own
}

TEST(GridPelRegions, AuxiliaryLightShadesOnlyItsRegion) {
  // SPEC 1.2 on the grid, as PelLights.AuxiliaryLightOnFeatureFreePatch…
  // on the mesh: a flat plane under the headlight has f = 1 (no line); a
  // spot at height 1 gives f = (ρ² + 1)^(-1/2) in its region, whose |∇f|
  // grows out to ρ = 1/√2, beyond the region's radius 0.4, so no line at
  // all, while a switch of f at the border would be an edge there.
  const int N = 128;
  const double tau = 2.0 / N;
  Geometry G(flatMesh(80));
  const GeometryImageChart chart = flatChart(N, 80, [](double, double) { return 1.0; });
  auto rigWithin = [&](double radius) {
    AuxiliaryLight spot;
    spot.position = {0, 0, 1};
    for (std::size_t v = 0; v < G.vertexCount(); ++v)
      if (norm(G.mesh().positions[v]) < radius) spot.region.push_back(int(v));
    LightRig rig;
    rig.auxiliary.push_back(spot);
    return prepareLights(G, rig);
  };
  const PreparedLights lights = rigWithin(0.4);
  const GridPelFields F = gridPelFields(chart, G, lights, topDown());
  int inside = 0, outside = 0;
  double worst = 0;
  for (std::size_t t = 0; t < F.f.size(); ++t) {
    const double rho = std::hypot(chart.position[t].x, chart.position[t].y);
    if (F.region[t] == 0) {
      ++inside;
      worst = std::max(worst, std::abs(F.f[t] - 1 / std::sqrt(rho * rho + 1)));
      EXPECT_LT(rho, 0.45);
      EXPECT_LT(F.f[t], 1.0);
    } else {
      ++outside;
      EXPECT_EQ(F.f[t], 1.0);
      EXPECT_GT(rho, 0.35);
    }
  }
  const LineSet pel = linesOn(G, {chart}, lights, topDown());
  std::printf("[grid PEL] spot region r=0.4: %d texels lit by the spot (f error %.2g), %d by the headlight, %zu lines\n",
              inside, worst, outside, pel.lines.size());
  EXPECT_GT(inside, 1000);
  EXPECT_LT(worst, 1e-6);
  EXPECT_EQ(pel.lines.size(), 0u);

  // Control: a region over the whole patch has the spot's PEL, the circle ρ = 1/√2.
  const LineSet whole = linesOn(G, {chart}, rigWithin(3), topDown());
  double off = 0;
  for (const auto& l : whole.lines)
    for (const auto& v : l.vertices) off = std::max(off, std::abs(std::hypot(v.position.x, v.position.y) - M_SQRT1_2));
  std::printf("[grid PEL] spot region over the patch: %zu lines, length %.4f (circle %.4f), off the circle %.3g texel\n",
              whole.lines.size(), whole.totalLength(), 2 * M_PI * M_SQRT1_2, off / tau);
  ASSERT_EQ(whole.lines.size(), 1u);
  EXPECT_TRUE(whole.lines[0].closed);
  EXPECT_NEAR(whole.totalLength(), 2 * M_PI * M_SQRT1_2, 0.01);
  EXPECT_LT(off, 0.1 * tau);
}

TEST(GridPelDeterminism, SameLinesWithOneAndTwoThreads) {
  const photic::testing::GaussianBump bump;
  Geometry G(flatMesh(32));
  const PreparedLights lights = prepareLights(G, LightRig{});
  using C = std::complex<double>;
  const double rho = 1.02 * std::tan(M_PI / 6);
  const photic::testing::PlaneMap stereographic{[](C z) { return z; }, [](C) { return 1.0; }, {-rho, -rho}, 2 * rho};
  std::vector<GeometryImageChart> charts = {photic::testing::conformalBumpChart(bump, 160, 32),
                                            photic::testing::sphereCapChart(stereographic, 128),
                                            flatChart(96, 32, edgeProfile)};
  const Camera camera = photic::testing::orthoToward(normalized({0.35, 0.2, 1}));
  auto run = [&](int threads) {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, threads);
    return linesOn(G, charts, lights, camera);
  };
  const LineSet one = run(1), two = run(2);
  std::printf("[grid PEL] three charts: %zu lines, %zu vertices\n", one.lines.size(), one.vertexCount());
  ASSERT_GT(one.lines.size(), 3u);
  ASSERT_EQ(one.lines.size(), two.lines.size());
  for (std::size_t i = 0; i < one.lines.size(); ++i) {
    const auto &a = one.lines[i], &b = two.lines[i];
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    EXPECT_EQ(a.closed, b.closed);
    EXPECT_EQ(a.strength, b.strength);
    for (std::size_t j = 0; j < a.vertices.size(); ++j) {
      EXPECT_EQ(a.vertices[j].position.x, b.vertices[j].position.x);
      EXPECT_EQ(a.vertices[j].position.y, b.vertices[j].position.y);
      EXPECT_EQ(a.vertices[j].position.z, b.vertices[j].position.z);
      EXPECT_EQ(a.vertices[j].face, b.vertices[j].face);
      EXPECT_EQ(a.vertices[j].gradientMagnitude, b.vertices[j].gradientMagnitude);
    }
  }
}

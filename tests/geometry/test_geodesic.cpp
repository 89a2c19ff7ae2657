// Geodesic discs and ring growth for light regions (geometry/geodesic.h).
#include <gtest/gtest.h>

#include <cmath>

#include "photic/core/error.h"
#include "photic/geometry/Geometry.h"
#include "photic/geometry/geodesic.h"
#include "support/analytic_meshes.h"

using namespace photic;

namespace {
// The face whose centroid is nearest to p.
SurfacePoint nearestFace(const Geometry& g, Vec3 p) {
  const auto& m = g.mesh();
  int best = 0;
  double bestD = 1e300;
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto& t = m.faces[f];
    const Vec3 c = (1.0 / 3) * (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]);
    if (squaredNorm(c - p) < bestD) bestD = squaredNorm(c - p), best = int(f);
  }
  return {best, {1.0 / 3, 1.0 / 3, 1.0 / 3}};
}
}  // namespace

TEST(Geodesic, DistancesOnAPlaneApproachEuclideanFromAbove) {
  // Edge paths are never shorter than the straight line and, on a regular
  // triangulated grid, at most the 8-direction path bound (1.083×) longer.
  Geometry g(photic::testing::heightField(60, 60, -1, 1, -1, 1, [](double, double) { return 0.0; }));
  const SurfacePoint s = nearestFace(g, {0.013, -0.021, 0});
  const auto& f = g.mesh().faces[std::size_t(s.face)];
  const auto& P = g.mesh().positions;
  const Vec3 p = (1.0 / 3) * (P[f[0]] + P[f[1]] + P[f[2]]);
  const auto d = geodesicDistances(g, s, 0.6);
  std::size_t reached = 0;
  for (std::size_t v = 0; v < P.size(); ++v) {
    const double e = norm(P[v] - p);
    if (!std::isfinite(d[v])) {
      EXPECT_GT(e, 0.6 / 1.09 - 1e-9) << v;  // only far vertices are unreached
      continue;
    }
    ++reached;
    EXPECT_GE(d[v], e - 1e-12);
    EXPECT_LE(d[v], 1.09 * e + 0.05);  // + one edge for the start inside the face
  }
  EXPECT_GT(reached, 500u);
}

TEST(Geodesic, DiscOnASphereIsTheSphericalCap) {
  // On the unit sphere the geodesic distance from the north pole is the polar
  // angle: the disc of radius ρ is the cap θ ≤ ρ. Edge paths zigzag on an
  // icosphere (up to ~13 % longer than the arc), so the disc holds at least
  // the cap of 0.87 ρ and nothing beyond ρ.
  Geometry g(photic::testing::icosphere(5));
  const SurfacePoint top = nearestFace(g, {0, 0, 1});
  const double rho = 0.5;
  const auto disc = geodesicDisc(g, top, rho);
  const auto& P = g.mesh().positions;
  std::size_t inCap = 0;
  for (std::size_t v = 0; v < P.size(); ++v)
    if (std::acos(std::clamp(P[v].z, -1.0, 1.0)) <= rho * 0.87) ++inCap;
  for (int v : disc) EXPECT_LE(std::acos(std::clamp(P[v].z, -1.0, 1.0)), rho + 0.03) << v;
  EXPECT_GE(disc.size(), inCap);
  EXPECT_TRUE(std::is_sorted(disc.begin(), disc.end()));
  // Radius 0 still gives the nearest corner: a light always has a region.
  EXPECT_EQ(geodesicDisc(g, top, 0).size(), 1u);
}

TEST(Geodesic, GrowAndShrinkByRings) {
  Geometry g(photic::testing::icosphere(4));
  const auto seed = geodesicDisc(g, nearestFace(g, {1, 0, 0}), 0);
  const auto one = growRegion(g, seed, 1);
  // One ring around a vertex: the vertex and its neighbours (valence 5 or 6).
  EXPECT_GE(one.size(), 6u);
  EXPECT_LE(one.size(), 7u);
  const auto three = growRegion(g, seed, 3);
  EXPECT_GT(three.size(), one.size());
  EXPECT_EQ(growRegion(g, three, -2), one);
  EXPECT_TRUE(growRegion(g, one, -1) == seed);
  EXPECT_TRUE(growRegion(g, seed, -1).empty());
  EXPECT_THROW(growRegion(g, {int(g.vertexCount())}, 1), ParameterError);
  EXPECT_THROW(geodesicDisc(g, {-1, {1, 0, 0}}, 0.1), ParameterError);
  EXPECT_THROW(geodesicDisc(g, {0, {1, 0, 0}}, -1), ParameterError);
}

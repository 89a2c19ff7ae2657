// Taubin λ|μ smoothing of isosurfaces (SPEC §1.7): noise goes, size stays,
// an open surface's border stays put.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mesh_checks.h"
#include "photic/volume/isosurface.h"

using namespace photic;
using namespace photic::test;

namespace {

struct Radii {
  double mean = 0, spread = 0;  // mean and standard deviation of |p|
};
Radii radii(const TriMesh& m) {
  Radii r;
  for (const Vec3& p : m.positions) r.mean += norm(p);
  r.mean /= double(m.positions.size());
  for (const Vec3& p : m.positions) r.spread += (norm(p) - r.mean) * (norm(p) - r.mean);
  r.spread = std::sqrt(r.spread / double(m.positions.size()));
  return r;
}

}  // namespace

TEST(TaubinSmooth, RemovesNoiseWithoutShrinking) {
  TriMesh m = isosurface(sampleCube(1.5, 1.0 / 16, [](Vec3 p) { return 1.0 - norm(p); }), 0.0);
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0, 0.01);
  for (Vec3& p : m.positions) p = p * (1 + noise(rng));
  const Radii before = radii(m);
  TriMesh shrunk = m;
  taubinSmooth(m, 10);
  const Radii after = radii(m);
  std::printf("noisy sphere: radius spread %.4f -> %.4f, mean %.5f -> %.5f\n", before.spread, after.spread,
              before.mean, after.mean);
  EXPECT_LT(after.spread, before.spread / 2);
  EXPECT_NEAR(after.mean, before.mean, 0.01 * before.mean);
  // The μ steps are what keeps the size: λ steps alone lose more than ten
  // times as much radius.
  taubinSmooth(shrunk, 10, 0.5, 0.0);
  EXPECT_GT(before.mean - radii(shrunk).mean, 10 * std::abs(after.mean - before.mean));
}

TEST(TaubinSmooth, KeepsTheBorderOfAnOpenSurface) {
  // A sphere cut by the volume's x = 0 face: an open cap with a circular rim.
  const Volume v = sampleField({30, 41, 41}, {0.05, 0.05, 0.05}, {0.3, -1, -1},
                               {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}},
                               [](Vec3 p) { return 0.9 - norm(p); });
  const TriMesh before = isosurface(v, 0.0);
  IsosurfaceOptions o;
  o.smoothingIterations = 5;
  const TriMesh after = isosurface(v, 0.0, o);
  ASSERT_EQ(before.positions.size(), after.positions.size());
  int border = 0, moved = 0;
  for (std::size_t i = 0; i < before.positions.size(); ++i) {
    if (std::abs(before.positions[i].x - 0.3) < 1e-12) {
      ++border;
      EXPECT_EQ(before.positions[i], after.positions[i]);
    } else if (before.positions[i] != after.positions[i]) {
      ++moved;
    }
  }
  EXPECT_GT(border, 20);
  EXPECT_GT(moved, 100);
  EXPECT_GT(meshFacts(after).boundaryEdges, 20);
}

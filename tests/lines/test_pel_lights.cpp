// The region-switching rule of the PEL light model (SPEC 1.2) and determinism.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>

#include "photic/core/error.h"
#include "photic/geometry/Geometry.h"
#include "photic/lines/pel.h"
#include "photic/lines/trace.h"
#include "support/analytic_meshes.h"

using namespace photic;

namespace {
Camera topDownOrtho() {
  Camera c;
  c.projection = Camera::Projection::Orthographic;
  c.eye = {0, 0, 5};
  c.target = {0, 0, 0};
  c.orthoHeight = 2.5;
  return c;
}

std::vector<int> verticesWithin(const Geometry& G, Vec3 c, double r) {
  std::vector<int> out;
  for (std::size_t v = 0; v < G.vertexCount(); ++v)
    if (norm(G.mesh().positions[v] - c) < r) out.push_back(int(v));
  return out;
}

std::vector<Vec3> samples(const LineSet& s) {
  std::vector<Vec3> out;
  for (const auto& l : s.lines)
    for (const auto& v : l.vertices) out.push_back(v.position);
  return out;
}

double distanceToSet(Vec3 p, const std::vector<Vec3>& set) {
  double best = 1e300;
  for (const Vec3& q : set) best = std::min(best, norm(p - q));
  return best;
}
}  // namespace

TEST(PelLights, AuxiliaryLightOnFeatureFreePatchAddsNoLineAlongRegionBorder) {
  // A flat plane under the headlight has constant f, so no PEL anywhere. A spot
  // at height 1 above the plane gives f = (ρ² + 1)^(-1/2) inside the region, whose
  // |∇f| grows monotonically out to ρ = 1/√2 — beyond the region radius 0.4 — so
  // the correct result is no line at all, while a naive switch of f at the
  // border would be an edge of illumination there.
  Geometry G(photic::testing::heightField(80, 80, -1, 1, -1, 1, [](double, double) { return 0.0; }));
  const double radius = 0.4;
  AuxiliaryLight spot;
  spot.position = {0, 0, 1};
  spot.region = verticesWithin(G, {0, 0, 0}, radius);
  LightRig rig;
  rig.auxiliary.push_back(spot);
  const auto lights = prepareLights(G, rig);
  const LineSet pel = photicExtremumLines(G, lights, topDownOrtho(), PelParameters{});
  EXPECT_EQ(pel.lines.size(), 0u);

  // Control: one field that switches from f_aux to f_main at the border has
  // kept maxima right on the border — what the rule prevents.
  PelFields mixed;
  mainIllumination(topDownOrtho(), MainLight::Headlight, 1.0, G.mesh().positions, G.vertexNormals(), mixed.f);
  for (int v : spot.region)
    mixed.f[v] = auxiliaryIllumination(lights.rig.auxiliary[0], G.mesh().positions[v], G.vertexNormals()[v]);
  pelDerivativeChain(G, mixed, 1e-9);
  int borderMaxima = 0;
  const auto& topo = G.topology();
  for (std::size_t e = 0; e < topo.edgeCount(); ++e) {
    const int a = topo.edgeVertices[e][0], b = topo.edgeVertices[e][1];
    const float t = zeroCrossing(mixed.h[a], mixed.h[b]);
    const double rho = std::hypot(G.mesh().positions[a].x, G.mesh().positions[a].y);
    if (t >= 0 && mixed.g[a] > 1e-9 && mixed.g[b] > 1e-9 && (1 - t) * mixed.k[a] + t * mixed.k[b] < 0 &&
        std::abs(rho - radius) < 0.1)
      ++borderMaxima;
  }
  EXPECT_GT(borderMaxima, 20);
}

namespace {
double relief(double x, double y) {
  return 0.06 * std::sin(5 * x + 0.3) * std::sin(4 * y) + 0.04 * std::exp(-8 * ((x - 0.3) * (x - 0.3) + y * y));
}
}  // namespace

TEST(PelLights, AuxiliaryLightOnRegionWithReliefChangesLinesOnlyInsideIt) {
  Geometry G(photic::testing::heightField(160, 160, -1, 1, -1, 1, relief));
  const Vec3 center{0.3, 0.2, 0};
  const double radius = 0.35;
  const LineSet before = photicExtremumLines(G, prepareLights(G, LightRig{}), topDownOrtho(), PelParameters{});

  AuxiliaryLight spot;
  spot.position = {1.2, 1.0, 0.8};  // oblique: lights the bumps from the side
  spot.region = verticesWithin(G, center, radius);
  LightRig rig;
  rig.auxiliary.push_back(spot);
  const LineSet after = photicExtremumLines(G, prepareLights(G, rig), topDownOrtho(), PelParameters{});

  const auto s0 = samples(before), s1 = samples(after);
  const double h = 2.0 / 160;
  int changedInside = 0, insideCount = 0;
  for (const Vec3& p : s1) {
    const double r = std::hypot(p.x - center.x, p.y - center.y);
    if (r < radius - 3 * h) {
      ++insideCount;
      if (distanceToSet(p, s0) > 2 * h) ++changedInside;
    }
    // Far from the region (beyond the 4-ring stencil) nothing may change.
    if (r > radius + 6 * h) EXPECT_LT(distanceToSet(p, s0), 1e-12) << "changed outside at " << p.x << "," << p.y;
  }
  for (const Vec3& p : s0)
    if (std::hypot(p.x - center.x, p.y - center.y) > radius + 6 * h) EXPECT_LT(distanceToSet(p, s1), 1e-12);
  EXPECT_GT(insideCount, 50);
  EXPECT_GT(changedInside, insideCount / 4) << "the light must change the lines inside its region";
}

TEST(PelLights, ResultIsIndependentOfThreadCount) {
  Geometry G(photic::testing::heightField(200, 200, -1, 1, -1, 1, relief));
  AuxiliaryLight spot;
  spot.position = {1.2, 1.0, 0.8};
  spot.region = verticesWithin(G, {0.3, 0.2, 0}, 0.35);
  LightRig rig;
  rig.auxiliary.push_back(spot);
  const auto lights = prepareLights(G, rig);
  LineSet one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = photicExtremumLines(G, lights, topDownOrtho(), PelParameters{});
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = photicExtremumLines(G, lights, topDownOrtho(), PelParameters{});
  }
  ASSERT_EQ(one.lines.size(), two.lines.size());
  ASSERT_GT(one.lines.size(), 5u);
  for (std::size_t i = 0; i < one.lines.size(); ++i) {
    ASSERT_EQ(one.lines[i].vertices.size(), two.lines[i].vertices.size());
    for (std::size_t j = 0; j < one.lines[i].vertices.size(); ++j)
      EXPECT_EQ(one.lines[i].vertices[j].position, two.lines[i].vertices[j].position);
    EXPECT_EQ(one.lines[i].strength, two.lines[i].strength);
  }
}

TEST(PelLights, BadLightParametersAreRejected) {
  Geometry G(photic::testing::heightField(4, 4, 0, 1, 0, 1, [](double, double) { return 0.0; }));
  AuxiliaryLight spot;
  spot.position = {0, 0, 1};
  LightRig rig;
  rig.auxiliary.push_back(spot);
  EXPECT_THROW(prepareLights(G, rig), ParameterError);  // empty region
  rig.auxiliary[0].region = {0, 99};
  EXPECT_THROW(prepareLights(G, rig), ParameterError);  // out of range
  rig.auxiliary[0].region = {0, 1};
  rig.auxiliary[0].intensity = std::nan("");
  EXPECT_THROW(prepareLights(G, rig), ParameterError);
}

// The optimal auxiliary light (SPEC 1.3): objective, constraints,
// determinism, effect on the PELs, errors, cancellation, an analytic case.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>

#include "photic/core/error.h"
#include "photic/geometry/Geometry.h"
#include "photic/lighting/optimal_light.h"
#include "photic/lines/pel.h"
#include "photic/lines/trace.h"
#include "photic/mesh/load.h"
#include "support/analytic_meshes.h"

using namespace photic;
using Type = AuxiliaryLight::Type;

namespace {
constexpr double kDegree = M_PI / 180;

const Geometry& bundled(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Geometry>> cache;
  auto& g = cache[name];
  if (!g) g = std::make_unique<Geometry>(loadMesh(std::string(PHOTIC_SOURCE_DIR) + "/assets/meshes/" + name).mesh);
  return *g;
}

std::vector<int> verticesWithin(const Geometry& G, Vec3 c, double r) {
  std::vector<int> out;
  for (std::size_t v = 0; v < G.vertexCount(); ++v)
    if (norm(G.mesh().positions[v] - c) < r) out.push_back(int(v));
  return out;
}

// The side of the bunny's head as seen from +Z (the cheek / eye mound, picked
// on a render from the front view): ~2K vertices, the size the time goal names.
std::vector<int> bunnyHeadRegion() { return verticesWithin(bundled("bunny.obj"), {-0.548, 0.1873, 0.5148}, 0.3); }

// A light uniformly distributed in the feasible shell (volume-uniform: r³ and
// cos θ uniform), or uniformly on the cap for a directional light.
AuxiliaryLight randomFeasible(const OptimalLightProblem& P, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const double cosMax = std::cos(P.maxPolarAngle());
  const double theta = std::acos(1 - u(rng) * (1 - cosMax)), phi = 2 * M_PI * u(rng);
  const double a = std::pow(P.minDistance(), 3), b = std::pow(P.maxDistance(), 3);
  return P.lightAt(theta, phi, std::cbrt(a + u(rng) * (b - a)));
}

// Tangent basis around n (any fixed choice).
std::pair<Vec3, Vec3> tangents(Vec3 n) {
  const Vec3 t = normalized(cross(n, std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0}));
  return {t, cross(n, t)};
}
}  // namespace

TEST(OptimalLight, ContrastEnergyMatchesTheFullMeshSum) {
  const Geometry& G = bundled("bunny.obj");
  const auto region = bunnyHeadRegion();
  AuxiliaryLight spot;
  spot.position = {-0.9, 0.6, 1.1};
  spot.kq = 0.5;
  spot.region = region;
  // Reference: f on every vertex, the full operator, the SPEC 1.3 sum.
  LightRig rig;
  rig.auxiliary.push_back(spot);
  const AuxiliaryLight resolved = prepareLights(G, rig).rig.auxiliary[0];
  std::vector<double> f(G.vertexCount());
  for (std::size_t v = 0; v < f.size(); ++v)
    f[v] = auxiliaryIllumination(resolved, G.mesh().positions[v], G.vertexNormals()[v]);
  double expected = 0;
  for (int v : region) {
    double gu, gw;
    G.vertexGradient().applyAt(f.data(), v, gu, gw);
    expected += G.vertexAreas()[v] * (gu * gu + gw * gw);
  }
  EXPECT_GT(expected, 0);
  EXPECT_NEAR(contrastEnergy(G, spot, region), expected, 1e-12 * expected);
  // A set, not a list: order and duplicates do not matter.
  std::vector<int> shuffled(region.rbegin(), region.rend());
  shuffled.push_back(region[5]);
  EXPECT_EQ(contrastEnergy(G, spot, shuffled), contrastEnergy(G, spot, region));
  // A directional light on a plane gives constant f: no contrast at all.
  Geometry plane(photic::testing::heightField(20, 20, -1, 1, -1, 1, [](double, double) { return 0.0; }));
  AuxiliaryLight sun;
  sun.type = Type::Directional;
  sun.direction = {0.3, 0.2, -1};
  EXPECT_NEAR(contrastEnergy(plane, sun, verticesWithin(plane, {0, 0, 0}, 0.5)), 0, 1e-20);
}

TEST(OptimalLight, OptimumBeatsRandomFeasibleLights) {
  const Geometry& G = bundled("bunny.obj");
  const auto region = bunnyHeadRegion();
  ASSERT_GT(region.size(), 1800u);
  for (Type type : {Type::Spot, Type::Point, Type::Directional}) {
    const OptimalLightProblem maxP(G, region, type, LightGoal::AddDetail);
    const OptimalLightProblem minP(G, region, type, LightGoal::RemoveLines);
    std::mt19937 rng(20240607);
    double best = -1, worst = 1e300;
    for (int i = 0; i < 200; ++i) {
      const AuxiliaryLight light = randomFeasible(maxP, rng);
      ASSERT_TRUE(maxP.feasible(light));
      const double E = maxP.energy(light);
      best = std::max(best, E);
      worst = std::min(worst, E);
    }
    // Timed for docs/optimal-light.md only (never asserted): the geometry's
    // caches are warm by now, as in an interactive session.
    const auto start = std::chrono::steady_clock::now();
    const auto hi = maxP.solve();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const auto lo = minP.solve();
    std::printf("%s: %zu region vertices, AddDetail solve %.1f ms, %d evaluations\n", toString(type).c_str(),
                region.size(), ms, hi.evaluations);
    std::printf("%s: E max %.6g (best of 200 random %.6g), min %.6g (worst of 200 %.6g)\n", toString(type).c_str(),
                hi.energy, best, lo.energy, worst);
    EXPECT_GE(hi.energy, best) << toString(type);
    EXPECT_LE(lo.energy, worst) << toString(type);
    EXPECT_GT(hi.energy, 1.5 * lo.energy) << toString(type);
    // Local optimality: no feasible light within ~1° and 1 % of distance does better.
    std::normal_distribution<double> gauss(0, 1);
    for (const auto* result : {&hi, &lo}) {
      const bool maximise = result == &hi;
      const Vec3 c = maxP.centroid();
      const Vec3 d0 = type == Type::Directional ? -result->light.direction : result->light.position - c;
      int tried = 0;
      for (int i = 0; i < 60; ++i) {
        const Vec3 kick{gauss(rng), gauss(rng), gauss(rng)};
        const Vec3 d = normalized(normalized(d0) + 0.6 * kDegree * kick);
        AuxiliaryLight near = result->light;
        near.cutoffDegrees = 0;
        if (type == Type::Directional) {
          near.direction = -d;
        } else {
          near.position = c + norm(d0) * (1 + 0.01 * gauss(rng)) * d;
          if (type == Type::Spot) near.direction = normalized(c - near.position);
        }
        if (!maxP.feasible(near)) continue;
        ++tried;
        const double E = maxP.energy(near);
        if (maximise)
          EXPECT_LE(E, result->energy * (1 + 1e-9)) << toString(type);
        else
          EXPECT_GE(E, result->energy * (1 - 1e-9)) << toString(type);
      }
      EXPECT_GT(tried, 10);
    }
  }
}

TEST(OptimalLight, ResultSatisfiesTheConstraints) {
  const Geometry& G = bundled("bunny.obj");
  const auto region = bunnyHeadRegion();
  for (Type type : {Type::Spot, Type::Point, Type::Directional})
    for (LightGoal goal : {LightGoal::AddDetail, LightGoal::RemoveLines}) {
      const OptimalLightProblem P(G, region, type, goal);
      const auto result = P.solve();
      const AuxiliaryLight& L = result.light;
      SCOPED_TRACE(toString(type) + (goal == LightGoal::AddDetail ? " add" : " remove"));
      EXPECT_FALSE(result.cancelled);
      EXPECT_EQ(L.type, type);
      EXPECT_EQ(L.region, P.region());
      EXPECT_TRUE(P.feasible(L));
      // The shell of SPEC 1.3, checked directly (not through feasible()).
      const Vec3 toLight = type == Type::Directional ? -L.direction : L.position - P.centroid();
      EXPECT_GT(dot(toLight, P.meanNormal()), 0);
      EXPECT_LE(std::acos(dot(normalized(toLight), P.meanNormal())), 80 * kDegree + 1e-9);
      if (type != Type::Directional) {
        const double r = norm(toLight);
        EXPECT_GE(r, P.minDistance() * (1 - 1e-12));
        EXPECT_LE(r, P.maxDistance() * (1 + 1e-12));
        EXPECT_GE(P.minDistance(), 1.5 * P.regionRadius() * (1 - 1e-12));
      }
      if (type == Type::Spot) {
        EXPECT_GT(dot(L.direction, normalized(P.centroid() - L.position)), 1 - 1e-12);  // points at c
        AuxiliaryLight automatic = L;
        automatic.cutoffDegrees = 0;
        LightRig rig;
        rig.auxiliary.push_back(automatic);
        EXPECT_DOUBLE_EQ(L.cutoffDegrees, prepareLights(G, rig).rig.auxiliary[0].cutoffDegrees);
        EXPECT_GT(L.cutoffDegrees, 0);
      }
      // The reported E is the light's E, cut-off included.
      EXPECT_NEAR(result.energy, contrastEnergy(G, L, region), 1e-12 * result.energy);
    }
}

// On a spherical cap a directional light gives |∇f|² = 1 − (n·l)², so E grows
// the more the light grazes: the maximum lies on the polar bound, which must hold.
TEST(OptimalLight, ThePolarBoundHoldsWhereItBinds) {
  Geometry sphere(photic::testing::icosphere(4));
  std::vector<int> cap;
  for (std::size_t v = 0; v < sphere.vertexCount(); ++v)
    if (sphere.mesh().positions[v].z > 0.8) cap.push_back(int(v));
  for (Type type : {Type::Directional, Type::Spot}) {
    const OptimalLightProblem P(sphere, cap, type, LightGoal::AddDetail);
    const auto result = P.solve();
    const Vec3 toLight = type == Type::Directional ? -result.light.direction : result.light.position - P.centroid();
    const double polar = std::acos(dot(normalized(toLight), P.meanNormal()));
    EXPECT_TRUE(P.feasible(result.light)) << toString(type);
    EXPECT_LE(polar, 80 * kDegree + 1e-9) << toString(type);
    if (type == Type::Directional) EXPECT_NEAR(polar, 80 * kDegree, 1e-6);
  }
}

TEST(OptimalLight, SameInputGivesTheSameLightForAnyThreadCount) {
  const Geometry& G = bundled("bunny.obj");
  const auto region = bunnyHeadRegion();
  for (Type type : {Type::Spot, Type::Directional}) {
    const auto a = optimizeLight(G, region, type, LightGoal::AddDetail);
    const auto b = optimizeLight(G, region, type, LightGoal::AddDetail);
    OptimalLightResult c;
    {
      tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      c = optimizeLight(G, region, type, LightGoal::AddDetail);
    }
    for (const OptimalLightResult* r : {&b, static_cast<const OptimalLightResult*>(&c)}) {
      EXPECT_EQ(r->light.position, a.light.position);
      EXPECT_EQ(r->light.direction, a.light.direction);
      EXPECT_EQ(r->light.cutoffDegrees, a.light.cutoffDegrees);
      EXPECT_EQ(r->energy, a.energy);
      EXPECT_EQ(r->evaluations, a.evaluations);
    }
  }
}

namespace {
struct BandLengths {
  double inside = 0;    // PEL length farther than one edge from the border, inside the region
  double strength = 0;  // ∫ |∇f| ds over the same pieces
  double border = 0;    // PEL length within one mean edge length of a region-boundary edge
};

double segmentDistance(Vec3 q, Vec3 a, Vec3 b) {
  const Vec3 ab = b - a;
  const double t = std::clamp(dot(q - a, ab) / dot(ab, ab), 0.0, 1.0);
  return norm(q - (a + t * ab));
}

// PEL pieces measured against a sphere region (centre, radius): inside,
// and in the band within one mean edge length of the region's boundary edges.
BandLengths measure(const Geometry& G, const std::vector<Polyline>& lines, const std::vector<char>& inRegion,
                    Vec3 centre, double radius) {
  const auto& P = G.mesh().positions;
  const double h = G.meanEdgeLength();
  std::vector<std::array<Vec3, 2>> boundary;  // edges with one end in the region
  for (const auto& e : G.topology().edgeVertices)
    if (inRegion[e[0]] != inRegion[e[1]]) boundary.push_back({P[e[0]], P[e[1]]});
  BandLengths out;
  for (const auto& line : lines) {
    const std::size_t n = line.vertices.size();
    for (std::size_t i = 0; i + (line.closed ? 0 : 1) < n; ++i) {
      const LineVertex &a = line.vertices[i], &b = line.vertices[(i + 1) % n];
      const Vec3 mid = 0.5 * (a.position + b.position);
      const double length = norm(b.position - a.position);
      if (norm(mid - centre) > radius + 3 * h) continue;  // far outside: neither
      double d = 1e300;
      for (const auto& e : boundary) d = std::min(d, segmentDistance(mid, e[0], e[1]));
      if (d < h) {
        out.border += length;
      } else if (norm(mid - centre) < radius) {  // a band's width from the border, so the sphere decides
        out.inside += length;
        out.strength += length * 0.5 * (a.gradientMagnitude + b.gradientMagnitude);
      }
    }
  }
  return out;
}

// Control: the PELs of ONE field that switches from f_aux (inside) to f_main
// (outside) at the border — the naive rule SPEC 1.2 forbids.
std::vector<Polyline> naiveSwitchLines(const Geometry& G, const AuxiliaryLight& light, const std::vector<int>& region,
                                       const Camera& camera, const StrengthThreshold& threshold) {
  PelFields F;
  mainIllumination(camera, MainLight::Headlight, 1.0, G.mesh().positions, G.vertexNormals(), F.f);
  for (int v : region) F.f[v] = auxiliaryIllumination(light, G.mesh().positions[v], G.vertexNormals()[v]);
  pelDerivativeChain(G, F, 1e-9);
  const auto& topo = G.topology();
  EdgeCrossings X;
  X.t.assign(topo.edgeCount(), -1.f);
  X.gradientMagnitude.assign(topo.edgeCount(), 0.f);
  for (std::size_t e = 0; e < topo.edgeCount(); ++e) {
    const int a = topo.edgeVertices[e][0], b = topo.edgeVertices[e][1];
    const float t = zeroCrossing(F.h[a], F.h[b]);
    if (t >= 0 && F.g[a] > 1e-9 && F.g[b] > 1e-9 && (1 - t) * F.k[a] + t * F.k[b] < 0) {
      X.t[e] = t;
      X.gradientMagnitude[e] = float((1 - t) * F.g[a] + t * F.g[b]);
    }
  }
  return traceEdgeCrossings(G, X, threshold).lines;
}
}  // namespace

// Nefertiti's left eye (lids and socket; picked on a front render): a clear
// feature that the headlight renders with a middling number of lines. The
// bunny has no such distinct eye (docs/optimal-light.md reports its numbers).
TEST(OptimalLight, AddDetailAndRemoveLinesChangeThePelsInsideAFeatureRegion) {
  const Geometry& G = bundled("nefertiti.obj");
  const Vec3 eye{0.1073, -0.5584, 0.1108};
  const double radius = 0.1;
  const auto region = verticesWithin(G, eye, radius);
  ASSERT_GT(region.size(), 300u);
  std::vector<char> inRegion(G.vertexCount(), 0);
  for (int v : region) inRegion[v] = 1;
  PelParameters params;
  params.threshold = {StrengthThreshold::Mode::Absolute, 0.3};  // the scene default (docs/pel.md)
  auto rigWith = [](const AuxiliaryLight& l) {
    LightRig rig;
    rig.auxiliary.push_back(l);
    return rig;
  };
  const auto add = optimizeLight(G, region, Type::Spot, LightGoal::AddDetail);
  const auto remove = optimizeLight(G, region, Type::Spot, LightGoal::RemoveLines);
  const auto noLight = prepareLights(G, LightRig{}), addLights = prepareLights(G, rigWith(add.light)),
             removeLights = prepareLights(G, rigWith(remove.light));
  // A line along the border would add about its length, 2π·radius; allow less than a third.
  const double borderSlack = 0.3 * 2 * M_PI * radius;
  const OptimalLightProblem P(G, region, Type::Spot, LightGoal::AddDetail);
  const auto [t1, t2] = tangents(P.meanNormal());
  // Three-quarter views, 40° off the region's normal, from four sides.
  for (double azimuth : {0.0, 90.0, 180.0, 270.0}) {
    SCOPED_TRACE("azimuth " + std::to_string(azimuth));
    Camera camera;
    camera.target = P.centroid();
    const double a = azimuth * kDegree;
    camera.eye = P.centroid() + 3.0 * (std::cos(40 * kDegree) * P.meanNormal() +
                                       std::sin(40 * kDegree) * (std::cos(a) * t1 + std::sin(a) * t2));
    camera.up = P.meanNormal();
    const auto none = measure(G, photicExtremumLines(G, noLight, camera, params).lines, inRegion, eye, radius);
    const auto more = measure(G, photicExtremumLines(G, addLights, camera, params).lines, inRegion, eye, radius);
    const auto fewer = measure(G, photicExtremumLines(G, removeLights, camera, params).lines, inRegion, eye, radius);
    std::printf(
        "view %3.0f: inside length none %.3f add %.3f remove %.3f; strength %.1f / %.1f / %.1f; "
        "border band %.3f / %.3f / %.3f\n",
        azimuth, none.inside, more.inside, fewer.inside, none.strength, more.strength, fewer.strength, none.border,
        more.border, fewer.border);
    EXPECT_GT(none.inside, 0.5);
    EXPECT_GT(more.inside, none.inside);
    EXPECT_LT(fewer.inside, none.inside);
    EXPECT_GT(more.strength, 1.2 * none.strength);
    EXPECT_LT(fewer.strength, none.strength);
    EXPECT_LT(more.border, none.border + borderSlack);
    EXPECT_LT(fewer.border, none.border + borderSlack);
    if (azimuth == 0) {  // the measure does see border lines where they exist
      const auto naive =
          measure(G, naiveSwitchLines(G, add.light, region, camera, params.threshold), inRegion, eye, radius);
      std::printf("naive switch: border band %.3f (slack %.3f)\n", naive.border, borderSlack);
      EXPECT_GT(naive.border, none.border + borderSlack);
    }
  }
}

TEST(OptimalLight, BadInputsAreParameterErrors) {
  const Geometry& G = bundled("bunny.obj");
  const auto region = bunnyHeadRegion();
  auto fails = [&](std::vector<int> r, OptimizeOptions o = {}) {
    EXPECT_THROW(OptimalLightProblem(G, r, Type::Spot, LightGoal::AddDetail, o), ParameterError);
  };
  fails({});
  fails({0, -1});
  fails({0, int(G.vertexCount())});
  OptimizeOptions o;
  o.minDistance = 0;
  fails(region, o);
  o = {};
  o.maxDistance = o.minDistance;
  fails(region, o);
  o = {};
  o.maxPolarDegrees = 90;
  fails(region, o);
  o = {};
  o.startDirections = 0;
  fails(region, o);
  o = {};
  o.valueTolerance = std::nan("");
  fails(region, o);
  o = {};
  o.kc = o.kl = o.kq = 0;
  fails(region, o);
  o = {};
  o.intensity = INFINITY;
  fails(region, o);
  // Zero area: a vertex no face uses.
  TriMesh m = photic::testing::heightField(4, 4, 0, 1, 0, 1, [](double, double) { return 0.0; });
  m.positions.push_back({5, 5, 5});
  Geometry withIsolated(std::move(m));
  EXPECT_THROW(
      OptimalLightProblem(withIsolated, {int(withIsolated.vertexCount()) - 1}, Type::Point, LightGoal::AddDetail),
      ParameterError);
  // No front side: the normals of a whole sphere cancel.
  Geometry sphere(photic::testing::icosphere(2));
  std::vector<int> all(sphere.vertexCount());
  for (std::size_t v = 0; v < all.size(); ++v) all[v] = int(v);
  EXPECT_THROW(optimizeLight(sphere, all, Type::Spot, LightGoal::RemoveLines), ParameterError);
  EXPECT_THROW(contrastEnergy(G, AuxiliaryLight{}, {}), ParameterError);
  try {
    OptimalLightProblem(G, {7, 99999999}, Type::Spot, LightGoal::AddDetail);
    ADD_FAILURE() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);  // one line
    EXPECT_NE(std::string(e.what()).find("99999999"), std::string::npos);
  }
}

TEST(OptimalLight, ProgressIsMonotoneAndCancellationIsPrompt) {
  const Geometry& G = bundled("bunny.obj");
  const auto region = bunnyHeadRegion();
  const OptimalLightProblem P(G, region, Type::Spot, LightGoal::AddDetail);
  std::vector<double> fractions;
  const auto full = P.solve([&](double f) { fractions.push_back(f); });
  ASSERT_FALSE(fractions.empty());
  EXPECT_FALSE(full.cancelled);
  for (std::size_t i = 0; i < fractions.size(); ++i) {
    EXPECT_GE(fractions[i], 0);
    EXPECT_LE(fractions[i], 1);
    if (i) EXPECT_GE(fractions[i], fractions[i - 1]);
  }
  EXPECT_EQ(fractions.back(), 1.0);

  std::atomic<bool> cancel{true};  // cancelled before it starts
  const auto none = P.solve({}, &cancel);
  EXPECT_TRUE(none.cancelled);
  EXPECT_EQ(none.evaluations, 0);
  EXPECT_TRUE(std::isnan(none.energy));
  EXPECT_TRUE(P.feasible(none.light));

  cancel = false;  // cancelled from the first progress report
  bool reported1 = false;
  const auto early = P.solve(
      [&](double) {
        cancel = true;
        reported1 = true;
      },
      &cancel);
  EXPECT_TRUE(reported1);
  EXPECT_TRUE(early.cancelled);
  EXPECT_LT(early.evaluations, full.evaluations / 4);
  EXPECT_TRUE(P.feasible(early.light));
  EXPECT_EQ(early.energy, P.energy(early.light));
}

// A flat disc of radius ρ under a spot light (kc = 1): f = H/δ with H the
// light's height, so E(θ, r) = ∫_disc H² ρ'² / δ⁶ dA, ρ' the distance to the
// light's foot point. E falls with r, and at r_min it has an interior maximum
// in θ (≈ 58°): the light leans over to put its |∇f| ring on the disc. The
// minimum is the light straight above the centre at r_max.
TEST(OptimalLight, FlatDiscMatchesTheAnalyticOptimum) {
  Geometry plane(photic::testing::heightField(160, 160, -1, 1, -1, 1, [](double, double) { return 0.0; }));
  const double rho = 0.3;
  const auto region = verticesWithin(plane, {0, 0, 0}, rho);
  const OptimalLightProblem maxP(plane, region, Type::Spot, LightGoal::AddDetail);
  const OptimalLightProblem minP(plane, region, Type::Spot, LightGoal::RemoveLines);
  auto analytic = [&](double theta, double r) {  // midpoint rule in polar coordinates
    const int n = 300;
    const double H = r * std::cos(theta), foot = r * std::sin(theta);
    double E = 0;
    for (int i = 0; i < n; ++i) {
      const double s = (i + 0.5) / n * rho;
      for (int j = 0; j < n; ++j) {
        const double t = (j + 0.5) / n * 2 * M_PI, x = s * std::cos(t) - foot, y = s * std::sin(t);
        const double p2 = x * x + y * y, d2 = p2 + H * H;
        E += H * H * p2 / (d2 * d2 * d2) * s * (rho / n) * (2 * M_PI / n);
      }
    }
    return E;
  };
  const double rMin = maxP.minDistance();
  double bestTheta = 0, bestE = 0;
  for (int k = 0; k <= 320; ++k) {  // dense 1D sampling, every 0.25°
    const double theta = k * 0.25 * kDegree, E = analytic(theta, rMin);
    if (E > bestE) bestE = E, bestTheta = theta;
  }
  ASSERT_GT(bestTheta, 30 * kDegree);  // interior
  ASSERT_LT(bestTheta, 75 * kDegree);
  const auto hi = maxP.solve();
  const Vec3 d = hi.light.position - maxP.centroid();
  std::printf("disc: max at θ %.2f° r %.4f E %.6g; dense analytic θ %.2f° E %.6g\n",
              std::acos(normalized(d).z) / kDegree, norm(d), hi.energy, bestTheta / kDegree, bestE);
  EXPECT_NEAR(norm(d), rMin, 1e-6 * rMin);
  EXPECT_NEAR(std::acos(normalized(d).z), bestTheta, 1.5 * kDegree);
  EXPECT_NEAR(hi.energy, bestE, 0.03 * bestE);  // mesh vs continuum

  const auto lo = minP.solve();
  const Vec3 e = lo.light.position - minP.centroid();
  std::printf("disc: min at θ %.3f° r %.4f (r_max %.4f) E %.6g; analytic %.6g\n", std::acos(normalized(e).z) / kDegree,
              norm(e), minP.maxDistance(), lo.energy, analytic(0, minP.maxDistance()));
  EXPECT_NEAR(norm(e), minP.maxDistance(), 1e-6 * minP.maxDistance());
  EXPECT_LT(std::acos(normalized(e).z), 1.0 * kDegree);
  EXPECT_NEAR(lo.energy, analytic(0, minP.maxDistance()), 0.03 * lo.energy);
}

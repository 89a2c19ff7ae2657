// Marching cubes on analytic fields (SPEC §1.7): convergence to the level set,
// closed manifold topology, orientation, world coordinates, ambiguous faces,
// levels through samples, the step option, non-finite samples, determinism.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>

#include "../../src/volume/cube_polygons.h"
#include "mesh_checks.h"
#include "photic/core/error.h"
#include "photic/volume/isosurface.h"

using namespace photic;
using namespace photic::test;

namespace {

constexpr double kR = 1.0;
const Vec3 kCentre{0.0123, -0.0271, 0.0317};  // off the grid's symmetry planes

double sphereField(Vec3 p) { return kR - norm(p - kCentre); }

Volume sphereVolume(double h) { return sampleCube(1.5 * kR, h, sphereField); }

void expectClosedSphere(const TriMesh& m) {
  const MeshFacts f = meshFacts(m);
  EXPECT_TRUE(f.closed()) << f.boundaryEdges << " boundary, " << f.overfullEdges << " overfull edges";
  EXPECT_TRUE(f.manifold()) << f.misorientedEdges << " misoriented edges, " << f.nonManifoldVertices
                            << " non-manifold vertices";
  EXPECT_EQ(f.components, 1);
  EXPECT_EQ(f.euler(), 2);
  EXPECT_EQ(f.unreferenced, 0);
  EXPECT_EQ(f.repeatedCornerFaces, 0);
  EXPECT_GT(f.minArea, 0);
}

}  // namespace

TEST(CubePolygons, EveryCrossedEdgeInExactlyOnePolygon) {
  for (int code = 0; code < 256; ++code)
    for (int joined = 0; joined < 64; ++joined) {
      const auto p = detail::polygonise(code, std::uint8_t(joined));
      std::array<int, 12> uses{};
      for (int q = 0; q < p.count; ++q) {
        EXPECT_GE(p.start[q + 1] - p.start[q], 3) << code;
        for (int m = p.start[q]; m < p.start[q + 1]; ++m) ++uses[p.edges[m]];
      }
      for (int e = 0; e < 12; ++e) {
        const int a = detail::cubeEdgeStart(e), b = a | (1 << detail::cubeEdgeAxis(e));
        EXPECT_EQ(uses[e], ((code >> a) & 1) != ((code >> b) & 1) ? 1 : 0) << "code " << code << " edge " << e;
      }
    }
  // One inside corner: a triangle; the complement: the same triangle reversed.
  const auto one = detail::polygonise(1, 0), seven = detail::polygonise(254, 0);
  ASSERT_EQ(one.count, 1);
  ASSERT_EQ(seven.count, 1);
  EXPECT_EQ(one.edges[0], seven.edges[0]);
  EXPECT_EQ(one.edges[1], seven.edges[2]);
}

TEST(Isosurface, SphereConvergesAsHSquaredAndIsAClosedOutwardSphere) {
  const double exact = 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
  VertexErrors previous;
  for (int div : {8, 16, 32}) {
    const double h = kR / div;
    const TriMesh m = isosurface(sphereVolume(h), 0.0);
    const VertexErrors e = vertexErrors(m, [](Vec3 p) { return norm(p - kCentre) - kR; });
    const MeshFacts f = meshFacts(m);
    const double volumeError = std::abs(f.signedVolume - exact) / exact;
    std::printf("sphere h = R/%d: %zu vertices, %zu faces, max %.3e R, rms %.3e R, volume error %.3e\n", div,
                m.positions.size(), m.faces.size(), e.max / kR, e.rms / kR, volumeError);
    expectClosedSphere(m);
    EXPECT_LT(e.max, 0.2 * h * h / kR);
    EXPECT_LT(volumeError, 1.0 * (h / kR) * (h / kR));
    if (previous.max > 0) {
      EXPECT_GT(previous.max / e.max, 3.0);
      EXPECT_GT(previous.rms / e.rms, 3.0);
    }
    previous = e;
    // High inside: every face's normal points away from the centre.
    int inward = 0;
    for (const auto& t : m.faces) {
      const Vec3 a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
      if (dot(cross(b - a, c - a), (a + b + c) / 3 - kCentre) <= 0) ++inward;
    }
    EXPECT_EQ(inward, 0);
  }
}

TEST(Isosurface, HighOutsideTurnsTheNormalsInward) {
  const TriMesh m = isosurface(sampleCube(1.5, 1.0 / 16, [](Vec3 p) { return norm(p - kCentre); }), kR);
  expectClosedSphere(m);
  EXPECT_LT(meshFacts(m).signedVolume, 0);
}

TEST(Isosurface, TorusIsClosedWithEulerCharacteristicZero) {
  const double big = 1.0, small = 0.35;
  const auto core = [=](Vec3 p) { return std::hypot(std::hypot(p.x, p.y) - big, p.z) - small; };
  VertexErrors previous;
  for (int div : {8, 16}) {
    const double h = small / div;
    const TriMesh m = isosurface(sampleCube(1.5, h, [&](Vec3 p) { return -core(p - kCentre); }), 0.0);
    const MeshFacts f = meshFacts(m);
    EXPECT_TRUE(f.closed());
    EXPECT_TRUE(f.manifold());
    EXPECT_EQ(f.components, 1);
    EXPECT_EQ(f.euler(), 0);
    const VertexErrors e = vertexErrors(m, [&](Vec3 p) { return core(p - kCentre); });
    std::printf("torus h = r/%d: %zu faces, max %.3e r, rms %.3e r\n", div, m.faces.size(), e.max / small,
                e.rms / small);
    EXPECT_LT(e.max, 0.2 * h * h / small);
    if (previous.max > 0) EXPECT_GT(previous.max / e.max, 3.0);
    previous = e;
  }
}

TEST(Isosurface, VerticesAreInWorldCoordinates) {
  // Rotated axes (about (1, 2, 2) / 3 by 0.7 rad), anisotropic spacing and
  // an origin: the grid covers the sphere about `centre` in world units.
  const Vec3 w = Vec3{1, 2, 2} / 3.0;
  const double c = std::cos(0.7), s = std::sin(0.7);
  const auto rotate = [&](Vec3 v) { return v * c + cross(w, v) * s + w * (dot(w, v) * (1 - c)); };
  const std::array<Vec3, 3> axes{rotate({1, 0, 0}), rotate({0, 1, 0}), rotate({0, 0, 1})};
  const Vec3 spacing{0.04, 0.06, 0.05}, centre{10, -4, 7};
  const std::array<int, 3> dims{76, 51, 61};
  const Vec3 origin = centre - axes[0] * (37.2 * spacing.x) - axes[1] * (25.3 * spacing.y) - axes[2] * (30.1 * spacing.z);
  const Volume v = sampleField(dims, spacing, origin, axes, [&](Vec3 p) { return kR - norm(p - centre); });
  const TriMesh m = isosurface(v, 0.0);
  expectClosedSphere(m);
  const double h = 0.06;
  const VertexErrors e = vertexErrors(m, [&](Vec3 p) { return norm(p - centre) - kR; });
  EXPECT_LT(e.max, 0.2 * h * h / kR);
  // The divergence theorem's sum does not depend on where the origin is.
  EXPECT_NEAR(meshFacts(m).signedVolume, 4.0 / 3.0 * std::numbers::pi, 0.01);
}

TEST(Isosurface, AmbiguousFacesStayWatertight) {
  // One cube, inside corners on both diagonals of every face. Where the
  // saddles are above the level (high = 3) the inside corners are joined
  // across every face and the four outside corners are cut off; below it
  // (high = 0.5) the four inside corners are. Either way four triangles,
  // each round its corner.
  for (float high : {3.0f, 0.5f}) {
    std::vector<float> values(8);
    for (int c = 0; c < 8; ++c) values[c] = ((c & 1) + ((c >> 1) & 1) + (c >> 2)) % 2 == 0 ? high : -1.0f;
    const TriMesh m = isosurface(valuesVolume({2, 2, 2}, values), 0.0);
    ASSERT_EQ(m.faces.size(), 4u);
    const MeshFacts f = meshFacts(m);
    EXPECT_EQ(f.components, 4);
    EXPECT_EQ(f.repeatedCornerFaces, 0);
    EXPECT_GT(f.minArea, 0);
    for (const auto& t : m.faces) {
      const Vec3 mid = (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0;
      const int corner = int(std::lround(mid.x)) | int(std::lround(mid.y)) << 1 | int(std::lround(mid.z)) << 2;
      EXPECT_EQ(values[corner] > 0, high < 1) << high;
      // Normals point from high values toward low.
      const Vec3 n = cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
      const Vec3 toCorner = Vec3(corner & 1, (corner >> 1) & 1, corner >> 2) - mid;
      EXPECT_EQ(dot(n, toCorner) > 0, values[corner] < 0);
    }
  }
  // Random signs with random magnitudes: every kind of ambiguous face, both
  // decisions. Interior edges have two faces; the others lie on the border.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1);
  const int n = 9;
  std::vector<float> values(n * n * n);
  for (float& x : values) x = u(rng);
  const Volume v = valuesVolume({n, n, n}, values);
  const TriMesh m = isosurface(v, 0.0);
  const MeshFacts f = meshFacts(m);
  EXPECT_EQ(f.overfullEdges, 0);
  EXPECT_EQ(f.misorientedEdges, 0);
  EXPECT_EQ(f.nonManifoldVertices, 0);
  EXPECT_EQ(f.repeatedCornerFaces, 0);
  EXPECT_GT(f.minArea, 0);
  const auto onBorder = [&](Vec3 a, Vec3 b) {
    for (int axis = 0; axis < 3; ++axis)
      for (double side : {0.0, double(n - 1)})
        if (a[axis] == side && b[axis] == side) return true;
    return false;
  };
  std::map<std::pair<int, int>, int> count;
  for (const auto& t : m.faces)
    for (int k = 0; k < 3; ++k) ++count[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  int open = 0;
  for (const auto& [e, c] : count)
    if (c == 1 && !onBorder(m.positions[e.first], m.positions[e.second])) ++open;
  EXPECT_EQ(open, 0);
  EXPECT_GT(f.boundaryEdges, 0);
  // Some polygons ran through both segments of an ambiguous face and were
  // fanned round a centre: vertices on no grid line.
  int centres = 0;
  for (const Vec3& p : m.positions)
    if (p.x != std::round(p.x) && p.y != std::round(p.y) && p.z != std::round(p.z)) ++centres;
  EXPECT_GT(centres, 0);
}

TEST(Isosurface, LevelThroughSamplesGivesNoZeroAreaFace) {
  // Small integers with the level at one of them: many samples sit exactly
  // on the level, where naive interpolation puts several vertices on one point.
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> u(0, 2);
  const int n = 10;
  std::vector<float> values(n * n * n);
  for (float& x : values) x = float(u(rng));
  const TriMesh m = isosurface(valuesVolume({n, n, n}, values), 1.0);
  const MeshFacts f = meshFacts(m);
  ASSERT_GT(f.faces, 100);
  EXPECT_GT(f.minArea, 1e-8);
  EXPECT_EQ(f.repeatedCornerFaces, 0);
  EXPECT_TRUE(f.manifold());
  // A sphere whose level passes through the grid's samples on the axes.
  const TriMesh s = isosurface(sampleCube(1.5, 0.125, [](Vec3 p) { return 1.0 - norm(p); }), 0.0);
  expectClosedSphere(s);
}

TEST(Isosurface, StepTwoIsCoarserAndStillConverges) {
  for (int div : {16, 32}) {
    const double h = kR / div;
    IsosurfaceOptions o;
    o.step = 2;
    const Volume v = sphereVolume(h);
    const TriMesh coarse = isosurface(v, 0.0, o), fine = isosurface(v, 0.0);
    EXPECT_LT(coarse.faces.size(), fine.faces.size() / 3);
    expectClosedSphere(coarse);
    const VertexErrors e = vertexErrors(coarse, [](Vec3 p) { return norm(p - kCentre) - kR; });
    EXPECT_LT(e.max, 0.2 * (2 * h) * (2 * h) / kR);
  }
  // A partial last cell is kept: a step of 3 on 8 samples ends at sample 7.
  IsosurfaceOptions o;
  o.step = 3;
  std::vector<float> ramp(8 * 8 * 8);
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) ramp[i + 8 * (j + 8 * k)] = float(i);
  const TriMesh m = isosurface(valuesVolume({8, 8, 8}, ramp), 6.5, o);
  ASSERT_FALSE(m.positions.empty());
  for (const Vec3& p : m.positions) EXPECT_NEAR(p.x, 6.5, 1e-9);
  EXPECT_THROW(isosurface(valuesVolume({8, 8, 8}, ramp), 6.5, {0, 0}), ParameterError);
}

TEST(Isosurface, IsovalueOutsideTheDataGivesAnEmptyMesh) {
  const Volume v = sphereVolume(1.0 / 8);
  for (double iso : {2.0, -5.0}) {
    const TriMesh m = isosurface(v, iso);
    EXPECT_TRUE(m.positions.empty());
    EXPECT_TRUE(m.faces.empty());
  }
  EXPECT_TRUE(isosurface(valuesVolume({1, 5, 5}, std::vector<float>(25, 1.0f)), 0.5).faces.empty());
  EXPECT_THROW(isosurface(valuesVolume({2, 2, 2}, std::vector<float>(7, 1.0f)), 0.5), ParameterError);
}

TEST(Isosurface, NonFiniteSamplesAreSkipped) {
  Volume v = sphereVolume(1.0 / 16);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // A slab of NaN through the sphere and one infinite sample on it.
  for (int k = 0; k < v.dims[2]; ++k)
    for (int j = 0; j < v.dims[1]; ++j)
      for (int i = 20; i < 23; ++i) v.values[v.index(i, j, k)] = nan;
  v.values[v.index(30, 24, 24)] = std::numeric_limits<float>::infinity();
  const TriMesh m = isosurface(v, 0.0);
  const MeshFacts f = meshFacts(m);
  ASSERT_GT(f.faces, 0);
  EXPECT_EQ(f.unreferenced, 0);
  EXPECT_TRUE(f.manifold());
  EXPECT_GT(f.boundaryEdges, 0);
  for (const Vec3& p : m.positions) EXPECT_TRUE(isFinite(p));
  // No vertex inside the NaN cells (x between samples 19 and 23).
  for (const Vec3& p : m.positions) EXPECT_FALSE(p.x > v.origin.x + 19 * v.spacing.x + 1e-9 && p.x < v.origin.x + 23 * v.spacing.x - 1e-9);
}

TEST(Isosurface, SameBytesForAnyThreadCount) {
  IsosurfaceOptions o;
  o.smoothingIterations = 3;
  const Volume v = sphereVolume(1.0 / 24);
  TriMesh one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = isosurface(v, 0.1, o);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = isosurface(v, 0.1, o);
  }
  ASSERT_EQ(one.positions.size(), two.positions.size());
  ASSERT_EQ(one.faces.size(), two.faces.size());
  EXPECT_EQ(std::memcmp(one.positions.data(), two.positions.data(), one.positions.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(std::memcmp(one.faces.data(), two.faces.data(), one.faces.size() * sizeof(one.faces[0])), 0);
}

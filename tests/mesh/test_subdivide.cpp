// Loop subdivision: face counts, topology preserved, convergence toward the
// limit surface, boundary rules, and the bunny sizes the benchmarks use.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "photic/mesh/load.h"
#include "photic/mesh/subdivide.h"

namespace photic {
namespace {

TriMesh octahedron() {
  TriMesh m;
  m.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
             {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

// Undirected edge → number of faces using it.
std::map<std::pair<int, int>, int> edgeFaces(const TriMesh& m) {
  std::map<std::pair<int, int>, int> e;
  for (const auto& f : m.faces)
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      ++e[{std::min(a, b), std::max(a, b)}];
    }
  return e;
}

double signedVolume(const TriMesh& m) {
  double v = 0;
  for (const auto& f : m.faces)
    v += dot(m.positions[f[0]], cross(m.positions[f[1]], m.positions[f[2]])) / 6.0;
  return v;
}

TEST(Loop, MultipliesFacesByFour) {
  const TriMesh o = octahedron();
  EXPECT_EQ(loopSubdivide(o, 1).faceCount(), 32u);
  const TriMesh t = loopSubdivide(o, 3);
  EXPECT_EQ(t.faceCount(), 8u * 64u);
  // Euler: V - E + F = 2 for a sphere; E = 3F/2.
  EXPECT_EQ(int(t.vertexCount()) - int(3 * t.faceCount() / 2) + int(t.faceCount()), 2);
  EXPECT_TRUE(loopSubdivide(o, 0).faces == o.faces);
}

TEST(Loop, ClosedMeshStaysClosedAndOriented) {
  const TriMesh t = loopSubdivide(octahedron(), 2);
  for (const auto& [edge, n] : edgeFaces(t)) EXPECT_EQ(n, 2);
  // Every directed half-edge used once: consistent orientation.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& f : t.faces)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(++directed[std::make_pair(f[k], f[(k + 1) % 3])], 1);
  EXPECT_GT(signedVolume(t), 0.0);
}

TEST(Loop, OctahedronConvergesToItsLimitSurface) {
  // Loop's limit position of a valence-n vertex is (1 - nχ) v + χ Σ neighbours
  // with χ = 1 / (3 / (8β) + n). For the octahedron's vertex (1,0,0), n = 4,
  // β = 31/256 and the neighbours sum to zero: limit (96/220, 0, 0).
  const double limit = 96.0 / 220.0;
  double previous = 1.0 - limit;
  for (int rounds = 1; rounds <= 5; ++rounds) {
    const TriMesh t = loopSubdivide(octahedron(), rounds);
    const double error = std::abs(t.positions[0].x - limit);
    EXPECT_LT(error, previous) << rounds;
    previous = error;
    // Every point stays inside the control polyhedron (convex hull property).
    for (const Vec3& p : t.positions)
      EXPECT_LE(std::abs(p.x) + std::abs(p.y) + std::abs(p.z), 1.0 + 1e-12);
  }
  EXPECT_LT(previous, 1e-4);
  // The limit surface is nearly a sphere: its farthest points are the six
  // vertex limits (radius 96/220 ≈ 0.4364) and its nearest ones lie towards
  // the face centres (≈ 0.4075, measured at 6 rounds). After 5 rounds every
  // point lies in that band, approaching it from outside.
  const TriMesh t = loopSubdivide(octahedron(), 5);
  double lo = 1e9, hi = 0;
  for (const Vec3& p : t.positions) {
    lo = std::min(lo, norm(p));
    hi = std::max(hi, norm(p));
  }
  EXPECT_GT(lo, 0.4070);
  EXPECT_LT(lo, 0.4085);
  EXPECT_GT(hi, limit);
  EXPECT_LT(hi, limit + 1e-4);
}

TEST(Loop, OpenPlanarPatchUsesBoundaryRules) {
  // A 2×2 grid of quads, split into triangles: planar, with a boundary.
  TriMesh m;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) m.positions.push_back({double(x), double(y), 0});
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      const int a = y * 3 + x;
      m.faces.push_back({a, a + 1, a + 4});
      m.faces.push_back({a, a + 4, a + 3});
    }
  const TriMesh t = loopSubdivide(m, 2);
  ASSERT_EQ(t.faceCount(), 8u * 16u);
  int boundaryEdges = 0;
  for (const auto& [edge, n] : edgeFaces(t)) boundaryEdges += n == 1;
  EXPECT_EQ(boundaryEdges, 8 * 4);
  for (const Vec3& p : t.positions) {
    EXPECT_EQ(p.z, 0.0);
    EXPECT_GE(p.x, 0.0);
    EXPECT_LE(p.x, 2.0);
    EXPECT_GE(p.y, 0.0);
    EXPECT_LE(p.y, 2.0);
  }
  // The boundary mask mixes only boundary neighbours (the interior vertex 4
  // and the diagonals play no part): 3/4 v + 1/8 (b1 + b2).
  const TriMesh once = loopSubdivide(m, 1);
  EXPECT_EQ(once.positions[1], Vec3(1, 0, 0));        // 3/4 (1,0) + 1/8 ((0,0) + (2,0))
  EXPECT_EQ(once.positions[0], Vec3(0.125, 0.125, 0));  // 1/8 ((1,0) + (0,1))
  // Boundary edge points are midpoints, interior ones use 3/8, 3/8, 1/8, 1/8.
  bool sawMidpoint = false;
  for (std::size_t i = m.vertexCount(); i < once.vertexCount(); ++i)
    sawMidpoint |= once.positions[i] == Vec3(0.5, 0, 0);
  EXPECT_TRUE(sawMidpoint);
  // Vertex 4 (interior, valence 6): β = 1/16, ring sum = 6 × (1,1): stays at (1,1).
  EXPECT_NEAR(norm(once.positions[4] - Vec3(1, 1, 0)), 0.0, 1e-15);
}

TEST(Loop, IsDeterministic) {
  const TriMesh a = loopSubdivide(octahedron(), 3);
  const TriMesh b = loopSubdivide(octahedron(), 3);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.faces, b.faces);
}

TEST(Loop, BunnyBenchmarkSizes) {
  const std::string path = std::string(PHOTIC_SOURCE_DIR) + "/assets/meshes/bunny.obj";
  const LoadedMesh bunny = loadMesh(path);
  const TriMesh s1 = loopSubdivide(bunny.mesh, 1);
  const TriMesh s2 = loopSubdivide(s1, 1);
  ASSERT_EQ(bunny.mesh.faceCount(), 69451u);
  EXPECT_EQ(s1.faceCount(), 277804u);
  EXPECT_EQ(s2.faceCount(), 1111216u);
  // Each round adds one vertex per edge.
  EXPECT_EQ(s1.vertexCount(), bunny.mesh.vertexCount() + edgeFaces(bunny.mesh).size());
  std::cout << "bunny " << bunny.mesh.faceCount() << " -> " << s1.faceCount() << " -> "
            << s2.faceCount() << " faces\n";
  // The bunny has holes: boundary edges stay boundary and double in number.
  auto boundary = [](const TriMesh& m) {
    int n = 0;
    for (const auto& [edge, c] : edgeFaces(m)) n += c == 1;
    return n;
  };
  const int b0 = boundary(bunny.mesh);
  EXPECT_GT(b0, 0);
  EXPECT_EQ(boundary(s1), 2 * b0);
  // Subdivision smooths but does not inflate: still inside the unit sphere (up to rounding).
  for (const Vec3& p : s2.positions) EXPECT_LE(norm(p), 1.0 + 1e-9);
}

}  // namespace
}  // namespace photic

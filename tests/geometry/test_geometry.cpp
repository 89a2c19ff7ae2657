// Cached geometric quantities: topology, normals, frames, mixed Voronoi areas,
// bilateral normal smoothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "photic/geometry/Geometry.h"
#include "support/analytic_meshes.h"

using namespace photic;
using photic::testing::heightField;
using photic::testing::icosphere;
using photic::testing::torus;

TEST(Topology, EulerCharacteristicAndEdgeFaces) {
  Geometry sphere(icosphere(3));
  const auto& t = sphere.topology();
  const long V = long(sphere.vertexCount()), E = long(t.edgeCount()), F = long(sphere.faceCount());
  EXPECT_EQ(V - E + F, 2);
  for (std::size_t e = 0; e < t.edgeCount(); ++e) {
    EXPECT_GE(t.edgeFaces[e][1], 0) << "a closed sphere has no boundary edge";
    EXPECT_LT(t.edgeVertices[e][0], t.edgeVertices[e][1]);
  }
  Geometry ring(torus(24, 12));
  EXPECT_EQ(long(ring.vertexCount()) - long(ring.topology().edgeCount()) + long(ring.faceCount()), 0);

  Geometry grid(heightField(4, 3, 0, 1, 0, 1, [](double, double) { return 0.0; }));
  int boundaryEdges = 0;
  for (const auto& ef : grid.topology().edgeFaces) boundaryEdges += ef[1] < 0;
  EXPECT_EQ(boundaryEdges, 2 * (4 + 3));
  for (int f = 0; f < int(grid.faceCount()); ++f)
    for (int i = 0; i < 3; ++i) {
      const auto& ev = grid.topology().edgeVertices[grid.topology().faceEdges[f][i]];
      const auto& c = grid.mesh().faces[f];
      EXPECT_EQ(std::minmax(c[i], c[(i + 1) % 3]), std::minmax(ev[0], ev[1]));
    }
}

TEST(Normals, SphereNormalsAreRadialAndFramesOrthonormal) {
  Geometry G(icosphere(3, 2.0));
  const auto& N = G.vertexNormals();
  const auto& fr = G.tangentFrames();
  for (std::size_t v = 0; v < G.vertexCount(); ++v) {
    EXPECT_GT(dot(N[v], normalized(G.mesh().positions[v])), 1 - 1e-9);  // Max's weights are exact on spheres
    EXPECT_NEAR(norm(fr.u[v]), 1, 1e-12);
    EXPECT_NEAR(dot(fr.u[v], N[v]), 0, 1e-12);
    EXPECT_NEAR(dot(fr.w[v], fr.u[v]), 0, 1e-12);
    EXPECT_GT(dot(cross(fr.u[v], fr.w[v]), N[v]), 1 - 1e-12);
  }
}

TEST(Areas, MixedVoronoiAreasPartitionTheSurface) {
  for (double jitter : {0.0, 0.25}) {
    Geometry G(heightField(12, 9, 0, 2, 0, 1, [](double x, double y) { return 0.2 * std::sin(3 * x) * y; }, jitter));
    const auto& A = G.vertexAreas();
    const double total = std::accumulate(G.faceAreas().begin(), G.faceAreas().end(), 0.0);
    EXPECT_NEAR(std::accumulate(A.begin(), A.end(), 0.0), total, 1e-12 * total);
    for (double a : A) EXPECT_GT(a, 0);
  }
  // A regular interior grid vertex of spacing h owns exactly h² (its Voronoi cell).
  Geometry grid(heightField(10, 10, 0, 1, 0, 1, [](double, double) { return 0.0; }));
  EXPECT_NEAR(grid.vertexAreas()[5 * 11 + 5], 0.01, 1e-14);
}

TEST(Areas, SphereAreaConverges) {
  double previous = 0;
  for (int level = 1; level <= 4; ++level) {
    Geometry G(icosphere(level));
    const auto& A = G.vertexAreas();
    const double err = std::abs(std::accumulate(A.begin(), A.end(), 0.0) - 4 * M_PI);
    if (level > 1) EXPECT_LT(err, previous / 3);  // O(h²): a quarter per level
    previous = err;
  }
}

namespace {
double meanAngleToRadial(const std::vector<Vec3>& N, const TriMesh& m) {
  double s = 0;
  for (std::size_t v = 0; v < N.size(); ++v)
    s += std::acos(std::min(1.0, dot(N[v], normalized(m.positions[v]))));
  return s / double(N.size());
}
}  // namespace

TEST(NormalSmoothing, BilateralFilterRemovesNoiseAndKeepsCreases) {
  TriMesh noisy = icosphere(4);
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0, 0.004);
  for (auto& p : noisy.positions) p = p * (1 + n(rng));
  Geometry raw{TriMesh(noisy)};
  Geometry smooth{TriMesh(noisy), GeometryOptions{true, 0}};
  const double before = meanAngleToRadial(raw.vertexNormals(), noisy);
  const double after = meanAngleToRadial(smooth.vertexNormals(), noisy);
  EXPECT_LT(after, 0.75 * before) << "before " << before << " after " << after;
  EXPECT_EQ(smooth.rawVertexNormals()[0], raw.vertexNormals()[0]);
  // A wider radius averages more of the noise away.
  Geometry wide{TriMesh(noisy), GeometryOptions{true, 3 * raw.meanEdgeLength()}};
  EXPECT_LT(meanAngleToRadial(wide.vertexNormals(), noisy), after);

  // A roof crease z = -|x|: bilateral weights keep the two flanks apart, so
  // normals one ring off the ridge stay much closer to their flank than a
  // plain average of the two flanks would.
  TriMesh roof = heightField(20, 20, -1, 1, -1, 1, [](double x, double) { return -0.8 * std::abs(x); });
  Geometry r{TriMesh(roof), GeometryOptions{true, 0}};
  const Vec3 flank = normalized({-0.8, 0, 1});
  for (std::size_t v = 0; v < roof.positions.size(); ++v) {
    const Vec3 p = roof.positions[v];
    if (p.x < -0.15 && p.x > -0.25 && std::abs(p.y) < 0.5)
      EXPECT_GT(dot(r.vertexNormals()[v], flank), std::cos(0.12)) << "x=" << p.x;
  }
}

// The wings of an edge are the other two edges of each of its faces, in the
// face's own order, and none where there is no face (the boundary).
TEST(Topology, EdgeWingsAreTheOtherEdgesOfEachFace) {
  for (const TriMesh& mesh : {icosphere(2), heightField(9, 7, -1, 1, -1, 1, [](double x, double y) { return x * y; })}) {
    Geometry G(mesh);
    const auto& t = G.topology();
    ASSERT_EQ(t.edgeWings.size(), t.edgeCount());
    std::size_t boundarySides = 0;
    for (std::size_t e = 0; e < t.edgeCount(); ++e)
      for (int s = 0; s < 2; ++s) {
        const int f = t.edgeFaces[e][s];
        const int w0 = t.edgeWings[e][2 * s], w1 = t.edgeWings[e][2 * s + 1];
        if (f < 0) {
          EXPECT_EQ(w0, -1);
          EXPECT_EQ(w1, -1);
          ++boundarySides;
          continue;
        }
        std::vector<int> others;
        for (int j = 0; j < 3; ++j)
          if (t.faceEdges[f][j] != int(e)) others.push_back(t.faceEdges[f][j]);
        ASSERT_EQ(others.size(), 2u);
        EXPECT_EQ(w0, others[0]);
        EXPECT_EQ(w1, others[1]);
        // Each wing shares exactly one vertex with e.
        for (int w : {w0, w1}) {
          const auto &a = t.edgeVertices[e], &b = t.edgeVertices[w];
          EXPECT_EQ(int(a[0] == b[0]) + int(a[0] == b[1]) + int(a[1] == b[0]) + int(a[1] == b[1]), 1);
        }
      }
    EXPECT_EQ(boundarySides > 0, mesh.faces.size() != icosphere(2).faces.size());
  }
}

// A roof, z = |x|, folds by 90° along x = 0: its crease edges at 30° are
// exactly the edges on that line; at 100° there are none; each angle's list
// is computed once.
TEST(Geometry, CreaseEdgesAreTheFoldCachedPerAngle) {
  Geometry roof(heightField(20, 10, -1, 1, -1, 1, [](double x, double) { return std::abs(x); }));
  const auto& t = roof.topology();
  const auto& P = roof.mesh().positions;
  const std::vector<int>& at30 = roof.creaseEdges(30);
  std::vector<int> onFold;
  for (std::size_t e = 0; e < t.edgeCount(); ++e)
    if (std::abs(P[t.edgeVertices[e][0]].x) < 1e-12 && std::abs(P[t.edgeVertices[e][1]].x) < 1e-12) onFold.push_back(int(e));
  ASSERT_EQ(onFold.size(), 10u);
  EXPECT_EQ(at30, onFold);
  EXPECT_TRUE(roof.creaseEdges(100).empty());
  EXPECT_EQ(&roof.creaseEdges(30), &at30);
  EXPECT_TRUE(std::is_sorted(at30.begin(), at30.end()));
}

// Geometry images (SPEC §1.6, docs/geometry-images.md): disk charts, least-
// squares conformal maps, and the resampled grids, on analytic meshes whose
// answers are known and on the bunny.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <set>

#include "../../src/geometry/geometry_image_internal.h"
#include "photic/geometry/Geometry.h"
#include "photic/mesh/load.h"
#include "support/analytic_meshes.h"

using namespace photic;
using photic::testing::heightField;
using photic::testing::icosphere;
using photic::testing::torus;

namespace {

const Geometry& bunny() {
  static const Geometry g(loadMesh(std::string(PHOTIC_SOURCE_DIR) + "/assets/meshes/bunny.obj").mesh);
  return g;
}

// Euler characteristic, boundary loops and face-connected components of a face set.
struct Topology {
  long euler = 0;
  int loops = 0, components = 0;
};

Topology faceSetTopology(const TriMesh& mesh, const std::vector<int>& faces) {
  std::map<std::pair<int, int>, std::vector<int>> edgeFaces;
  std::set<int> vertices;
  for (int f : faces)
    for (int i = 0; i < 3; ++i) {
      const auto& c = mesh.faces[f];
      edgeFaces[std::minmax(c[i], c[(i + 1) % 3])].push_back(f);
      vertices.insert(c[i]);
    }
  Topology t;
  t.euler = long(vertices.size()) - long(edgeFaces.size()) + long(faces.size());
  // Union-find over faces (through interior edges) and over boundary vertices (through boundary edges).
  std::map<int, int> parent;
  const auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  const auto unite = [&](int a, int b) { parent[find(a)] = find(b); };
  for (int f : faces) parent[f] = f;
  std::set<int> boundary;
  for (const auto& [edge, fs] : edgeFaces)
    if (fs.size() == 2) unite(fs[0], fs[1]);
  std::map<int, int> vparent;
  const auto vfind = [&](int x) {
    while (vparent[x] != x) x = vparent[x] = vparent[vparent[x]];
    return x;
  };
  for (const auto& [edge, fs] : edgeFaces)
    if (fs.size() == 1) vparent[edge.first] = edge.first, vparent[edge.second] = edge.second;
  for (const auto& [edge, fs] : edgeFaces)
    if (fs.size() == 1) vparent[vfind(edge.first)] = vfind(edge.second);
  std::set<int> roots, vroots;
  for (int f : faces) roots.insert(find(f));
  for (const auto& [v, p] : vparent) vroots.insert(vfind(v));
  t.components = int(roots.size());
  t.loops = int(vroots.size());
  return t;
}

// Checks that every face is in exactly one chart and every chart is a
// connected disk; the faces outside their chart's normal cone (those of
// dissolved small charts) stay under 2 % of the area.
void expectDiskCharts(const char* name, const Geometry& g, double degrees) {
  const std::vector<int> chart = diskCharts(g.mesh(), g.topology(), g.faceNormals(), degrees);
  ASSERT_EQ(chart.size(), g.faceCount());
  const auto growth = detail::growCharts(g.mesh(), g.topology(), g.faceNormals(), std::cos(degrees * M_PI / 180));
  EXPECT_EQ(growth.chart, chart);
  const int count = 1 + *std::max_element(chart.begin(), chart.end());
  ASSERT_EQ(int(growth.seed.size()), count);
  std::vector<std::vector<int>> faces(count);
  for (int f = 0; f < int(chart.size()); ++f) {
    ASSERT_GE(chart[f], 0) << "face " << f << " in no chart";
    faces[chart[f]].push_back(f);
  }
  std::size_t smallest = chart.size(), largest = 0;
  double outside = 0, worstInside = 0;
  const auto& A = g.faceAreas();
  for (int c = 0; c < count; ++c) {
    ASSERT_FALSE(faces[c].empty()) << "chart " << c << " is empty";
    const Topology t = faceSetTopology(g.mesh(), faces[c]);
    EXPECT_EQ(t.components, 1) << name << " chart " << c;
    EXPECT_EQ(t.euler, 1) << name << " chart " << c;
    EXPECT_EQ(t.loops, 1) << name << " chart " << c;
    EXPECT_EQ(chart[growth.seed[c]], c);
    const Vec3 axis = g.faceNormals()[growth.seed[c]];
    for (int f : faces[c]) {
      const double angle = std::acos(std::clamp(dot(g.faceNormals()[f], axis), -1.0, 1.0)) * 180 / M_PI;
      if (angle > degrees + 1e-9) outside += A[f];
      else worstInside = std::max(worstInside, angle);
    }
    smallest = std::min(smallest, faces[c].size());
    largest = std::max(largest, faces[c].size());
  }
  const double area = std::accumulate(A.begin(), A.end(), 0.0);
  EXPECT_LT(outside, 0.02 * area) << name;
  std::printf("%s: %zu faces, %d charts (faces per chart %zu..%zu), %.2f %% of the area outside its chart's %g° cone\n",
              name, g.faceCount(), count, smallest, largest, 100 * outside / area, degrees);
}

// The three angles of a triangle.
std::array<double, 3> angles(Vec3 a, Vec3 b, Vec3 c) {
  const auto at = [](Vec3 p, Vec3 q, Vec3 r) { return std::acos(std::clamp(dot(normalized(q - p), normalized(r - p)), -1.0, 1.0)); };
  return {at(a, b, c), at(b, c, a), at(c, a, b)};
}
Vec3 lift(Vec2 p) { return {p.x, p.y, 0}; }
double signedArea(Vec2 a, Vec2 b, Vec2 c) { return 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)); }

// Max |angle_uv − angle_3D| over the faces, and the smallest signed uv area.
std::pair<double, double> angleDistortion(const TriMesh& m, const std::vector<int>& faces, const std::vector<Vec2>& uv) {
  double worst = 0, minArea = INFINITY;
  for (int f : faces) {
    const auto& c = m.faces[f];
    const auto a3 = angles(m.positions[c[0]], m.positions[c[1]], m.positions[c[2]]);
    const auto a2 = angles(lift(uv[c[0]]), lift(uv[c[1]]), lift(uv[c[2]]));
    for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(a3[i] - a2[i]));
    minArea = std::min(minArea, signedArea(uv[c[0]], uv[c[1]], uv[c[2]]));
  }
  return {worst, minArea};
}

std::vector<int> allFaces(const TriMesh& m) {
  std::vector<int> f(m.faces.size());
  std::iota(f.begin(), f.end(), 0);
  return f;
}

}  // namespace

TEST(GeometryImageCharts, SphereTorusAndBunnyAreCutIntoDisks) {
  expectDiskCharts("sphere", Geometry(icosphere(4)), 60);
  expectDiskCharts("torus", Geometry(torus(64, 24)), 60);
  expectDiskCharts("bunny", bunny(), 60);
  // A wide cone still has to cut the closed surfaces: the disk rule alone does.
  expectDiskCharts("sphere, 180°", Geometry(icosphere(3)), 180);
  expectDiskCharts("torus, 180°", Geometry(torus(32, 12)), 180);
}

TEST(GeometryImageConformalMap, PlanarPatchMapsBySimilarity) {
  TriMesh m = heightField(9, 7, 0, 1.5, 0, 1, [](double, double) { return 0.0; }, 0.3, 5);
  // Rotate arbitrarily (Rodrigues about a skew axis) and move it away from the origin.
  const Vec3 axis = normalized(Vec3{0.3, -0.8, 0.52});
  const double angle = 1.1;
  for (Vec3& p : m.positions)
    p = Vec3{2, -1, 3} + std::cos(angle) * p + std::sin(angle) * cross(axis, p) + (1 - std::cos(angle)) * dot(axis, p) * axis;
  const std::vector<int> faces = allFaces(m);
  const std::vector<Vec2> uv = leastSquaresConformalMap(m, faces);
  const auto [worst, minArea] = angleDistortion(m, faces, uv);
  std::printf("planar patch: max angle change %.3g rad, min uv area %.3g\n", worst, minArea);
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(minArea, 0);
  // Lengths scale by one factor: the pins keep their 3D distance, so by 1.
  for (int f : faces) {
    const auto& c = m.faces[f];
    EXPECT_NEAR(norm(uv[c[1]] - uv[c[0]]), norm(m.positions[c[1]] - m.positions[c[0]]), 1e-9);
  }
}

TEST(GeometryImageConformalMap, SphericalCapDistortionFallsUnderRefinement) {
  double previous = INFINITY;
  for (int level : {2, 3, 4, 5}) {
    const TriMesh sphere = icosphere(level);
    std::vector<int> cap;
    for (int f = 0; f < int(sphere.faces.size()); ++f) {
      const auto& c = sphere.faces[f];
      if ((sphere.positions[c[0]] + sphere.positions[c[1]] + sphere.positions[c[2]]).z / 3 > 0.5) cap.push_back(f);
    }
    const std::vector<Vec2> uv = leastSquaresConformalMap(sphere, cap);
    const auto [worst, minArea] = angleDistortion(sphere, cap, uv);
    std::printf("spherical cap, level %d (%zu faces): max |angle_uv - angle_3D| %.4f rad, min uv area %.3g\n", level,
                cap.size(), worst, minArea);
    EXPECT_GT(minArea, 0) << "level " << level << ": a folded triangle";
    EXPECT_LT(worst, previous) << "level " << level;
    EXPECT_LT(worst, 0.1);
    previous = worst;
  }
}

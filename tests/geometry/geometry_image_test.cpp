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

namespace {

// The texel centre (x + 0.5, y + 0.5) of a chart's texel index.
Vec2 centre(const GeometryImageChart& c, std::size_t t) { return {double(t % c.width) + 0.5, double(t / c.width) + 0.5}; }

bool sameImage(const GeometryImage& a, const GeometryImage& b) {
  if (a.resolution != b.resolution || a.texelSize != b.texelSize || a.faceChart != b.faceChart ||
      a.charts.size() != b.charts.size())
    return false;
  for (std::size_t i = 0; i < a.charts.size(); ++i) {
    const auto &p = a.charts[i], &q = b.charts[i];
    if (p.width != q.width || p.height != q.height || p.position != q.position || p.normal != q.normal ||
        p.scale != q.scale || p.face != q.face || p.barycentric != q.barycentric || p.own != q.own || p.faces != q.faces)
      return false;
  }
  return true;
}

}  // namespace

TEST(GeometryImage, FlatSquareIsOneChartSampledBySimilarity) {
  Geometry g(heightField(16, 16, 0, 1, 0, 1, [](double, double) { return 0.0; }, 0.2, 3));
  GeometryImageOptions options;
  options.resolution = 64;
  const GeometryImage image = geometryImage(g.mesh(), g.topology(), g.faceNormals(), g.vertexNormals(), options);
  ASSERT_EQ(image.charts.size(), 1u);
  EXPECT_NEAR(image.texelSize, 1.0 / 64, 1e-15);
  const GeometryImageChart& c = image.charts[0];
  // The map is a similarity, so position is one affine function of the texel
  // centre: read it off three valid texels, then check every texel against it.
  std::size_t t0 = 0;
  while (t0 < c.face.size() && !(c.valid(int(t0 % c.width), int(t0 / c.width)) && c.valid(int(t0 % c.width) + 1, int(t0 / c.width)) &&
                                  c.valid(int(t0 % c.width), int(t0 / c.width) + 1)))
    ++t0;
  ASSERT_LT(t0, c.face.size());
  const Vec3 p0 = c.position[t0], du = c.position[t0 + 1] - p0, dv = c.position[t0 + c.width] - p0;
  EXPECT_NEAR(norm(du), image.texelSize, 1e-12);
  EXPECT_NEAR(dot(du, dv), 0, 1e-12);
  float lo = INFINITY, hi = 0;
  int inside = 0, valid = 0;
  for (std::size_t t = 0; t < c.face.size(); ++t) {
    const Vec2 d = centre(c, t) - centre(c, t0);
    const Vec3 expected = p0 + d.x * du + d.y * dv;
    const bool strictlyInside = expected.x > 1e-9 && expected.x < 1 - 1e-9 && expected.y > 1e-9 && expected.y < 1 - 1e-9;
    inside += strictlyInside;
    if (c.face[t] < 0) {
      EXPECT_FALSE(strictlyInside) << "texel " << t << " inside the square but invalid";
      continue;
    }
    ++valid;
    EXPECT_LT(norm(c.position[t] - expected), 1e-10);
    EXPECT_EQ(c.position[t].z, 0);
    EXPECT_EQ(c.own[t], 1);
    EXPECT_NEAR(norm(c.normal[t]), 1, 1e-12);
    lo = std::min(lo, c.scale[t]);
    hi = std::max(hi, c.scale[t]);
  }
  EXPECT_LT((hi - lo) / hi, 1e-6);
  EXPECT_NEAR(hi, image.texelSize, 1e-6 * image.texelSize);
  std::printf("flat square: %d × %d grid, %d valid texels (%d centres inside the square), σ %.9g..%.9g\n", c.width,
              c.height, valid, inside, lo, hi);
}

TEST(GeometryImage, BunnyTexelsLieOnTheSurfaceAndCoverIt) {
  const Geometry& g = bunny();
  const auto& P = g.mesh().positions;
  const auto& A = g.faceAreas();
  const double area = std::accumulate(A.begin(), A.end(), 0.0);
  for (int n : {256, 512}) {
    const GeometryImage& image = g.geometryImage(n);
    ASSERT_EQ(image.resolution, n);
    ASSERT_EQ(image.faceChart.size(), g.faceCount());
    const double h = image.texelSize;
    EXPECT_NEAR(h * h * n * n, area, 1e-9 * area);
    std::vector<int> ownTexels(g.faceCount(), 0);
    std::size_t texels = 0, validCount = 0, ownCount = 0, margin = 0;
    double worstPlane = 0, worstNormal = 0;
    std::vector<float> sigma;
    for (std::size_t ci = 0; ci < image.charts.size(); ++ci) {
      const GeometryImageChart& c = image.charts[ci];
      std::vector<int> expectedFaces;
      for (int f = 0; f < int(g.faceCount()); ++f)
        if (image.faceChart[f] == int(ci)) expectedFaces.push_back(f);
      EXPECT_EQ(c.faces, expectedFaces);
      texels += c.face.size();
      for (std::size_t t = 0; t < c.face.size(); ++t) {
        const int f = c.face[t];
        if (f < 0) continue;
        ++validCount;
        const Vec3 b = c.barycentric[t];
        ASSERT_TRUE(b.x >= 0 && b.x <= 1 && b.y >= 0 && b.y <= 1 && b.z >= 0 && b.z <= 1);
        EXPECT_NEAR(b.x + b.y + b.z, 1, 1e-12);
        const auto& k = g.mesh().faces[f];
        EXPECT_LT(norm(c.position[t] - (b.x * P[k[0]] + b.y * P[k[1]] + b.z * P[k[2]])), 1e-12);
        worstPlane = std::max(worstPlane, std::abs(dot(c.position[t] - P[k[0]], g.faceNormals()[f])));
        worstNormal = std::max(worstNormal, std::abs(norm(c.normal[t]) - 1));
        EXPECT_EQ(c.own[t], image.faceChart[f] == int(ci));
        EXPECT_TRUE(std::isfinite(c.scale[t]) && c.scale[t] > 0);
        sigma.push_back(c.scale[t] / float(h));
        if (c.own[t]) {
          ++ownCount;
          ++ownTexels[f];
        } else {
          ++margin;
        }
      }
    }
    EXPECT_LT(worstPlane, 1e-9);
    EXPECT_LT(worstNormal, 1e-9);
    const double ownArea = double(ownCount) * h * h;
    EXPECT_NEAR(ownArea, area, 0.05 * area);
    EXPECT_GT(margin, 0u) << "no margin texels";
    int large = 0, missed = 0;
    for (int f = 0; f < int(g.faceCount()); ++f)
      if (A[f] >= 4 * h * h) {
        ++large;
        missed += ownTexels[f] == 0;
      }
    EXPECT_EQ(missed, 0) << "faces of area ≥ 4 texels without an own texel";
    std::sort(sigma.begin(), sigma.end());
    std::printf("bunny N=%d: %zu charts, %zu grid texels (%.2f N²), %zu valid, %zu own (area %.4f of the mesh's), %zu "
                "margin; %d faces ≥ 4 texels, %d without an own texel; σ/texelSize 1%% %.3f, median %.3f, 99%% %.3f; "
                "plane distance %.2g\n",
                n, image.charts.size(), texels, double(texels) / (double(n) * n), validCount, ownCount, ownArea / area,
                margin, large, missed, sigma[sigma.size() / 100], sigma[sigma.size() / 2], sigma[sigma.size() * 99 / 100],
                worstPlane);
  }
}

TEST(GeometryImage, GeometryCachesOneImagePerResolution) {
  Geometry g(icosphere(3));
  const GeometryImage& automatic = g.geometryImage(0);
  EXPECT_EQ(automatic.resolution, automaticGeometryImageResolution(g.vertexCount()));
  EXPECT_EQ(&automatic, &g.geometryImage(automatic.resolution));
  const GeometryImage& small = g.geometryImage(64);
  EXPECT_EQ(small.resolution, 64);
  EXPECT_NE(&small, &automatic);
  EXPECT_EQ(&small, &g.geometryImage(64));
  EXPECT_EQ(automaticGeometryImageResolution(100), 128);
  EXPECT_EQ(automaticGeometryImageResolution(40000), 600);
  EXPECT_EQ(automaticGeometryImageResolution(10'000'000), 2048);
}

TEST(GeometryImage, SameImageEveryTimeAndForAnyThreadCount) {
  const Geometry& g = bunny();
  GeometryImageOptions options;
  options.resolution = 256;
  const auto build = [&] { return geometryImage(g.mesh(), g.topology(), g.faceNormals(), g.vertexNormals(), options); };
  const GeometryImage first = build();
  EXPECT_TRUE(sameImage(first, build()));
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    EXPECT_TRUE(sameImage(first, build())) << threads << " threads";
  }
}

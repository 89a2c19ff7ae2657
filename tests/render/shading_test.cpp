// Shaded renders against closed forms: a unit sphere under an orthographic
// headlight has n·l = z at the ray hit, and its image is a disk of known area.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <tuple>
#include <utility>

#include "photic/core/error.h"
#include "photic/render/shading.h"
#include "support/analytic_meshes.h"

using namespace photic;
using photic::testing::heightField;
using photic::testing::icosphere;

namespace {

constexpr int kSize = 256;

Camera orthoCamera() {
  Camera c;
  c.projection = Camera::Projection::Orthographic;
  c.eye = {0, 0, 3};
  c.target = {0, 0, 0};
  c.orthoHeight = 2.2;
  return c;
}

double pixelsPerUnit() { return kSize / 2.2; }

// World (x, y) of a point in pixel coordinates under orthoCamera().
std::pair<double, double> worldOf(double px, double py) {
  return {(px - 0.5 * kSize) / pixelsPerUnit(), (0.5 * kSize - py) / pixelsPerUnit()};
}

// The exact n·l of the unit sphere averaged over the pixel's sample grid,
// which is what a correct supersampled render shows there.
double analyticLambert(int px, int py, int samples) {
  double sum = 0;
  for (int j = 0; j < samples; ++j)
    for (int i = 0; i < samples; ++i) {
      const auto [x, y] = worldOf(px + (i + 0.5) / samples, py + (j + 0.5) / samples);
      sum += std::sqrt(std::max(0.0, 1 - x * x - y * y));
    }
  return sum / (samples * samples);
}

const std::uint8_t* pixel(const RasterImage& img, int x, int y) {
  return img.rgba.data() + 4 * (static_cast<std::size_t>(y) * img.width + x);
}

TriMesh merged(const TriMesh& a, const TriMesh& b) {
  TriMesh m = a;
  const int offset = static_cast<int>(m.positions.size());
  m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
  for (auto f : b.faces) m.faces.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  return m;
}

// Image points spread over the disk, up to 0.9 of its radius (away from the
// silhouette, where the inscribed mesh and the sphere differ most).
std::vector<std::pair<int, int>> probePoints() {
  std::vector<std::pair<int, int>> points;
  for (const double r : {0.0, 0.3, 0.6, 0.9})
    for (int k = 0; k < 8; ++k) {
      const double a = 2 * M_PI * k / 8 + 0.3;
      points.emplace_back(static_cast<int>(0.5 * kSize + r * std::cos(a) * pixelsPerUnit()),
                          static_cast<int>(0.5 * kSize - r * std::sin(a) * pixelsPerUnit()));
    }
  return points;
}

}  // namespace

TEST(Shading, LambertMatchesAnalyticSphereAndConvergesWithRefinement) {
  ShadingParameters p;  // Lambert, headlight, white base
  double previous = 1;
  for (const int level : {2, 3, 4}) {
    const Geometry g(icosphere(level));
    const RasterImage img = renderShaded(g, orthoCamera(), kSize, kSize, p);
    double worst = 0;
    for (const auto& [x, y] : probePoints()) {
      const double expected = analyticLambert(x, y, p.samplesPerAxis);
      EXPECT_EQ(pixel(img, x, y)[3], 255);
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(pixel(img, x, y)[c] / 255.0 - expected));
    }
    EXPECT_LT(worst, previous) << "level " << level;
    previous = worst;
  }
  // Level 4 (5120 faces): normals interpolated within 1 %, 8-bit rounding included.
  EXPECT_LT(previous, 0.01);
}

TEST(Shading, CoveredAreaIsTheDisk) {
  const Geometry g(icosphere(4));
  for (const Background bg : {Background::Transparent, Background::White}) {
    ShadingParameters p;
    p.background = bg;
    const ShadedRender r = renderShadedBuffers(g, orthoCamera(), kSize, kSize, p);
    double covered = 0;
    for (const std::uint8_t c : r.coverage) covered += c / 255.0;
    const double disk = M_PI * pixelsPerUnit() * pixelsPerUnit();
    EXPECT_NEAR(covered / disk, 1.0, 0.01);
    if (bg == Background::Transparent) {
      for (std::size_t i = 0; i < r.coverage.size(); ++i) ASSERT_EQ(r.image.rgba[4 * i + 3], r.coverage[i]);
    } else {
      // Corners are empty background: opaque white.
      for (int c = 0; c < 4; ++c) EXPECT_EQ(pixel(r.image, 0, 0)[c], 255);
    }
  }
}

TEST(Shading, ToonHasExactlyNBands) {
  const Geometry g(icosphere(4));
  for (const int bands : {3, 5}) {
    ShadingParameters p;
    p.style = ShadingStyle::Toon;
    p.toonBands = bands;
    p.samplesPerAxis = 1;  // no blending across band borders
    const RasterImage img = renderShaded(g, orthoCamera(), kSize, kSize, p);
    std::set<std::tuple<int, int, int, int>> values;
    for (std::size_t i = 0; i < img.rgba.size(); i += 4)
      values.insert({img.rgba[i], img.rgba[i + 1], img.rgba[i + 2], img.rgba[i + 3]});
    EXPECT_EQ(values.size(), static_cast<std::size_t>(bands) + 1);  // + the transparent background
    EXPECT_TRUE(values.count({0, 0, 0, 0}));
    for (int k = 1; k <= bands; ++k) {
      const int v = static_cast<int>(std::lround(255.0 * k / bands));
      EXPECT_TRUE(values.count({v, v, v, 255})) << bands << " bands, level " << k;
    }
  }
}

TEST(Shading, ZBufferShowsTheNearerSurface) {
  const TriMesh big = icosphere(4), small = icosphere(3, 0.3, {0.5, 0, 1.0});
  // Pixel over the small sphere at 0.25 to the right of its centre.
  const int px = static_cast<int>(0.5 * kSize + 0.75 * pixelsPerUnit()), py = kSize / 2;
  const double smallNl = std::sqrt(1 - std::pow(0.25 / 0.3, 2)), bigNl = std::sqrt(1 - 0.75 * 0.75);
  ASSERT_GT(std::abs(smallNl - bigNl), 0.08);
  for (const bool smallFirst : {true, false}) {
    const Geometry g(smallFirst ? merged(small, big) : merged(big, small));
    const ShadedRender r = renderShadedBuffers(g, orthoCamera(), kSize, kSize, ShadingParameters{});
    const auto [x, y] = worldOf(px + 0.5, py + 0.5);
    const double exact = std::sqrt(1 - (std::pow(x - 0.5, 2) + y * y) / 0.09);
    EXPECT_NEAR(pixel(r.image, px, py)[0] / 255.0, exact, 0.03) << smallFirst;
    EXPECT_NEAR(r.depth[static_cast<std::size_t>(py) * kSize + px], 3 - (1.0 + 0.3 * exact), 0.02);
  }
}

TEST(Shading, GoochEndpointsAreWarmAndCool) {
  const Geometry g(icosphere(4));
  ShadingParameters p;
  p.style = ShadingStyle::Gooch;
  p.baseColor = {0.6, 0.4, 0.2};
  const Vec3 warm = p.goochYellow + p.goochBeta * p.baseColor, cool = p.goochBlue + p.goochAlpha * p.baseColor;
  const auto expectColor = [](const std::uint8_t* px, Vec3 c) {
    EXPECT_NEAR(px[0], 255 * c.x, 1.0);
    EXPECT_NEAR(px[1], 255 * c.y, 1.0);
    EXPECT_NEAR(px[2], 255 * c.z, 1.0);
  };
  // The sphere's centre faces the headlight: n·l = 1.
  expectColor(pixel(renderShaded(g, orthoCamera(), kSize, kSize, p), kSize / 2, kSize / 2), warm);
  // A light from behind the sphere: n·l = -1 at the same point.
  p.lightDirection = {0, 0, -1};
  expectColor(pixel(renderShaded(g, orthoCamera(), kSize, kSize, p), kSize / 2, kSize / 2), cool);
  // The formula itself at both ends and halfway (n ⟂ l).
  const Vec3 n{0, 0, 1};
  EXPECT_EQ(shadeColor(p, n, n, {0, 1, 0}), warm);
  EXPECT_EQ(shadeColor(p, n, -n, {0, 1, 0}), cool);
  const Vec3 mid = shadeColor(p, n, {1, 0, 0}, {0, 1, 0});
  EXPECT_NEAR(norm(mid - 0.5 * (warm + cool)), 0, 1e-12);
}

TEST(Shading, HemisphereBlendsSkyAboveAndGroundBelow) {
  const Geometry g(icosphere(4));
  ShadingParameters p;
  p.style = ShadingStyle::Hemisphere;
  p.samplesPerAxis = 1;
  const RasterImage img = renderShaded(g, orthoCamera(), kSize, kSize, p);
  // Near the top of the disk n ≈ up, near the bottom n ≈ -up.
  const int top = static_cast<int>(0.5 * kSize - 0.99 * pixelsPerUnit());
  const int bottom = static_cast<int>(0.5 * kSize + 0.99 * pixelsPerUnit());
  EXPECT_NEAR(pixel(img, kSize / 2, top)[2], 255 * p.skyColor.z, 6);
  EXPECT_NEAR(pixel(img, kSize / 2, bottom)[0], 255 * p.groundColor.x, 6);
  EXPECT_NEAR(pixel(img, kSize / 2, kSize / 2)[0], 255 * 0.5 * (p.skyColor.x + p.groundColor.x), 2);
}

TEST(Shading, FlatWhiteFillsTheSilhouette) {
  const Geometry g(icosphere(3));
  ShadingParameters p;
  p.style = ShadingStyle::FlatWhite;
  const RasterImage img = renderShaded(g, orthoCamera(), kSize, kSize, p);
  for (const auto& [x, y] : probePoints())
    for (int c = 0; c < 4; ++c) EXPECT_EQ(pixel(img, x, y)[c], 255);
  EXPECT_EQ(pixel(img, 0, 0)[3], 0);
}

TEST(Shading, DeterministicForAnyThreadCount) {
  const Geometry g(photic::testing::torus(96, 48));
  const Camera camera = orbitCamera({0, 0, 0}, 30, 40, 4);
  ShadingParameters p;
  p.style = ShadingStyle::Gooch;
  // Allows arenas wider than the machine, so 8 threads really run on 2 cores.
  const tbb::global_control allow(tbb::global_control::max_allowed_parallelism, 8);
  const auto renderWith = [&](int threads) {
    tbb::task_arena arena(threads);
    ShadedRender r;
    arena.execute([&] { r = renderShadedBuffers(g, camera, 300, 200, p); });
    return r;
  };
  const ShadedRender one = renderWith(1);
  for (const int threads : {2, 3, 8}) {
    const ShadedRender other = renderWith(threads);
    EXPECT_EQ(one.image.rgba, other.image.rgba) << threads;
    EXPECT_EQ(one.coverage, other.coverage) << threads;
    EXPECT_EQ(0, std::memcmp(one.depth.data(), other.depth.data(), one.depth.size() * sizeof(float)));
  }
}

TEST(Shading, DepthRegistersWithProjector) {
  // Under perspective the pixel Projector puts a vertex in must show that
  // vertex's depth: the shading and the projected lines share one mapping.
  const Geometry g(icosphere(4));
  const Camera camera = orbitCamera({0, 0, 0}, 20, 15, 3.5);
  const int w = 320, h = 240;
  const ShadedRender r = renderShadedBuffers(g, camera, w, h, ShadingParameters{});
  const Projector projector(camera, w, h);
  int checked = 0;
  for (std::size_t v = 0; v < g.vertexCount(); v += 7) {
    const Vec3 p = g.mesh().positions[v];
    if (dot(g.vertexNormals()[v], camera.toViewer(p)) < 0.5) continue;
    const Vec2 px = projector.toPixel(p);
    const std::size_t i = static_cast<std::size_t>(px.y) * w + static_cast<std::size_t>(px.x);
    // Depth varies by under 0.01 per pixel across the front of this sphere.
    EXPECT_NEAR(r.depth[i], projector.depth(p), 0.01) << v;
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(Shading, PerspectiveCorrectDepthOnASlantedPlane) {
  // Two triangles spanning a plane seen at a grazing angle: interpolation
  // linear in the image would be off by far more than float rounding.
  const Geometry g(heightField(1, 1, -1, 1, -1, 1, [](double, double) { return 0.0; }));
  Camera camera;
  camera.eye = {0, -2, 1.5};
  camera.target = {0, 0, 0};
  camera.up = {0, 0, 1};
  ShadingParameters p;
  p.samplesPerAxis = 1;
  const int w = 120, h = 90;
  const ShadedRender r = renderShadedBuffers(g, camera, w, h, p);
  const double ppu = 0.5 * h / std::tan(0.5 * camera.fovYDegrees * M_PI / 180);
  int checked = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float d = r.depth[static_cast<std::size_t>(y) * w + x];
      if (!std::isfinite(d)) continue;
      // The pixel centre's ray, scaled to unit depth, meets z = 0 at depth t.
      const Vec3 ray = camera.forward() + ((x + 0.5 - 0.5 * w) / ppu) * camera.right() -
                       ((y + 0.5 - 0.5 * h) / ppu) * camera.trueUp();
      const double t = -camera.eye.z / ray.z;
      ASSERT_NEAR(d, t, 1e-5 * t) << x << "," << y;
      ++checked;
    }
  EXPECT_GT(checked, w * h / 4);
}

TEST(Shading, NearPlaneClipsGeometryBehindTheEye) {
  // A floor that runs under and behind the camera: faces crossing the near
  // plane are clipped, not dropped or projected through the eye.
  const Geometry g(heightField(40, 40, -10, 10, -10, 10, [](double, double) { return 0.0; }));
  Camera camera;
  camera.eye = {0, -1, 0.5};
  camera.target = {0, 5, 0};
  camera.up = {0, 0, 1};
  ShadingParameters p;
  p.samplesPerAxis = 1;
  const ShadedRender r = renderShadedBuffers(g, camera, 64, 64, p);
  for (int x = 0; x < 64; ++x) {
    EXPECT_EQ(pixel(r.image, x, 63)[3], 255) << x;  // the floor right below the view axis
    EXPECT_EQ(pixel(r.image, x, 0)[3], 0) << x;     // sky above the horizon
  }
}

TEST(Shading, TwoSidedLightsBackFaces) {
  // A plane facing +z, seen from -z with the headlight.
  const Geometry g(heightField(4, 4, -1, 1, -1, 1, [](double, double) { return 0.0; }));
  Camera camera = orthoCamera();
  camera.eye = {0, 0, -3};
  ShadingParameters p;
  EXPECT_EQ(pixel(renderShaded(g, camera, 32, 32, p), 16, 16)[0], 255);
  p.twoSided = false;
  const RasterImage dark = renderShaded(g, camera, 32, 32, p);
  EXPECT_EQ(pixel(dark, 16, 16)[0], 0);
  EXPECT_EQ(pixel(dark, 16, 16)[3], 255);
}

TEST(Shading, RejectsBadParameters) {
  const Geometry g(icosphere(1));
  ShadingParameters p;
  EXPECT_THROW(renderShaded(g, orthoCamera(), 0, 10, p), ParameterError);
  p.samplesPerAxis = 5;
  EXPECT_THROW(renderShaded(g, orthoCamera(), 10, 10, p), ParameterError);
  p = {};
  p.toonBands = 0;
  EXPECT_THROW(renderShaded(g, orthoCamera(), 10, 10, p), ParameterError);
  Camera c = orthoCamera();
  c.target = c.eye;
  EXPECT_THROW(renderShaded(g, c, 10, 10, ShadingParameters{}), ParameterError);
  EXPECT_EQ(shadingStyleFromString("gooch"), ShadingStyle::Gooch);
  EXPECT_EQ(toString(ShadingStyle::FlatWhite), "flat");
  EXPECT_THROW(shadingStyleFromString("phong"), ParameterError);
}

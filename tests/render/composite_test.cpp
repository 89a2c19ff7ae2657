// A shaded render as the underlay of a line drawing: the PNG shows the lines
// over the shading, the SVG carries the shading as its own layer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "photic/output/writers.h"
#include "photic/render/shading.h"
#include "support/analytic_meshes.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using namespace photic;

namespace {

struct TempDir : photic::testing::TempDir {
  TempDir() : photic::testing::TempDir("photic-composite-test") {}
};

const std::uint8_t* pixel(const RasterImage& img, int x, int y) {
  return img.rgba.data() + 4 * (static_cast<std::size_t>(y) * img.width + x);
}

// The unit sphere under a perspective camera, with its equator (a 3D line on
// the surface, projected by the output module) drawn in red.
Drawing sphereWithEquator(const Camera& camera, int w, int h, ShadingStyle style) {
  const Geometry g(photic::testing::icosphere(4));
  ShadingParameters p;
  p.style = style;
  Drawing d;
  d.width = w;
  d.height = h;
  d.underlay = renderShaded(g, camera, w, h, p);
  Polyline equator;
  equator.closed = true;
  for (int k = 0; k < 256; ++k) {
    LineVertex v;
    v.position = {std::cos(2 * M_PI * k / 256), 0, std::sin(2 * M_PI * k / 256)};
    equator.vertices.push_back(v);
  }
  DrawingLayer layer;
  layer.name = "equator";
  layer.style.color = "#ff0000";
  layer.style.width = 2;
  layer.polylines = projectPolylines({equator}, Projector(camera, w, h));
  d.layers.push_back(layer);
  return d;
}

}  // namespace

TEST(Composite, PngHasLinePixelsOverShadingPixels) {
  const Camera camera = orbitCamera({0, 0, 0}, 0, 0, 4);
  const int w = 200, h = 160;
  const Drawing d = sphereWithEquator(camera, w, h, ShadingStyle::Lambert);
  TempDir dir;
  const fs::path file = dir.path / "composite.png";
  writePng(d, file.string(), Background::White);
  const RasterImage img = readPng(file.string());
  const Projector projector(camera, w, h);
  // The front of the equator (z = 1) lies on the image centre row.
  const Vec2 front = projector.toPixel({0, 0, 1});
  const std::uint8_t* line = pixel(img, static_cast<int>(front.x), static_cast<int>(front.y));
  EXPECT_EQ(line[0], 255);
  EXPECT_LT(line[1], 40);
  EXPECT_LT(line[2], 40);
  // Away from the line the pixels are the shading itself: grey, lit, opaque.
  const Vec2 above = projector.toPixel({0, 0.5, std::sqrt(0.75)});
  const std::uint8_t* shade = pixel(img, static_cast<int>(above.x), static_cast<int>(above.y));
  const std::uint8_t* under = pixel(*d.underlay, static_cast<int>(above.x), static_cast<int>(above.y));
  for (int c = 0; c < 4; ++c) EXPECT_EQ(shade[c], under[c]);
  EXPECT_GT(shade[0], 150);
  EXPECT_EQ(shade[0], shade[1]);
  // Outside the sphere: the white background.
  for (int c = 0; c < 4; ++c) EXPECT_EQ(pixel(img, 2, 2)[c], 255);
}

TEST(Composite, EquatorRegistersWithTheShadedSilhouette) {
  // Seen from distance 4 the sphere's rim is the circle z = 1/4, which meets
  // the equator at its two outermost image points: the projected line and
  // the covered shading must span the same width on the centre row.
  const Camera camera = orbitCamera({0, 0, 0}, 0, 0, 4);
  const int w = 200, h = 160;
  const Drawing d = sphereWithEquator(camera, w, h, ShadingStyle::FlatWhite);
  const Projector projector(camera, w, h);
  const double rim = std::sqrt(1 - 1.0 / 16);
  const double rimWidth = projector.toPixel({rim, 0, 0.25}).x - projector.toPixel({-rim, 0, 0.25}).x;
  double minX = w, maxX = 0;
  for (const Polyline2D& l : d.layers[0].polylines)
    for (const Vec2& p : l.points) {
      minX = std::min(minX, p.x);
      maxX = std::max(maxX, p.x);
    }
  EXPECT_NEAR(maxX - minX, rimWidth, 0.05);
  const int row = static_cast<int>(projector.toPixel({0, 0, 0}).y);
  double covered = 0;
  for (int x = 0; x < w; ++x) covered += pixel(*d.underlay, x, row)[3] / 255.0;
  // Within a pixel: the inscribed mesh is slightly smaller than the sphere.
  EXPECT_NEAR(covered, rimWidth, 1.0);
  // And centred on the same point as the line.
  double first = -1, last = -1;
  for (int x = 0; x < w; ++x)
    if (pixel(*d.underlay, x, row)[3] > 0) {
      if (first < 0) first = x;
      last = x + 1;
    }
  EXPECT_NEAR(0.5 * (first + last), 0.5 * (minX + maxX), 0.5);
}

TEST(Composite, SvgWithShadingParsesAndHasTheShadingLayer) {
  const Camera camera = orbitCamera({0, 0, 0}, 30, 20, 4);
  const Drawing d = sphereWithEquator(camera, 96, 64, ShadingStyle::Toon);
  const std::string svg = svgDocument(d);
  const std::size_t layer = svg.find("inkscape:label=\"shading\"");
  ASSERT_NE(layer, std::string::npos);
  EXPECT_NE(svg.find("<image", layer), std::string::npos);
  EXPECT_LT(svg.find("<image", layer), svg.find("inkscape:label=\"equator\""));
  if (std::system("command -v xmllint >/dev/null 2>&1") != 0) GTEST_SKIP() << "xmllint not installed";
  TempDir dir;
  const fs::path file = dir.path / "composite.svg";
  writeSvg(d, file.string());
  EXPECT_EQ(std::system(("xmllint --noout '" + file.string() + "'").c_str()), 0);
}

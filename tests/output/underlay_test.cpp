// A raster underlay below the lines: the PNG composites it pixel for pixel,
// the SVG embeds it losslessly in a bottom layer "shading".
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "output_support.h"
#include "photic/core/error.h"
#include "photic/output/writers.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using namespace photic;
using photic::testing::embeddedPngs;

namespace {

struct TempDir : photic::testing::TempDir {
  TempDir() : photic::testing::TempDir("photic-underlay-test") {}
};

// A gradient with varying alpha, so any resampling or alpha mistake shows.
RasterImage gradient(int w, int h, bool opaque) {
  RasterImage img;
  img.width = w;
  img.height = h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      img.rgba.push_back(static_cast<std::uint8_t>(x * 255 / std::max(1, w - 1)));
      img.rgba.push_back(static_cast<std::uint8_t>(y * 255 / std::max(1, h - 1)));
      img.rgba.push_back(90);
      img.rgba.push_back(opaque ? 255 : static_cast<std::uint8_t>(128 + (x + y) % 100));
    }
  return img;
}

Drawing withUnderlay(RasterImage underlay) {
  Drawing d;
  d.width = underlay.width;
  d.height = underlay.height;
  d.underlay = std::move(underlay);
  DrawingLayer layer;
  layer.name = "pel";
  layer.style.width = 3;
  layer.polylines.push_back({{{4, 20}, {60, 20}}, false});
  d.layers.push_back(layer);
  return d;
}

}  // namespace

TEST(Underlay, RasterKeepsOpaqueUnderlayExactlyAndDrawsLinesOnTop) {
  const Drawing d = withUnderlay(gradient(64, 40, true));
  const RasterImage img = rasterize(d, Background::Transparent);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 64; ++x) {
      const std::size_t i = 4 * (static_cast<std::size_t>(y) * 64 + x);
      if (y >= 16 && y <= 24) continue;  // the line and its anti-aliased edge
      for (int c = 0; c < 4; ++c) ASSERT_EQ(img.rgba[i + c], d.underlay->rgba[i + c]) << x << "," << y;
    }
  const std::size_t onLine = 4 * (20 * 64 + 32);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(img.rgba[onLine + c], 0);
  EXPECT_EQ(img.rgba[onLine + 3], 255);
}

TEST(Underlay, TranslucentUnderlayComposesOverWhite) {
  const Drawing d = withUnderlay(gradient(64, 40, false));
  const RasterImage img = rasterize(d, Background::White);
  const std::size_t i = 4 * (5 * 64 + 50);
  const double a = d.underlay->rgba[i + 3] / 255.0;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(img.rgba[i + c], d.underlay->rgba[i + c] * a + 255 * (1 - a), 1.5);
  EXPECT_EQ(img.rgba[i + 3], 255);
}

TEST(Underlay, StretchedOverALargerDrawing) {
  Drawing d = withUnderlay(gradient(32, 20, true));
  d.width = 64;
  d.height = 40;
  const RasterImage img = rasterize(d, Background::Transparent);
  // Every pixel, the borders included, is covered by the opaque underlay.
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) ASSERT_EQ(img.rgba[i], 255);
}

TEST(Underlay, SvgEmbedsItLosslesslyInABottomShadingLayer) {
  const Drawing d = withUnderlay(gradient(64, 40, false));
  const std::string svg = svgDocument(d);
  EXPECT_EQ(svg, svgDocument(d));  // byte-stable
  const std::size_t shading = svg.find("inkscape:label=\"shading\"");
  ASSERT_NE(shading, std::string::npos);
  EXPECT_LT(shading, svg.find("inkscape:label=\"pel\""));
  EXPECT_NE(svg.find("<image x=\"0\" y=\"0\" width=\"64\" height=\"40\""), std::string::npos);
  const auto pngs = embeddedPngs(svg);
  ASSERT_EQ(pngs.size(), 1u);
  const std::vector<std::uint8_t>& png = pngs[0];
  EXPECT_EQ(png, encodePng(*d.underlay));

  TempDir dir;
  const fs::path file = dir.path / "underlay.png";
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(png.data()),
                                              static_cast<std::streamsize>(png.size()));
  const RasterImage back = readPng(file.string());
  EXPECT_EQ(back.width, 64);
  EXPECT_EQ(back.height, 40);
  EXPECT_EQ(back.rgba, d.underlay->rgba);
}

TEST(Underlay, SvgWithUnderlayParsesAsXml) {
  if (std::system("command -v xmllint >/dev/null 2>&1") != 0) GTEST_SKIP() << "xmllint not installed";
  TempDir dir;
  const fs::path file = dir.path / "drawing.svg";
  writeSvg(withUnderlay(gradient(16, 16, false)), file.string());
  EXPECT_EQ(std::system(("xmllint --noout '" + file.string() + "'").c_str()), 0);
}

TEST(Underlay, AbsentUnderlayLeavesTheSvgAsBefore) {
  Drawing d = withUnderlay(gradient(8, 8, true));
  d.underlay.reset();
  const std::string svg = svgDocument(d);
  EXPECT_EQ(svg.find("shading"), std::string::npos);
  EXPECT_EQ(svg.find("xlink"), std::string::npos);
  EXPECT_EQ(svg.find("<image"), std::string::npos);
}

TEST(Underlay, InconsistentUnderlayIsRejected) {
  Drawing d = withUnderlay(gradient(8, 8, true));
  d.underlay->rgba.pop_back();
  EXPECT_THROW(svgDocument(d), ParameterError);
  EXPECT_THROW(rasterize(d, Background::White), ParameterError);
  d.underlay->width = 0;
  EXPECT_THROW(validateDrawing(d), ParameterError);
}

TEST(Underlay, EncodePngIsDeterministic) {
  const RasterImage img = gradient(20, 10, false);
  EXPECT_EQ(encodePng(img), encodePng(img));
  RasterImage bad = img;
  bad.height = 11;
  EXPECT_THROW(encodePng(bad), ParameterError);
}

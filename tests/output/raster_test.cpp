// Rasterizer and PNG I/O: anti-aliased strokes, straight alpha, exact round
// trips, size limits and clean failures.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

#include "output_support.h"
#include "photic/core/error.h"
#include "photic/output/writers.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using namespace photic;

namespace {

struct TempDir : photic::testing::TempDir {
  TempDir() : photic::testing::TempDir("photic-png-test") {}
};

using photic::testing::Pixel;
const auto at = photic::testing::pixelAt;

Drawing oneLine(int size, std::vector<Vec2> points, LineStyle style = {}, bool closed = false) {
  Drawing d;
  d.width = d.height = size;
  DrawingLayer layer;
  layer.name = "pel";
  layer.style = style;
  layer.polylines.push_back({std::move(points), closed});
  d.layers.push_back(layer);
  return d;
}

LineStyle width(double w) {
  LineStyle s;
  s.width = w;
  return s;
}

}  // namespace

TEST(Raster, DiagonalLineRoundTripsThroughPng) {
  const RasterImage img = rasterize(oneLine(64, {{8, 8}, {56, 56}}, width(3)), Background::White);
  ASSERT_EQ(img.width, 64);
  ASSERT_EQ(img.height, 64);
  ASSERT_EQ(img.rgba.size(), 64u * 64 * 4);
  TempDir dir;
  const std::string file = (dir.path / "line.png").string();
  writePng(img, file);
  const RasterImage back = readPng(file);
  ASSERT_EQ(back.width, 64);
  ASSERT_EQ(back.height, 64);
  EXPECT_EQ(back.rgba, img.rgba);
  for (int t = 10; t <= 54; ++t) {
    const Pixel p = at(back, t, t);
    EXPECT_LT(p.r, 60) << t;
    EXPECT_EQ(p.r, p.g);
    EXPECT_EQ(p.a, 255);
  }
  for (const auto [x, y] : {std::pair{56, 8}, {8, 56}, {62, 1}, {1, 40}, {0, 0}, {63, 63}}) {
    const Pixel p = at(back, x, y);
    EXPECT_EQ(p.r, 255) << x << "," << y;
    EXPECT_EQ(p.g, 255);
    EXPECT_EQ(p.b, 255);
    EXPECT_EQ(p.a, 255);
  }
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"line.png"});
}

TEST(Raster, TransparentBackgroundKeepsStraightAlpha) {
  LineStyle orange = width(3);
  orange.color = "#ff8000";
  const RasterImage img = rasterize(oneLine(64, {{8, 8}, {56, 56}}, orange), Background::Transparent);
  EXPECT_EQ(at(img, 56, 8).a, 0);
  EXPECT_EQ(at(img, 0, 63).a, 0);
  const Pixel centre = at(img, 32, 32);
  EXPECT_EQ(centre.a, 255);
  EXPECT_EQ(centre.r, 255);
  EXPECT_NEAR(centre.g, 128, 1);
  EXPECT_EQ(centre.b, 0);
  // Edge pixels are partly covered: their colour is still orange (straight
  // alpha), not darkened by the coverage as premultiplied values would be.
  int partial = 0;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
    const int a = img.rgba[i + 3];
    if (a > 40 && a < 215) {
      ++partial;
      EXPECT_NEAR(img.rgba[i], 255, 4);
      EXPECT_NEAR(img.rgba[i + 1], 128, 6);
    }
  }
  EXPECT_GT(partial, 20);
  TempDir dir;
  const std::string file = (dir.path / "line.png").string();
  writePng(oneLine(64, {{8, 8}, {56, 56}}, orange), file, Background::Transparent);
  EXPECT_EQ(readPng(file).rgba, img.rgba);
}

TEST(Raster, AntiAliasingGivesIntermediateGreys) {
  const RasterImage img = rasterize(oneLine(64, {{4, 10}, {60, 40}}, width(2)), Background::White);
  std::set<int> levels;
  int midGrey = 0;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
    levels.insert(img.rgba[i]);
    if (img.rgba[i] > 40 && img.rgba[i] < 215) ++midGrey;
  }
  EXPECT_GT(levels.size(), 10u);
  EXPECT_GT(midGrey, 30);
}

TEST(Raster, OpacityAndWidthFollowTheStyle) {
  LineStyle half = width(6);
  half.opacity = 0.5;
  const RasterImage img = rasterize(oneLine(64, {{8, 32}, {56, 32}}, half), Background::White);
  EXPECT_NEAR(at(img, 32, 32).r, 128, 2);
  EXPECT_NEAR(at(img, 32, 30).r, 128, 2);  // 3 px from the centre: still inside
  EXPECT_EQ(at(img, 32, 26).r, 255);       // 6 px away: outside
  // Round caps reach half a width beyond the end points.
  EXPECT_LT(at(img, 6, 32).r, 200);
  EXPECT_EQ(at(img, 3, 32).r, 255);
}

TEST(Raster, DashedLinesHaveGaps) {
  LineStyle dashed = width(2);
  dashed.dashed = true;
  const RasterImage d = rasterize(oneLine(128, {{4, 64}, {124, 64}}, dashed), Background::White);
  const RasterImage s = rasterize(oneLine(128, {{4, 64}, {124, 64}}, width(2)), Background::White);
  int dark = 0, white = 0;
  for (int x = 8; x < 120; ++x) {
    EXPECT_LT(at(s, x, 64).r, 60) << x;
    const int v = at(d, x, 64).r;
    dark += v < 60;
    white += v > 200;
  }
  EXPECT_GT(dark, 20);
  EXPECT_GT(white, 20);
}

TEST(Raster, ClosedPolylinesDrawTheirLastEdge) {
  const std::vector<Vec2> square{{10, 10}, {50, 10}, {50, 50}, {10, 50}};
  const RasterImage closed = rasterize(oneLine(64, square, width(2), true), Background::White);
  const RasterImage open = rasterize(oneLine(64, square, width(2), false), Background::White);
  EXPECT_LT(at(closed, 10, 30).r, 60);
  EXPECT_EQ(at(open, 10, 30).r, 255);
  EXPECT_LT(at(open, 50, 30).r, 60);
}

TEST(Raster, LaterLayersAreOnTop) {
  Drawing d = oneLine(32, {{2, 16}, {30, 16}}, width(4));
  DrawingLayer red;
  red.style = width(4);
  red.style.color = "#ff0000";
  red.polylines.push_back({{{16, 2}, {16, 30}}, false});
  d.layers.push_back(red);
  const Pixel p = at(rasterize(d, Background::White), 16, 16);
  EXPECT_EQ(p.r, 255);
  EXPECT_EQ(p.g, 0);
}

TEST(Raster, HugeCoordinatesStillDrawTheVisiblePart) {
  LineStyle dashed = width(2);
  const Drawing d = oneLine(64, {{-1e9, 32}, {1e9, 32}}, dashed);
  const RasterImage img = rasterize(d, Background::White);
  for (int x = 0; x < 64; ++x) {
    EXPECT_LT(at(img, x, 32).r, 60) << x;
    EXPECT_EQ(at(img, x, 20).r, 255) << x;
  }
  dashed.dashed = true;
  const RasterImage dash = rasterize(oneLine(64, {{-1e9, 32}, {1e9, 32}, {1e9, 1e9}}, dashed), Background::White);
  int dark = 0;
  for (int x = 0; x < 64; ++x) dark += at(dash, x, 32).r < 60;
  EXPECT_GT(dark, 10);
  EXPECT_LT(dark, 60);
}

TEST(Raster, RejectsAbsurdSizes) {
  for (const auto [w, h] : {std::pair{0, 10}, {10, 0}, {-5, 10}, {16385, 10}, {10, 100000}}) {
    Drawing d;
    d.width = w;
    d.height = h;
    EXPECT_THROW(rasterize(d, Background::White), ParameterError) << w << "x" << h;
  }
  Drawing longest;
  longest.width = 16384;
  longest.height = 1;
  EXPECT_EQ(rasterize(longest, Background::Transparent).rgba.size(), 16384u * 4);
  RasterImage inconsistent;
  inconsistent.width = inconsistent.height = 4;
  inconsistent.rgba.resize(10);
  TempDir dir;
  EXPECT_THROW(writePng(inconsistent, (dir.path / "x.png").string()), ParameterError);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Png, MissingFolderThrowsNamingThePath) {
  TempDir dir;
  const RasterImage img = rasterize(oneLine(8, {{1, 1}, {7, 7}}), Background::White);
  photic::testing::expectMissingFolderFails(dir, "out.png", [&](const std::string& target) { writePng(img, target); });
}

TEST(Png, ExistingTargetSurvivesAFailedWrite) {
  TempDir dir;
  const std::string target = (dir.path / "out.png").string();
  writePng(oneLine(16, {{1, 1}, {15, 15}}), target, Background::White);
  const RasterImage before = readPng(target);
  Drawing bad = oneLine(16, {{1, 1}, {15, 1}});
  bad.layers[0].style.color = "black";
  EXPECT_THROW(writePng(bad, target, Background::White), ParameterError);
  EXPECT_EQ(readPng(target).rgba, before.rgba);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.png"});
}

TEST(Png, ReadRejectsMissingAndGarbageFiles) {
  TempDir dir;
  const std::string missing = (dir.path / "missing.png").string();
  try {
    readPng(missing);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(missing + ": ", 0), 0u) << e.what();
  }
  const std::string garbage = (dir.path / "garbage.png").string();
  std::ofstream(garbage, std::ios::binary) << "this is not a PNG file at all, just text\n";
  try {
    readPng(garbage);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(garbage + ": ", 0), 0u) << e.what();
  }
  // A real PNG cut in half.
  const std::string whole = (dir.path / "whole.png").string();
  writePng(oneLine(64, {{1, 1}, {60, 60}}), whole, Background::White);
  const std::string cut = (dir.path / "cut.png").string();
  fs::copy_file(whole, cut);
  fs::resize_file(cut, fs::file_size(whole) / 2);
  try {
    readPng(cut);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  // Full length, but the compressed pixel data is overwritten.
  const std::string scrambled = (dir.path / "scrambled.png").string();
  {
    std::ifstream in(whole, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t idat = bytes.find("IDAT");
    ASSERT_NE(idat, std::string::npos);
    for (std::size_t i = idat + 6; i < bytes.size() - 16; ++i) bytes[i] = static_cast<char>(0xA5 ^ i);
    std::ofstream(scrambled, std::ios::binary) << bytes;
  }
  EXPECT_THROW(readPng(scrambled), InputError);
  EXPECT_THROW(readPng(dir.path.string()), InputError);  // a folder
}

TEST(Png, ReadExpandsGreyAndRgb) {
  TempDir dir;
  const auto write = [&](const std::string& name, int channels, const std::vector<std::uint8_t>& data) {
    const std::string file = (dir.path / name).string();
    auto out = OIIO::ImageOutput::create("png");
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(2, 1, channels, OIIO::TypeDesc::UINT8);
    ASSERT_TRUE(out->open(file, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, data.data()));
    ASSERT_TRUE(out->close());
  };
  write("grey.png", 1, {0, 200});
  write("rgb.png", 3, {10, 20, 30, 40, 50, 60});
  EXPECT_EQ(readPng((dir.path / "grey.png").string()).rgba, (std::vector<std::uint8_t>{0, 0, 0, 255, 200, 200, 200, 255}));
  EXPECT_EQ(readPng((dir.path / "rgb.png").string()).rgba,
            (std::vector<std::uint8_t>{10, 20, 30, 255, 40, 50, 60, 255}));
}

// A polyline's own opacity (fading by strength) multiplies the layer's, in
// the PNG and in the SVG alike.
TEST(Raster, PolylineOpacityMultipliesTheLayerOpacity) {
  LineStyle half = width(6);
  half.opacity = 0.5;
  Drawing d = oneLine(64, {{8, 20}, {56, 20}}, half);
  d.layers[0].polylines.push_back({{{8, 44}, {56, 44}}, false, 0.5});
  const RasterImage img = rasterize(d, Background::White);
  EXPECT_NEAR(at(img, 32, 20).r, 128, 2);  // 255 · (1 − 0.5)
  EXPECT_NEAR(at(img, 32, 44).r, 191, 2);  // 255 · (1 − 0.25)
  const std::string svg = svgDocument(d);
  EXPECT_EQ(svg.find("<polyline stroke-opacity"), svg.rfind("<polyline stroke-opacity"));  // only the faded one
  EXPECT_NE(svg.find("stroke-opacity=\"0.250\" points"), std::string::npos) << svg;
  d.layers[0].polylines[1].opacity = 1.5;
  EXPECT_THROW(rasterize(d, Background::White), ParameterError);
}

TEST(Raster, APolylineOwnColourReplacesTheLayersInBothWriters) {
  Drawing d = oneLine(64, {{8, 20}, {56, 20}}, width(6));
  Polyline2D red{{{8, 44}, {56, 44}}, false, 1.0, "#ff0000"};
  d.layers[0].polylines.push_back(red);
  const RasterImage img = rasterize(d, Background::White);
  EXPECT_LT(at(img, 32, 20).r, 10);  // the layer's black
  EXPECT_GT(at(img, 32, 44).r, 245);
  EXPECT_LT(at(img, 32, 44).g, 10);
  const std::string svg = svgDocument(d);
  EXPECT_EQ(svg.find("stroke=\"#ff0000\""), svg.rfind("stroke=\"#ff0000\""));  // on the one element
  EXPECT_NE(svg.find("<polyline stroke=\"#ff0000\" points"), std::string::npos) << svg;
  d.layers[0].polylines[1].color = "red";
  EXPECT_THROW(rasterize(d, Background::White), ParameterError);
}

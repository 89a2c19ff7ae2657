// Filled shapes (the outlines of DBSC strokes, SPEC §5.2): SVG <path>
// elements that read back to the Béziers, PNG fills that cover the exact
// area by the nonzero rule, at any resolution, and clean rejection of bad
// shapes.
#include <gtest/gtest.h>

#include <algorithm>
#include <clocale>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "output_support.h"
#include "photic/core/error.h"
#include "photic/dbsc/bspline.h"
#include "photic/dbsc/outline.h"
#include "photic/output/writers.h"
#include "support/shell.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using namespace photic;
using namespace photic::testing;

namespace {

Drawing withShapes(int size, std::vector<FilledShape> shapes, LineStyle style = {}) {
  Drawing d;
  d.width = d.height = size;
  DrawingLayer layer;
  layer.name = "strokes";
  layer.style = style;
  layer.shapes = std::move(shapes);
  d.layers.push_back(std::move(layer));
  return d;
}

FilledShape shapeOf(std::vector<std::vector<CubicBezier>> contours, double opacity = 1, std::string color = {}) {
  FilledShape s;
  s.contours = std::move(contours);
  s.opacity = opacity;
  s.color = std::move(color);
  return s;
}

// A straight stroke of constant radius r from a to b: its outline bounds the
// stadium of area 2 r |b − a| + π r².
DiskBSpline straightStroke(Vec2 a, Vec2 b, double r) {
  DiskBSpline c;
  c.degree = 3;
  c.knots = {0, 0, 0, 0, 1, 1, 1, 1};
  for (int i = 0; i < 4; ++i) c.disks.push_back({a + (b - a) * (i / 3.0), r});
  return c;
}

// The d attribute of every <path>, its numbers in order, and its commands.
struct PathData {
  std::string commands;
  std::vector<double> numbers;
};
std::vector<PathData> parsePaths(const std::string& svg) {
  std::vector<PathData> paths;
  for (std::size_t pos = svg.find("<path "); pos != std::string::npos; pos = svg.find("<path ", pos + 1)) {
    const std::size_t d = svg.find(" d=\"", pos) + 4;
    std::string text = svg.substr(d, svg.find('"', d) - d);
    PathData path;
    for (char& c : text)
      if (c == ',') c = ' ';
    std::istringstream in(text);
    in.imbue(std::locale::classic());
    for (std::string token; in >> token;) {
      if (std::isalpha(static_cast<unsigned char>(token[0]))) path.commands += token;
      else path.numbers.push_back(std::stod(token));
    }
    paths.push_back(path);
  }
  return paths;
}

}  // namespace

TEST(Shapes, SvgHasOnePathPerShapeThatReadsBackToItsBeziers) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> any(0, 400);
  std::vector<FilledShape> shapes;
  for (int i = 0; i < 6; ++i) {
    std::vector<std::vector<CubicBezier>> contours(1 + i % 2);
    for (auto& contour : contours) {
      Vec2 start{any(rng), any(rng)}, p = start;
      for (int k = 0; k < 3 + i; ++k) {
        const Vec2 next = k == 2 + i ? start : Vec2{any(rng), any(rng)};
        contour.push_back({p, {any(rng), any(rng)}, {any(rng), any(rng)}, next});
        p = next;
      }
    }
    shapes.push_back(shapeOf(contours, 0.25 * (i % 4 + 1), i == 3 ? "#C80" : ""));
  }
  const Drawing d = withShapes(400, shapes);
  const std::string svg = svgDocument(d);
  EXPECT_EQ(svg, svgDocument(d));  // byte-stable
  EXPECT_EQ(countOf(svg, "<path "), shapes.size());
  EXPECT_EQ(countOf(svg, "fill-rule=\"nonzero\" stroke=\"none\""), shapes.size());
  EXPECT_EQ(countOf(svg, "<path fill=\"#cc8800\""), 1u);  // the own colour, normalised
  EXPECT_EQ(countOf(svg, "<path fill=\"#000000\" fill-opacity=\"0.500\""), 2u);  // shapes 1 and 5

  const std::vector<PathData> paths = parsePaths(svg);
  ASSERT_EQ(paths.size(), shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    std::string expected;
    std::vector<double> numbers;
    for (const auto& contour : shapes[i].contours) {
      expected += "M" + std::string(contour.size(), 'C') + "Z";
      numbers.insert(numbers.end(), {contour[0].p0.x, contour[0].p0.y});
      for (const CubicBezier& b : contour) numbers.insert(numbers.end(), {b.p1.x, b.p1.y, b.p2.x, b.p2.y, b.p3.x, b.p3.y});
    }
    EXPECT_EQ(paths[i].commands, expected) << i;
    ASSERT_EQ(paths[i].numbers.size(), numbers.size()) << i;
    for (std::size_t k = 0; k < numbers.size(); ++k) EXPECT_NEAR(paths[i].numbers[k], numbers[k], 0.0005) << i;
  }

  if (std::system("command -v xmllint >/dev/null 2>&1") != 0) GTEST_SKIP() << "xmllint not installed";
  TempDir dir("photic-shapes-test");
  const fs::path file = dir.path / "shapes.svg";
  writeSvg(d, file.string());
  EXPECT_EQ(std::system(("xmllint --noout " + quote(file.string())).c_str()), 0);
}

TEST(Shapes, SvgJoinsGapsWithLinesAndLeavesEmptyShapesOut) {
  // The second segment starts away from the first one's end: a straight line joins them.
  const std::vector<CubicBezier> gapped{{{0, 0}, {1, 0}, {2, 0}, {3, 0}}, {{3, 3}, {2, 3}, {1, 3}, {0, 3}}};
  const Drawing d = withShapes(10, {shapeOf({gapped}), shapeOf({}), shapeOf({{}, {}})});
  const std::string svg = svgDocument(d);
  EXPECT_EQ(countOf(svg, "<path "), 1u);
  EXPECT_NE(svg.find("d=\"M 0.000,0.000 C 1.000,0.000 2.000,0.000 3.000,0.000 L 3.000,3.000 C 2.000,3.000 "
                     "1.000,3.000 0.000,3.000 Z\""),
            std::string::npos)
      << svg;
}

TEST(Shapes, FilledDiskCoversItsArea) {
  const double r = 40;
  const std::vector<CubicBezier> circle = circleContour({64.3, 61.7}, r);
  const double exact = contourArea(circle);
  EXPECT_NEAR(exact, M_PI * r * r, 1e-3 * M_PI * r * r);  // four arcs are nearly the circle
  const RasterImage img = rasterize(withShapes(128, {shapeOf({circle})}), Background::White);
  EXPECT_NEAR(inkCoverage(img), exact, 0.01 * exact);
  std::size_t covered = 0;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) covered += img.rgba[i] < 128;
  EXPECT_NEAR(static_cast<double>(covered), exact, 0.01 * exact);
  // Clockwise is filled alike (nonzero: any nonzero winding number).
  const RasterImage cw = rasterize(withShapes(128, {shapeOf({circleContour({64.3, 61.7}, r, false)})}), Background::White);
  EXPECT_NEAR(inkCoverage(cw), exact, 0.01 * exact);
}

TEST(Shapes, RingKeepsItsHoleAndNonzeroFillsSameTurningContours) {
  const Vec2 c{64, 64};
  const double outer = 50, inner = 25;
  // Opposite orientations (a closed DBSC's two rings): winding 0 in the hole.
  const RasterImage ring =
      rasterize(withShapes(128, {shapeOf({circleContour(c, outer), circleContour(c, inner, false)})}), Background::White);
  const double ringArea = contourArea(circleContour(c, outer)) - contourArea(circleContour(c, inner));
  EXPECT_NEAR(inkCoverage(ring), ringArea, 0.01 * ringArea);
  EXPECT_EQ(pixelAt(ring, 64, 64).r, 255);
  EXPECT_EQ(pixelAt(ring, 64, 64 - 37).r, 0);
  // The same turning sense: winding 2 inside the small circle, still filled
  // (the even-odd rule would leave a hole).
  const RasterImage same =
      rasterize(withShapes(128, {shapeOf({circleContour(c, outer), circleContour(c, inner)})}), Background::White);
  const double diskArea = contourArea(circleContour(c, outer));
  EXPECT_NEAR(inkCoverage(same), diskArea, 0.01 * diskArea);
  EXPECT_EQ(pixelAt(same, 64, 64).r, 0);
}

TEST(Shapes, StrokeOutlineFillsItsStadium) {
  const double r = 9, length = 70;
  const std::vector<CubicBezier> outline = outlineBeziers(straightStroke({30, 64}, {30 + length, 64}, r), 0.01);
  const double stadium = 2 * r * length + M_PI * r * r;
  EXPECT_NEAR(std::abs(contourArea(outline)), stadium, 1e-3 * stadium);
  const RasterImage img = rasterize(withShapes(128, {shapeOf({outline})}), Background::White);
  EXPECT_NEAR(inkCoverage(img), stadium, 0.01 * stadium);
}

TEST(Shapes, OpacityAndColourMultiplyTheLayers) {
  LineStyle style;
  style.color = "#0000ff";
  style.opacity = 0.5;
  const auto square = [](double x0) {
    return std::vector<CubicBezier>{{{x0, 8}, {x0 + 4, 8}, {x0 + 8, 8}, {x0 + 12, 8}},
                                    {{x0 + 12, 8}, {x0 + 12, 12}, {x0 + 12, 16}, {x0 + 12, 20}},
                                    {{x0 + 12, 20}, {x0 + 8, 20}, {x0 + 4, 20}, {x0, 20}},
                                    {{x0, 20}, {x0, 16}, {x0, 12}, {x0, 8}}};
  };
  const Drawing d = withShapes(48, {shapeOf({square(2)}), shapeOf({square(18)}, 0.5), shapeOf({square(34)}, 1, "#ff0000")},
                               style);
  const RasterImage img = rasterize(d, Background::White);
  const auto a = pixelAt(img, 8, 14), b = pixelAt(img, 24, 14), c = pixelAt(img, 40, 14);
  EXPECT_NEAR(a.r, 128, 1);  // blue at 0.5 over white
  EXPECT_EQ(a.b, 255);
  EXPECT_NEAR(b.r, 191, 1);  // 0.5 · 0.5
  EXPECT_EQ(c.r, 255);       // red at 0.5 over white
  EXPECT_NEAR(c.g, 128, 1);
  EXPECT_EQ(pixelAt(img, 16, 14).r, 255);  // between the squares
}

TEST(Shapes, ResolutionIndependent) {
  // The same drawing at 512 px and, every coordinate doubled, at 1024 px: the
  // large render averaged over 2 × 2 blocks is the small one.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> any(20, 492), radius(4, 40);
  Drawing small = withShapes(512, {});
  for (int i = 0; i < 12; ++i) {
    const Vec2 c{any(rng), any(rng)};
    const double r = radius(rng);
    small.layers[0].shapes.push_back(shapeOf({circleContour(c, r), circleContour(c, r / 2, false)}, 0.8));
    const Vec2 a{any(rng), any(rng)}, b{any(rng), any(rng)};
    small.layers[0].shapes.push_back(shapeOf({outlineBeziers(straightStroke(a, b, r / 4), 0.05)}, 0.6, "#aa3311"));
  }
  small.layers[0].polylines.push_back({{{10, 10}, {500, 300}, {40, 480}}, false});
  Drawing large = small;
  large.width = large.height = 1024;
  large.layers[0].style.width *= 2;
  for (FilledShape& s : large.layers[0].shapes)
    for (auto& contour : s.contours)
      for (CubicBezier& b : contour) b = {b.p0 * 2.0, b.p1 * 2.0, b.p2 * 2.0, b.p3 * 2.0};
  for (Polyline2D& l : large.layers[0].polylines)
    for (Vec2& p : l.points) p = p * 2.0;
  const RasterImage a = rasterize(small, Background::White);
  const RasterImage b = downsample2(rasterize(large, Background::White));
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  // Cairo's coverage is exact horizontally and sampled on a few sub-rows
  // vertically, so a near-horizontal edge pixel may differ by a fraction of
  // a sub-row's area; anything misplaced or mis-scaled differs along whole
  // edges and moves the total ink.
  int worst = 0, over8 = 0;
  double sum = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    const int diff = std::abs(int(a.rgba[i]) - int(b.rgba[i]));
    worst = std::max(worst, diff);
    over8 += diff > 8;
    sum += diff;
  }
  EXPECT_LE(worst, 32);
  EXPECT_LT(over8, static_cast<int>(a.rgba.size() / 200));  // 0.5 % of the values
  EXPECT_LT(sum / a.rgba.size(), 0.1);
  EXPECT_NEAR(inkCoverage(b), inkCoverage(a), 1e-3 * inkCoverage(a));
}

TEST(Shapes, HugeControlPointsStillFillTheVisiblePart) {
  // Far beyond cairo's fixed-point range (±8.4e6): a ring whose outer circle
  // is 1e9 across and whose hole is the middle of the image.
  const Vec2 c{32, 32};
  const Drawing d = withShapes(64, {shapeOf({circleContour(c, 1e9), circleContour(c, 12, false)})});
  const RasterImage img = rasterize(d, Background::White);
  const double hole = M_PI * 12 * 12;
  EXPECT_NEAR(inkCoverage(img), 64 * 64 - hole, 0.01 * hole);
  EXPECT_EQ(pixelAt(img, 32, 32).r, 255);
  EXPECT_EQ(pixelAt(img, 0, 0).r, 0);
  EXPECT_EQ(pixelAt(img, 63, 40).r, 0);
  // A thin sliver with one control point far away: what it covers in view
  // stays put (the control point's pull), not wrapped round.
  const std::vector<CubicBezier> sliver{{{0, 30}, {1e12, 30}, {1e12, 34}, {0, 34}}, {{0, 34}, {0, 33}, {0, 31}, {0, 30}}};
  const RasterImage s = rasterize(withShapes(64, {shapeOf({sliver})}), Background::White);
  for (int x = 0; x < 64; ++x) {
    EXPECT_LT(pixelAt(s, x, 32).r, 10) << x;
    EXPECT_EQ(pixelAt(s, x, 20).r, 255) << x;
  }
}

TEST(Shapes, BadShapesAreRejectedNamingLayerAndShape) {
  Drawing d = withShapes(32, {shapeOf({circleContour({16, 16}, 8)}), shapeOf({circleContour({16, 16}, 4)})});
  EXPECT_EQ(validationMessage(d), "");
  d.layers[0].shapes[1].contours[0][2].p1.y = std::nan("");
  EXPECT_EQ(validationMessage(d), "layer 'strokes': shape 1 contour 0 has a non-finite control point");
  EXPECT_THROW(svgDocument(d), ParameterError);
  EXPECT_THROW(rasterize(d, Background::White), ParameterError);
  d.layers[0].shapes[1].contours[0][2].p1.y = INFINITY;
  EXPECT_THROW(pdfDocument(d, 96, Background::White), ParameterError);
  d.layers[0].shapes[1].contours[0][2].p1.y = 3;
  for (const double opacity : {-0.1, 1.01, std::nan("")}) {
    d.layers[0].shapes[0].opacity = opacity;
    EXPECT_EQ(validationMessage(d), "layer 'strokes': shape 0 opacity must be in [0, 1]") << opacity;
  }
  d.layers[0].shapes[0].opacity = 1;
  d.layers[0].shapes[0].color = "blue";
  const std::string colour = validationMessage(d);
  EXPECT_EQ(colour.rfind("layer 'strokes': shape 0: colour 'blue'", 0), 0u) << colour;
  EXPECT_EQ(colour.find('\n'), std::string::npos);
}

// SVG writer: structure Inkscape relies on, valid XML, byte-stable output and
// exact scaling of coordinates.
#include <gtest/gtest.h>

#include <clocale>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "output_support.h"
#include "photic/core/atomic_file.h"
#include "photic/core/error.h"
#include "photic/output/writers.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using namespace photic;

namespace {

struct TempDir : photic::testing::TempDir {
  TempDir() : photic::testing::TempDir("photic-svg-test") {}
};

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

using photic::testing::countOf;

Drawing sampleDrawing() {
  Drawing d;
  d.width = 640;
  d.height = 480;
  DrawingLayer pel;
  pel.name = "pel";
  pel.polylines.push_back({{{10, 20}, {30.5, 40.25}, {50, 60}}, false});
  pel.polylines.push_back({{{100, 100}, {200, 100}}, false});
  pel.polylines.push_back({{{300, 300}, {400, 300}, {350, 380}}, true});
  DrawingLayer hidden;
  hidden.name = "pel hidden";
  hidden.style.color = "#ABC";
  hidden.style.dashed = true;
  hidden.style.opacity = 0.5;
  hidden.polylines.push_back({{{1, 1}, {2, 2}, {3, 1}}, false});
  DrawingLayer empty;
  empty.name = "a<b & \"c\"";
  d.layers = {pel, hidden, empty};
  return d;
}

// All numbers of every points="..." attribute, in document order.
std::vector<double> parsePoints(const std::string& svg) {
  std::vector<double> values;
  const std::string key = "points=\"";
  for (std::size_t pos = svg.find(key); pos != std::string::npos; pos = svg.find(key, pos)) {
    pos += key.size();
    const std::size_t end = svg.find('"', pos);
    std::string list = svg.substr(pos, end - pos);
    for (char& c : list)
      if (c == ',') c = ' ';
    std::istringstream in(list);
    in.imbue(std::locale::classic());
    for (double v; in >> v;) values.push_back(v);
    pos = end;
  }
  return values;
}

}  // namespace

TEST(Svg, HasInkscapeLayersAndElements) {
  const std::string svg = svgDocument(sampleDrawing());
  EXPECT_EQ(svg.rfind("<?xml version=\"1.0\"", 0), 0u);
  EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(svg.find("xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\""), std::string::npos);
  EXPECT_NE(svg.find("width=\"640\" height=\"480\" viewBox=\"0 0 640 480\""), std::string::npos);

  EXPECT_EQ(countOf(svg, "<g "), 3u);
  EXPECT_EQ(countOf(svg, "inkscape:groupmode=\"layer\""), 3u);
  EXPECT_EQ(countOf(svg, "</g>"), 3u);
  EXPECT_NE(svg.find("inkscape:label=\"pel\" id=\"layer-pel\""), std::string::npos);
  EXPECT_NE(svg.find("inkscape:label=\"pel hidden\" id=\"layer-pel-hidden\""), std::string::npos);
  // The empty layer is still there, with its name escaped and an empty body.
  const std::size_t empty = svg.find("inkscape:label=\"a&lt;b &amp; &quot;c&quot;\" id=\"layer-a-b----c-\"");
  ASSERT_NE(empty, std::string::npos);
  const std::size_t bodyStart = svg.find(">\n", empty);
  EXPECT_EQ(svg.compare(bodyStart, 9, ">\n  </g>\n"), 0);

  EXPECT_EQ(countOf(svg, "<polyline "), 3u);
  EXPECT_EQ(countOf(svg, "<polygon "), 1u);
  EXPECT_EQ(countOf(svg, "fill=\"none\""), 3u);
  EXPECT_EQ(countOf(svg, "stroke-linecap=\"round\" stroke-linejoin=\"round\""), 3u);
  EXPECT_EQ(countOf(svg, "stroke-dasharray=\"6.000 6.000\""), 1u);  // width 1.5 → 4 widths
  EXPECT_NE(svg.find("stroke=\"#aabbcc\" stroke-width=\"1.500\" stroke-opacity=\"0.500\""), std::string::npos);
  EXPECT_NE(svg.find("points=\"10.000,20.000 30.500,40.250 50.000,60.000\""), std::string::npos);
  EXPECT_NE(svg.find("<polygon points=\"300.000,300.000 400.000,300.000 350.000,380.000\"/>"), std::string::npos);
}

TEST(Svg, LayerOrderAndUniqueIds) {
  Drawing d;
  d.width = d.height = 10;
  d.layers.resize(3);
  d.layers[0].name = "same";
  d.layers[1].name = "same";
  d.layers[2].name = "last";
  const std::string svg = svgDocument(d);
  const std::size_t a = svg.find("id=\"layer-same\""), b = svg.find("id=\"layer-same-2\""),
                    c = svg.find("id=\"layer-last\"");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(c, std::string::npos);
  EXPECT_LT(a, b);
  EXPECT_LT(b, c);
}

TEST(Svg, SinglePointPolylinesAreLeftOut) {
  Drawing d;
  d.width = d.height = 10;
  d.layers.resize(1);
  d.layers[0].polylines = {{{{1, 1}}, false}, {{}, true}, {{{1, 1}, {2, 2}}, false}};
  EXPECT_EQ(countOf(svgDocument(d), "<polyline "), 1u);
}

TEST(Svg, ParsesAsXml) {
  if (std::system("command -v xmllint >/dev/null 2>&1") != 0) GTEST_SKIP() << "xmllint not installed";
  TempDir dir;
  const fs::path file = dir.path / "drawing.svg";
  writeSvg(sampleDrawing(), file.string());
  const std::string cmd = "xmllint --noout '" + file.string() + "' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << readFile(file);
}

TEST(Svg, RejectsInvalidDrawings) {
  Drawing d = sampleDrawing();
  d.layers[0].style.color = "red";
  EXPECT_THROW(svgDocument(d), ParameterError);
  d = sampleDrawing();
  d.layers[1].polylines[0].points[1].x = std::nan("");
  EXPECT_THROW(svgDocument(d), ParameterError);
  d = sampleDrawing();
  d.layers[0].style.opacity = 1.5;
  EXPECT_THROW(svgDocument(d), ParameterError);
  d = sampleDrawing();
  d.width = 0;
  EXPECT_THROW(svgDocument(d), ParameterError);
}

TEST(Svg, DeterministicBytes) {
  const Drawing d = sampleDrawing();
  TempDir dir;
  writeSvg(d, (dir.path / "a.svg").string());
  writeSvg(d, (dir.path / "b.svg").string());
  const std::string a = readFile(dir.path / "a.svg");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, readFile(dir.path / "b.svg"));
  EXPECT_EQ(a, svgDocument(d));
  // A C locale with a decimal comma must not leak into the numbers.
  const std::string before = std::setlocale(LC_ALL, nullptr);
  if (std::setlocale(LC_ALL, "de_DE.UTF-8") != nullptr) {
    EXPECT_EQ(svgDocument(d), a);
    std::setlocale(LC_ALL, before.c_str());
  }
}

TEST(Svg, RoundsToThreeDecimalsWithoutNegativeZero) {
  Drawing d;
  d.width = d.height = 10;
  d.layers.resize(1);
  d.layers[0].polylines = {{{{-0.0001, 1.23456}, {2.0005, 1e6 / 3}}, false}};
  const std::string svg = svgDocument(d);
  EXPECT_NE(svg.find("points=\"0.000,1.235 "), std::string::npos) << svg;
  EXPECT_NE(svg.find(",333333.333\""), std::string::npos) << svg;
}

TEST(Svg, ScalesExactlyWithTheDrawingSize) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> grid(0, 512 * 8);  // multiples of 1/8 pixel: exact in 3 decimals
  std::uniform_real_distribution<double> any(0, 512);
  Drawing small, large;
  small.width = small.height = 512;
  large.width = large.height = 4096;
  small.layers.resize(2);
  large.layers.resize(2);
  for (int layer = 0; layer < 2; ++layer) {
    small.layers[layer].style.width = 1.5;
    large.layers[layer].style.width = 12;
    for (int i = 0; i < 20; ++i) {
      Polyline2D a, b;
      a.closed = b.closed = i % 3 == 0;
      for (int k = 0; k < 5; ++k) {
        const Vec2 p = layer == 0 ? Vec2{grid(rng) / 8.0, grid(rng) / 8.0} : Vec2{any(rng), any(rng)};
        a.points.push_back(p);
        b.points.push_back(p * 8.0);
      }
      small.layers[layer].polylines.push_back(a);
      large.layers[layer].polylines.push_back(b);
    }
  }
  const std::string s = svgDocument(small), l = svgDocument(large);
  EXPECT_NE(l.find("viewBox=\"0 0 4096 4096\""), std::string::npos);
  EXPECT_NE(l.find("stroke-width=\"12.000\""), std::string::npos);
  const std::vector<double> ps = parsePoints(s), pl = parsePoints(l);
  ASSERT_EQ(ps.size(), 2u * 20 * 5 * 2);
  ASSERT_EQ(ps.size(), pl.size());
  const std::size_t gridValues = ps.size() / 2;
  for (std::size_t i = 0; i < gridValues; ++i) EXPECT_EQ(pl[i], 8 * ps[i]) << i;
  // Arbitrary coordinates: equal up to the rounding of the printed decimals.
  for (std::size_t i = gridValues; i < ps.size(); ++i) EXPECT_NEAR(pl[i], 8 * ps[i], 8 * 0.0005 + 0.0005) << i;
}

TEST(Svg, MissingFolderThrowsAndLeavesNoFiles) {
  TempDir dir;
  photic::testing::expectMissingFolderFails(dir, "out.svg",
                                            [](const std::string& target) { writeSvg(sampleDrawing(), target); });
}

TEST(Svg, ExistingTargetSurvivesAFailedWrite) {
  TempDir dir;
  const std::string target = (dir.path / "out.svg").string();
  writeSvg(sampleDrawing(), target);
  const std::string good = readFile(target);

  Drawing bad = sampleDrawing();
  bad.layers[0].style.color = "#12";
  EXPECT_THROW(writeSvg(bad, target), ParameterError);
  EXPECT_EQ(readFile(target), good);

  // A writer that fails half-way (the contract writeSvg and writePng rely on).
  EXPECT_THROW(writeFileAtomically(target,
                                   [](const std::string& tmp) {
                                     std::ofstream(tmp) << "<svg";
                                     throw std::runtime_error("disk full");
                                   }),
               InputError);
  EXPECT_EQ(readFile(target), good);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.svg"});
}

TEST(Color, ParsesHexForms) {
  const Rgb a = parseColor("#ff8000");
  EXPECT_DOUBLE_EQ(a.r, 1.0);
  EXPECT_DOUBLE_EQ(a.g, 128 / 255.0);
  EXPECT_DOUBLE_EQ(a.b, 0.0);
  const Rgb b = parseColor("#F0a");
  EXPECT_DOUBLE_EQ(b.r, 1.0);
  EXPECT_DOUBLE_EQ(b.g, 0.0);
  EXPECT_DOUBLE_EQ(b.b, 170 / 255.0);
  for (const char* bad : {"", "#", "ff0000", "#12345", "#1234567", "#gg0000", "#12 456", "rgb(0,0,0)"})
    EXPECT_THROW(parseColor(bad), ParameterError) << bad;
}

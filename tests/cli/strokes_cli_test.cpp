// photic-render's strokes flags end to end (issue 9): layers per level,
// statistics, bad values and empty drawings.
#include <nlohmann/json.hpp>


#include "cli_fixture.h"

namespace {

// The drawing an SVG of photic-render's holds, read back: every layer's
// stroke, width and opacity, every element's points, closing, and the
// opacity and colour it overrides. Enough to rasterise it again.
photic::Drawing drawingOfSvg(const std::string& svg) {
  // An attribute of the tag that starts at `at` ("" when it has none).
  auto attr = [&](std::size_t at, const std::string& name) -> std::string {
    const std::size_t end = svg.find('>', at), key = svg.find(" " + name + "=\"", at);
    if (key == std::string::npos || key > end) return "";
    const std::size_t from = key + name.size() + 3;
    return svg.substr(from, svg.find('"', from) - from);
  };
  photic::Drawing d;
  d.width = std::stoi(attr(svg.find("<svg"), "width"));
  d.height = std::stoi(attr(svg.find("<svg"), "height"));
  for (std::size_t g = svg.find("<g inkscape:groupmode=\"layer\""); g != std::string::npos;
       g = svg.find("<g inkscape:groupmode=\"layer\"", g + 1)) {
    photic::DrawingLayer l;
    l.name = attr(g, "inkscape:label");
    l.style.color = attr(g, "stroke");
    l.style.width = std::stod(attr(g, "stroke-width"));
    l.style.opacity = std::stod(attr(g, "stroke-opacity"));
    const std::size_t end = svg.find("</g>", g);
    for (std::size_t e = svg.find("<poly", g); e < end; e = svg.find("<poly", e + 1)) {
      photic::Polyline2D p;
      p.closed = svg.compare(e, 8, "<polygon") == 0;
      if (const std::string o = attr(e, "stroke-opacity"); !o.empty()) p.opacity = std::stod(o) / l.style.opacity;
      p.color = attr(e, "stroke");
      std::istringstream pts(attr(e, "points"));
      for (std::string xy; pts >> xy;) {
        const auto comma = xy.find(',');
        p.points.push_back({std::stod(xy.substr(0, comma)), std::stod(xy.substr(comma + 1))});
      }
      l.polylines.push_back(std::move(p));
    }
    d.layers.push_back(std::move(l));
  }
  return d;
}

// Its own suite: a fixture class of one name must not span test files.
class StrokesCli : public Cli {};

TEST_F(StrokesCli, StrokesGiveOneLayerPerLevelAndStats) {
  const Outcome r = run(quote(asset("bunny.obj")) + " --strokes --spacing 4 --size 512x512 -o s.svg -o s.png --stats st.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string svg = (dir_ / "s.svg").string();
  EXPECT_EQ(std::system(("xmllint --noout " + quote(svg)).c_str()), 0);
  const std::string text = readFile(svg);
  const auto j = nlohmann::json::parse(readFile(dir_ / "st.json"));
  ASSERT_TRUE(j.contains("strokes"));
  const auto& levels = j["strokes"]["levels"];
  ASSERT_EQ(levels.size(), 4u);
  std::printf("samples %d, strokes %d\n", j["strokes"]["samples"].get<int>(), j["strokes"]["strokes"].get<int>());
  for (const auto& l : levels) {
    const std::string name = "inkscape:label=\"strokes K=" + std::to_string(l["K"].get<int>()) + "\"";
    EXPECT_NE(text.find(name), std::string::npos) << name;
    EXPECT_GT(l["strokes"].get<int>(), 0);
    std::printf("K=%d: %d clusters, %d strokes\n", l["K"].get<int>(), l["clusters"].get<int>(), l["strokes"].get<int>());
  }
  // The stroked types' clean visible layers are replaced by the strokes.
  EXPECT_EQ(text.find("inkscape:label=\"pel\""), std::string::npos);
  for (const char* t : {"affinity", "eigensolve", "discretization", "fit"})
    EXPECT_TRUE(j["strokes"]["timings_ms"].contains(t)) << t;
  const auto png = photic::readPng((dir_ / "s.png").string());
  EXPECT_GT(darkPixels(png), 1500u);
  // The PNG is the SVG's content: the SVG read back and rasterised again
  // gives the same pixels, but for its three-decimal rounding.
  const photic::Drawing back = drawingOfSvg(text);
  std::size_t strokesBack = 0;
  for (const auto& l : back.layers)
    if (l.name.rfind("strokes", 0) == 0) strokesBack += l.polylines.size();
  EXPECT_EQ(strokesBack, j["strokes"]["strokes"].get<std::size_t>());
  const photic::RasterImage again = photic::rasterize(back, photic::Background::White);
  ASSERT_EQ(again.width, png.width);
  ASSERT_EQ(again.rgba.size(), png.rgba.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < png.rgba.size(); i += 4) {
    int d = 0;
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(png.rgba[i + k]) - int(again.rgba[i + k])));
    differing += d > 8;
  }
  std::printf("PNG against its SVG rasterised again: %zu of %zu pixels differ by more than 8\n", differing,
              png.rgba.size() / 4);
  EXPECT_LT(differing, png.rgba.size() / 4 / 1000);
}

TEST_F(StrokesCli, StrokesOfChosenTypesOnlyAndTheBaseline) {
  const Outcome r = run(quote(asset("bunny.obj")) +
                        " --strokes --stroke-types contours --segmentation curvature-breaks --size 256x256 -o s.svg");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = readFile(dir_ / "s.svg");
  EXPECT_NE(text.find("inkscape:label=\"pel\""), std::string::npos);  // PELs stay clean lines
  EXPECT_EQ(text.find("inkscape:label=\"contours\""), std::string::npos);
  EXPECT_NE(text.find("inkscape:label=\"strokes curvature-breaks\""), std::string::npos);
}

TEST_F(StrokesCli, StrokeFlagsAreCheckedAndNamed) {
  const std::string in = quote(asset("bunny.obj")) + " --size 64x64 -o a.svg ";
  expectOneLineError(run(in + "--strokes --sigma 0"), 2, {"--sigma"});
  expectOneLineError(run(in + "--strokes --sigma nan"), 2, {"--sigma"});
  expectOneLineError(run(in + "--strokes --levels 0,60"), 2, {"--levels"});
  expectOneLineError(run(in + "--strokes --levels ''"), 2, {"--levels"});
  expectOneLineError(run(in + "--strokes --spacing -1"), 2, {"--spacing"});
  expectOneLineError(run(in + "--strokes --affinity circle"), 2, {"--affinity", "figure8"});
  expectOneLineError(run(in + "--strokes --stroke-types nothing"), 2, {"--stroke-types"});
  expectOneLineError(run(in + "--sigma 8"), 2, {"--sigma", "--strokes"});
  EXPECT_FALSE(fs::exists(dir_ / "a.svg"));
}

TEST_F(StrokesCli, TooManyStrokesAreClampedWithAWarning) {
  // The octahedron's outline is a few hundred samples: K = 1000 cannot be met.
  write("octa.obj", kOctahedron);
  const Outcome r = run("octa.obj --view 20,30 --strokes --levels 1000 --spacing 8 --size 256x256 -o a.svg --stats st.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(readFile(dir_ / "st.json"));
  const auto& warnings = j["strokes"]["warnings"];
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings[0].get<std::string>().find("clamped"), std::string::npos);
  std::printf("%d samples, K clamped to %d\n", j["strokes"]["samples"].get<int>(), j["strokes"]["levels"][0]["K"].get<int>());
  EXPECT_LE(j["strokes"]["levels"][0]["K"].get<int>(), j["strokes"]["samples"].get<int>());
  EXPECT_NE(readFile(dir_ / "a.svg").find("strokes K="), std::string::npos);
  expectOneLineError(run("octa.obj --strokes --levels 1001 -o b.svg"), 2, {"--levels"});
}

TEST_F(StrokesCli, AnEmptyDrawingWithStrokesStillWritesItsFiles) {
  // Only boundaries on a closed mesh: nothing to draw, nothing to stroke.
  const Outcome r = run(quote(asset("bunny.obj")) + " --lines boundaries --strokes --size 128x128 -o e.svg -o e.png");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "e.svg"));
  EXPECT_TRUE(fs::exists(dir_ / "e.png"));
}

TEST_F(StrokesCli, StrokesAreTheSameFromASavedScene) {
  const std::string in = quote(asset("cow.obj")) + " --strokes --sketchy-rounds 2 --seed 7 --spacing 4 --size 256x256 ";
  ASSERT_EQ(run(in + "-o a.svg --save-scene s.json").code, 0);
  ASSERT_EQ(run("s.json -o b.svg").code, 0);
  const std::string a = readFile(dir_ / "a.svg");
  EXPECT_NE(a.find("strokes K="), std::string::npos);
  EXPECT_EQ(a, readFile(dir_ / "b.svg"));
}

}  // namespace

namespace {

TEST_F(StrokesCli, ThreadCountDoesNotChangeTheStrokes) {
  const std::string in = quote(asset("cow.obj")) + " --strokes --spacing 4 --size 256x256 ";
  ASSERT_EQ(run(in + "--threads 1 -o one.svg").code, 0);
  ASSERT_EQ(run(in + "--threads 2 -o two.svg").code, 0);
  const std::string one = readFile(dir_ / "one.svg");
  EXPECT_NE(one.find("strokes K="), std::string::npos);
  EXPECT_EQ(one, readFile(dir_ / "two.svg"));
}

}  // namespace

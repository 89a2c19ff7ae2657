// photic-render's strokes flags end to end (issue 9): layers per level,
// statistics, bad values and empty drawings.
#include <nlohmann/json.hpp>

#include <regex>

#include "cli_fixture.h"

namespace {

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

// photic-render's style flags and --from-image end to end (issue 10): filled
// outlines in the SVG, a medium's layer, stats, the scene written back, bad
// values and bad photographs.
#include <nlohmann/json.hpp>

#include "cli_fixture.h"
#include "photic/output/writers.h"
#include "photic/scene/scene_io.h"

namespace {

class StyleCli : public Cli {};

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_F(StyleCli, StyleDrawsOneFilledPathPerBodyAndSavesTheStyle) {
  const Outcome r = run(quote(asset("spot.obj")) +
                        " --size 256x256 --style --medium pencil --grade 4B --dash 8,4 --cap butt --thickness "
                        "constant,depth,taper -o a.svg -o a.png --stats st.json --save-scene s.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string svg = readFile(dir_ / "a.svg");
  const auto stats = nlohmann::json::parse(readFile(dir_ / "st.json"));
  const std::size_t bodies = stats["style"]["bodies"];
  std::printf("%zu bodies, %zu control disks\n", bodies, std::size_t(stats["style"]["control_disks"]));
  EXPECT_GT(bodies, 0u);
  EXPECT_EQ(count(svg, "fill-rule=\"nonzero\""), bodies);
  EXPECT_EQ(count(svg, "<polyline"), 0u);  // every visible line became a body
  EXPECT_GT(std::size_t(stats["style"]["media_strokes"]), 0u);
  const photic::Scene saved = photic::loadScene((dir_ / "s.json").string());
  EXPECT_TRUE(saved.style.enabled);
  EXPECT_EQ(saved.style.medium, photic::Medium::Pencil);
  EXPECT_EQ(saved.style.grade, photic::PencilGrade::B4);
  EXPECT_EQ(saved.style.modifiers.cap, photic::CapStyle::Butt);
  EXPECT_TRUE(saved.style.thickness.depth.enabled);
  EXPECT_FALSE(saved.style.thickness.random.enabled);
  // The saved scene draws the same PNG bytes.
  ASSERT_EQ(run("s.json -o b.png").code, 0);
  EXPECT_EQ(readFile(dir_ / "a.png"), readFile(dir_ / "b.png"));
}

TEST_F(StyleCli, StyleFlagsAreCheckedAndNamed) {
  const std::string in = quote(asset("spot.obj")) + " --size 64x64 -o a.svg ";
  expectOneLineError(run(in + "--style --medium crayon"), 2, {"--medium", "pencil"});
  expectOneLineError(run(in + "--style --grade 10B"), 2, {"--grade"});
  expectOneLineError(run(in + "--style --pressure 2"), 2, {"--pressure"});
  expectOneLineError(run(in + "--style --tolerance 0"), 2, {"--tolerance"});
  expectOneLineError(run(in + "--style --thickness constant,bold"), 2, {"--thickness"});
  expectOneLineError(run(in + "--style --dash 8"), 2, {"--dash"});
  expectOneLineError(run(in + "--style --cap pointy"), 2, {"--cap"});
  expectOneLineError(run(in + "--style --paper papyrus"), 2, {"--paper"});
  expectOneLineError(run(in + "--style --paper missing.png"), 2, {"--paper"});
  expectOneLineError(run(in + "--style --medium-for nothing=pencil"), 2, {"--medium-for"});
  expectOneLineError(run(in + "--style --override contours"), 2, {"--override", "SELECTOR"});
  expectOneLineError(run(in + "--style --override contours:opacity=2"), 2, {"--override", "2"});
  expectOneLineError(run(in + "--style --override nothing:medium=pencil"), 2, {"--override", "nothing"});
  expectOneLineError(run(in + "--style --override contours:hue=1"), 2, {"--override", "hue"});
  expectOneLineError(run(in + "--style --override contours@-1:medium=ink"), 2, {"--override"});
  expectOneLineError(run(in + "--style --override contours:color=red"), 2, {"--override", "red"});
  expectOneLineError(run(in + "--style --override contours:width_factor"), 2, {"--override", "KEY=VALUE"});
  expectOneLineError(run(in + "--medium pencil"), 2, {"--medium", "--style"});
  expectOneLineError(run(in + "--edge-blur 2"), 2, {"--edge-blur", "--from-image"});
  EXPECT_FALSE(fs::exists(dir_ / "a.svg"));
}

TEST_F(StyleCli, FromImageDrawsAPhotographsEdgesInPencil) {
  // A synthetic photograph: a dark disk and a bar on white.
  photic::RasterImage photo;
  photo.width = 160, photo.height = 120;
  photo.rgba.assign(std::size_t(photo.width * photo.height) * 4, 255);
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x) {
      const bool disk = (x - 60) * (x - 60) + (y - 60) * (y - 60) < 30 * 30;
      const bool bar = x > 110 && x < 130 && y > 20 && y < 100;
      if (disk || bar)
        for (int k = 0; k < 3; ++k) photo.rgba[(std::size_t(y) * photo.width + x) * 4 + k] = 40;
    }
  photic::writePng(photo, (dir_ / "photo.png").string());
  const Outcome r = run("--from-image photo.png -o d.png -o d.svg --stats st.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto stats = nlohmann::json::parse(readFile(dir_ / "st.json"));
  EXPECT_GE(std::size_t(stats["style"]["bodies"]), 2u);  // the circle and the bar's outline
  const photic::RasterImage d = photic::readPng((dir_ / "d.png").string());
  EXPECT_EQ(d.width, 160);
  EXPECT_EQ(d.height, 120);
  EXPECT_NE(readFile(dir_ / "d.svg").find("inkscape:label=\"edges\""), std::string::npos);
  // Graphite lies along the disk's edge, not at its centre.
  auto grey = [&](int x, int y) { return int(d.rgba[(std::size_t(y) * d.width + x) * 4]); };
  int darkest = 255;
  for (int a = 0; a < 360; a += 3)
    darkest = std::min(darkest, grey(60 + int(std::lround(30 * std::cos(a * M_PI / 180))),
                                     60 + int(std::lround(30 * std::sin(a * M_PI / 180)))));
  EXPECT_LT(darkest, grey(60, 60) - 20);
  // Bad photographs: exit 1, one line naming the file, nothing written.
  write("text.png", "not an image");
  expectOneLineError(run("--from-image text.png -o e.png"), 1, {"text.png"});
  expectOneLineError(run("--from-image gone.png -o e.png"), 1, {"gone.png"});
  expectOneLineError(run(quote(asset("spot.obj")) + " --from-image photo.png -o e.png"), 2, {"--from-image"});
  EXPECT_FALSE(fs::exists(dir_ / "e.png"));
}

// --override: per type and per strokes level looks, in the order given and
// ahead of the scene file's own overrides (the first match sets a field).
TEST_F(StyleCli, OverridesSetLooksPerTypeAndLevelAndWinOverTheScenesOwn) {
  const std::string in = quote(asset("spot.obj")) + " --size 256x256 --style ";
  ASSERT_EQ(run(in + "--override 'contours:color=#00ff00' --save-scene file.json -o f.svg").code, 0);
  const Outcome r = run("file.json --override 'contours:color=#ff0000,width_factor=2;@0:medium=pencil,grade=6B' "
                        "--save-scene s.json -o a.svg");
  ASSERT_EQ(r.code, 0) << r.err;
  const photic::Scene saved = photic::loadScene((dir_ / "s.json").string());
  ASSERT_EQ(saved.style.overrides.size(), 3u);
  const photic::StyleOverride &first = saved.style.overrides[0], &second = saved.style.overrides[1];
  EXPECT_EQ(first.type, photic::LineType::Contour);
  EXPECT_FALSE(first.level.has_value());
  EXPECT_EQ(first.color, "#ff0000");
  EXPECT_EQ(first.widthFactor, 2.0);
  EXPECT_FALSE(second.type.has_value());
  EXPECT_EQ(second.level, 0);
  EXPECT_EQ(second.medium, photic::Medium::Pencil);
  EXPECT_EQ(second.grade, photic::PencilGrade::B6);
  EXPECT_EQ(saved.style.overrides[2].color, "#00ff00");  // the file's, after the flags'
  const std::string before = readFile(dir_ / "f.svg"), after = readFile(dir_ / "a.svg");
  EXPECT_GT(count(before, "fill=\"#00ff00\""), 0u);
  EXPECT_EQ(count(after, "fill=\"#00ff00\""), 0u);
  EXPECT_EQ(count(after, "fill=\"#ff0000\""), count(before, "fill=\"#00ff00\""));
}

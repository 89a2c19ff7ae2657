// photic-render on volumes (docs/cli.md, "Volumes"): isosurfaces from the
// command line, the stats per surface, the scene written back, and the bad
// inputs and flags, each one line with its exit code.
#include <nlohmann/json.hpp>

#include "cli_fixture.h"
#include "photic/scene/scene_io.h"

namespace {

class VolumeCli : public Cli {};

std::string volume(const std::string& name) { return std::string(PHOTIC_SOURCE_DIR) + "/assets/volumes/" + name; }

}  // namespace

TEST_F(VolumeCli, TwoIsosurfacesWithTheirOwnLineTypesStatsAndScene) {
  const Outcome r = run(quote(volume("HeadMRVolume.mhd")) +
                        " --iso 40:contours --iso 110:pel,contours --iso-smooth 5 --size 300x300 -o a.svg "
                        "--stats st.json --save-scene s.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto stats = nlohmann::json::parse(readFile(dir_ / "st.json"));
  ASSERT_EQ(stats["surfaces"].size(), 2u);
  EXPECT_EQ(stats["surfaces"][0]["label"], "iso 40");
  EXPECT_FALSE(stats["surfaces"][0]["lines"].contains("pel"));
  EXPECT_GT(std::size_t(stats["surfaces"][0]["lines"]["contours"]["visible_pieces"]), 0u);
  EXPECT_GT(std::size_t(stats["surfaces"][1]["lines"]["pel"]["visible_pieces"]), 0u);
  EXPECT_GT(std::size_t(stats["surfaces"][1]["faces"]), 1000u);
  EXPECT_TRUE(stats["timings_ms"].contains("volume"));
  EXPECT_TRUE(stats["timings_ms"].contains("iso 110: isosurface"));
  const std::string svg = readFile(dir_ / "a.svg");
  EXPECT_NE(svg.find("iso 40 contours"), std::string::npos);
  EXPECT_NE(svg.find("iso 110 pel"), std::string::npos);
  const photic::Scene saved = photic::loadScene((dir_ / "s.json").string());
  ASSERT_EQ(saved.volume.surfaces.size(), 2u);
  EXPECT_EQ(saved.volume.surfaces[1].smoothing, 5);
  // The saved scene draws the same SVG.
  const Outcome again = run("s.json -o b.svg --size 300x300");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(readFile(dir_ / "b.svg"), svg);
}

TEST_F(VolumeCli, AutoIsovalueIsOtsusThresholdInsideTheData) {
  const Outcome r = run(quote(volume("skull_2.9.inr")) + " --iso auto --size 200x200 -o a.svg --save-scene s.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const photic::Scene saved = photic::loadScene((dir_ / "s.json").string());
  ASSERT_EQ(saved.volume.surfaces.size(), 1u);
  EXPECT_GT(saved.volume.surfaces[0].isovalue, 0.0);
  EXPECT_LT(saved.volume.surfaces[0].isovalue, 10.0);  // the skull's values lie in 0..~6
}

TEST_F(VolumeCli, RawVolumesNeedTheirHeaderAndAreCheckedAgainstIt) {
  std::string bytes(4 * 5 * 6, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = char(i % 7 == 0 ? 200 : 10);
  write("v.raw", bytes);
  expectOneLineError(run("v.raw --iso 100 -o a.svg"), 2, {"--raw-dims"});
  expectOneLineError(run("v.raw --raw-dims 4x5x7 --iso 100 -o a.svg"), 1, {"v.raw", "truncated"});
  expectOneLineError(run("v.raw --raw-dims 4x5 --iso 100 -o a.svg"), 2, {"--raw-dims", "XxYxZ"});
  expectOneLineError(run("v.raw --raw-dims 4x5x6 --raw-type complex64 --iso 100 -o a.svg"), 1, {"v.raw", "complex64"});
}

TEST_F(VolumeCli, BadVolumeFlagsAndFilesAreOneLineErrors) {
  const std::string head = quote(volume("HeadMRVolume.mhd"));
  expectOneLineError(run(head + " -o a.svg"), 2, {"is a volume", "--iso"});
  expectOneLineError(run(head + " --iso 900 -o a.svg"), 2, {"--iso", "900", "outside the values", "0 to 255"});
  expectOneLineError(run(head + " --iso 40:nonsense -o a.svg"), 2, {"--iso 40:nonsense"});
  expectOneLineError(run(head + " --iso 40 --iso-step 0 -o a.svg"), 2, {"--iso-step"});
  expectOneLineError(run(quote(asset("spot.obj")) + " --iso 40 -o a.svg"), 2, {"--iso", "needs a volume"});
  expectOneLineError(run(quote(asset("spot.obj")) + " --raw-dims 2x2x2 -o a.svg"), 2, {"--raw-dims", ".raw"});
  write("empty.nii", "");
  expectOneLineError(run("empty.nii --iso 1 -o a.svg"), 1, {"empty.nii"});
  write("bad.mhd", "ObjectType = Image\nNDims = 3\nDimSize = 4 4\n");
  expectOneLineError(run("bad.mhd --iso 1 -o a.svg"), 1, {"bad.mhd"});
  EXPECT_FALSE(fs::exists(dir_ / "a.svg"));  // nothing written by any of them
}

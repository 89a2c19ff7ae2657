// The Volume section as a user drives it (docs/gui.md, "Volume"): a volume
// opened from the command line, its surfaces' isovalues and line types
// edited, undone, saved and rendered again by photic-render.
#include "gui_fixture.h"

namespace {

class VolumeGui : public Gui {};

TEST_F(VolumeGui, SurfacesEditedSavedAndRenderedAgain) {
  REQUIRE_XVFB();
  const std::string script = "expect-surfaces 1\n"
                             "iso 1 45\n"
                             "expect-error iso 1 1000\n"  // outside the data: a banner, nothing changes
                             "iso-add 110\n"
                             "iso-edit 1\n"
                             "lines pel off\n"
                             "iso-edit 2\n"
                             "lines contours off\n"
                             "lines contours on\n"
                             "undo\n"  // the contours of surface 2 off again
                             "expect-surfaces 2\n"
                             "view 90 10\n"
                             "screenshot " + path("shot.png") + "\n"
                             "save " + path("volume.json") + "\n";
  const Outcome o = gui(script, "", "assets/volumes/HeadMRVolume.mhd");
  ASSERT_EQ(o.code, 0) << o.err << o.out;
  const photic::Scene saved = photic::loadScene(path("volume.json"));
  ASSERT_EQ(saved.volume.surfaces.size(), 2u);
  EXPECT_EQ(saved.volume.surfaces[0].isovalue, 45);
  EXPECT_EQ(saved.volume.surfaces[1].isovalue, 110);
  EXPECT_FALSE(saved.volume.surfaces[0].lineType(photic::LineType::Pel).enabled);
  EXPECT_TRUE(saved.volume.surfaces[0].lineType(photic::LineType::Contour).enabled);
  EXPECT_TRUE(saved.volume.surfaces[1].lineType(photic::LineType::Pel).enabled);
  EXPECT_FALSE(saved.volume.surfaces[1].lineType(photic::LineType::Contour).enabled);
  const photic::RasterImage shot = photic::readPng(path("shot.png"));
  EXPECT_GT(count(shot, 0, 0, shot.width, shot.height).dark, 500);  // lines drawn in the view
  // The saved scene renders from the command line, both surfaces with lines.
  const Outcome cli = shell(quote(renderBinary()) + " " + quote(path("volume.json")) + " --size 400x400 -o " +
                            quote(path("export.svg")) + " --stats " + quote(path("stats.json")));
  ASSERT_EQ(cli.code, 0) << cli.err;
  const auto stats = nlohmann::json::parse(readFile(path("stats.json")));
  ASSERT_EQ(stats["surfaces"].size(), 2u);
  EXPECT_GT(std::size_t(stats["surfaces"][0]["lines"]["contours"]["visible_pieces"]), 0u);
  EXPECT_GT(std::size_t(stats["surfaces"][1]["lines"]["pel"]["visible_pieces"]), 0u);
}

}  // namespace

// Visibility is decided in object space (SPEC 3), so the vector drawing does
// not depend on the output size: the SVG at 4096 px is the one at 512 px
// scaled by 8, hidden layers included.
#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

#include "photic/output/writers.h"
#include "photic/scene/pipeline.h"

using namespace photic;

namespace {
std::vector<double> svgNumbers(const std::string& svg) {
  std::vector<double> out;
  static const std::regex points("points=\"([^\"]*)\"");
  static const std::regex number("-?[0-9]+(\\.[0-9]+)?");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), points); it != std::sregex_iterator(); ++it) {
    const std::string list = (*it)[1];
    for (auto n = std::sregex_iterator(list.begin(), list.end(), number); n != std::sregex_iterator(); ++n)
      out.push_back(std::strtod(n->str().c_str(), nullptr));
  }
  return out;
}
}  // namespace

TEST(Resolution, SvgGeometryIsTheSameAt512And4096Pixels) {
  Scene scene;
  scene.mesh.path = std::string(PHOTIC_SOURCE_DIR) + "/assets/meshes/spot.obj";
  OrbitView view;
  view.azimuthDegrees = 35;
  view.elevationDegrees = 10;
  scene.camera.view = view;
  scene.output.hiddenLines = true;
  RenderSession session;
  scene.output.width = scene.output.height = 512;
  const RenderResult small = session.render(scene);
  scene.output.width = scene.output.height = 4096;
  const RenderResult large = session.render(scene);

  ASSERT_EQ(small.drawing.layers.size(), large.drawing.layers.size());
  std::size_t points = 0, hiddenPoints = 0;
  for (std::size_t l = 0; l < small.drawing.layers.size(); ++l) {
    const auto &a = small.drawing.layers[l], &b = large.drawing.layers[l];
    ASSERT_EQ(a.polylines.size(), b.polylines.size()) << a.name;
    for (std::size_t i = 0; i < a.polylines.size(); ++i) {
      ASSERT_EQ(a.polylines[i].points.size(), b.polylines[i].points.size());
      for (std::size_t j = 0; j < a.polylines[i].points.size(); ++j) {
        EXPECT_NEAR(b.polylines[i].points[j].x, 8 * a.polylines[i].points[j].x, 1e-7);
        EXPECT_NEAR(b.polylines[i].points[j].y, 8 * a.polylines[i].points[j].y, 1e-7);
        ++points;
        if (a.name.find("hidden") != std::string::npos) ++hiddenPoints;
      }
    }
  }
  EXPECT_GT(points, 1000u);
  EXPECT_GT(hiddenPoints, 100u) << "the comparison must include hidden lines";

  // And in the written SVG: the same numbers, to the printed precision.
  const auto s = svgNumbers(svgDocument(small.drawing)), t = svgNumbers(svgDocument(large.drawing));
  ASSERT_EQ(s.size(), t.size());
  ASSERT_EQ(s.size(), 2 * points);
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_NEAR(t[i], 8 * s[i], 8 * 0.0005 + 0.0005);
}

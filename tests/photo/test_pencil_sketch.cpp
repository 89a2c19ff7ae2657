// pencilSketchBaseline: cv::pencilSketch's grey output as an opaque image,
// white on flat paper and dark where the photograph has texture, and its
// parameters checked.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "photic/core/error.h"
#include "photic/photo/pencil_sketch.h"
#include "synthetic.h"

using namespace photic;
using namespace photic::testing;

namespace {

// cv::pencilSketch leaves flat paper white and shades texture dark: the
// left half of the image is noise, the right half flat.
TEST(PencilSketch, GreyOpaqueImageWhiteWhereFlatDarkWhereTextured) {
  RasterImage image = flatImage(160, 120, 0.8);
  RasterImage noise = flatImage(160, 120, 0.8);
  addNoise(noise, 0.2, 5);
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 80; ++x)
      for (int k = 0; k < 3; ++k) {
        const std::size_t i = (std::size_t(y) * 160 + std::size_t(x)) * 4 + std::size_t(k);
        image.rgba[i] = noise.rgba[i];
      }
  const RasterImage sketch = pencilSketchBaseline(image);
  ASSERT_EQ(sketch.width, 160);
  ASSERT_EQ(sketch.height, 120);
  ASSERT_EQ(sketch.rgba.size(), image.rgba.size());
  double left = 0, right = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x) {
      const std::uint8_t* p = sketch.rgba.data() + (std::size_t(y) * 160 + std::size_t(x)) * 4;
      EXPECT_EQ(p[1], p[0]);
      EXPECT_EQ(p[2], p[0]);
      EXPECT_EQ(p[3], 255);
      (x < 80 ? left : right) += p[0] / (80.0 * 120.0);
    }
  EXPECT_LT(left + 100, right);
  EXPECT_GT(right, 250);
  EXPECT_EQ(pencilSketchBaseline(image).rgba, sketch.rgba);  // deterministic
  const RasterImage flat = pencilSketchBaseline(flatImage(160, 120, 0.35));
  for (std::size_t i = 0; i < flat.rgba.size(); ++i) EXPECT_EQ(flat.rgba[i], 255);
}

TEST(PencilSketch, BadParametersThrowParameterErrorNamingTheField) {
  const RasterImage image = flatImage(16, 16, 0.5);
  const auto expectRefused = [&](auto change, const std::string& field) {
    PencilSketchParameters p;
    change(p);
    expectParameterErrorNaming([&] { pencilSketchBaseline(image, p); }, field);
  };
  expectRefused([](PencilSketchParameters& p) { p.sigmaS = 0; }, "sigmaS");
  expectRefused([](PencilSketchParameters& p) { p.sigmaR = std::numeric_limits<double>::quiet_NaN(); }, "sigmaR");
  expectRefused([](PencilSketchParameters& p) { p.shadeFactor = 0.5; }, "shadeFactor");
  EXPECT_THROW(pencilSketchBaseline(RasterImage{}), ParameterError);
}

}  // namespace

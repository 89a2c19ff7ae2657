// The synthesis stage's float images: RGBA in and out, luminance, bad input.
#include <gtest/gtest.h>

#include "photic/core/error.h"
#include "photic/synthesis/image.h"

using namespace photic;

TEST(FloatImage, RgbaRoundTripAndLuminance) {
  RasterImage im;
  im.width = 2, im.height = 1;
  im.rgba = {255, 0, 0, 255, 10, 200, 30, 0};  // red; a fully transparent pixel reads as white paper
  const FloatImage colour = toFloatImage(im, ColourMode::Colour);
  ASSERT_EQ(colour.channels, 3);
  EXPECT_FLOAT_EQ(colour.at(0, 0, 0), 1.0f);
  EXPECT_FLOAT_EQ(colour.at(0, 0, 1), 0.0f);
  EXPECT_FLOAT_EQ(colour.at(1, 0, 2), 1.0f);
  const FloatImage grey = toFloatImage(im, ColourMode::Luminance);
  ASSERT_EQ(grey.channels, 1);
  EXPECT_NEAR(grey.at(0, 0), 0.2126f, 1e-6);
  EXPECT_NEAR(luminanceOf(colour).at(0, 0), 0.2126f, 1e-6);
  const RasterImage back = toRasterImage(colour);
  EXPECT_EQ(back.rgba, (std::vector<std::uint8_t>{255, 0, 0, 255, 255, 255, 255, 255}));
  const RasterImage g = toRasterImage(grey);
  EXPECT_EQ(g.rgba[0], 54);  // 0.2126 * 255 = 54.2
  EXPECT_EQ(g.rgba[0], g.rgba[2]);
}

TEST(FloatImage, BadImagesAreErrors) {
  RasterImage im;
  im.width = 3, im.height = 3;
  im.rgba.resize(10);
  EXPECT_THROW(toFloatImage(im, ColourMode::Colour), ParameterError);
  EXPECT_THROW(toRasterImage(FloatImage(2, 2, 2)), ParameterError);
}

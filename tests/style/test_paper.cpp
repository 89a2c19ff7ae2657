// Paper height fields (SPEC §5.6): procedural kinds, from images (the
// bundled assets/papers/), tiling, and the paper background image.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>

#include "photic/output/writers.h"
#include "photic/style/paper.h"
#include "../../src/style/noise.h"
#include "test_media_curves.h"

using namespace photic;
using namespace photic::test;

namespace {

struct FieldStats {
  double min, max, mean, neighbourCorrelation, meanStep, seamStep;
};

// Range, mean, the correlation of horizontally adjacent texels (white noise
// has about 0), the mean |step| between adjacent texels inside the tile and
// across its wrap-around seam (x = width − 1 to x = 0).
FieldStats statsOf(const Paper& p) {
  FieldStats s{1e9, -1e9, 0, 0, 0, 0};
  const std::size_t w = std::size_t(p.width), n = p.heights.size();
  for (float h : p.heights) s.min = std::min(s.min, double(h)), s.max = std::max(s.max, double(h)), s.mean += h;
  s.mean /= double(n);
  double var = 0, cov = 0, steps = 0, seam = 0;
  for (std::size_t y = 0; y < std::size_t(p.height); ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const double a = p.heights[y * w + x] - s.mean, b = p.heights[y * w + (x + 1) % w] - s.mean;
      var += a * a, cov += a * b;
      if (x + 1 < w) steps += std::abs(a - b);
      else seam += std::abs(a - b);
    }
  s.neighbourCorrelation = cov / var;
  s.meanStep = steps / double(std::size_t(p.height) * (w - 1));
  s.seamStep = seam / double(p.height);
  return s;
}

TEST(PaperKinds, NamedKindsAndBadNames) {
  EXPECT_LT(paperParameters("smooth").roughness, paperParameters("medium").roughness);
  EXPECT_LT(paperParameters("medium").roughness, paperParameters("rough").roughness);
  for (const char* bad : {"", "Rough", "canvas"}) {
    const std::string message = parameterErrorOf([&] { paperParameters(bad); });
    EXPECT_NE(message.find("smooth"), std::string::npos) << message;
    EXPECT_NE(message.find("rough"), std::string::npos) << message;
  }
  PaperParameters p;
  p.roughness = 1.5;
  EXPECT_NE(parameterErrorOf([&] { proceduralPaper(p, 1); }).find("roughness"), std::string::npos);
  p = {};
  p.grain = 0;
  EXPECT_NE(parameterErrorOf([&] { proceduralPaper(p, 1); }).find("grain"), std::string::npos);
  p = {};
  p.size = 4;
  EXPECT_NE(parameterErrorOf([&] { proceduralPaper(p, 1); }).find("size"), std::string::npos);
}

// Heights in [1 − roughness, 1], grain rather than white noise (adjacent
// texels correlated), no seam where the tile wraps, deterministic per seed.
TEST(ProceduralPaper, TileableGrainInTheKindsRange) {
  for (const char* kind : {"smooth", "medium", "rough"}) {
    const Paper paper = proceduralPaper(kind, 17);
    const FieldStats s = statsOf(paper);
    const double roughness = paperParameters(kind).roughness;
    std::printf("%-6s: heights [%.3f, %.3f] mean %.3f, neighbour correlation %.3f, step %.4f, seam step %.4f\n",
                kind, s.min, s.max, s.mean, s.neighbourCorrelation, s.meanStep, s.seamStep);
    ASSERT_EQ(paper.width, 512);
    ASSERT_EQ(paper.heights.size(), 512u * 512u);
    EXPECT_GE(s.min, 1 - roughness - 1e-6);
    EXPECT_LE(s.max, 1.0);
    EXPECT_GT(s.max - s.min, 0.9 * roughness);
    EXPECT_GT(s.neighbourCorrelation, 0.3) << kind;
    EXPECT_LT(s.seamStep, 1.5 * s.meanStep) << kind;
    EXPECT_EQ(proceduralPaper(kind, 17).heights, paper.heights);
    EXPECT_NE(proceduralPaper(kind, 18).heights, paper.heights);
  }
}

RasterImage imageOf(int width, int height, auto&& luminance) {
  RasterImage im;
  im.width = width, im.height = height;
  im.rgba.assign(std::size_t(width) * std::size_t(height) * 4, 255);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = &im.rgba[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
      p[0] = p[1] = p[2] = std::uint8_t(luminance(x, y));
    }
  return im;
}

TEST(PaperFromImage, HeightFollowsLuminance) {
  const RasterImage ramp = imageOf(256, 4, [](int x, int) { return x; });
  const Paper p = paperFromImage(ramp, 1);
  for (int x = 1; x < 256; ++x) EXPECT_GE(p.heights[std::size_t(x)], p.heights[std::size_t(x - 1)]);
  EXPECT_EQ(p.heights.front(), 0.0f);
  EXPECT_EQ(p.heights[255], 1.0f);
  const Paper half = paperFromImage(ramp, 0.5);
  EXPECT_NEAR(half.heights.front(), 0.5, 1e-6);
  const Paper flat = paperFromImage(imageOf(8, 8, [](int, int) { return 90; }));
  for (float h : flat.heights) EXPECT_EQ(h, 1.0f);
}

TEST(PaperFromImage, EmptyOrInconsistentImagesAreErrors) {
  RasterImage empty;
  EXPECT_NE(parameterErrorOf([&] { paperFromImage(empty); }).find("size 0 x 0"), std::string::npos);
  RasterImage wide;
  wide.width = 10;
  EXPECT_NE(parameterErrorOf([&] { paperFromImage(wide); }).find("paper image"), std::string::npos);
  RasterImage short_ = imageOf(4, 4, [](int, int) { return 1; });
  short_.rgba.pop_back();
  EXPECT_NE(parameterErrorOf([&] { paperFromImage(short_); }).find("bytes"), std::string::npos);
  EXPECT_NE(parameterErrorOf([&] { paperFromImage(imageOf(2, 2, [](int, int) { return 1; }), -0.1); })
                .find("roughness"),
            std::string::npos);
}

TEST(PaperImage, OpaqueTiledAndScaled) {
  const Paper paper = proceduralPaper("rough", 3);
  const RasterImage image = paperImage(paper, 1100, 40, 1);
  ASSERT_EQ(image.rgba.size(), 1100u * 40u * 4u);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x + 512 < 1100; ++x) {
      ASSERT_EQ(pixel(image, x, y)[3], 255);
      ASSERT_EQ(pixel(image, x, y)[1], pixel(image, x + 512, y)[1]);  // the tile repeats
    }
  // colour = reflectance · (1 − grainShading · (1 − h)) at a texel centre.
  const double h = paper.heights[7 * 512 + 5];
  EXPECT_NEAR(pixel(image, 5, 7)[0], 255 * paper.reflectance.x * (1 - paper.grainShading * (1 - h)), 0.5 + 1e-9);
  // At scale 2 a texel spans two pixels: pixel (2x + 1, 2y + 1)'s centre lies
  // a quarter texel past texel (x, y)'s.
  const RasterImage big = paperImage(paper, 64, 64, 2);
  EXPECT_NEAR(paperHeightAtPixel(paper, 11, 15, 2), paperHeight(paper, 5.25, 7.25), 1e-12);
  EXPECT_EQ(pixel(big, 11, 15)[3], 255);
  EXPECT_NE(parameterErrorOf([&] { paperImage(paper, 0, 10, 1); }).find("size"), std::string::npos);
  EXPECT_NE(parameterErrorOf([&] { paperImage(paper, 10, 10, 0); }).find("scale"), std::string::npos);
  EXPECT_NE(parameterErrorOf([&] { paperImage(Paper{}, 10, 10, 1); }).find("paper"), std::string::npos);
}

TEST(PaperHeight, BilinearAndWrapping) {
  Paper p;
  p.width = 2, p.height = 1;
  p.heights = {0.2f, 0.6f};
  EXPECT_NEAR(paperHeight(p, 0.5, 0), 0.4, 1e-7);
  EXPECT_NEAR(paperHeight(p, 1.5, 0), 0.4, 1e-7);  // between texel 1 and texel 0 (wrapped)
  EXPECT_NEAR(paperHeight(p, -1, 0), 0.6, 1e-7);
  EXPECT_NEAR(paperHeight(p, 2.0, 5), 0.2, 1e-7);
  EXPECT_EQ(paperHeight(p, std::nan(""), 0), 1.0);
}

// The bundled MyPaint tiles make papers whose grain spans the heights and
// tiles without a seam.
TEST(BundledPapers, LoadAsTileableHeightFields) {
  const std::filesystem::path dir = std::filesystem::path(PHOTIC_SOURCE_DIR) / "assets/papers";
  for (const char* name : {"HR_RoughPaper.png", "HR_PastelPaper_02.png", "mamurk_e_2.png"}) {
    const Paper paper = paperFromImage(readPng((dir / name).string()), 1);
    const FieldStats s = statsOf(paper);
    std::printf("%-20s %d x %d: heights [%.3f, %.3f] mean %.3f, neighbour correlation %.3f, step %.4f, seam %.4f\n",
                name, paper.width, paper.height, s.min, s.max, s.mean, s.neighbourCorrelation, s.meanStep,
                s.seamStep);
    EXPECT_EQ(s.min, 0.0);
    EXPECT_EQ(s.max, 1.0);
    EXPECT_LT(s.seamStep, 1.5 * s.meanStep) << name;
  }
}

}  // namespace

// The procedural paper samples its tiling lattices from tables hashed once
// (noise.h: PeriodicValueNoise); they must give valueNoise's values to the
// bit, at lattice points, inside cells, far outside the tile and at
// negative coordinates, for square and stretched periods.
TEST(PeriodicValueNoise, EqualsHashedValueNoiseToTheBit) {
  using photic::style_detail::PeriodicValueNoise;
  using photic::style_detail::valueNoise;
  for (const auto [px, py] : {std::pair<std::int64_t, std::int64_t>{1, 1}, {7, 7}, {43, 5}, {256, 341}}) {
    const std::uint64_t seed = 0x5eed + std::uint64_t(px * 31 + py);
    const PeriodicValueNoise table(seed, px, py);
    for (double x : {-1000.25, -3.0, -0.5, 0.0, 0.3, 1.0, 6.999, 42.5, 255.75, 1e6 + 0.125})
      for (double y : {-77.5, -1.0, 0.0, 0.45, 4.0, 340.9, 12345.678}) {
        const double a = table(x, y), b = valueNoise(seed, x, y, px, py);
        EXPECT_EQ(a, b) << "period " << px << "x" << py << " at (" << x << ", " << y << ")";
      }
  }
}

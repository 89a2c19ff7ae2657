// Media names, the compositing rules (SPEC §5.6: thick REPLACE, wet ADD, dry
// MIN) on single pixels and on rendered overlaps, coverage, determinism.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "photic/style/media.h"
#include "test_media_curves.h"

using namespace photic;
using namespace photic::test;

namespace {

constexpr Medium kMedia[] = {Medium::Ink,        Medium::DryBrush, Medium::WetBrush,
                             Medium::ThickBrush, Medium::Charcoal, Medium::Pencil};

TEST(MediaNames, RoundTripAndBadNamesAreOneLineErrors) {
  for (Medium m : kMedia) EXPECT_EQ(mediumFromString(toString(m)), m) << toString(m);
  EXPECT_EQ(toString(Medium::DryBrush), "dry-brush");
  for (const char* bad : {"", "Ink", "dry brush", "oil"}) {
    const std::string message = parameterErrorOf([&] { mediumFromString(bad); });
    for (Medium m : kMedia) EXPECT_NE(message.find(toString(m)), std::string::npos) << message;
  }
}

TEST(MediaCompositing, EachMediumHasItsRule) {
  EXPECT_EQ(compositingOf(Medium::Ink), Compositing::Over);
  EXPECT_EQ(compositingOf(Medium::ThickBrush), Compositing::Replace);
  EXPECT_EQ(compositingOf(Medium::WetBrush), Compositing::Add);
  EXPECT_EQ(compositingOf(Medium::DryBrush), Compositing::Min);
  EXPECT_EQ(compositingOf(Medium::Charcoal), Compositing::Min);
  EXPECT_EQ(compositingOf(Medium::Pencil), Compositing::Min);
}

const MediaPixel kEmpty{};

TEST(MediaCompositing, AddSumsDensitiesAndClampsAtOne) {
  const Vec3 blue{0.1, 0.2, 0.8};
  const MediaPixel first = compositePixel(Compositing::Add, kEmpty, {blue, 0.25}, 1);
  EXPECT_EQ(first.alpha, 0.25);
  const MediaPixel second = compositePixel(Compositing::Add, first, {blue, 0.5}, 1);
  EXPECT_EQ(second.alpha, 0.75);
  EXPECT_NEAR(second.colour.z, 0.8, 1e-15);
  EXPECT_EQ(compositePixel(Compositing::Add, second, {blue, 0.5}, 1).alpha, 1.0);
  // Coverage scales the added density; colours mix by density.
  const MediaPixel half = compositePixel(Compositing::Add, {{1, 0, 0}, 0.25}, {{0, 0, 1}, 0.5}, 0.5);
  EXPECT_EQ(half.alpha, 0.5);
  EXPECT_NEAR(half.colour.x, 0.5, 1e-15);
  EXPECT_NEAR(half.colour.z, 0.5, 1e-15);
}

TEST(MediaCompositing, MinKeepsTheDarkerMarkWhole) {
  const MediaPixel grey{{0, 0, 0}, 0.3};
  EXPECT_EQ(compositePixel(Compositing::Min, grey, {{0, 0, 0}, 0.6}, 1).alpha, 0.6);  // darker mark wins
  const MediaPixel kept = compositePixel(Compositing::Min, grey, {{0, 0, 0}, 0.2}, 1);
  EXPECT_EQ(kept.alpha, 0.3);  // lighter mark: the pixel stays
  // Darkness over white: yellow at full alpha (luminance 0.93) is lighter
  // than black at 0.3 (luminance over white 0.7).
  const MediaPixel yellow = compositePixel(Compositing::Min, grey, {{1, 1, 0}, 1}, 1);
  EXPECT_EQ(yellow.alpha, 0.3);
  EXPECT_EQ(yellow.colour, Vec3(0, 0, 0));
  const MediaPixel blue = compositePixel(Compositing::Min, grey, {{0, 0, 1}, 1}, 1);  // luminance 0.07
  EXPECT_EQ(blue.colour, Vec3(0, 0, 1));
  EXPECT_EQ(blue.alpha, 1.0);
  // Over empty paper any mark is darker.
  EXPECT_EQ(compositePixel(Compositing::Min, kEmpty, {{0.5, 0.5, 0.5}, 0.4}, 0.5).alpha, 0.2);
}

TEST(MediaCompositing, ReplaceGivesTheLaterMarkWhereItCovers) {
  const MediaPixel red{{1, 0, 0}, 1};
  const MediaPixel blue{{0, 0, 1}, 0.9};
  const MediaPixel covered = compositePixel(Compositing::Replace, red, blue, 1);
  EXPECT_EQ(covered.colour, blue.colour);
  EXPECT_EQ(covered.alpha, 0.9);  // even a lighter alpha than below
  // Partial coverage: premultiplied mix by coverage.
  const MediaPixel edge = compositePixel(Compositing::Replace, red, blue, 0.25);
  EXPECT_NEAR(edge.alpha, 0.25 * 0.9 + 0.75 * 1, 1e-15);
  EXPECT_NEAR(edge.colour.z, 0.25 * 0.9 / edge.alpha, 1e-15);
  EXPECT_NEAR(edge.colour.x, 0.75 / edge.alpha, 1e-15);
  EXPECT_EQ(compositePixel(Compositing::Replace, red, blue, 0).colour, red.colour);
}

TEST(MediaCompositing, OverIsPorterDuff) {
  const MediaPixel o = compositePixel(Compositing::Over, {{1, 0, 0}, 0.5}, {{0, 0, 1}, 0.5}, 1);
  EXPECT_EQ(o.alpha, 0.75);
  EXPECT_NEAR(o.colour.z, 0.5 / 0.75, 1e-15);
  EXPECT_NEAR(o.colour.x, 0.25 / 0.75, 1e-15);
  // Clamped and NaN-free inputs.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const MediaPixel n = compositePixel(Compositing::Over, kEmpty, {{nan, 2, -1}, nan}, nan);
  EXPECT_EQ(n.alpha, 0.0);
  EXPECT_TRUE(std::isfinite(n.colour.x));
}

// Two crossing strokes: a horizontal one, then a vertical one, both wide.
// Deep inside both (at least 3 px from either boundary) every pixel is fully
// covered by both, so the pair's pixel is the rule applied to the two single
// strokes' pixels (each rounded to bytes: within 1/255 of it per rounding).
void expectOverlapFollowsRule(Medium medium, Vec3 firstColour, Vec3 secondColour) {
  const MediaStroke a = strokeOf(constantSegment({10, 40}, {70, 40}, 10), medium, firstColour, 1, 3);
  const MediaStroke b = strokeOf(constantSegment({40, 10}, {40, 70}, 10), medium, secondColour, 1, 4);
  const MediaOptions o = optionsOf(80, 80);
  const RasterImage ia = renderMedia({a}, o), ib = renderMedia({b}, o), iab = renderMedia({a, b}, o);
  const Compositing rule = compositingOf(medium);
  for (int y = 33; y <= 46; ++y)
    for (int x = 33; x <= 46; ++x) {
      const auto pixelOf = [&](const RasterImage& im) {
        const std::uint8_t* p = pixel(im, x, y);
        return MediaPixel{{p[0] / 255.0, p[1] / 255.0, p[2] / 255.0}, p[3] / 255.0};
      };
      const MediaPixel expected = compositePixel(rule, pixelOf(ia), pixelOf(ib), 1);
      const MediaPixel got = pixelOf(iab);
      ASSERT_NEAR(got.alpha, expected.alpha, 2.5 / 255) << toString(medium) << " at " << x << "," << y;
      if (expected.alpha > 0.05)
        for (int c = 0; c < 3; ++c)
          ASSERT_NEAR(got.colour[c], expected.colour[c], 0.02) << toString(medium) << " at " << x << "," << y;
    }
}

TEST(MediaRender, OverlapsFollowTheMediumsRule) {
  expectOverlapFollowsRule(Medium::ThickBrush, {0.8, 0.1, 0.1}, {0.1, 0.2, 0.9});
  expectOverlapFollowsRule(Medium::WetBrush, {0.2, 0.3, 0.8}, {0.2, 0.3, 0.8});
  expectOverlapFollowsRule(Medium::DryBrush, {0.1, 0.1, 0.1}, {0.1, 0.1, 0.1});
  expectOverlapFollowsRule(Medium::Charcoal, {0.05, 0.05, 0.05}, {0.05, 0.05, 0.05});
  expectOverlapFollowsRule(Medium::Ink, {0, 0, 0}, {0.9, 0.1, 0.1});
}

TEST(MediaRender, ThickPaintCoversAndWetPaintAccumulates) {
  const MediaOptions o = optionsOf(80, 80);
  const Vec3 red{0.8, 0.1, 0.1}, blue{0.1, 0.2, 0.9};
  const auto crossing = [](Medium m, Vec3 c1, Vec3 c2) {
    return std::vector<MediaStroke>{strokeOf(constantSegment({10, 40}, {70, 40}, 10), m, c1, 1, 3),
                                    strokeOf(constantSegment({40, 10}, {40, 70}, 10), m, c2, 1, 4)};
  };
  // Thick: at the crossing's centre the later (blue) stroke, opaque.
  const RasterImage thick = renderMedia(crossing(Medium::ThickBrush, red, blue), o);
  const std::uint8_t* centre = pixel(thick, 40, 40);
  EXPECT_EQ(centre[3], 255);
  EXPECT_GT(centre[2], 3 * centre[0]);
  // Wet: the crossing is denser than either arm.
  const RasterImage wet = renderMedia(crossing(Medium::WetBrush, blue, blue), o);
  EXPECT_GT(alphaAt(wet, 40, 40), alphaAt(wet, 20, 40) + 40);
  EXPECT_GT(alphaAt(wet, 40, 40), alphaAt(wet, 40, 20) + 40);
  // Two ink strokes at opacities 0.25 and 0.5 over each other: 0.625.
  std::vector<MediaStroke> ink = crossing(Medium::Ink, {0, 0, 0}, {0, 0, 0});
  ink[0].opacity = 0.25, ink[1].opacity = 0.5;
  EXPECT_EQ(alphaAt(renderMedia(ink, o), 40, 40), int(std::lround(0.625 * 255)));
}

// A straight ink stroke of constant radius r and length L covers the area
// 2 r L + π r² (a rectangle and two half disks); the rendered alpha summed
// over the image is that area within a few percent, at any angle.
TEST(MediaRender, CoverageSumIsTheStrokeArea) {
  for (const double radius : {1.0, 2.5, 6.0})
    for (const double angle : {0.0, 0.3, 0.785}) {
      const double length = 120;
      const Vec2 a{30, 30}, b = a + Vec2{length * std::cos(angle), length * std::sin(angle)};
      const RasterImage image =
          renderMedia({strokeOf(constantSegment(a, b, radius), Medium::Ink)}, optionsOf(200, 200));
      const double area = 2 * radius * length + kPi * radius * radius, sum = alphaSum(image);
      std::printf("r = %.1f angle %.3f: alpha sum %.2f, area %.2f, error %+.3f %%\n", radius, angle, sum, area,
                  100 * (sum - area) / area);
      EXPECT_NEAR(sum, area, 0.02 * area) << "r " << radius << " angle " << angle;
    }
}

TEST(MediaRender, TransparentWhereNoStrokeIs) {
  const RasterImage image =
      renderMedia({strokeOf(constantSegment({10, 10}, {50, 10}, 3), Medium::WetBrush, {0.3, 0.3, 0.9})},
                  optionsOf(64, 64));
  ASSERT_EQ(image.rgba.size(), 64u * 64u * 4u);
  for (int y = 20; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      for (int c = 0; c < 4; ++c) ASSERT_EQ(pixel(image, x, y)[c], 0) << x << "," << y;
  EXPECT_GT(alphaAt(image, 30, 10), 0);
}

// Every medium on a few wandering strokes across tile borders.
std::vector<MediaStroke> mixedDrawing(std::uint64_t seed) {
  std::vector<MediaStroke> strokes;
  for (int i = 0; i < 12; ++i) {
    const Medium m = kMedia[i % 6];
    DiskBSpline c = segmentCurve({10.0 + 13 * i, 20}, {150.0 - 7 * i, 230}, {1.5, 4, 7, 5, 6, 2});
    c.disks[2].centre.x += 30, c.disks[3].centre.x -= 25;
    MediaStroke s = strokeOf(c, m, {0.1 * (i % 4), 0.2, 0.5}, 0.9, seed + std::uint64_t(i));
    s.grade = PencilGrade(i % kPencilGradeCount);
    s.pressure = 0.5 + 0.04 * i;
    strokes.push_back(s);
  }
  return strokes;
}

TEST(MediaRender, SameBytesForAFixedSeedAtOneAndTwoThreads) {
  const Paper paper = proceduralPaper("rough", 5);
  MediaOptions o = optionsOf(200, 250, &paper);
  o.jitter = 0.7;
  const std::vector<MediaStroke> strokes = mixedDrawing(11);
  const RasterImage reference = renderMedia(strokes, o);
  EXPECT_EQ(renderMedia(strokes, o).rgba, reference.rgba);
  for (int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    EXPECT_EQ(renderMedia(strokes, o).rgba, reference.rgba) << threads << " threads";
  }
}

TEST(MediaRender, ADifferentSeedChangesTheTexture) {
  const Paper paper = proceduralPaper("medium", 2);
  for (Medium m : {Medium::DryBrush, Medium::WetBrush, Medium::ThickBrush, Medium::Charcoal}) {
    MediaOptions o = optionsOf(120, 60, &paper);
    const MediaStroke s = strokeOf(constantSegment({10, 30}, {110, 30}, 9), m, {0.2, 0.2, 0.2}, 1, 1);
    MediaStroke other = s;
    other.seed = 2;
    const RasterImage a = renderMedia({s}, o), b = renderMedia({other}, o);
    o.seed = 99;
    const RasterImage c = renderMedia({s}, o);
    int differ = 0, differOptions = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i)
      differ += a.rgba[i] != b.rgba[i], differOptions += a.rgba[i] != c.rgba[i];
    EXPECT_GT(differ, 100) << toString(m);
    EXPECT_GT(differOptions, 100) << toString(m);
  }
  // Pencil's grain is the paper's; its seed moves the jitter.
  MediaOptions o = optionsOf(120, 60, &paper);
  o.jitter = 1;
  MediaStroke s = strokeOf(constantSegment({10, 30}, {110, 30}, 4), Medium::Pencil, {0.1, 0.1, 0.1}, 1, 1);
  const RasterImage a = renderMedia({s}, o);
  s.seed = 2;
  EXPECT_NE(renderMedia({s}, o).rgba, a.rgba);
}

// Textures read arc length, not t: the same straight stroke with its
// control disks bunched towards one end (t runs unevenly along it) looks the
// same as with even ones.
TEST(MediaRender, TexturesFollowArcLengthNotTheParameter) {
  const Paper paper = proceduralPaper("medium", 3);
  const MediaOptions o = optionsOf(160, 40, &paper);
  const DiskBSpline even = constantSegment({10, 20}, {150, 20}, 8, 8);
  DiskBSpline bunched = even;
  for (std::size_t i = 0; i < bunched.disks.size(); ++i) {
    const double f = double(i) / double(bunched.disks.size() - 1);
    bunched.disks[i].centre.x = 10 + 140 * f * f;
  }
  for (Medium m : {Medium::DryBrush, Medium::ThickBrush, Medium::Charcoal}) {
    const RasterImage a = renderMedia({strokeOf(even, m, {0.2, 0.2, 0.2})}, o);
    const RasterImage b = renderMedia({strokeOf(bunched, m, {0.2, 0.2, 0.2})}, o);
    std::size_t close = 0, inked = 0;
    for (std::size_t i = 3; i < a.rgba.size(); i += 4) {
      if (a.rgba[i] == 0 && b.rgba[i] == 0) continue;
      ++inked;
      close += std::abs(int(a.rgba[i]) - int(b.rgba[i])) <= 8;
    }
    std::printf("%s: %zu of %zu inked pixels within 8/255\n", toString(m).c_str(), close, inked);
    EXPECT_GT(double(close), 0.97 * double(inked)) << toString(m);
  }
}

TEST(MediaRender, JitterMakesTheEdgeFluffyAndKeepsTheInk) {
  MediaOptions o = optionsOf(140, 40);
  const MediaStroke s = strokeOf(constantSegment({10, 20}, {130, 20}, 5), Medium::Ink);
  const RasterImage plain = renderMedia({s}, o);
  o.jitter = 1.5;
  const RasterImage fluffy = renderMedia({s}, o);
  EXPECT_NEAR(alphaSum(fluffy), alphaSum(plain), 0.03 * alphaSum(plain));
  // The boundary rows change pixel by pixel; the core stays inked.
  int changed = 0;
  for (int x = 20; x < 120; ++x) changed += alphaAt(fluffy, x, 15) != alphaAt(plain, x, 15);
  EXPECT_GT(changed, 50);
  for (int x = 20; x < 120; ++x) EXPECT_EQ(alphaAt(fluffy, x, 20), 255);
}

TEST(MediaRender, BadOptionsAndStrokesAreOneLineErrors) {
  const std::vector<MediaStroke> one{strokeOf(constantSegment({10, 10}, {50, 10}, 3), Medium::Ink)};
  const auto withOption = [&](auto change) {
    MediaOptions o = optionsOf(64, 64);
    change(o);
    return parameterErrorOf([&] { renderMedia(one, o); });
  };
  EXPECT_NE(withOption([](MediaOptions& o) { o.width = 0; }).find("size"), std::string::npos);
  EXPECT_NE(withOption([](MediaOptions& o) { o.scale = 0; }).find("scale"), std::string::npos);
  EXPECT_NE(withOption([](MediaOptions& o) { o.tolerance = std::nan(""); }).find("tolerance"), std::string::npos);
  EXPECT_NE(withOption([](MediaOptions& o) { o.jitter = -1; }).find("jitter"), std::string::npos);
  Paper empty;
  EXPECT_NE(withOption([&](MediaOptions& o) { o.paper = &empty; }).find("paper"), std::string::npos);
  const auto withStroke = [&](auto change) {
    std::vector<MediaStroke> s = one;
    s.push_back(one[0]);
    change(s[1]);
    return parameterErrorOf([&] { renderMedia(s, optionsOf(64, 64)); });
  };
  EXPECT_NE(withStroke([](MediaStroke& s) { s.opacity = 2; }).find("media stroke 1 opacity"), std::string::npos);
  EXPECT_NE(withStroke([](MediaStroke& s) { s.pressure = -0.1; }).find("pressure"), std::string::npos);
  EXPECT_NE(withStroke([](MediaStroke& s) { s.colour.y = 1.5; }).find("colour"), std::string::npos);
  EXPECT_NE(withStroke([](MediaStroke& s) { s.curve.disks[2].radius = -1; }).find("media stroke 1"),
            std::string::npos);
  EXPECT_NE(withStroke([](MediaStroke& s) { s.medium = static_cast<Medium>(17); }).find("medium"), std::string::npos);
  EXPECT_NE(withStroke([](MediaStroke& s) { s.curve.disks[1].centre.x = 1e7; }).find("control disk 1"),
            std::string::npos);
  // No strokes at all: a transparent image.
  const RasterImage none = renderMedia({}, optionsOf(8, 8));
  EXPECT_EQ(none.rgba, std::vector<std::uint8_t>(8 * 8 * 4, 0));
}

// Strokes with no area or away from the image draw nothing; a stroke
// larger than the image covers it.
TEST(MediaRender, DegenerateAndFarStrokes) {
  const MediaOptions o = optionsOf(40, 40);
  const std::vector<std::uint8_t> clear(40 * 40 * 4, 0);
  EXPECT_EQ(renderMedia({strokeOf(constantSegment({5, 5}, {35, 30}, 0), Medium::Ink)}, o).rgba, clear);
  EXPECT_EQ(renderMedia({strokeOf(constantSegment({-500, 5}, {-100, 30}, 20), Medium::Pencil)}, o).rgba, clear);
  const RasterImage big =
      renderMedia({strokeOf(constantSegment({-1000, 20}, {1000, 20}, 5000), Medium::ThickBrush, {0.5, 0.5, 0.5})}, o);
  for (std::size_t i = 3; i < big.rgba.size(); i += 4) ASSERT_EQ(big.rgba[i], 255);
}

}  // namespace

// The feature field (SPEC §6): the 3-4 chamfer against brute force, v and κ
// on hand-computed pixels, Canny on a synthetic disk, feature lines drawn
// into a mask, bad parameters, and the same bytes at any thread count.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "photic/core/error.h"
#include "photic/synthesis/feature_field.h"

using namespace photic;

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// The 3-4 chamfer by its definition: the cheapest 3/4-weighted path to the
// nearest feature pixel, in pixels.
std::vector<float> bruteForceChamfer(const std::vector<std::uint8_t>& features, int width, int height) {
  std::vector<float> out(features.size(), kInf);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      long best = -1;
      for (int fy = 0; fy < height; ++fy)
        for (int fx = 0; fx < width; ++fx) {
          if (!features[std::size_t(fy * width + fx)]) continue;
          const long ax = std::abs(x - fx), ay = std::abs(y - fy);
          const long lo = std::min(ax, ay), hi = std::max(ax, ay);
          const long cost = 4 * lo + 3 * (hi - lo);
          if (best < 0 || cost < best) best = cost;
        }
      if (best >= 0) out[std::size_t(y * width + x)] = float(double(best) / 3);
    }
  return out;
}

std::vector<std::uint8_t> randomMask(int width, int height, double density, std::mt19937& rng) {
  std::bernoulli_distribution coin(density);
  std::vector<std::uint8_t> mask(std::size_t(width) * std::size_t(height));
  for (auto& m : mask) m = coin(rng) ? 1 : 0;
  return mask;
}

// f() throws a ParameterError whose message names `name`.
void expectParameterError(const std::function<void()>& f, const std::string& name) {
  try {
    f();
    ADD_FAILURE() << "no ParameterError for " << name;
  } catch (const ParameterError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(name), std::string::npos) << "message does not name " << name << ": " << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

// A dark disk (0.2) on a light ground (0.9), anti-aliased by 4×4 samples a
// pixel, as 3-channel RGB.
FloatImage diskImage(int width, int height, double cx, double cy, double r) {
  FloatImage im(width, height, 3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      int inside = 0;
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
          const double px = x + (i + 0.5) / 4 - cx, py = y + (j + 0.5) / 4 - cy;
          inside += px * px + py * py < r * r;
        }
      const float value = float(0.9 - 0.7 * inside / 16.0);
      for (int c = 0; c < 3; ++c) im.at(x, y, c) = value;
    }
  return im;
}

std::set<std::pair<int, int>> markedPixels(const std::vector<std::uint8_t>& mask, int width) {
  std::set<std::pair<int, int>> out;
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) out.insert({int(i % std::size_t(width)), int(i / std::size_t(width))});
  return out;
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

}  // namespace

// ---- chamferDistance34 ------------------------------------------------------

TEST(ChamferDistance34, EqualsBruteForceOnRandomFeatureSets) {
  std::mt19937 rng(20240611);
  const std::pair<int, int> sizes[] = {{1, 1}, {1, 9}, {9, 1}, {2, 2}, {5, 3}, {3, 7}, {17, 13}, {40, 31}, {64, 48}};
  int cases = 0;
  for (const auto& [w, h] : sizes)
    for (double density : {0.003, 0.03, 0.3, 0.9})
      for (int trial = 0; trial < 3; ++trial) {
        const auto mask = randomMask(w, h, density, rng);
        const auto d = chamferDistance34(mask, w, h);
        const auto expected = bruteForceChamfer(mask, w, h);
        ASSERT_EQ(d.size(), expected.size());
        for (std::size_t i = 0; i < d.size(); ++i)
          ASSERT_EQ(d[i], expected[i]) << w << "x" << h << " density " << density << " pixel " << i;
        ++cases;
      }
  EXPECT_EQ(cases, 9 * 4 * 3);
}

TEST(ChamferDistance34, OnePointByHand) {
  // A feature at (2, 1) of a 5×3 image: axial steps cost 1, diagonal 4/3.
  std::vector<std::uint8_t> mask(15, 0);
  mask[1 * 5 + 2] = 1;
  const auto d = chamferDistance34(mask, 5, 3);
  const float a = float(7.0 / 3), b = float(4.0 / 3);  // diagonal + axial; one diagonal
  const std::vector<float> expected = {
      a, b, 1, b, a,  //
      2, 1, 0, 1, 2,  //
      a, b, 1, b, a,
  };
  EXPECT_EQ(d, expected);
  // 1 × n: distances along the line.
  EXPECT_EQ(chamferDistance34({0, 0, 1, 0}, 4, 1), (std::vector<float>{2, 1, 0, 1}));
  EXPECT_EQ(chamferDistance34({1, 0, 0}, 1, 3), (std::vector<float>{0, 1, 2}));
  EXPECT_EQ(chamferDistance34({7}, 1, 1), (std::vector<float>{0}));  // any nonzero byte is a feature
}

TEST(ChamferDistance34, NoFeaturesIsInfiniteAllFeaturesIsZero) {
  for (const auto& [w, h] : {std::pair{1, 1}, {1, 6}, {6, 1}, {23, 17}}) {
    const std::size_t n = std::size_t(w) * std::size_t(h);
    const auto none = chamferDistance34(std::vector<std::uint8_t>(n, 0), w, h);
    EXPECT_TRUE(std::all_of(none.begin(), none.end(), [](float v) { return std::isinf(v) && v > 0; })) << w << "x" << h;
    const auto all = chamferDistance34(std::vector<std::uint8_t>(n, 1), w, h);
    EXPECT_TRUE(std::all_of(all.begin(), all.end(), [](float v) { return v == 0; })) << w << "x" << h;
  }
}

TEST(ChamferDistance34, BadSizesAreParameterErrors) {
  expectParameterError([] { chamferDistance34({1, 0, 0}, 2, 2); }, "features");
  expectParameterError([] { chamferDistance34({}, 0, 0); }, "image size");
  expectParameterError([] { chamferDistance34({1}, -1, -1); }, "image size");
}

// ---- featureField, coherenceWeights, featureMaps ---------------------------

TEST(FeatureField, HandComputedPixels) {
  // w = 0.2, σ = 7: v = exp(−(0.2 d)² / 98).
  const std::vector<float> d = {0, 10, 35, 8.2424f / 0.2f, kInf};
  const auto v = featureField(d, 0.2, 7);
  ASSERT_EQ(v.size(), d.size());
  EXPECT_EQ(v[0], 1.0f);
  EXPECT_NEAR(v[1], std::exp(-4.0 / 98), 1e-7);  // (0.2 · 10)² = 4
  EXPECT_NEAR(v[2], std::exp(-0.5), 1e-7);       // w d = σ
  EXPECT_NEAR(v[3], 0.5, 1e-4);                  // w d = σ √(2 ln 2) = 8.2424
  EXPECT_EQ(v[4], 0.0f);                         // no feature anywhere
  // Only σ / w matters.
  EXPECT_EQ(featureField({12}, 0.1, 3.5)[0], featureField({12}, 0.2, 7)[0]);
  EXPECT_TRUE(featureField({}, 0.2, 7).empty());
}

TEST(CoherenceWeights, LinearInV) {
  const auto k = coherenceWeights({1, 0, 0.5f, 0.25f}, 0.5, 25);
  EXPECT_EQ(k, (std::vector<float>{0.5f, 25, 12.75f, 18.875f}));
  EXPECT_EQ(coherenceWeights({0.3f}, 4, 4), (std::vector<float>{4}));  // a global κ
  EXPECT_EQ(coherenceWeights({0.3f}, 0, 0), (std::vector<float>{0}));
}

TEST(FeatureMaps, ChainsTheThreeMaps) {
  std::mt19937 rng(7);
  const auto mask = randomMask(31, 19, 0.01, rng);
  const FeatureFieldParameters p;
  const FeatureMaps maps = featureMaps(mask, 31, 19, p);
  EXPECT_EQ(maps.distance, chamferDistance34(mask, 31, 19));
  EXPECT_EQ(maps.v, featureField(maps.distance, p.w, p.sigma));
  EXPECT_EQ(maps.kappa, coherenceWeights(maps.v, p.kappaNear, p.kappaFar));
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) {
      EXPECT_EQ(maps.v[i], 1.0f);
      EXPECT_EQ(maps.kappa[i], float(p.kappaNear));
    }
  // Defaults (SPEC §6): w in [0.1, 0.3], σ = 7, κ_near < κ_far.
  EXPECT_GE(p.w, 0.1);
  EXPECT_LE(p.w, 0.3);
  EXPECT_EQ(p.sigma, 7);
  EXPECT_LT(p.kappaNear, p.kappaFar);
  EXPECT_NO_THROW(validate(p));
}

TEST(FeatureField, BadParametersAreParameterErrors) {
  for (double w : {0.0, 0.009, 10.5, -1.0, kNaN}) expectParameterError([w] { featureField({1}, w, 7); }, ": w ");
  for (double s : {0.0, -2.0, 100.5, kNaN, double(kInf)})
    expectParameterError([s] { featureField({1}, 0.2, s); }, ": sigma ");
  expectParameterError([] { featureField({1, -1}, 0.2, 7); }, "distance[1]");
  expectParameterError([] { featureField({float(kNaN)}, 0.2, 7); }, "distance[0]");

  expectParameterError([] { coherenceWeights({0.5f}, -0.1, 25); }, "kappaNear");
  expectParameterError([] { coherenceWeights({0.5f}, kNaN, 25); }, "kappaNear");
  expectParameterError([] { coherenceWeights({0.5f}, 5, 4); }, "kappaFar");
  expectParameterError([] { coherenceWeights({0.5f}, 0.5, 1001); }, "kappaFar");
  expectParameterError([] { coherenceWeights({0.5f}, 0.5, kNaN); }, "kappaFar");
  expectParameterError([] { coherenceWeights({0.5f, 1.5f}, 0.5, 25); }, "v[1]");
  expectParameterError([] { coherenceWeights({float(kNaN)}, 0.5, 25); }, "v[0]");

  const auto bad = [](auto set) {
    FeatureFieldParameters p;
    set(p);
    return [p] { validate(p); };
  };
  expectParameterError(bad([](FeatureFieldParameters& p) { p.w = 0; }), ": w ");
  expectParameterError(bad([](FeatureFieldParameters& p) { p.w = 11; }), ": w ");
  expectParameterError(bad([](FeatureFieldParameters& p) { p.sigma = 0; }), ": sigma ");
  expectParameterError(bad([](FeatureFieldParameters& p) { p.sigma = kNaN; }), ": sigma ");
  expectParameterError(bad([](FeatureFieldParameters& p) { p.kappaNear = -1; }), "kappaNear");
  expectParameterError(bad([](FeatureFieldParameters& p) { p.kappaFar = 0.1; }), "kappaFar");
  expectParameterError(bad([](FeatureFieldParameters& p) { p.kappaFar = 2000; }), "kappaFar");
  FeatureFieldParameters p;
  p.sigma = -1;
  expectParameterError([&] { featureMaps({1}, 1, 1, p); }, ": sigma ");
}

// ---- cannyFeaturePoints -----------------------------------------------------

TEST(CannyFeaturePoints, FindsTheOutlineOfADisk) {
  const int w = 128, h = 120;
  const double cx = 63.7, cy = 58.4, r = 31;
  const FloatImage im = diskImage(w, h, cx, cy, r);
  struct Setting {
    double low, high, blur;
  };
  for (const Setting s : {Setting{0, 0, 1.5}, Setting{20, 40, 1.5}, Setting{0, 0, 0}, Setting{10, 30, 3}}) {
    const auto mask = cannyFeaturePoints(im, s.low, s.high, s.blur);
    ASSERT_EQ(mask.size(), std::size_t(w * h));
    const auto pixels = markedPixels(mask, w);
    ASSERT_FALSE(pixels.empty());
    // Nothing far from the circle...
    for (const auto& [x, y] : pixels) {
      const double off = std::hypot(x + 0.5 - cx, y + 0.5 - cy) - r;
      EXPECT_LE(std::abs(off), 1.5) << "pixel " << x << "," << y << " low " << s.low << " high " << s.high;
    }
    // ...and all of it found: a feature pixel within 1.5 px of every point of it.
    for (int degree = 0; degree < 360; ++degree) {
      const double a = degree * M_PI / 180, px = cx + r * std::cos(a), py = cy + r * std::sin(a);
      double nearest = 1e9;
      for (const auto& [x, y] : pixels) nearest = std::min(nearest, std::hypot(x + 0.5 - px, y + 0.5 - py));
      EXPECT_LE(nearest, 1.5) << "no feature near angle " << degree << " low " << s.low << " high " << s.high;
    }
    for (std::uint8_t m : mask) EXPECT_LE(m, 1);
  }
}

TEST(CannyFeaturePoints, ThresholdsAreInGreyLevels) {
  // A sharp vertical step from grey 100 to grey 140, unblurred: g = 40.
  FloatImage im(16, 8, 1);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x) im.at(x, y) = (x < 8 ? 100 : 140) / 255.0f;
  const auto count = [&](double low, double high) {
    const auto m = cannyFeaturePoints(im, low, high, 0);
    return std::count(m.begin(), m.end(), 1);
  };
  EXPECT_EQ(count(20, 39), 8);  // one column of the two beside the step
  EXPECT_EQ(count(20, 40), 0);  // Canny starts edges above high
  EXPECT_EQ(count(0, 0), 8);    // automatic: Otsu splits 0 from 40
}

TEST(CannyFeaturePoints, FlatAndTinyImagesHaveNoFeatures) {
  // Noise of up to 6 grey levels: g stays below the automatic threshold's floor.
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> level(0, 6);
  FloatImage flat(40, 30, 1);
  for (float& s : flat.data) s = float(120 + level(rng)) / 255.0f;
  auto m = cannyFeaturePoints(flat, 0, 0, 0);
  EXPECT_EQ(std::count(m.begin(), m.end(), 1), 0);  // the automatic high threshold's floor
  FloatImage one(1, 1, 3);
  m = cannyFeaturePoints(one, 0, 0, 2);
  EXPECT_EQ(m, std::vector<std::uint8_t>{0});
  FloatImage oddSamples(3, 2, 1);
  oddSamples.data = {float(kNaN), 2.0f, -1.0f, 0.5f, kInf, 0.0f};  // clamped, NaN as 0
  m = cannyFeaturePoints(oddSamples, 0, 0, 0);
  EXPECT_EQ(m.size(), 6u);
}

TEST(CannyFeaturePoints, BadParametersAreParameterErrors) {
  const FloatImage im(8, 8, 1);
  expectParameterError([&] { cannyFeaturePoints(im, 0, 0, -1); }, "blurSigma");
  expectParameterError([&] { cannyFeaturePoints(im, 0, 0, kNaN); }, "blurSigma");
  expectParameterError([&] { cannyFeaturePoints(im, -1, 10, 1); }, ": low ");
  expectParameterError([&] { cannyFeaturePoints(im, 10, 256, 1); }, ": high ");
  expectParameterError([&] { cannyFeaturePoints(im, kNaN, 10, 1); }, ": low ");
  expectParameterError([&] { cannyFeaturePoints(im, 30, 20, 1); }, "low must not exceed high");
  expectParameterError([] { cannyFeaturePoints(FloatImage(), 0, 0, 1); }, "cannyFeaturePoints: image");
  expectParameterError([] { cannyFeaturePoints(FloatImage(4, 4, 2), 0, 0, 1); }, "cannyFeaturePoints: image");
  FloatImage shortData(4, 4, 3);
  shortData.data.resize(10);
  expectParameterError([&] { cannyFeaturePoints(shortData, 0, 0, 1); }, "cannyFeaturePoints: image");
}

// ---- rasterizeFeatureLines --------------------------------------------------

TEST(RasterizeFeatureLines, MarksADiagonalLinesPixelsExactly) {
  const int w = 8, h = 6;
  std::vector<std::uint8_t> mask(w * h, 0);
  // 45° through pixel corners: straight on diagonally, the side pixels untouched.
  rasterizeFeatureLines(mask, w, h, {{{0.5, 0.5}, {4.5, 4.5}}});
  EXPECT_EQ(markedPixels(mask, w), (std::set<std::pair<int, int>>{{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}}));
  // Slope 1/2 from (0.5, 0.5) to (6.5, 3.5): y = 0.5 + (x − 0.5) / 2 crosses
  // x = 1 … 6 at y = 0.75, 1.25, 1.75, 2.25, 2.75, 3.25 and y = 1, 2, 3 at
  // x = 1.5, 3.5, 5.5.
  std::fill(mask.begin(), mask.end(), 0);
  rasterizeFeatureLines(mask, w, h, {{{0.5, 0.5}, {6.5, 3.5}}});
  EXPECT_EQ(
      markedPixels(mask, w),
      (std::set<std::pair<int, int>>{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {3, 1}, {3, 2}, {4, 2}, {5, 2}, {5, 3}, {6, 3}}));
  // The same line backwards marks the same pixels; a polyline joins its segments.
  std::fill(mask.begin(), mask.end(), 0);
  rasterizeFeatureLines(mask, w, h, {{{6.5, 3.5}, {3.5, 2.0}, {0.5, 0.5}}});
  EXPECT_EQ(markedPixels(mask, w).size(), 10u);
  // Anti-diagonal, up and to the right, from inside pixels rather than centres.
  std::fill(mask.begin(), mask.end(), 0);
  rasterizeFeatureLines(mask, w, h, {{{1.2, 4.9}, {3.7, 2.1}}});
  // Crossings in order: x = 2 at y = 4.004, y = 4 at x = 2.0036, y = 3 at
  // x = 2.896, x = 3 at y = 2.884.
  EXPECT_EQ(markedPixels(mask, w), (std::set<std::pair<int, int>>{{1, 4}, {2, 4}, {2, 3}, {2, 2}, {3, 2}}));
}

TEST(RasterizeFeatureLines, ClipsOffImageParts) {
  const int w = 8, h = 5;
  std::vector<std::uint8_t> mask(w * h, 0);
  rasterizeFeatureLines(mask, w, h, {{{-5, 2.5}, {20, 2.5}}});
  std::set<std::pair<int, int>> row;
  for (int x = 0; x < w; ++x) row.insert({x, 2});
  EXPECT_EQ(markedPixels(mask, w), row);

  std::fill(mask.begin(), mask.end(), 0);
  rasterizeFeatureLines(mask, w, h,
                        {{{-3, -3}, {-1, 10}},            // left of the image
                         {{0, -1}, {30, -0.5}},           // above it
                         {{8, 0.5}, {8, 4.5}},            // along its right edge x = width (outside)
                         {{9.5, 1.5}},                    // one point outside
                         {{-1e300, 1.5}, {-1e299, 2}}});  // far away
  EXPECT_TRUE(markedPixels(mask, w).empty());

  std::fill(mask.begin(), mask.end(), 0);
  rasterizeFeatureLines(mask, w, h, {{{-2.5, -2.5}, {2.5, 2.5}}, {{6.5, 3.5}, {6.5, 1e9}}});
  EXPECT_EQ(markedPixels(mask, w), (std::set<std::pair<int, int>>{{0, 0}, {1, 1}, {2, 2}, {6, 3}, {6, 4}}));

  // Huge but finite coordinates across the image still give the row.
  std::fill(mask.begin(), mask.end(), 0);
  rasterizeFeatureLines(mask, w, h, {{{-1e300, 0.5}, {1e300, 0.5}}});
  EXPECT_EQ(std::count(mask.begin(), mask.end(), 1), w);
}

TEST(RasterizeFeatureLines, MarksThePixelsRandomSegmentsCross) {
  // Against dense sampling (every 0.002 px): a marked pixel has a sample in
  // its square grown by 0.01 px; an unmarked one none in it shrunk by 0.01.
  const int w = 20, h = 15;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-6, w + 6), y(-6, h + 6);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 a{x(rng), y(rng)}, b{x(rng), y(rng)};
    std::vector<std::uint8_t> mask(w * h, 0);
    rasterizeFeatureLines(mask, w, h, {{a, b}});
    const int samples = int(std::ceil(norm(b - a) / 0.002)) + 1;
    std::vector<std::uint8_t> near(w * h, 0), inside(w * h, 0);
    for (int k = 0; k <= samples; ++k) {
      const Vec2 p = a + (b - a) * (double(k) / samples);
      for (int j = int(std::floor(p.y - 0.01)); j <= int(std::floor(p.y + 0.01)); ++j)
        for (int i = int(std::floor(p.x - 0.01)); i <= int(std::floor(p.x + 0.01)); ++i) {
          if (i < 0 || j < 0 || i >= w || j >= h) continue;
          near[std::size_t(j * w + i)] = 1;
          if (p.x > i + 0.01 && p.x < i + 0.99 && p.y > j + 0.01 && p.y < j + 0.99) inside[std::size_t(j * w + i)] = 1;
        }
    }
    for (int i = 0; i < w * h; ++i) {
      if (mask[std::size_t(i)])
        EXPECT_TRUE(near[std::size_t(i)]) << "trial " << trial << " pixel " << i;
      else
        EXPECT_FALSE(inside[std::size_t(i)]) << "trial " << trial << " pixel " << i;
    }
  }
}

TEST(RasterizeFeatureLines, NonFinitePointsBreakTheLine) {
  const int w = 6, h = 6;
  const double nan = kNaN, inf = kInf;
  std::vector<std::uint8_t> mask(w * h, 0);
  mask[5 * w + 5] = 1;  // already set: stays set
  rasterizeFeatureLines(
      mask, w, h, {{{0.5, 0.5}, {nan, 3}, {3.5, 3.5}, {3.5, 4.5}, {inf, 1}, {nan, nan}, {0.5, 5.5}}, {{2.5, 0.5}}, {}});
  EXPECT_EQ(markedPixels(mask, w), (std::set<std::pair<int, int>>{{0, 0}, {3, 3}, {3, 4}, {0, 5}, {2, 0}, {5, 5}}));
}

TEST(RasterizeFeatureLines, BadMaskIsParameterError) {
  std::vector<std::uint8_t> mask(10);
  expectParameterError([&] { rasterizeFeatureLines(mask, 4, 4, {}); }, "mask");
  expectParameterError([&] { rasterizeFeatureLines(mask, 0, 10, {}); }, "image size");
}

TEST(FeatureLinesAsFeatures, DistanceFromAPaintedLine) {
  // A horizontal line on row 3 of a 9×9 mask: d is the row distance.
  const int n = 9;
  std::vector<std::uint8_t> mask(n * n, 0);
  rasterizeFeatureLines(mask, n, n, {{{0.2, 3.5}, {8.9, 3.5}}});
  const auto d = chamferDistance34(mask, n, n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) EXPECT_EQ(d[std::size_t(y * n + x)], float(std::abs(y - 3)));
}

// ---- thread-count independence ----------------------------------------------

TEST(FeatureFieldThreads, SameBytesOnOneThreadAndMany) {
  std::mt19937 rng(99);
  const int w = 403, h = 317;  // several chunks of the elementwise passes
  const auto mask = randomMask(w, h, 0.0005, rng);
  const FloatImage disk = diskImage(300, 260, 140.3, 131.9, 90);
  FeatureFieldParameters p;
  FeatureMaps one, many;
  std::vector<std::uint8_t> cannyOne, cannyMany;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = featureMaps(mask, w, h, p);
    cannyOne = cannyFeaturePoints(disk, 0, 0, 2);
  }
  many = featureMaps(mask, w, h, p);
  cannyMany = cannyFeaturePoints(disk, 0, 0, 2);
  EXPECT_TRUE(sameBytes(one.distance, many.distance));
  EXPECT_TRUE(sameBytes(one.v, many.v));
  EXPECT_TRUE(sameBytes(one.kappa, many.kappa));
  EXPECT_TRUE(sameBytes(cannyOne, cannyMany));
  EXPECT_GT(std::count(cannyOne.begin(), cannyOne.end(), 1), 500);
}

// Image analogies (SPEC §6, analogy.h): the identity analogy, translation,
// a learned filter against its ground truth, determinism over threads, and
// bad input.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <tuple>

#include "photic/core/error.h"
#include "photic/synthesis/analogy.h"
#include "photic/synthesis/feature_field.h"
#include "photic/synthesis/quilting.h"
#include "photic/synthesis/pyramid.h"
#include "synthesis_fixtures.h"

using namespace photic;
using namespace photic::test;

TEST(GaussianPyramid, SizesAndConstantImages) {
  FloatImage im(37, 20, 3);
  for (float& v : im.data) v = 0.25f;
  const std::vector<FloatImage> p = gaussianPyramid(im, 4);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[1].width, 19);
  EXPECT_EQ(p[1].height, 10);
  EXPECT_EQ(p[3].width, 5);
  EXPECT_EQ(p[3].height, 3);
  for (float v : p[3].data) EXPECT_FLOAT_EQ(v, 0.25f);  // the kernel sums to 1
  EXPECT_EQ(maximumLevels(37, 20), 5);                   // 20 → 10 → 5 → 3 → 2 → 1 is six halvings of 37, five of 20
  EXPECT_THROW(gaussianPyramid(im, 6), ParameterError);
  EXPECT_EQ(automaticLevels(512, 512), 5);
  EXPECT_EQ(automaticLevels(40, 300), 1);
}

// With B = A every pixel finds itself: the ANN gives an exact match for the
// first pixels and coherence continues it, so B′ is A′.
TEST(ImageAnalogy, IdentityAnalogyReproducesTheExample) {
  const FloatImage a = noiseImage(96, 80, 1, 7), ap = embossed(a);
  const AnalogyResult r = imageAnalogy(a, ap, a, AnalogyParameters{});
  ASSERT_EQ(r.bPrime.width, a.width);
  std::size_t exact = 0;
  for (std::size_t i = 0; i < r.source.size(); ++i) exact += r.source[i] == std::int32_t(i);
  std::printf("identity analogy: %zu of %zu pixels from their own place; %zu coherent\n", exact, r.source.size(),
              r.stats.coherent);
  EXPECT_GE(double(exact), 0.99 * double(r.source.size()));
}

// A translated B gives the translated A′ away from the borders: by an even
// shift with two levels (the coarse level then shifts by whole pixels too),
// and by an odd one on one level.
TEST(ImageAnalogy, TranslatedSourceGivesTheTranslatedExample) {
  const FloatImage big = noiseImage(120, 100, 1, 11), bigP = embossed(big);
  const FloatImage a = crop(big, 0, 0, 96, 80), ap = crop(bigP, 0, 0, 96, 80);
  for (const auto [sx, sy, levels] : {std::tuple{8, 6, 2}, std::tuple{9, 5, 1}}) {
    const FloatImage b = crop(big, sx, sy, 96, 80);
    AnalogyParameters p;
    p.levels = levels;
    const AnalogyResult r = imageAnalogy(a, ap, b, p);
    std::size_t inside = 0, right = 0;
    for (int y = 8; y < 80 - sy - 8; ++y)
      for (int x = 8; x < 96 - sx - 8; ++x) {
        ++inside;
        right += r.source[std::size_t(y) * 96 + std::size_t(x)] == std::int32_t((y + sy) * 96 + (x + sx));
      }
    std::printf("translated by (%d, %d), %d levels: %zu of %zu interior pixels from the translated place\n", sx, sy,
                levels, right, inside);
    EXPECT_GE(double(right), 0.95 * double(inside));
  }
}

// Hertzmann's learned filter: A′ = F(A), B another image, truth F(B).
TEST(ImageAnalogy, LearnsAFilterFromOneExample) {
  const FloatImage a = noiseImage(96, 96, 1, 3), b = noiseImage(96, 96, 1, 4);
  const FloatImage ap = embossed(a), truth = embossed(b);
  const AnalogyResult r = imageAnalogy(a, ap, b, AnalogyParameters{});
  const double learned = psnr(r.bPrime, truth), unfiltered = psnr(b, truth);
  std::printf("learned emboss: PSNR %.2f dB against F(B); B itself %.2f dB\n", learned, unfiltered);
  EXPECT_GT(learned, unfiltered + 5);
}

// The dissertation's claim on a learned filter: near features (a band of
// 3 px round Canny edges of B) the feature-guided result is not worse than
// plain image analogies (global κ, plain L2); PSNR against the truth F(B),
// with image quilting's beside them.
TEST(ImageAnalogy, FeatureGuidedIsNotWorseNearFeatures) {
  const FloatImage a = noiseImage(128, 128, 1, 21), b = noiseImage(128, 128, 1, 22);
  const FloatImage ap = embossed(a), truth = embossed(b);
  const std::vector<std::uint8_t> edges = cannyFeaturePoints(b, 0, 0, 1.0);
  FeatureFieldParameters f;
  f.w = 0.2 * 1024 / 128;
  FeatureMaps maps = featureMaps(edges, b.width, b.height, f);
  const std::vector<float> distance = maps.distance;
  const FeatureGuide guide{std::move(maps.v), std::move(maps.kappa)};
  const AnalogyResult plain = imageAnalogy(a, ap, b, AnalogyParameters{});
  const AnalogyResult guided = imageAnalogy(a, ap, b, AnalogyParameters{}, &guide);
  const auto band = [&](int x, int y) { return distance[std::size_t(y) * 128 + std::size_t(x)] <= 3; };
  const double nearPlain = psnr(plain.bPrime, truth, band), nearGuided = psnr(guided.bPrime, truth, band);
  QuiltingParameters q;
  q.patch = 12;
  const FloatImage quilt = imageQuilting(a, ap, b, q);
  std::printf("PSNR against F(B), near features / whole image: analogy %.2f / %.2f dB, feature-guided %.2f / %.2f dB, "
              "quilting %.2f / %.2f dB\n",
              nearPlain, psnr(plain.bPrime, truth), nearGuided, psnr(guided.bPrime, truth), psnr(quilt, truth, band),
              psnr(quilt, truth));
  EXPECT_GE(nearGuided, nearPlain);
}

TEST(ImageAnalogy, DeterministicAndTheSameOnOneThread) {
  const FloatImage a = noiseImage(64, 64, 3, 5), b = noiseImage(70, 60, 3, 6), ap = embossed(a);
  FeatureGuide guide;
  for (int i = 0; i < 70 * 60; ++i) {
    guide.v.push_back(float((i % 70) / 69.0));
    guide.kappa.push_back(float(25 - 24.5 * guide.v.back()));
  }
  const AnalogyResult two = imageAnalogy(a, ap, b, AnalogyParameters{}, &guide);
  AnalogyResult one;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = imageAnalogy(a, ap, b, AnalogyParameters{}, &guide);
  }
  EXPECT_EQ(one.source, two.source);
  EXPECT_EQ(one.bPrime.data, two.bPrime.data);
  EXPECT_EQ(two.bPrime.channels, 3);
}

TEST(ImageAnalogy, BadInputIsNamed) {
  const FloatImage a = noiseImage(32, 32, 1, 1), b = noiseImage(40, 40, 1, 2);
  const FloatImage wrong = noiseImage(31, 32, 1, 1);
  const auto message = [](auto&& f) {
    try {
      f();
    } catch (const ParameterError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] { imageAnalogy(a, wrong, b, {}); }).find("A' is 31 x 32"), std::string::npos);
  AnalogyParameters p;
  p.levels = 7;
  EXPECT_NE(message([&] { imageAnalogy(a, a, b, p); }).find("levels"), std::string::npos);
  p = {};
  p.neighbourhood = 4;
  EXPECT_NE(message([&] { imageAnalogy(a, a, b, p); }).find("neighbourhood"), std::string::npos);
  EXPECT_NE(message([&] { imageAnalogy(FloatImage{}, a, b, {}); }).find("image A is empty"), std::string::npos);
  FeatureGuide g;
  g.v.assign(10, 0.5f), g.kappa.assign(10, 1.0f);
  EXPECT_NE(message([&] { imageAnalogy(a, a, b, {}, &g); }).find("feature guide"), std::string::npos);
}

TEST(ImageAnalogy, ProgressCanCancel) {
  const FloatImage a = noiseImage(48, 48, 1, 1);
  int calls = 0;
  const std::function<bool(double)> stop = [&](double f) {
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
    return ++calls < 5;
  };
  const AnalogyResult r = imageAnalogy(a, a, a, {}, nullptr, &stop);
  EXPECT_TRUE(r.stats.cancelled);
  EXPECT_TRUE(r.bPrime.empty());
  EXPECT_EQ(calls, 5);
}

// Image quilting (SPEC §6 baseline): B = A gives back A′, a learned colour
// map beats both the unfiltered B and a random-block quilt, the same bytes at
// one and two threads, and bad parameters name their field.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <set>
#include <string>
#include <tuple>

#include "photic/core/error.h"
#include "photic/synthesis/quilting.h"

using namespace photic;

namespace {

// A grey test image in [0, 1]: a tone ramp, discs of other tones and fine
// noise, so that every block of it is different from every other one.
FloatImage texture(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  struct Disc {
    float x, y, r, tone;
  };
  std::vector<Disc> discs;
  for (int i = 0; i < 10; ++i) discs.push_back({u(rng) * w, u(rng) * h, 4 + u(rng) * w / 5.0f, u(rng)});
  FloatImage im(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float v = 0.02f + 0.96f * (float(x) / w * 0.5f + float(y) / h * 0.5f);
      for (const Disc& d : discs)
        if (std::hypot(x - d.x, y - d.y) < d.r) v = d.tone;
      im.at(x, y) = std::clamp(v + (u(rng) - 0.5f) * 0.08f, 0.0f, 1.0f);
    }
  return im;
}

// The learned filter F: a non-monotone colour map of the grey tone (a warm
// ink whose blue channel peaks in the mid-tones), so that B itself is far
// from F(B) and only a filter learned from A : A′ gets close.
FloatImage colourMap(const FloatImage& g) {
  FloatImage out(g.width, g.height, 3);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const float t = g.at(x, y);
      out.at(x, y, 0) = std::sqrt(t);
      out.at(x, y, 1) = t * t;
      out.at(x, y, 2) = 4 * t * (1 - t);
    }
  return out;
}

FloatImage asColour(const FloatImage& g) {
  FloatImage out(g.width, g.height, 3);
  for (std::size_t i = 0; i < g.data.size(); ++i)
    for (int c = 0; c < 3; ++c) out.data[3 * i + std::size_t(c)] = g.data[i];
  return out;
}

double meanAbsoluteError(const FloatImage& x, const FloatImage& y) {
  double s = 0;
  for (std::size_t i = 0; i < x.data.size(); ++i) s += std::abs(double(x.data[i]) - y.data[i]);
  return s / double(x.data.size());
}

double psnr(const FloatImage& x, const FloatImage& y) {
  double s = 0;
  for (std::size_t i = 0; i < x.data.size(); ++i) s += std::pow(double(x.data[i]) - y.data[i], 2);
  return 10 * std::log10(1.0 / std::max(1e-12, s / double(x.data.size())));
}

std::string errorOf(const FloatImage& a, const FloatImage& ap, const FloatImage& b, const QuiltingParameters& p) {
  try {
    imageQuilting(a, ap, b, p);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// B = A: the matching block of A′ has error exactly 0 (correspondence and
// overlaps alike), and (1 + tolerance) · 0 admits no other block, because
// every other block of the noisy texture differs somewhere. So B′ is A′ to
// the bit, for the defaults, for correspondence weight 1 and tolerance 0,
// and for several passes: the bound 1e-6 only allows float noise.
TEST(Quilting, BEqualsAReproducesAPrime) {
  const FloatImage a = texture(70, 58, 3);
  const FloatImage aPrime = colourMap(a);
  QuiltingParameters exact;
  exact.patch = 12;
  exact.alpha = 1;
  exact.tolerance = 0;
  EXPECT_LE(meanAbsoluteError(imageQuilting(a, aPrime, a, exact), aPrime), 1e-6);
  QuiltingParameters defaults;
  defaults.patch = 12;
  EXPECT_LE(meanAbsoluteError(imageQuilting(a, aPrime, a, defaults), aPrime), 1e-6);
  QuiltingParameters passes = defaults;
  passes.iterations = 3;
  EXPECT_LE(meanAbsoluteError(imageQuilting(a, aPrime, a, passes), aPrime), 1e-6);
}

// A : A′ with A′ = F(A), B another image of the same kind: B′ should be
// close to F(B), clearly closer than B (unfiltered) and than a quilt of
// random blocks (alpha 0 and an unbounded tolerance: any block is as good).
TEST(Quilting, LearnsAColourMap) {
  const FloatImage a = texture(96, 96, 11), b = texture(96, 80, 12);
  const FloatImage aPrime = colourMap(a), truth = colourMap(b);
  QuiltingParameters p;
  p.patch = 8;
  p.alpha = 0.8;
  const FloatImage quilt = imageQuilting(a, aPrime, b, p);
  ASSERT_EQ(quilt.width, b.width);
  ASSERT_EQ(quilt.height, b.height);
  ASSERT_EQ(quilt.channels, 3);
  QuiltingParameters random = p;
  random.alpha = 0;
  random.tolerance = 1e12;
  const double learned = psnr(quilt, truth), unfiltered = psnr(asColour(b), truth),
               randomBlocks = psnr(imageQuilting(a, aPrime, b, random), truth);
  std::printf("[ quilting ] colour map PSNR: quilting %.2f dB, unfiltered B %.2f dB, random blocks %.2f dB\n", learned,
              unfiltered, randomBlocks);
  EXPECT_GT(learned, unfiltered + 6);
  EXPECT_GT(learned, randomBlocks + 6);
  EXPECT_GT(learned, 17);
  // Quilting copies samples and never blends: every pixel of B′ is a pixel of A′.
  std::set<std::tuple<float, float, float>> colours;
  for (std::size_t i = 0; i < aPrime.data.size(); i += 3)
    colours.insert({aPrime.data[i], aPrime.data[i + 1], aPrime.data[i + 2]});
  for (std::size_t i = 0; i < quilt.data.size(); i += 3)
    ASSERT_TRUE(colours.count({quilt.data[i], quilt.data[i + 1], quilt.data[i + 2]})) << "sample " << i / 3;
}

// The same seed gives the same bytes with one thread and with two, for a
// single pass and for the iterated schedule; another seed gives another quilt.
TEST(Quilting, SameBytesAtAnyThreadCount) {
  const FloatImage a = texture(64, 64, 5), b = texture(72, 60, 6);
  const FloatImage aPrime = colourMap(a);
  for (int iterations : {1, 2}) {
    QuiltingParameters p;
    p.patch = 10;
    p.iterations = iterations;
    p.tolerance = 0.3;
    p.seed = 42;
    FloatImage one, two;
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
      one = imageQuilting(a, aPrime, b, p);
    }
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
      two = imageQuilting(a, aPrime, b, p);
    }
    ASSERT_EQ(one.data.size(), two.data.size());
    EXPECT_EQ(std::memcmp(one.data.data(), two.data.data(), one.data.size() * sizeof(float)), 0)
        << "iterations " << iterations;
    p.seed = 43;
    const FloatImage other = imageQuilting(a, aPrime, b, p);
    EXPECT_NE(std::memcmp(one.data.data(), other.data.data(), one.data.size() * sizeof(float)), 0);
  }
}

TEST(Quilting, BadParametersNameTheField) {
  const FloatImage a = texture(32, 32, 1), aPrime = colourMap(a), b = texture(20, 20, 2);
  const auto refused = [&](QuiltingParameters p, const char* field) {
    const std::string message = errorOf(a, aPrime, b, p);
    EXPECT_NE(message.find(field), std::string::npos) << "'" << message << "' should name " << field;
  };
  QuiltingParameters p;
  p.patch = 3;
  refused(p, "patch");
  p = {};
  p.overlap = 12;  // = patch / 2
  refused(p, "overlap");
  p.overlap = -1;
  refused(p, "overlap");
  p = {};
  p.alpha = 1.5;
  refused(p, "alpha");
  p.alpha = std::nan("");
  refused(p, "alpha");
  p = {};
  p.iterations = 0;
  refused(p, "iterations");
  p.iterations = 6;
  refused(p, "iterations");
  p = {};
  p.tolerance = -0.1;
  refused(p, "tolerance");
  p = {};
  p.patch = 40;  // larger than A′
  refused(p, "patch");
  // Images: sizes and channels.
  const QuiltingParameters ok;
  EXPECT_NE(errorOf(texture(31, 32, 1), aPrime, b, ok).find("a is 31x32"), std::string::npos);
  EXPECT_NE(errorOf(a, FloatImage(32, 32, 2), b, ok).find("aPrime has 2 channels"), std::string::npos);
  EXPECT_NE(errorOf(a, aPrime, FloatImage(), ok).find("b is empty"), std::string::npos);
  FloatImage broken = a;
  broken.data.pop_back();
  EXPECT_NE(errorOf(broken, aPrime, b, ok).find("a holds"), std::string::npos);
  // One line each.
  EXPECT_EQ(errorOf(a, aPrime, b, p).find('\n'), std::string::npos);
  // Accepted edges of the ranges.
  p = {};
  p.patch = 4;
  p.overlap = 1;
  p.iterations = 5;
  p.tolerance = 0;
  EXPECT_EQ(errorOf(a, aPrime, b, p), "");
  // B smaller than one block: a single clipped block.
  const FloatImage tiny = imageQuilting(a, aPrime, texture(10, 7, 4));
  EXPECT_EQ(tiny.width, 10);
  EXPECT_EQ(tiny.height, 7);
  EXPECT_EQ(tiny.channels, 3);
}

// exampleSource (SPEC §6: A from A′ by an edge-preserving smoothing): the
// hatching goes, the tone per block and a step edge stay; OpenCV's domain
// transform, the alternative measured in docs/synthesis.md ("The example source"),
// keeps the strokes; bad parameters name their field.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include "photic/core/error.h"
#include "photic/synthesis/example_source.h"

using namespace photic;

namespace {

// Pencil hatching of two tones, like the tonal art maps of
// shared/styles/hatching-tam: paper 0.95; the top half light (horizontal
// strokes every 5 px), the bottom half dark (strokes every 3 px, crossed by
// vertical ones). Stroke darkness and length vary, seeded.
FloatImage hatched(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  FloatImage im(w, h, 1);
  std::fill(im.data.begin(), im.data.end(), 0.95f);
  const auto stroke = [&](bool horizontal, int at, int from, int to, float ink) {
    for (int t = from; t < to; ++t) {
      float& v = horizontal ? im.at(t, at) : im.at(at, t);
      v = std::min(v, ink);
    }
  };
  for (int y = 0; y < h; y += 1) {
    const bool dark = y >= h / 2;
    if (y % (dark ? 3 : 5) != 0) continue;
    for (int x = 0; x < w;) {
      const int len = 10 + int(u(rng) * 30), gap = int(u(rng) * 4);
      stroke(true, y, x, std::min(w, x + len), 0.1f + 0.3f * u(rng));
      x += len + gap;
    }
  }
  for (int x = 0; x < w; x += 3)
    for (int y = h / 2; y < h;) {
      const int len = 10 + int(u(rng) * 30), gap = int(u(rng) * 4);
      stroke(false, x, y, std::min(h, y + len), 0.1f + 0.3f * u(rng));
      y += len + gap;
    }
  return im;
}

// Mean over pixels at least `margin` from the image border and from row
// `edgeRow` of the 9 × 9 local variance.
double meanLocalVariance(const FloatImage& im, int edgeRow, int margin) {
  double sum = 0;
  int n = 0;
  for (int y = margin; y < im.height - margin; ++y) {
    if (std::abs(y - edgeRow) < margin) continue;
    for (int x = margin; x < im.width - margin; ++x) {
      double s = 0, s2 = 0;
      for (int dy = -4; dy <= 4; ++dy)
        for (int dx = -4; dx <= 4; ++dx) {
          const double v = im.at(x + dx, y + dy);
          s += v;
          s2 += v * v;
        }
      sum += s2 / 81 - (s / 81) * (s / 81);
      ++n;
    }
  }
  return sum / n;
}

double blockMean(const FloatImage& im, int bx, int by, int size) {
  double s = 0;
  for (int y = by; y < by + size; ++y)
    for (int x = bx; x < bx + size; ++x) s += im.at(x, y);
  return s / (size * size);
}

std::string errorOf(const FloatImage& im, const ExampleSourceParameters& p) {
  try {
    exampleSource(im, p);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// On the defaults the hatching's local variance falls by more than 100×
// (measured: docs/synthesis.md ("The example source")), while every 32 × 32 block
// keeps its mean tone within 0.03: diffusion only moves ink around inside
// a tone region, it neither adds nor removes it.
TEST(ExampleSource, RemovesHatchingKeepsTone) {
  const FloatImage aPrime = hatched(128, 128, 7);
  const FloatImage a = exampleSource(aPrime);
  ASSERT_EQ(a.width, 128);
  ASSERT_EQ(a.height, 128);
  ASSERT_EQ(a.channels, 1);
  const double before = meanLocalVariance(aPrime, 64, 8), after = meanLocalVariance(a, 64, 8);
  double worst = 0;
  for (int by = 0; by < 128; by += 32)
    for (int bx = 0; bx < 128; bx += 32)
      worst = std::max(worst, std::abs(blockMean(a, bx, by, 32) - blockMean(aPrime, bx, by, 32)));
  std::printf("[ example source ] hatching: local variance %.5f -> %.6f (/%.1f), worst 32x32 tone change %.4f\n",
              before, after, before / after, worst);
  EXPECT_GT(before / after, 100);
  EXPECT_LT(worst, 0.03);
}

// A clean step from 0.2 to 0.8: the steepest step across the edge after
// smoothing stays above half of the original 0.6 (a Gaussian blur of σ =
// strokeScale would leave 0.6 · 0.13 = 0.08), and the two sides keep their
// tones a few pixels away.
TEST(ExampleSource, KeepsAStepEdgeSharp) {
  FloatImage step(64, 48, 1);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) step.at(x, y) = x < 32 ? 0.2f : 0.8f;
  const FloatImage a = exampleSource(step);
  double steepest = 0;
  for (int x = 0; x + 1 < 64; ++x) steepest = std::max(steepest, double(a.at(x + 1, 24) - a.at(x, 24)));
  std::printf("[ example source ] step edge: steepest step %.3f of 0.6; sides %.3f, %.3f\n", steepest, a.at(26, 24),
              a.at(37, 24));
  EXPECT_GT(steepest, 0.3);
  EXPECT_NEAR(a.at(26, 24), 0.2, 0.02);
  EXPECT_NEAR(a.at(37, 24), 0.8, 0.02);
}

// The alternative the docs reject: cv::edgePreservingFilter sees every
// pencil stroke as an edge and keeps it (the variance falls by less than 2×
// at OpenCV's sigma_r up to 0.8).
TEST(ExampleSource, DomainTransformKeepsStrokes) {
  const FloatImage aPrime = hatched(128, 128, 7);
  ExampleSourceParameters p;
  p.method = ExampleSmoothing::DomainTransform;
  p.sigmaR = 0.8;
  const FloatImage a = exampleSource(aPrime, p);
  ASSERT_EQ(a.channels, 1);
  const double ratio = meanLocalVariance(aPrime, 64, 8) / meanLocalVariance(a, 64, 8);
  std::printf("[ example source ] domain transform (sigma_r 0.8): local variance /%.2f\n", ratio);
  EXPECT_LT(ratio, 2);
  EXPECT_GT(ratio, 1);
}

// One channel of grey and three equal channels flow alike; the same bytes
// at one and two threads.
TEST(ExampleSource, GreyInAnyChannelsAndAnyThreads) {
  const FloatImage grey = hatched(64, 64, 3);
  FloatImage rgb(64, 64, 3);
  for (std::size_t i = 0; i < grey.data.size(); ++i)
    for (int c = 0; c < 3; ++c) rgb.data[3 * i + std::size_t(c)] = grey.data[i];
  FloatImage one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = exampleSource(rgb);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = exampleSource(rgb);
  }
  EXPECT_EQ(std::memcmp(one.data.data(), two.data.data(), one.data.size() * sizeof(float)), 0);
  const FloatImage g = exampleSource(grey);
  double worst = 0;
  for (std::size_t i = 0; i < g.data.size(); ++i)
    for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(one.data[3 * i + std::size_t(c)] - g.data[i])));
  EXPECT_LT(worst, 1e-4);
}

TEST(ExampleSource, BadParametersNameTheField) {
  const FloatImage im = hatched(16, 16, 1);
  const auto refused = [&](const ExampleSourceParameters& p, const char* field) {
    const std::string message = errorOf(im, p);
    EXPECT_NE(message.find(field), std::string::npos) << "'" << message << "' should name " << field;
    EXPECT_EQ(message.find('\n'), std::string::npos);
  };
  ExampleSourceParameters p;
  p.iterations = 0;
  refused(p, "iterations");
  p = {};
  p.timeStep = 0.3;
  refused(p, "timeStep");
  p.timeStep = 0;
  refused(p, "timeStep");
  p = {};
  p.kappa = -1;
  refused(p, "kappa");
  p = {};
  p.strokeScale = std::nan("");
  refused(p, "strokeScale");
  p = {};
  p.sigmaS = 0;
  refused(p, "sigmaS");
  p = {};
  p.sigmaR = 2;
  refused(p, "sigmaR");
  p = {};
  p.method = ExampleSmoothing(7);
  refused(p, "method");
  EXPECT_NE(errorOf(FloatImage(8, 8, 2), {}).find("aPrime has 2 channels"), std::string::npos);
  EXPECT_NE(errorOf(FloatImage(), {}).find("aPrime is empty"), std::string::npos);
}

// The whole strokes stage on drawings whose perceptual strokes are known
// (issue 9): what normalized cuts must and must not join.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "photic/core/error.h"
#include "photic/strokes/strokes.h"

namespace photic {
namespace {

StrokeInputLine line(std::vector<Vec2> points, bool closed = false) {
  StrokeInputLine l;
  l.points = std::move(points);
  l.depth.assign(l.points.size(), 1.0);
  l.gradientMagnitude.assign(l.points.size(), 1.0);
  l.closed = closed;
  return l;
}

std::vector<Vec2> segment(Vec2 a, Vec2 b, int n = 100) {
  std::vector<Vec2> p;
  for (int i = 0; i <= n; ++i) p.push_back(a + (b - a) * (double(i) / n));
  return p;
}

// Exactly the K asked for (no scaling by sample count), no overshoot or
// jitter, so a stroke's points are the smoothed samples themselves.
StrokeParameters plain(int K, const std::vector<StrokeInputLine>& lines) {
  StrokeParameters p;
  p.enabled = true;
  p.levels = {K};
  p.referenceSamples = int(resampleLines(lines, p.spacing, p.tangentRadius).size());
  p.overshoot = 0;
  p.perturbation = 0;
  p.minLength = 0;
  p.lambda = 1;
  return p;
}

double distanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double t = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
  return norm(p - (a + d * t));
}

// The index of the segment every point of `s` lies within `tol` of, or -1.
int onOneSegment(const Stroke& s, const std::vector<std::pair<Vec2, Vec2>>& segments, double tol) {
  for (std::size_t k = 0; k < segments.size(); ++k) {
    bool all = true;
    for (Vec2 p : s.points) all = all && distanceToSegment(p, segments[k].first, segments[k].second) < tol;
    if (all) return int(k);
  }
  return -1;
}

TEST(StrokeStage, CrossingLinesAreTwoStrokesAtKTwo) {
  // Two 200 px lines crossing at right angles in their middles.
  const std::vector<std::pair<Vec2, Vec2>> seg{{{100, 200}, {300, 200}}, {{200, 100}, {200, 300}}};
  const std::vector<StrokeInputLine> in{line(segment(seg[0].first, seg[0].second)),
                                        line(segment(seg[1].first, seg[1].second))};
  for (AffinityMeasure m : {AffinityMeasure::CircularArc, AffinityMeasure::Figure8}) {
    SCOPED_TRACE(toString(m));
    StrokeParameters p = plain(2, in);
    p.affinity.measure = m;
    StrokeStats stats;
    const StrokeSet out = sketchStrokes(in, p, 1024, &stats);
    std::printf("%s: %zu samples, %zu affinity entries, %zu strokes\n", toString(m).c_str(), stats.samples,
                stats.affinityEntries, out.strokes.size());
    ASSERT_EQ(out.strokes.size(), 2u);
    const int a = onOneSegment(out.strokes[0], seg, 0.5), b = onOneSegment(out.strokes[1], seg, 0.5);
    EXPECT_GE(a, 0);
    EXPECT_GE(b, 0);
    EXPECT_NE(a, b);
    // Each covers its whole line.
    for (const Stroke& s : out.strokes) EXPECT_NEAR(s.parameter.back(), 200, 3);
  }
}

TEST(StrokeStage, SquareIsFourStrokesSplitAtTheCorners) {
  const std::vector<Vec2> c{{100, 100}, {300, 100}, {300, 300}, {100, 300}};
  std::vector<Vec2> outline;
  for (int s = 0; s < 4; ++s) {
    auto side = segment(c[s], c[(s + 1) % 4]);
    outline.insert(outline.end(), side.begin(), side.end() - 1);
  }
  const std::vector<StrokeInputLine> in{line(outline, true)};
  const StrokeSet out = sketchStrokes(in, plain(4, in), 1024);
  ASSERT_EQ(out.strokes.size(), 4u);
  std::vector<std::pair<Vec2, Vec2>> sides;
  for (int s = 0; s < 4; ++s) sides.push_back({c[s], c[(s + 1) % 4]});
  std::vector<int> seen;
  for (const Stroke& s : out.strokes) {
    // A stroke may reach round a corner by no more than a few samples: its
    // points lie on one side but near its ends.
    int best = -1;
    for (int k = 0; k < 4; ++k) {
      int near = 0;
      for (Vec2 p : s.points) near += distanceToSegment(p, sides[k].first, sides[k].second) < 1.0;
      if (near > int(s.points.size()) * 0.9) best = k;
    }
    std::printf("stroke of %zu points, length %.1f px, on side %d\n", s.points.size(), s.parameter.back(), best);
    EXPECT_GE(best, 0);
    seen.push_back(best);
    EXPECT_NEAR(s.parameter.back(), 200, 12);
  }
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2, 3}));
}

TEST(StrokeStage, CircleStaysOneStrokeAtKOne) {
  std::vector<Vec2> circle;
  for (int i = 0; i < 400; ++i) circle.push_back({300 + 120 * std::cos(2 * M_PI * i / 400), 300 + 120 * std::sin(2 * M_PI * i / 400)});
  const std::vector<StrokeInputLine> in{line(circle, true)};
  const StrokeSet out = sketchStrokes(in, plain(1, in), 1024);
  ASSERT_EQ(out.strokes.size(), 1u);
  const Stroke& s = out.strokes[0];
  std::printf("circle stroke: %zu points, length %.2f px (2 pi r = %.2f)\n", s.points.size(), s.parameter.back(), 2 * M_PI * 120);
  ASSERT_TRUE(s.closed);  // drawn closed: its last point joins its first
  const double closing = norm(s.points.front() - s.points.back());
  EXPECT_NEAR(s.parameter.back() + closing, 2 * M_PI * 120, 2.0);
  EXPECT_LT(closing, 2 * 2.0);  // about one spacing
  // The fit keeps the circle: every point within a pixel of it.
  for (Vec2 p : s.points) EXPECT_NEAR(norm(p - Vec2{300, 300}), 120, 1.0);
}

TEST(StrokeStage, NoStrokeCrossesAGapWiderThanTheRadius) {
  // One line with a gap of 3 affinity radii (a hidden part, say): two pieces.
  StrokeParameters probe;
  const double gap = 3 * probe.affinity.radius;
  const std::vector<std::pair<Vec2, Vec2>> seg{{{100, 300}, {300, 300}}, {{300 + gap, 300}, {500 + gap, 300}}};
  const std::vector<StrokeInputLine> in{line(segment(seg[0].first, seg[0].second)),
                                        line(segment(seg[1].first, seg[1].second))};
  for (int K : {1, 2, 3}) {
    SCOPED_TRACE(K);
    StrokeStats stats;
    const StrokeSet out = sketchStrokes(in, plain(K, in), 1024, &stats);
    EXPECT_EQ(stats.components, 2);
    ASSERT_FALSE(out.strokes.empty());
    for (const Stroke& s : out.strokes) {
      EXPECT_GE(onOneSegment(s, seg, 0.5), 0);
      for (std::size_t k = 1; k < s.points.size(); ++k) EXPECT_LT(norm(s.points[k] - s.points[k - 1]), gap / 2);
    }
  }
}

TEST(StrokeStage, SameSeedSameStrokesOtherSeedOtherJitter) {
  std::vector<Vec2> wave;
  for (int i = 0; i <= 300; ++i) wave.push_back({100 + 2.0 * i, 300 + 40 * std::sin(i / 30.0)});
  const std::vector<StrokeInputLine> in{line(wave)};
  StrokeParameters p;
  p.enabled = true;
  p.sketchyRounds = 2;
  const StrokeSet a = sketchStrokes(in, p, 1024), b = sketchStrokes(in, p, 1024);
  ASSERT_FALSE(a.strokes.empty());
  ASSERT_EQ(a.strokes.size(), b.strokes.size());
  for (std::size_t i = 0; i < a.strokes.size(); ++i) EXPECT_EQ(a.strokes[i].points, b.strokes[i].points);
  p.seed = 2;
  const StrokeSet c = sketchStrokes(in, p, 1024);
  bool differs = c.strokes.size() != a.strokes.size();
  for (std::size_t i = 0; !differs && i < a.strokes.size(); ++i) differs = c.strokes[i].points != a.strokes[i].points;
  EXPECT_TRUE(differs);
  // Each stroke twice (sketchy rounds), the second drawing jittered.
  EXPECT_EQ(a.strokes.size() % 2, 0u);
}

TEST(StrokeStage, LevelsAreScaledWithTheSampleCountAndClamped) {
  StrokeParameters p;
  p.levels = {60, 90};
  p.referenceSamples = 2000;
  p.minSamplesPerStroke = 4;
  EXPECT_EQ(scaledLevels(p, 2000), (std::vector<int>{60, 90}));
  EXPECT_EQ(scaledLevels(p, 1000), (std::vector<int>{30, 45}));
  EXPECT_EQ(scaledLevels(p, 100), (std::vector<int>{3, 5}));
  EXPECT_EQ(scaledLevels(p, 8000), (std::vector<int>{60, 90}));  // never scaled up
  EXPECT_EQ(scaledLevels(p, 8), (std::vector<int>{1, 1}));  // at most n / 4, at least 1
  // Asked for more strokes than samples allow: clamped, with a warning.
  std::vector<Vec2> pts = segment({100, 100}, {140, 100}, 20);
  StrokeParameters q;
  q.enabled = true;
  q.levels = {500};
  q.referenceSamples = 1;
  StrokeStats stats;
  const StrokeSet out = sketchStrokes({line(pts)}, q, 1024, &stats);
  ASSERT_EQ(stats.levels.size(), 1u);
  EXPECT_LE(stats.levels[0].K, int(stats.samples));
  ASSERT_FALSE(stats.warnings.empty());
  EXPECT_NE(stats.warnings[0].find("clamped"), std::string::npos) << stats.warnings[0];
  EXPECT_FALSE(out.strokes.empty());
}

TEST(StrokeStage, EmptyInputGivesNoStrokes) {
  StrokeParameters p;
  p.enabled = true;
  StrokeStats stats;
  EXPECT_TRUE(sketchStrokes({}, p, 1024, &stats).strokes.empty());
  EXPECT_EQ(stats.samples, 0u);
}

TEST(StrokeStage, BadParametersNameTheField) {
  const std::vector<StrokeInputLine> in{line(segment({0, 0}, {100, 0}))};
  auto message = [&](auto edit) {
    StrokeParameters p;
    edit(p);
    try {
      sketchStrokes(in, p, 1024);
    } catch (const ParameterError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([](StrokeParameters& p) { p.affinity.sigma = 0; }).find("sigma"), std::string::npos);
  EXPECT_NE(message([](StrokeParameters& p) { p.affinity.sigma = NAN; }).find("sigma"), std::string::npos);
  EXPECT_NE(message([](StrokeParameters& p) { p.levels = {}; }).find("level"), std::string::npos);
  EXPECT_NE(message([](StrokeParameters& p) { p.levels = {0}; }).find("level"), std::string::npos);
  EXPECT_NE(message([](StrokeParameters& p) { p.spacing = -1; }).find("spacing"), std::string::npos);
}

TEST(StrokeStage, CancelStopsWithAWarningAndNoStrokes) {
  std::vector<Vec2> wave;
  for (int i = 0; i <= 300; ++i) wave.push_back({100 + 2.0 * i, 300 + 40 * std::sin(i / 30.0)});
  StrokeParameters p;
  p.enabled = true;
  int calls = 0;
  const std::function<bool(double)> cancel = [&](double) { return ++calls < 2; };
  StrokeStats stats;
  const StrokeSet out = sketchStrokes({line(wave)}, p, 1024, &stats, &cancel);
  EXPECT_TRUE(out.strokes.empty());
  ASSERT_FALSE(stats.warnings.empty());
  EXPECT_EQ(stats.warnings.back(), kStrokesCancelled);
}

}  // namespace
}  // namespace photic

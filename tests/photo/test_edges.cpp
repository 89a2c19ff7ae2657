// edgeChains on synthetic photographs whose edges are known: shapes give
// closed chains on their boundaries, junctions continue straight, the result
// is the same for every run and thread count and scales with the image.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "photic/core/error.h"
#include "photic/photo/edges.h"
#include "synthetic.h"

using namespace photic;
using namespace photic::testing;

namespace {

// The distance from p to the axis-aligned rectangle's boundary.
double distanceToRectangle(Vec2 p, Vec2 lo, Vec2 hi) {
  const double dx = std::max({lo.x - p.x, 0.0, p.x - hi.x}), dy = std::max({lo.y - p.y, 0.0, p.y - hi.y});
  if (dx > 0 || dy > 0) return std::hypot(dx, dy);
  return std::min({p.x - lo.x, hi.x - p.x, p.y - lo.y, hi.y - p.y});
}

double closestPoint(const EdgeChain& c, Vec2 q) {
  double best = std::numeric_limits<double>::infinity();
  for (Vec2 p : c.points) best = std::min(best, norm(p - q));
  return best;
}

void expectStrengthsInRange(const EdgeChain& c) {
  ASSERT_EQ(c.strength.size(), c.points.size());
  for (double s : c.strength) {
    EXPECT_GT(s, 0);
    EXPECT_LE(s, 1);
  }
}

TEST(EdgeChains, FilledDiskGivesOneClosedChainOnItsCircle) {
  const Vec2 centre(200.3, 149.6);
  const double radius = 90;
  RasterImage image = flatImage(400, 300, 0.95);
  paintDisk(image, 0.15, centre, radius);
  const std::vector<EdgeChain> chains = edgeChains(image);
  ASSERT_EQ(chains.size(), 1u);
  const EdgeChain& c = chains[0];
  EXPECT_TRUE(c.closed);
  for (Vec2 p : c.points) EXPECT_NEAR(norm(p - centre), radius, 1.0) << p.x << ", " << p.y;
  // One point per pixel of an 8-connected digital circle: 8 R / √2 of them,
  // 2√2 / π ≈ 0.90 of the circumference; smoothed, the polyline's length
  // is the circumference.
  const double circumference = 2 * M_PI * radius;
  EXPECT_NEAR(double(c.points.size()), 2 * M_SQRT2 / M_PI * circumference, 0.03 * circumference);
  EXPECT_NEAR(chainLength(c), circumference, 0.02 * circumference);
  expectStrengthsInRange(c);
}

TEST(EdgeChains, FilledRectangleGivesOneClosedChainThroughItsFourCorners) {
  const Vec2 lo(80, 60), hi(330, 230);
  RasterImage image = flatImage(400, 300, 0.9);
  paintRectangle(image, 0.3, lo, hi);
  const std::vector<EdgeChain> chains = edgeChains(image);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_TRUE(chains[0].closed);
  for (Vec2 p : chains[0].points) EXPECT_LT(distanceToRectangle(p, lo, hi), 1.0) << p.x << ", " << p.y;
  for (Vec2 corner : {lo, hi, Vec2(lo.x, hi.y), Vec2(hi.x, lo.y)}) EXPECT_LT(closestPoint(chains[0], corner), 2.0);
  const double perimeter = 2 * ((hi.x - lo.x) + (hi.y - lo.y));
  EXPECT_NEAR(chainLength(chains[0]), perimeter, 0.03 * perimeter);
  expectStrengthsInRange(chains[0]);
}

// Above y = 150 white; below, grey on the left of x = 200 and black on the
// right: a horizontal edge across the image, met by a vertical one (a T).
TEST(EdgeChains, TJunctionContinuesTheLongEdgeUnbroken) {
  RasterImage image = flatImage(400, 300, 1.0);
  paintRectangle(image, 0.5, Vec2(-1, 150), Vec2(200, 301));
  paintRectangle(image, 0.0, Vec2(200, 150), Vec2(401, 301));
  const std::vector<EdgeChain> chains = edgeChains(image);
  ASSERT_EQ(chains.size(), 2u);
  int across = -1, down = -1;
  for (int i = 0; i < 2; ++i) {
    const std::vector<Vec2>& points = chains[std::size_t(i)].points;
    const auto [minX, maxX] = std::minmax_element(points.begin(), points.end(),
                                                  [](Vec2 a, Vec2 b) { return a.x < b.x; });
    if (maxX->x - minX->x > 300) across = i;
    else down = i;
  }
  ASSERT_GE(across, 0);
  ASSERT_GE(down, 0);
  const EdgeChain& h = chains[std::size_t(across)];
  const EdgeChain& v = chains[std::size_t(down)];
  EXPECT_FALSE(h.closed);
  EXPECT_FALSE(v.closed);
  for (Vec2 p : h.points) EXPECT_NEAR(p.y, 150, 1.0);
  EXPECT_LT(std::min(h.points.front().x, h.points.back().x), 5);
  EXPECT_GT(std::max(h.points.front().x, h.points.back().x), 395);
  for (Vec2 p : v.points) EXPECT_NEAR(p.x, 200, 1.0);
  // The stem runs from the junction to the bottom of the image.
  EXPECT_LT(std::min(v.points.front().y, v.points.back().y), 152);
  EXPECT_GT(std::max(v.points.front().y, v.points.back().y), 295);
}

// Four quadrants of four greys, darkest top-left: two edges crossing (an
// X); each goes straight through, so two chains, each across the image.
TEST(EdgeChains, CrossingContinuesBothEdgesStraight) {
  RasterImage image = flatImage(400, 300, 0.9);
  paintRectangle(image, 0.1, Vec2(-1, -1), Vec2(200, 150));
  paintRectangle(image, 0.5, Vec2(200, -1), Vec2(401, 150));
  paintRectangle(image, 0.6, Vec2(-1, 150), Vec2(200, 301));
  const std::vector<EdgeChain> chains = edgeChains(image);
  ASSERT_EQ(chains.size(), 2u);
  for (const EdgeChain& c : chains) {
    EXPECT_FALSE(c.closed);
    const Vec2 d = c.points.back() - c.points.front();
    const bool horizontal = std::abs(d.x) > std::abs(d.y);
    EXPECT_GT(horizontal ? std::abs(d.x) : std::abs(d.y), horizontal ? 390 : 290);
    for (Vec2 p : c.points) EXPECT_NEAR(horizontal ? p.y : p.x, horizontal ? 150 : 200, 1.5);
  }
}

TEST(EdgeChains, TwoSeparateSquaresGiveTwoClosedChains) {
  RasterImage image = flatImage(400, 300, 0.9);
  paintRectangle(image, 0.2, Vec2(40, 60), Vec2(160, 180));
  paintRectangle(image, 0.4, Vec2(230, 90), Vec2(350, 210));
  const std::vector<EdgeChain> chains = edgeChains(image);
  ASSERT_EQ(chains.size(), 2u);
  for (const EdgeChain& c : chains) EXPECT_TRUE(c.closed);
  // Raster order of their first points: the left square's top edge (y = 60) first.
  EXPECT_LT(chains[0].points.front().y, chains[1].points.front().y);
}

TEST(EdgeChains, BlankImageGivesNoChains) {
  EXPECT_TRUE(edgeChains(flatImage(300, 200, 0.5)).empty());
  EXPECT_TRUE(edgeChains(flatImage(1, 1, 0.0)).empty());
  RasterImage transparent = flatImage(64, 48, 0.0);
  for (std::size_t i = 3; i < transparent.rgba.size(); i += 4) transparent.rgba[i] = 0;  // white paper shows
  EXPECT_TRUE(edgeChains(transparent).empty());
}

TEST(EdgeChains, SameChainsInTheSameOrderForEveryRunAndThreadCount) {
  RasterImage image = shapesScene(2);
  addNoise(image, 0.08, 3);
  const std::vector<EdgeChain> first = edgeChains(image);
  ASSERT_GE(first.size(), 3u);
  const auto same = [&](const std::vector<EdgeChain>& other) {
    ASSERT_EQ(other.size(), first.size());
    for (std::size_t i = 0; i < first.size(); ++i) {
      EXPECT_EQ(other[i].closed, first[i].closed);
      ASSERT_EQ(other[i].points.size(), first[i].points.size());
      for (std::size_t k = 0; k < first[i].points.size(); ++k) {
        ASSERT_EQ(other[i].points[k], first[i].points[k]);
        ASSERT_EQ(other[i].strength[k], first[i].strength[k]);
      }
    }
  };
  same(edgeChains(image));
  {
    const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    same(edgeChains(image));
  }
  {
    const tbb::global_control three(tbb::global_control::max_allowed_parallelism, 3);
    same(edgeChains(image));
  }
}

// The same drawing at twice the size: as many chains, each closed as before,
// twice as long (lengths in px at 1024 width make the parameters scale).
TEST(EdgeChains, DrawingAtTwiceTheSizeGivesChainsTwiceAsLong) {
  const std::vector<EdgeChain> small = edgeChains(shapesScene(1.6));
  const std::vector<EdgeChain> large = edgeChains(shapesScene(3.2));
  ASSERT_EQ(small.size(), 3u);
  ASSERT_EQ(large.size(), small.size());
  double smallTotal = 0, largeTotal = 0;
  for (std::size_t i = 0; i < small.size(); ++i) {
    EXPECT_TRUE(small[i].closed);
    EXPECT_TRUE(large[i].closed);
    EXPECT_NEAR(chainLength(large[i]) / chainLength(small[i]), 2.0, 0.06) << "chain " << i;
    EXPECT_NEAR(large[i].points.front().x / small[i].points.front().x, 2.0, 0.05);
    smallTotal += chainLength(small[i]);
    largeTotal += chainLength(large[i]);
  }
  EXPECT_NEAR(largeTotal / smallTotal, 2.0, 0.04);
}

TEST(EdgeChains, BadParametersThrowParameterErrorNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const RasterImage image = flatImage(8, 8, 0.5);
  const auto expectRefused = [&](auto change, const std::string& field) {
    EdgeParameters p;
    change(p);
    expectParameterErrorNaming([&] { edgeChains(image, p); }, field);
  };
  expectRefused([](EdgeParameters& p) { p.blurSigma = -1; }, "blurSigma");
  expectRefused([&](EdgeParameters& p) { p.lowThreshold = nan; }, "lowThreshold");
  expectRefused([&](EdgeParameters& p) { p.highThreshold = nan; }, "highThreshold");
  expectRefused([](EdgeParameters& p) { p.lowThreshold = 0.2, p.highThreshold = 0.1; }, "lowThreshold");
  expectRefused([](EdgeParameters& p) { p.lowRatio = 1.5; }, "lowRatio");
  expectRefused([](EdgeParameters& p) { p.minChainPixels = 0; }, "minChainPixels");
  expectRefused([](EdgeParameters& p) { p.smoothing = std::numeric_limits<double>::infinity(); }, "smoothing");
  expectRefused([](EdgeParameters& p) { p.continuationDegrees = 181; }, "continuationDegrees");
  expectRefused([](EdgeParameters& p) { p.gapPixels = -0.5; }, "gapPixels");
}

TEST(EdgeChains, InconsistentImageThrowsParameterError) {
  RasterImage image = flatImage(10, 10, 0.5);
  image.rgba.pop_back();
  EXPECT_THROW(edgeChains(image), ParameterError);
  EXPECT_THROW(edgeChains(RasterImage{}), ParameterError);
}

// Given thresholds are used as given: above the gradient of a faint edge
// none is found, below it the edge is.
TEST(EdgeChains, ExplicitThresholdsDecideWhichEdgesAreFound) {
  RasterImage image = flatImage(400, 300, 0.5);
  paintDisk(image, 0.45, Vec2(200, 150), 80);  // contrast 0.05
  EdgeParameters p;
  p.highThreshold = 0.5;
  EXPECT_TRUE(edgeChains(image, p).empty());
  p.highThreshold = 0.005;
  EXPECT_EQ(edgeChains(image, p).size(), 1u);
}

}  // namespace

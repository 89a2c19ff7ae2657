// The linking of edge pixels (src/photo/link_chains.h) on drawn pixel maps:
// staircases are paths, spurs are cut, junctions continue the straightest
// pair, gaps are bridged, loops are closed, the form is canonical.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "../../src/photo/link_chains.h"

using photic::detail::LinkParameters;
using photic::detail::linkEdgePixels;
using photic::detail::PixelChain;

namespace {

struct Map {
  int width = 0, height = 0;
  std::vector<std::uint8_t> edge;
};

// '#' marks an edge pixel; every row as long as the first.
Map draw(const std::vector<std::string>& rows) {
  Map m;
  m.height = int(rows.size());
  m.width = int(rows[0].size());
  for (const std::string& r : rows)
    for (char c : r) m.edge.push_back(c == '#');
  return m;
}

LinkParameters params(int minChain = 3, bool gaps = false) {
  LinkParameters p;
  p.minChainPixels = minChain;
  p.tangentPixels = 3;
  p.maxTurnDegrees = 50;
  p.linkGaps = gaps;
  p.gapPixels = 2.9;
  return p;
}

std::vector<PixelChain> link(const Map& m, const LinkParameters& p) {
  return linkEdgePixels(m.edge, m.width, m.height, p);
}

// The map's one chain (a failure, and an empty chain, where there is not
// exactly one).
PixelChain onlyChain(const Map& m, const LinkParameters& p) {
  const auto chains = link(m, p);
  EXPECT_EQ(chains.size(), 1u);
  return chains.size() == 1 ? chains[0] : PixelChain{};
}

int count(const Map& m) {
  int n = 0;
  for (auto e : m.edge) n += e;
  return n;
}

bool neighbours8(int a, int b, int width) {
  return a != b && std::abs(a % width - b % width) <= 1 && std::abs(a / width - b / width) <= 1;
}

// A staircase as Canny marks it, 4-connected: one path (no three-way
// junctions at its corners), its corner pixels left out so consecutive
// pixels are 8-neighbours and diagonal runs take √2 per step.
TEST(LinkChains, StaircaseIsOnePathWithoutItsCornerPixels) {
  const Map m = draw({"##.........",
                      ".###.......",
                      "...###.....",
                      ".....####..",
                      "........###"});
  const PixelChain c = onlyChain(m, params());
  ASSERT_FALSE(c.pixels.empty());
  EXPECT_FALSE(c.closed);
  EXPECT_EQ(c.pixels.front(), 0);  // starts at its raster-first end
  EXPECT_EQ(c.pixels.back(), m.width * m.height - 1);
  for (std::size_t i = 1; i < c.pixels.size(); ++i) EXPECT_TRUE(neighbours8(c.pixels[i - 1], c.pixels[i], m.width));
  // The four corners (1, 0), (3, 1), (5, 2), (8, 3) are gone; nothing else.
  EXPECT_EQ(int(c.pixels.size()), count(m) - 4);
  for (int corner : {1, m.width + 3, 2 * m.width + 5, 3 * m.width + 8})
    EXPECT_EQ(std::count(c.pixels.begin(), c.pixels.end(), corner), 0) << corner;
}

// Maps that link into one chain, and what it is.
struct OneChainCase {
  const char* behaviour;
  std::vector<std::string> rows;
  int minChainPixels;
  std::size_t pixels;
  bool closed;
};

TEST(LinkChains, SpursAreCutShortChainsDroppedLoopsKept) {
  const OneChainCase cases[] = {
      {"a spur shorter than the minimum is cut, the line stays whole",
       {"..........#.........",
        "..........#.........",
        "####################"},
       4, 20, false},
      {"three short branches meet: the straightest two survive as one chain",
       {"....#....",
        "....#....",
        "#########"},
       6, 9, false},
      {"a loop with a spur becomes a closed loop of 16 pixels",
       {"...####.....",
        "..#....#....",
        ".#......####",
        ".#......#...",
        "..#....#....",
        "...####....."},
       5, 16, true},
      {"a chain shorter than the minimum is dropped",
       {"###.......",
        "..........",
        "...#######"},
       5, 7, false},
  };
  for (const OneChainCase& k : cases) {
    SCOPED_TRACE(k.behaviour);
    const PixelChain c = onlyChain(draw(k.rows), params(k.minChainPixels));
    EXPECT_EQ(c.pixels.size(), k.pixels);
    EXPECT_EQ(c.closed, k.closed);
  }
}

TEST(LinkChains, CrossingPairsTheStraightBranches) {
  const Map m = draw({"....#....",
                      "....#....",
                      "....#....",
                      "....#....",
                      "#########",
                      "....#....",
                      "....#....",
                      "....#....",
                      "....#...."});
  const auto chains = link(m, params(3));
  ASSERT_EQ(chains.size(), 2u);
  for (const PixelChain& c : chains) {
    EXPECT_EQ(c.pixels.size(), 9u);
    const int dx = c.pixels.back() % m.width - c.pixels.front() % m.width;
    const int dy = c.pixels.back() / m.width - c.pixels.front() / m.width;
    EXPECT_TRUE((dx == 8 && dy == 0) || (dx == 0 && dy == 8)) << dx << " " << dy;
  }
}

// A Y: arms up-left and up-right, stem down. Arm into stem turns 45°, arm
// into arm 90°: with 50° allowed one arm continues into the stem (two
// chains), with 40° nothing continues (three chains end at the junction).
TEST(LinkChains, JunctionContinuesOnlyWithinTheTurnAllowed) {
  const Map m = draw({"#.......#",
                      ".#.....#.",
                      "..#...#..",
                      "...#.#...",
                      "....#....",
                      "....#....",
                      "....#....",
                      "....#....",
                      "....#...."});
  LinkParameters p = params(3);
  const auto continued = link(m, p);
  ASSERT_EQ(continued.size(), 2u);
  const std::size_t stem = continued[0].pixels.size() > continued[1].pixels.size() ? 0 : 1;
  EXPECT_EQ(continued[stem].pixels.size(), 9u);  // an arm of four, the junction and the stem's four
  EXPECT_EQ(continued[stem].pixels.back(), m.width * m.height - 5);
  p.maxTurnDegrees = 40;
  EXPECT_EQ(link(m, p).size(), 3u);
}

// Gaps: ends pointing at each other are joined up to gapPixels apart; one
// missing pixel is bridged whatever the ends' directions (an acute corner
// of a shape, where Canny leaves its tip out); ends that point past each
// other further apart are not.
TEST(LinkChains, GapsAreBridgedWhenAsked) {
  const Map line = draw({"##########..##########"});
  EXPECT_EQ(link(line, params(3, false)).size(), 2u);
  LinkParameters wide = params(3, true);
  wide.gapPixels = 4;
  const auto joined = link(line, wide);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_EQ(joined[0].pixels.size(), 20u);

  const Map corner = draw({"#########.",
                           "..........",
                           "#########."});
  EXPECT_EQ(link(corner, params(3, true)).size(), 1u);  // (8, 0) and (8, 2): one pixel between

  const Map apart = draw({"#########...",
                          "............",
                          "............",
                          "#########..."});
  EXPECT_EQ(link(apart, wide).size(), 2u);  // 3 apart, pointing along, not across
}

TEST(LinkChains, RingIsClosedAndStartsAtItsFirstPixel) {
  const Map m = draw({"...####...",
                      "..#....#..",
                      ".#......#.",
                      ".#......#.",
                      "..#....#..",
                      "...####..."});
  const PixelChain c = onlyChain(m, params());
  ASSERT_EQ(int(c.pixels.size()), count(m));
  EXPECT_TRUE(c.closed);
  EXPECT_EQ(c.pixels[0], 3);
  EXPECT_LT(c.pixels[1], c.pixels.back());
}

// A digital circle of radius 9 with two pixels of it missing at the top:
// open without gap linking, closed with it.
TEST(LinkChains, RingWithAGapIsClosedByLinking) {
  Map m;
  m.width = m.height = 23;
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) m.edge.push_back(std::abs(std::hypot(x - 11, y - 11) - 9) <= 0.5);
  m.edge[std::size_t(2 * m.width + 11)] = 0;
  m.edge[std::size_t(2 * m.width + 12)] = 0;
  LinkParameters p = params(3, false);
  const auto open = link(m, p);
  ASSERT_EQ(open.size(), 1u);
  EXPECT_FALSE(open[0].closed);
  p.linkGaps = true;
  p.gapPixels = 4;
  const auto closed = link(m, p);
  ASSERT_EQ(closed.size(), 1u);
  EXPECT_TRUE(closed[0].closed);
  EXPECT_EQ(closed[0].pixels.size(), open[0].pixels.size());
}

}  // namespace

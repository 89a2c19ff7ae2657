// The comparison measure itself: line-pixel rule, exact distance transform,
// and the within/histogram figures on drawings whose answer is known exactly.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "photic/core/error.h"
#include "photic/evaluation/compare.h"
#include "photic/output/writers.h"
#include "support/temp_dir.h"

using namespace photic;

namespace {

LineMask emptyMask(int w, int h) {
  LineMask m;
  m.width = w;
  m.height = h;
  m.line.assign(static_cast<std::size_t>(w) * h, 0);
  return m;
}

void set(LineMask& m, int x, int y) { m.line[static_cast<std::size_t>(y) * m.width + x] = 1; }

std::vector<std::int64_t> bruteForce(const LineMask& m) {
  std::vector<std::int64_t> d(m.line.size(), kNoLinePixel);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x)
      for (int v = 0; v < m.height; ++v)
        for (int u = 0; u < m.width; ++u)
          if (m.line[static_cast<std::size_t>(v) * m.width + u]) {
            const std::int64_t d2 = std::int64_t{x - u} * (x - u) + std::int64_t{y - v} * (y - v);
            auto& best = d[static_cast<std::size_t>(y) * m.width + x];
            best = std::min(best, d2);
          }
  return d;
}

// Black lines on white paper, fully opaque: read by luminance.
RasterImage paper(const LineMask& m) {
  RasterImage img;
  img.width = m.width;
  img.height = m.height;
  img.rgba.resize(m.line.size() * 4);
  for (std::size_t i = 0; i < m.line.size(); ++i) {
    const std::uint8_t v = m.line[i] ? 0 : 255;
    img.rgba[i * 4] = img.rgba[i * 4 + 1] = img.rgba[i * 4 + 2] = v;
    img.rgba[i * 4 + 3] = 255;
  }
  return img;
}

// Horizontal and vertical segments, spaced far enough apart (40 px) that for a
// shift of at most 5 px every pixel's nearest partner lies on its own segment.
struct Segments {
  int h = 0, v = 0, hLength = 30, vLength = 20;
};

LineMask segments(const Segments& s, int shiftY, int w = 300, int h = 200) {
  LineMask m = emptyMask(w, h);
  for (int i = 0; i < s.h; ++i)
    for (int x = 0; x < s.hLength; ++x) set(m, 10 + 60 * i + x, 20 + shiftY);
  for (int i = 0; i < s.v; ++i)
    for (int y = 0; y < s.vLength; ++y) set(m, 20 + 60 * i, 80 + y + shiftY);
  return m;
}

double pct(std::size_t part, std::size_t whole) { return 100.0 * static_cast<double>(part) / static_cast<double>(whole); }

}  // namespace

TEST(DistanceTransform, MatchesBruteForceOnRandomImages) {
  std::mt19937 rng(20240611);
  const double densities[] = {0.0, 0.002, 0.03, 0.2, 0.7, 1.0};
  for (int trial = 0; trial < 240; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 37), h = 1 + static_cast<int>(rng() % 29);
    const double density = densities[trial % 6];
    std::bernoulli_distribution on(density);
    LineMask m = emptyMask(w, h);
    for (auto& p : m.line) p = on(rng) ? 1 : 0;
    if (trial % 12 == 1) set(m, static_cast<int>(rng() % w), static_cast<int>(rng() % h));  // a lone pixel
    ASSERT_EQ(squaredDistanceTransform(m), bruteForce(m)) << w << "x" << h << " density " << density;
  }
}

TEST(DistanceTransform, LongThinAndCornerCases) {
  for (auto [w, h] : {std::pair{1, 1}, {1, 300}, {300, 1}, {2, 150}}) {
    LineMask m = emptyMask(w, h);
    EXPECT_EQ(squaredDistanceTransform(m), std::vector<std::int64_t>(m.line.size(), kNoLinePixel));
    set(m, w - 1, h - 1);
    EXPECT_EQ(squaredDistanceTransform(m), bruteForce(m)) << w << "x" << h;
    set(m, 0, 0);
    EXPECT_EQ(squaredDistanceTransform(m), bruteForce(m)) << w << "x" << h;
  }
  // The far corner of a large image: distances beyond 32-bit range squared sums.
  LineMask big = emptyMask(3000, 2000);
  set(big, 0, 0);
  const auto d = squaredDistanceTransform(big);
  EXPECT_EQ(d.back(), std::int64_t{2999} * 2999 + std::int64_t{1999} * 1999);
  EXPECT_EQ(d[1999], std::int64_t{1999} * 1999);
}

TEST(LineRule, OpaqueImagesUseLuminance) {
  RasterImage img;
  img.width = 5;
  img.height = 1;
  img.rgba = {0, 0, 0, 255,   102, 102, 102, 255,   153, 153, 153, 255,   0, 0, 255, 255,   255, 255, 255, 255};
  LineMask m = lineMask(img);
  EXPECT_FALSE(m.byAlpha);
  EXPECT_EQ(m.line, (std::vector<std::uint8_t>{1, 1, 0, 1, 0}));  // pure blue is dark (luma 0.07)
  LineRule rule;
  rule.luminanceThreshold = 0.7;
  EXPECT_EQ(lineMask(img, rule).line, (std::vector<std::uint8_t>{1, 1, 1, 1, 0}));
}

TEST(LineRule, TransparentImagesUseAlpha) {
  RasterImage img;
  img.width = 4;
  img.height = 1;
  // Colour under low alpha is meaningless: black at alpha 0 is no line, white at alpha 255 is.
  img.rgba = {0, 0, 0, 0,   0, 0, 0, 127,   0, 0, 0, 128,   255, 255, 255, 255};
  LineMask m = lineMask(img);
  EXPECT_TRUE(m.byAlpha);
  EXPECT_EQ(m.line, (std::vector<std::uint8_t>{0, 0, 1, 1}));
}

TEST(Compare, IdenticalDrawingsMatchAtZeroPixels) {
  const RasterImage img = paper(segments({3, 2}, 0));
  const Comparison c = compareDrawings(img, "a.png", img, "b.png");
  for (const auto* d : {&c.aToB, &c.bToA}) {
    EXPECT_EQ(d->linePixels, 3u * 30 + 2u * 20);
    for (const auto& w : d->within) EXPECT_DOUBLE_EQ(*w, 100.0);
    EXPECT_EQ(d->histogram.size(), 21u);
    EXPECT_EQ(d->histogram[0], d->linePixels);
    EXPECT_DOUBLE_EQ(*d->meanDistance, 0.0);
  }
  EXPECT_TRUE(comparisonWarnings(c).empty());
}

// Shifting vertically by k: every pixel of a horizontal segment is exactly k
// away; a vertical segment of length L overlaps its shifted copy in L - k
// pixels (distance 0) and its k end pixels are 1, 2, ..., k away.
TEST(Compare, ShiftedDrawingHasTheAnalyticShares) {
  const Segments s{4, 3};
  for (int k : {1, 2, 3, 5}) {
    const Comparison c = compareDrawings(paper(segments(s, 0)), "a", paper(segments(s, k)), "b");
    const std::size_t n = static_cast<std::size_t>(s.h * s.hLength + s.v * s.vLength);
    for (const auto* d : {&c.aToB, &c.bToA}) {  // symmetric by construction
      ASSERT_EQ(d->linePixels, n);
      for (std::size_t i = 0; i < kWithinRadii.size(); ++i) {
        const int r = kWithinRadii[i];
        const std::size_t inside =
            r >= k ? n : static_cast<std::size_t>(s.v * (s.vLength - k) + s.v * r);
        EXPECT_NEAR(*d->within[i], pct(inside, n), 1e-9) << "k=" << k << " r=" << r;
      }
      std::vector<std::size_t> hist(21, 0);
      hist[0] = static_cast<std::size_t>(s.v * (s.vLength - k));
      for (int r = 1; r < k; ++r) hist[r] = static_cast<std::size_t>(s.v);
      hist[k] = static_cast<std::size_t>(s.h * s.hLength + s.v);
      EXPECT_EQ(d->histogram, hist) << "k=" << k;
    }
    // Just below k nothing of a horizontal segment is matched.
    EXPECT_LT(*c.aToB.within[0], 100.0);
  }
}

TEST(Compare, SubsetIsPreciseButIncomplete) {
  // A holds the first of B's two horizontal segments: all of A lies on B, half of B is missing in A.
  const RasterImage a = paper(segments({1, 0}, 0)), b = paper(segments({2, 0}, 0));
  const Comparison c = compareDrawings(a, "a", b, "b");
  for (const auto& w : c.aToB.within) EXPECT_DOUBLE_EQ(*w, 100.0);
  EXPECT_DOUBLE_EQ(*c.bToA.within[0], 50.0);
  EXPECT_DOUBLE_EQ(*c.bToA.within[5], 50.0);  // the missing segment is 30+ px away
  EXPECT_EQ(c.bToA.histogram[20], 30u);       // ... so it lands in the overflow bin
  EXPECT_EQ(c.bToA.linePixels, 60u);
}

TEST(Compare, WithinUsesExactDistanceHistogramRounds) {
  LineMask to = emptyMask(60, 60);
  set(to, 10, 10);
  auto single = [&](int x, int y) {
    LineMask from = emptyMask(60, 60);
    set(from, x, y);
    return directedDistances(from, to, 20);
  };
  const DirectedDistances diag = single(11, 11);  // sqrt 2 = 1.41
  EXPECT_EQ(diag.histogram[1], 1u);
  EXPECT_DOUBLE_EQ(*diag.within[1], 0.0);
  EXPECT_DOUBLE_EQ(*diag.within[2], 100.0);
  EXPECT_EQ(single(12, 11).histogram[2], 1u);   // sqrt 5 = 2.24
  EXPECT_EQ(single(12, 12).histogram[3], 1u);   // sqrt 8 = 2.83
  EXPECT_EQ(single(10, 40).histogram[20], 1u);  // 30 px: overflow
  EXPECT_NEAR(*single(13, 14).meanDistance, 5.0, 1e-12);
  EXPECT_DOUBLE_EQ(*single(13, 14).within[4], 100.0);  // exactly 5 counts as within 5
}

TEST(Compare, EmptyDrawingIsUndefinedNotZero) {
  const RasterImage a = paper(emptyMask(50, 40)), b = paper(segments({1, 0}, 0, 50, 40));
  const Comparison c = compareDrawings(a, "empty.png", b, "b.png");
  EXPECT_EQ(c.aToB.linePixels, 0u);
  EXPECT_EQ(c.bToA.linePixels, 30u);
  for (const auto* d : {&c.aToB, &c.bToA}) {
    EXPECT_FALSE(d->defined());
    for (const auto& w : d->within) EXPECT_FALSE(w.has_value());
    EXPECT_FALSE(d->meanDistance.has_value());
    EXPECT_EQ(d->histogram, std::vector<std::size_t>(21, 0));
  }
  const auto warnings = comparisonWarnings(c);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("empty.png: no line pixels"), std::string::npos);
  const auto j = nlohmann::json::parse(comparisonJson(c));
  EXPECT_TRUE(j["a_to_b"]["within"]["3"].is_null());
  EXPECT_TRUE(j["b_to_a"]["within"]["0"].is_null());
  EXPECT_NE(comparisonTable(c).find("n/a"), std::string::npos);
}

TEST(Compare, DifferentSizesNameBothImages) {
  const RasterImage a = paper(emptyMask(50, 40)), b = paper(emptyMask(40, 50));
  try {
    compareDrawings(a, "first.png", b, "second.png");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("first.png"), std::string::npos) << m;
    EXPECT_NE(m.find("second.png"), std::string::npos) << m;
    EXPECT_NE(m.find("50x40"), std::string::npos) << m;
  }
  CompareOptions bad;
  bad.rule.luminanceThreshold = 0;
  EXPECT_THROW(compareDrawings(a, "a", a, "a", bad), ParameterError);
  bad = {};
  bad.maxBin = 0;
  EXPECT_THROW(compareDrawings(a, "a", a, "a", bad), ParameterError);
}

TEST(Compare, TransparentPngIsReadByAlpha) {
  photic::testing::TempDir dir("photic-compare");
  const LineMask lines = segments({2, 2}, 0);
  // Transparent: black everywhere, only the lines opaque. Read by luminance,
  // every pixel would be a line; read by alpha, it equals the paper version.
  RasterImage clear = paper(lines);
  for (std::size_t i = 0; i < lines.line.size(); ++i) {
    clear.rgba[i * 4] = clear.rgba[i * 4 + 1] = clear.rgba[i * 4 + 2] = 0;
    clear.rgba[i * 4 + 3] = lines.line[i] ? 255 : 0;
  }
  const std::string pa = (dir.path / "clear.png").string(), pb = (dir.path / "paper.png").string();
  writePng(clear, pa);
  writePng(paper(lines), pb);
  const Comparison c = compareFiles(pa, pb);
  EXPECT_TRUE(c.aByAlpha);
  EXPECT_FALSE(c.bByAlpha);
  EXPECT_EQ(c.aToB.linePixels, lines.count());
  EXPECT_DOUBLE_EQ(*c.aToB.within[0], 100.0);
  EXPECT_DOUBLE_EQ(*c.bToA.within[0], 100.0);
}

TEST(Compare, JsonHasTheDocumentedShape) {
  const Comparison c = compareDrawings(paper(segments({2, 1}, 0)), "a", paper(segments({2, 1}, 2)), "b");
  const auto j = nlohmann::json::parse(comparisonJson(c));
  for (const char* dir : {"a_to_b", "b_to_a"}) {
    ASSERT_TRUE(j.contains(dir));
    for (const char* r : {"0", "1", "2", "3", "5", "10"}) EXPECT_TRUE(j[dir]["within"][r].is_number()) << r;
    EXPECT_EQ(j[dir]["histogram"].size(), 21u);
    EXPECT_EQ(j[dir]["line_pixels"], 80);
  }
  EXPECT_DOUBLE_EQ(j["a_to_b"]["within"]["2"].get<double>(), 100.0);
  EXPECT_NEAR(j["a_to_b"]["within"]["0"].get<double>(), pct(18, 80), 1e-9);
}

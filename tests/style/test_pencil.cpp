// Pencil (SPEC §5.6, dissertation 6.3.3): grades 9H … 8B, the pressure
// profile, graphite deposit by pressure × grade × paper height, and how a
// soft pencil on rough paper differs from a hard one on smooth paper.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "photic/style/media.h"
#include "photic/style/pencil.h"
#include "test_media_curves.h"

using namespace photic;
using namespace photic::test;

namespace {

std::vector<PencilGrade> allGrades() {
  std::vector<PencilGrade> g;
  for (int i = 0; i < kPencilGradeCount; ++i) g.push_back(static_cast<PencilGrade>(i));
  return g;
}

TEST(PencilGrades, NamesRoundTripFrom9HTo8B) {
  EXPECT_EQ(toString(PencilGrade::H9), "9H");
  EXPECT_EQ(toString(PencilGrade::H), "H");
  EXPECT_EQ(toString(PencilGrade::F), "F");
  EXPECT_EQ(toString(PencilGrade::HB), "HB");
  EXPECT_EQ(toString(PencilGrade::B2), "2B");
  EXPECT_EQ(toString(PencilGrade::B8), "8B");
  for (PencilGrade g : allGrades()) EXPECT_EQ(pencilGradeFromString(toString(g)), g);
  for (const char* bad : {"", "hb", "10H", "9B", "1H", "B0", "HB "}) {
    const std::string message = parameterErrorOf([&] { pencilGradeFromString(bad); });
    EXPECT_NE(message.find("pencil grade"), std::string::npos) << message;
    EXPECT_NE(message.find("9H"), std::string::npos) << message;
    EXPECT_NE(message.find("8B"), std::string::npos) << message;
  }
}

TEST(PencilGrades, SofterGradesAreDarkerAndReachDeeper) {
  PencilGradeInfo previous = pencilGradeInfo(PencilGrade::H9);
  EXPECT_EQ(previous.softness, 0.0);
  EXPECT_EQ(pencilGradeInfo(PencilGrade::B8).softness, 1.0);
  for (PencilGrade g : allGrades()) {
    const PencilGradeInfo info = pencilGradeInfo(g);
    EXPECT_DOUBLE_EQ(info.hardness, 1 - info.softness);
    EXPECT_GE(info.softness, previous.softness);
    EXPECT_GE(info.darkness, previous.darkness);
    EXPECT_GE(info.reach, previous.reach);
    EXPECT_GE(info.tipWidth, previous.tipWidth);
    EXPECT_LE(info.tipWidth, 1);
    EXPECT_GT(info.darkness, 0);
    EXPECT_LE(info.darkness, 1);
    previous = info;
  }
  EXPECT_GT(pencilGradeInfo(PencilGrade::B6).darkness, 2 * pencilGradeInfo(PencilGrade::H2).darkness);
}

TEST(PencilPressure, OneInTheMiddleFallingToAFifthAtTheBoundary) {
  EXPECT_DOUBLE_EQ(pencilPressure(1, 0), 1.0);
  EXPECT_DOUBLE_EQ(pencilPressure(1, 1), 0.2);
  EXPECT_DOUBLE_EQ(pencilPressure(1, 0.5), 0.6);
  EXPECT_DOUBLE_EQ(pencilPressure(0.5, 1), 0.1);
  EXPECT_DOUBLE_EQ(pencilPressure(1, 3), 0.2);   // ρ clamped
  EXPECT_DOUBLE_EQ(pencilPressure(2, 0), 1.0);   // pressure clamped
  EXPECT_EQ(pencilPressure(std::nan(""), 0), 0.0);
}

// graphiteDeposit on a grid: non-decreasing in pressure, grade and height,
// within [0, darkness].
TEST(GraphiteDeposit, NeverLessForMorePressureSofterGradeOrHigherCell) {
  const int n = 41;
  for (PencilGrade g : allGrades())
    for (int ih = 0; ih < n; ++ih)
      for (int ip = 0; ip < n; ++ip) {
        const double h = double(ih) / (n - 1), p = double(ip) / (n - 1);
        const double d = graphiteDeposit(h, p, g);
        ASSERT_GE(d, 0);
        ASSERT_LE(d, pencilGradeInfo(g).darkness);
        if (ip > 0) ASSERT_GE(d, graphiteDeposit(h, double(ip - 1) / (n - 1), g)) << h << " " << p;
        if (ih > 0) ASSERT_GE(d, graphiteDeposit(double(ih - 1) / (n - 1), p, g)) << h << " " << p;
        if (g != PencilGrade::H9) ASSERT_GE(d, graphiteDeposit(h, p, static_cast<PencilGrade>(int(g) - 1)));
      }
  EXPECT_EQ(graphiteDeposit(0.7, 0, PencilGrade::B8), 0.0);  // no pressure, no graphite
}

// The mark across the stroke: the tip's pressure profile over the grade's
// tip width, nothing beyond it, never less nearer the centre line, and the
// deposit of pencilPressure at the tip's own fraction.
TEST(PencilMark, ProfileOverTheTipWidth) {
  for (PencilGrade g : allGrades()) {
    const double tip = pencilGradeInfo(g).tipWidth;
    EXPECT_EQ(pencilMark(1, 1, tip + 1e-9, g), 0.0) << toString(g);
    EXPECT_DOUBLE_EQ(pencilMark(0.9, 0.8, 0.5 * tip, g), graphiteDeposit(0.9, pencilPressure(0.8, 0.5), g));
    double previous = pencilMark(1, 1, 0, g);
    for (int i = 1; i <= 100; ++i) {
      const double m = pencilMark(1, 1, i / 100.0, g);
      ASSERT_LE(m, previous) << toString(g) << " rho " << i / 100.0;
      previous = m;
      if (g != PencilGrade::H9) ASSERT_GE(m, pencilMark(1, 1, i / 100.0, static_cast<PencilGrade>(int(g) - 1)));
    }
  }
  EXPECT_EQ(pencilGradeInfo(PencilGrade::B8).tipWidth, 1.0);
  EXPECT_GT(pencilMark(1, 1, 0.95, PencilGrade::B8), 0);
}

// Peaks catch graphite first: at a light pressure only cells near the top
// of the tooth take any; as the pressure grows, the lowest height that
// takes graphite goes down.
TEST(GraphiteDeposit, PeaksCatchGraphiteFirst) {
  double previousLowest = 2;
  for (double p : {0.1, 0.3, 0.5, 0.8, 1.0}) {
    double lowest = 2;
    for (int i = 0; i <= 1000; ++i)
      if (graphiteDeposit(i / 1000.0, p, PencilGrade::HB) > 0) lowest = std::min(lowest, i / 1000.0);
    std::printf("pressure %.1f: graphite from height %.3f up\n", p, lowest);
    EXPECT_LT(lowest, previousLowest);
    previousLowest = lowest;
  }
  EXPECT_GT(graphiteDeposit(0.98, 0.1, PencilGrade::HB), 0);
  EXPECT_EQ(graphiteDeposit(0.5, 0.1, PencilGrade::HB), 0);
}

RasterImage pencilLine(const Paper& paper, PencilGrade grade, double pressure, double radius, std::uint64_t seed = 5,
                       double jitter = 0) {
  MediaStroke s = strokeOf(constantSegment({12, 30}, {188, 30}, radius), Medium::Pencil, {0.1, 0.1, 0.12}, 1, seed);
  s.grade = grade;
  s.pressure = pressure;
  MediaOptions o = optionsOf(200, 60, &paper);
  o.jitter = jitter;
  return renderMedia({s}, o);
}

// Rendered: per pixel, more pressure never deposits less, and a softer
// grade never deposits less (same seed, same paper, jitter included).
TEST(PencilRender, MorePressureOrASofterGradeNeverDepositsLessPerPixel) {
  const Paper paper = proceduralPaper("rough", 9);
  for (double jitter : {0.0, 0.8}) {
    RasterImage previous = pencilLine(paper, PencilGrade::HB, 0.1, 6, 5, jitter);
    for (double p : {0.3, 0.5, 0.7, 0.9, 1.0}) {
      const RasterImage image = pencilLine(paper, PencilGrade::HB, p, 6, 5, jitter);
      for (std::size_t i = 3; i < image.rgba.size(); i += 4) ASSERT_GE(image.rgba[i], previous.rgba[i]) << p;
      EXPECT_GT(alphaSum(image), alphaSum(previous)) << p;
      previous = image;
    }
    previous = pencilLine(paper, PencilGrade::H9, 0.8, 6, 5, jitter);
    for (PencilGrade g : allGrades()) {
      const RasterImage image = pencilLine(paper, g, 0.8, 6, 5, jitter);
      for (std::size_t i = 3; i < image.rgba.size(); i += 4) ASSERT_GE(image.rgba[i], previous.rgba[i]) << toString(g);
      previous = image;
    }
  }
}

// Per paper cell: the rendered alpha of the line's centre row follows the
// paper's height there (higher cells darker), at a light pressure where the
// valleys stay white.
TEST(PencilRender, HigherPaperCellsAreDarker) {
  const Paper paper = proceduralPaper("rough", 4);
  const RasterImage image = pencilLine(paper, PencilGrade::B2, 0.5, 6);
  std::vector<double> h, a;
  for (int x = 30; x < 170; ++x) {
    h.push_back(paperHeightAtPixel(paper, x, 30, 1));
    a.push_back(alphaAt(image, x, 30));
  }
  // Every pair: the higher cell never has less graphite (by more than a
  // byte's rounding).
  for (std::size_t i = 0; i < h.size(); ++i)
    for (std::size_t j = 0; j < h.size(); ++j)
      if (h[i] > h[j]) ASSERT_GE(a[i] + 1, a[j]) << h[i] << " vs " << h[j];
}

struct LineLook {
  double meanAlpha, variation, brokenFraction, width;
};

// What a draughtsman sees in a line: its tone (mean alpha over the core
// rows, ρ <= 0.3 for a radius of 5), grain (coefficient of variation there), how broken it is (share of
// core pixels with almost no graphite) and width (rows whose mean alpha is
// at least 0.03, a grey one sees on white).
LineLook lookOf(const RasterImage& image) {
  double sum = 0, sum2 = 0, broken = 0, count = 0;
  for (int y = 28; y <= 31; ++y)
    for (int x = 30; x < 170; ++x) {
      const double v = alphaAt(image, x, y) / 255.0;
      sum += v, sum2 += v * v, count += 1, broken += v < 0.05;
    }
  const double mean = sum / count;
  std::vector<double> rows;
  for (int y = 0; y < image.height; ++y) {
    double r = 0;
    for (int x = 30; x < 170; ++x) r += alphaAt(image, x, y) / 255.0;
    rows.push_back(r / 140);
  }
  double width = 0;
  for (double r : rows) width += r >= 0.03;
  return {mean, std::sqrt(std::max(0.0, sum2 / count - mean * mean)) / mean, broken / count, width};
}

TEST(PencilRender, SixBOnRoughPaperIsDarkGrainyBrokenAndWideTwoHOnSmoothIsLightEvenAndThin) {
  const Paper rough = proceduralPaper("rough", 21), smooth = proceduralPaper("smooth", 21);
  const LineLook soft = lookOf(pencilLine(rough, PencilGrade::B6, 0.9, 5));
  const LineLook hard = lookOf(pencilLine(smooth, PencilGrade::H2, 0.9, 5));
  std::printf("6B rough: tone %.3f, grain %.3f, broken %.3f, width %.0f px\n", soft.meanAlpha, soft.variation,
              soft.brokenFraction, soft.width);
  std::printf("2H smooth: tone %.3f, grain %.3f, broken %.3f, width %.0f px\n", hard.meanAlpha, hard.variation,
              hard.brokenFraction, hard.width);
  EXPECT_GT(soft.meanAlpha, 1.8 * hard.meanAlpha);  // dark against light grey
  EXPECT_LT(hard.meanAlpha, 0.4);
  EXPECT_GT(soft.variation, 3 * hard.variation);  // grainy against even
  EXPECT_LT(hard.variation, 0.15);
  EXPECT_GT(soft.brokenFraction, 0.05);  // the valleys stay white
  EXPECT_LT(hard.brokenFraction, 0.01);
  EXPECT_GT(soft.width, hard.width);  // the soft lead marks out to the edge
}

TEST(PencilRender, DarkerInTheMiddleThanAtTheEdge) {
  const Paper smooth = proceduralPaper("smooth", 3);
  const RasterImage image = pencilLine(smooth, PencilGrade::B4, 1, 8);
  double middle = 0, edge = 0;
  for (int x = 30; x < 170; ++x) middle += alphaAt(image, x, 30), edge += alphaAt(image, x, 23) + alphaAt(image, x, 37);
  EXPECT_GT(middle, 1.5 * edge / 2);
}

}  // namespace

// The spline fit with overshoot (SPEC 4.4) and the step from labels or
// curvature breaks to runs along a line (SPEC 4.3, 4.5). Each test prints the
// numbers it checks, so a regression shows by how much.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "photic/core/error.h"
#include "photic/strokes/fit.h"
#include "photic/strokes/segment.h"

using namespace photic;

namespace {

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// Discrete curvature at node j: the turning between its two steps over
// their mean length.
double curvatureAt(const std::vector<Vec2>& p, int j) {
  const Vec2 a = p[j] - p[j - 1], b = p[j + 1] - p[j];
  return std::atan2(std::abs(cross(a, b)), dot(a, b)) / (0.5 * (norm(a) + norm(b)));
}

std::vector<Vec2> arc(double radius, int n, double phase) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) {
    const double t = phase + i / radius;  // unit arc-length spacing
    p.push_back({radius * std::cos(t), radius * std::sin(t)});
  }
  return p;
}

// The fit's system built densely and solved by Eigen: the reference for the
// banded solver. c follows fit.h: the end second differences times 0.7 per
// node that the row's outermost node lies past the data.
std::vector<Vec2> denseFit(const std::vector<Vec2>& x, int mb, int ma, double lambda, bool continuation) {
  const int n = int(x.size()), N = n + mb + ma, first = mb, last = mb + n - 1;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(std::max(N - 2, 0), N), S = Eigen::MatrixXd::Zero(N, N);
  for (int k = 0; k + 2 < N; ++k) C(k, k) = 1, C(k, k + 1) = -2, C(k, k + 2) = 1;
  for (int i = first; i <= last; ++i) S(i, i) = 1;
  const Eigen::MatrixXd A = S + lambda * C.transpose() * C;
  std::vector<Vec2> y(N);
  for (int axis = 0; axis < 2; ++axis) {
    auto coord = [&](Vec2 v) { return axis == 0 ? v.x : v.y; };
    Eigen::VectorXd b = Eigen::VectorXd::Zero(N), c = Eigen::VectorXd::Zero(std::max(N - 2, 0));
    for (int i = 0; i < n; ++i) b(first + i) = coord(x[i]);
    if (continuation && n >= 3) {
      const double d0 = coord(x[0] - 2.0 * x[1] + x[2]), d1 = coord(x[n - 3] - 2.0 * x[n - 2] + x[n - 1]);
      for (int k = 0; k + 2 < N; ++k) {
        if (k < first) c(k) = d0 * std::pow(0.7, first - k);
        if (k + 2 > last) c(k) = d1 * std::pow(0.7, k + 2 - last);
      }
      b += lambda * C.transpose() * c;
    }
    const Eigen::VectorXd sol = A.ldlt().solve(b);
    for (int i = 0; i < N; ++i) (axis == 0 ? y[i].x : y[i].y) = sol(i);
  }
  return y;
}

double maxDifference(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double e = 0;
  for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, norm(a[i] - b[i]));
  return e;
}

}  // namespace

TEST(OvershootFit, StraightDataGivesTheLineAndItsExtension) {
  const Vec2 origin{3.5, -2}, step{1.3 * 0.6, 1.3 * 0.8};  // spacing 1.3, off the axes
  std::vector<Vec2> x;
  for (int i = 0; i < 25; ++i) x.push_back(origin + double(i) * step);
  for (bool continuation : {false, true}) {
    const OvershootFit f = fitWithOvershoot(x, 4, 6, 4.0, continuation);
    ASSERT_EQ(f.points.size(), 35u);
    double offLine = 0, spacingError = 0;
    for (int j = 0; j < int(f.points.size()); ++j) {
      const Vec2 d = f.points[j] - origin;
      offLine = std::max(offLine, std::abs(cross(d, step)) / norm(step));
      // Node j should sit at parameter j − before along the line.
      spacingError = std::max(spacingError, norm(f.points[j] - (origin + double(j - f.before) * step)));
    }
    std::printf("straight (continuation %d): max distance to line %.3g, max distance to the extension's node %.3g\n",
                continuation, offLine, spacingError);
    EXPECT_LT(offLine, 1e-9);
    EXPECT_LT(spacingError, 1e-9);
  }
}

TEST(OvershootFit, TinyLambdaInterpolatesTheData) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3, 3);
  std::vector<Vec2> x;
  for (int i = 0; i < 40; ++i) x.push_back({i + u(rng), 0.5 * i + u(rng)});
  for (double lambda : {1e-8, 0.0}) {
    const OvershootFit f = fitWithOvershoot(x, 3, 5, lambda);
    double e = 0;
    for (int i = 0; i < 40; ++i) e = std::max(e, norm(f.points[f.before + i] - x[i]));
    // The λ → 0 overshoot continues the last data step straight.
    const double ext = norm(f.points.back() - (x[39] + 5.0 * (x[39] - x[38])));
    std::printf("lambda %g: max |y - x| on the data %.3g, overshoot off the straight extension %.3g\n", lambda,
                e, ext);
    EXPECT_LT(e, 1e-6);
    EXPECT_LT(ext, 1e-4);
  }
}

TEST(OvershootFit, ArcOvershootCurvatureDecaysOutward) {
  const double radius = 20;
  const int n = 30, m = 6;
  const std::vector<Vec2> x = arc(radius, n, 0.3);
  double pastEnd[2][2] = {};  // [continuation][end]
  for (bool continuation : {false, true}) {
    const OvershootFit f = fitWithOvershoot(x, m, m, 4.0, continuation);
    // Walk outward from each data end: after the data, then (mirrored)
    // before it. Nodes last − 3 .. N − 2 show the fit flattening and the
    // overshoot; the check runs from the last data node outward.
    std::vector<Vec2> fwd = f.points, rev(f.points.rbegin(), f.points.rend());
    for (int end = 0; end < 2; ++end) {
      const std::vector<Vec2>& p = end == 0 ? rev : fwd;  // end 0: the start of the data
      const int last = m + n - 1;
      std::printf("arc (continuation %d, %s end), curvature outward (arc %.4f):", continuation,
                  end == 0 ? "start" : "last", 1 / radius);
      for (int j = last - 3; j + 1 < int(p.size()); ++j) std::printf(" %.4f", curvatureAt(p, j));
      std::printf("\n");
      for (int j = last + 1; j + 1 < int(p.size()); ++j)
        EXPECT_LE(curvatureAt(p, j), curvatureAt(p, j - 1) + 1e-12) << "node " << j;
      pastEnd[continuation][end] = curvatureAt(p, last + 1);
      if (continuation) {
        // The overshoot's second differences are the end's, times 0.7 per node.
        const Vec2 c1 = p[last] - 2.0 * p[last + 1] + p[last + 2], c2 = p[last + 1] - 2.0 * p[last + 2] + p[last + 3];
        EXPECT_NEAR(norm(c2) / norm(c1), 0.7, 1e-9);
      } else {
        EXPECT_LT(pastEnd[0][end], 1e-9);  // the plain overshoot is straight
      }
    }
  }
  for (int end = 0; end < 2; ++end) {
    std::printf("arc: curvature right past the %s end: %.4f plain, %.4f continued (arc %.4f)\n",
                end == 0 ? "start" : "last", pastEnd[0][end], pastEnd[1][end], 1 / radius);
    EXPECT_LT(std::abs(pastEnd[1][end] - 1 / radius), std::abs(pastEnd[0][end] - 1 / radius));
  }
}

TEST(OvershootFit, FitErrorFallsWithLambda) {
  std::vector<Vec2> x;
  for (int i = 0; i < 80; ++i) x.push_back({double(i), 10 * std::sin(i / 9.0)});
  double previous = INFINITY;
  for (double lambda : {100.0, 10.0, 1.0, 0.1, 0.01, 0.001}) {
    const OvershootFit f = fitWithOvershoot(x, 4, 4, lambda);
    double e = 0;
    for (int i = 0; i < 80; ++i) e = std::max(e, norm(f.points[f.before + i] - x[i]));
    std::printf("smooth curve: lambda %-6g max fit error %.3e\n", lambda, e);
    EXPECT_LT(e, previous);
    previous = e;
  }
  EXPECT_LT(previous, 1e-2);
}

TEST(OvershootFit, BandedSolverMatchesEigenDenseLdlt) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  struct Case {
    int n, mb, ma;
    double lambda;
  };
  for (const Case& k : {Case{37, 5, 3, 2.7}, Case{3, 4, 4, 0.3}, Case{2, 3, 0, 10}, Case{60, 0, 7, 40}}) {
    std::vector<Vec2> x;
    for (int i = 0; i < k.n; ++i) x.push_back({0.4 * i + u(rng), std::sin(0.2 * i) + u(rng)});
    for (bool continuation : {false, true}) {
      const double e = maxDifference(fitWithOvershoot(x, k.mb, k.ma, k.lambda, continuation).points,
                                     denseFit(x, k.mb, k.ma, k.lambda, continuation));
      std::printf("n %d, m %d/%d, lambda %g, continuation %d: banded vs Eigen LDLT %.3g\n", k.n, k.mb, k.ma,
                  k.lambda, continuation, e);
      EXPECT_LT(e, 1e-9);
    }
  }
}

TEST(OvershootFit, EdgeCases) {
  const OvershootFit one = fitWithOvershoot({{2, 3}}, 2, 3, 4.0);
  ASSERT_EQ(one.points.size(), 6u);
  for (Vec2 p : one.points) EXPECT_EQ(p, Vec2(2, 3));
  const std::vector<Vec2> x = {{0, 0}, {1, 2}, {3, 3}};
  EXPECT_EQ(fitWithOvershoot(x, 0, 0, 0.0).points, x);
  EXPECT_THROW(fitWithOvershoot({}, 1, 1, 1.0), ParameterError);
  EXPECT_THROW(fitWithOvershoot(x, -1, 1, 1.0), ParameterError);
  EXPECT_THROW(fitWithOvershoot(x, 1, 1, -1.0), ParameterError);
  EXPECT_THROW(fitWithOvershoot(x, 1, 1, NAN), ParameterError);
}

// ---- runs -----------------------------------------------------------------

namespace {

SampleSet sampleSet(const std::vector<std::vector<Vec2>>& lines) {
  SampleSet s;
  for (std::size_t r = 0; r < lines.size(); ++r) {
    for (Vec2 p : lines[r]) {
      StrokeSample q;
      q.position = p;
      s.samples.push_back(q);
      s.line.push_back(int(r));
    }
    s.start.push_back(int(s.samples.size()));
  }
  return s;
}

std::vector<Vec2> points(int n) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) p.push_back({double(i), 0});
  return p;
}

void printRuns(const char* what, const std::vector<SampleRun>& runs) {
  std::printf("%s:", what);
  for (const SampleRun& r : runs) std::printf(" (line %d, first %d, count %d)", r.line, r.first, r.count);
  std::printf("\n");
}

// A square of side 40 traced from 5.5 along its first side at unit spacing,
// so every corner falls halfway between two samples (offsets 34.5, 74.5, ...).
std::vector<Vec2> square() {
  std::vector<Vec2> p;
  for (int i = 0; i < 160; ++i) {
    const double s = std::fmod(i + 5.5, 160.0), t = std::fmod(s, 40.0);
    const int side = int(s / 40);
    const Vec2 corner[4] = {{0, 0}, {40, 0}, {40, 40}, {0, 40}}, dir[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    p.push_back(corner[side] + t * dir[side]);
  }
  return p;
}

}  // namespace

TEST(StrokeRuns, ClosedLineWithOneLabelIsOneRun) {
  const SampleSet s = sampleSet({points(3), points(8)});
  const auto runs = contiguousRuns(s, {4, 4, 4, 7, 7, 7, 7, 7, 7, 7, 7}, {false, true});
  printRuns("one label", runs);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1].line, 1);
  EXPECT_EQ(runs[1].first, 3);
  EXPECT_EQ(runs[1].count, 8);
}

TEST(StrokeRuns, LabelRunAcrossAClosedLinesStartWraps) {
  const SampleSet s = sampleSet({points(8)});
  const auto runs = contiguousRuns(s, {1, 1, 2, 2, 2, 1, 1, 1}, {true});
  printRuns("wrap", runs);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].first, 2);
  EXPECT_EQ(runs[0].count, 3);
  EXPECT_EQ(runs[1].first, 5);  // samples 5, 6, 7, 0, 1
  EXPECT_EQ(runs[1].count, 5);
  // The same labels on an open line: three runs, nothing wraps.
  EXPECT_EQ(contiguousRuns(s, {1, 1, 2, 2, 2, 1, 1, 1}, {false}).size(), 3u);
}

TEST(StrokeRuns, OpenLineSplitsAtEachLabelChange) {
  const SampleSet s = sampleSet({points(5)});
  const auto runs = contiguousRuns(s, {0, 0, 1, 1, 0}, {false});
  printRuns("open 0,0,1,1,0", runs);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].count, 2);
  EXPECT_EQ(runs[1].first, 2);
  EXPECT_EQ(runs[1].count, 2);
  EXPECT_EQ(runs[2].first, 4);
  EXPECT_EQ(runs[2].count, 1);
  EXPECT_THROW(contiguousRuns(s, {0, 0, 1}, {false}), ParameterError);
}

TEST(StrokeRuns, SquareBreaksAtItsCorners) {
  const SampleSet s = sampleSet({points(4), square()});  // an open line first: offsets are global
  const auto runs = curvatureBreakRuns(s, {false, true}, 3, 0.5);
  printRuns("square", runs);
  ASSERT_EQ(runs.size(), 5u);
  int total = 0;
  for (int j = 1; j < 5; ++j) {
    const double offset = runs[j].first - 4, corner = 34.5 + 40 * (j - 1);
    std::printf("square: run %d starts at offset %g, corner at %g\n", j, offset, corner);
    EXPECT_LE(std::abs(offset - corner), 1.0);
    total += runs[j].count;
  }
  EXPECT_EQ(total, 160);
  EXPECT_GT(runs[4].first - 4 + runs[4].count, 160);  // the last side wraps past the start
}

TEST(StrokeRuns, CircleAndLineAreOneRun) {
  std::vector<Vec2> circle;
  for (int i = 0; i < 188; ++i) circle.push_back({30 * std::cos(2 * M_PI * i / 188), 30 * std::sin(2 * M_PI * i / 188)});
  const SampleSet s = sampleSet({circle, points(50)});
  const auto runs = curvatureBreakRuns(s, {true, false}, 3, 0.5);
  printRuns("circle, line", runs);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].count, 188);
  EXPECT_EQ(runs[1].count, 50);
}

TEST(StrokeRuns, OpenCornerSplitsOnce) {
  std::vector<Vec2> l;
  for (int i = 0; i <= 20; ++i) l.push_back({double(i), 0});
  for (int i = 1; i <= 20; ++i) l.push_back({20, double(i)});
  const auto runs = curvatureBreakRuns(sampleSet({l}), {false}, 3, 0.5);
  printRuns("open L", runs);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1].first, 20);
  EXPECT_THROW(curvatureBreakRuns(sampleSet({l}), {false}, 0, 0.5), ParameterError);
}

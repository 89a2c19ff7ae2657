// Stroke samples and their affinities (SPEC 4.1, 4.2) against hand-computed
// numbers and closed forms: the arc length on a known circle, the figure-8
// formula, spacing along a line and a circle, the grid search against brute
// force.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "photic/core/error.h"
#include "photic/strokes/affinity.h"
#include "photic/strokes/samples.h"

using namespace photic;

namespace {

constexpr double kPi = 3.14159265358979323846;

double angleBetweenUndirected(Vec2 a, Vec2 b) {
  return std::atan2(std::abs(a.x * b.y - a.y * b.x), std::abs(dot(a, b)));
}

// The message of the ParameterError that f throws ("" when it throws none).
template <class F>
std::string parameterErrorOf(F&& f) {
  try {
    f();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

StrokeInputLine inputLine(std::vector<Vec2> points, bool closed = false) {
  StrokeInputLine line;
  line.points = std::move(points);
  line.closed = closed;
  return line;
}

SampleSet randomSamples(int n, double width, double height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(0, width), y(0, height), angle(0, kPi);
  SampleSet set;
  for (int i = 0; i < n; ++i) {
    StrokeSample s;
    s.position = {x(rng), y(rng)};
    const double a = angle(rng);
    s.tangent = {std::cos(a), std::sin(a)};
    set.samples.push_back(s);
    set.line.push_back(0);
  }
  set.samples[1].position = set.samples[0].position;  // coincident samples are a pair too
  set.start.push_back(n);
  return set;
}

// The definition of W (affinity.h) pair by pair: the reference for the grid.
SparseAffinity bruteForce(const SampleSet& set, const AffinityParameters& p) {
  auto directed = [&](const StrokeSample& a, const StrokeSample& b) {
    return p.measure == AffinityMeasure::Figure8
               ? figure8Affinity(a.position, a.tangent, b.position, b.tangent, p.sigma, p.alpha)
               : arcAffinity(a.position, a.tangent, b.position, b.tangent, p.sigma);
  };
  SparseAffinity w;
  w.n = int(set.size());
  for (std::size_t i = 0; i < set.size(); ++i) {
    for (std::size_t j = 0; j < set.size(); ++j) {
      const Vec2 d = set.samples[j].position - set.samples[i].position;
      if (i == j || d.x * d.x + d.y * d.y > p.radius * p.radius) continue;
      const double v = std::sqrt(directed(set.samples[i], set.samples[j]) * directed(set.samples[j], set.samples[i]));
      if (v < 1e-12) continue;
      w.column.push_back(int(j));
      w.weight.push_back(v);
    }
    w.rowStart.push_back(int(w.column.size()));
  }
  return w;
}

void expectSameMatrix(const SparseAffinity& a, const SparseAffinity& b) {
  EXPECT_EQ(a.n, b.n);
  EXPECT_EQ(a.rowStart, b.rowStart);
  EXPECT_EQ(a.column, b.column);
  EXPECT_EQ(a.weight, b.weight);
}

}  // namespace

// ---- the arc measure -------------------------------------------------------

TEST(Affinity, CollinearPointsHaveArcLengthEqualToChord) {
  EXPECT_EQ(arcLength({1, 2}, {1, 0}, {4, 2}), 3.0);
  EXPECT_EQ(arcLength({1, 2}, {1, 0}, {-2, 2}), 3.0);  // behind p_i: the tangent is undirected
  EXPECT_EQ(arcLength({1, 2}, {1, 0}, {1, 2}), 0.0);
  const double diagonal = arcLength({0, 0}, {0.6, 0.8}, {3, 4});
  std::printf("collinear: l = %.17g (c = 5)\n", diagonal);
  EXPECT_NEAR(diagonal, 5.0, 1e-14);
  // (o_i · o_j)² exp(−c²/σ²) with o_i · o_j = 0.96, c = 5, σ = 10: 0.9216 e^{−1/4}.
  const double w = arcAffinity({0, 0}, {0.6, 0.8}, {3, 4}, {0.8, 0.6}, 10);
  std::printf("collinear: W = %.17g (hand 0.7177428016786067)\n", w);
  EXPECT_NEAR(w, 0.7177428016786067, 1e-14);
}

TEST(Affinity, ArcLengthOnAKnownCircleIsRadiusTimesAngle) {
  // The circle of radius r through p_i = (0, 0) tangent to o_i = (1, 0) has
  // its centre at (0, r); at arc angle φ it passes (r sin φ, r − r cos φ).
  const double r = 10;
  double worst = 0;
  for (double phi : {0.01, 0.1, 0.5, 1.0, 2.0, 3.0, kPi}) {
    const Vec2 pj{r * std::sin(phi), r - r * std::cos(phi)};
    for (Vec2 oi : {Vec2{1, 0}, Vec2{-1, 0}}) {
      const double l = arcLength({0, 0}, oi, pj);
      worst = std::max(worst, std::abs(l - r * phi) / (r * phi));
      EXPECT_NEAR(l, r * phi, 1e-12 * r * phi) << "phi " << phi;
    }
  }
  std::printf("circle r = 10: worst relative error of l against r*phi: %.3g\n", worst);
}

TEST(Affinity, ArcLengthIsContinuousAsThetaGoesToZero) {
  const double c = 7;
  EXPECT_EQ(arcLength({0, 0}, {1, 0}, {c, 0}), c);
  // θ/sin θ in long double as the reference, across the small-angle branch.
  for (double theta : {1e-12, 1e-9, 1e-6, 1e-4 * (1 - 1e-9), 1e-4 * (1 + 1e-9), 1e-3, 0.1}) {
    const Vec2 pj{c * std::cos(theta), c * std::sin(theta)};
    const long double t = std::atan2((long double)pj.y, (long double)pj.x);
    const double expected = double((long double)norm(pj) * t / std::sin(t));
    const double l = arcLength({0, 0}, {1, 0}, pj);
    std::printf("theta %.10g: l = %.17g, c*theta/sin(theta) = %.17g\n", theta, l, expected);
    EXPECT_NEAR(l, expected, 4e-16 * c) << "theta " << theta;
  }
  EXPECT_NEAR(arcLength({0, 0}, {1, 0}, {c * std::cos(1e-9), c * std::sin(1e-9)}), c, 1e-15 * c);
}

TEST(Affinity, ParallelOffsetLinesMatchHandNumbers) {
  // p_j = (4, 3) off p_i = (0, 0), both tangents (1, 0): c = 5, θ = atan(3/4),
  // l = 5 θ / 0.6 = 5.362509239944036, W = exp(−(l/8)²) = 0.6380616335007528.
  const double l = arcLength({0, 0}, {1, 0}, {4, 3});
  const double w = arcAffinity({0, 0}, {1, 0}, {4, 3}, {1, 0}, 8);
  std::printf("parallel offset: l = %.17g, W_arc = %.17g\n", l, w);
  EXPECT_NEAR(l, 5.362509239944036, 1e-13);
  EXPECT_NEAR(w, 0.6380616335007528, 1e-14);
  // Figure-8: d_o = 4, d_p = 3, α = 2: (4 + 2·3/4) = 5.5, W = exp(−(5.5/8)²).
  const double w8 = figure8Affinity({0, 0}, {1, 0}, {4, 3}, {1, 0}, 8, 2);
  std::printf("parallel offset: W_figure8 = %.17g (hand 0.6233443089596343)\n", w8);
  EXPECT_NEAR(w8, 0.6233443089596343, 1e-14);
}

TEST(Affinity, PerpendicularTangentsGiveZeroForBothMeasures) {
  for (Vec2 oj : {Vec2{0, 1}, Vec2{0, -1}}) {
    EXPECT_EQ(arcAffinity({0, 0}, {1, 0}, {3, 0}, oj, 8), 0.0);
    EXPECT_EQ(figure8Affinity({0, 0}, {1, 0}, {3, 0}, oj, 8, 2), 0.0);
    EXPECT_EQ(arcAffinity({0, 0}, {1, 0}, {2, 1}, oj, 8), 0.0);
  }
}

TEST(Affinity, Figure8MatchesHandNumbers) {
  // o_i = (0.6, 0.8), p_j = p_i + 2 o_i + 1·(−0.8, 0.6): d_o = 2, d_p = 1;
  // o_j = (1, 0): |o_i · o_j| = 0.6; α = 0.5, σ = 3: (2 + 0.5/2)/3 = 0.75,
  // W = 0.6 e^{−0.5625} = 0.3418696948385538.
  const Vec2 pi{5, -1}, oi{0.6, 0.8};
  const Vec2 pj = pi + 2.0 * oi + Vec2{-0.8, 0.6};
  const double w = figure8Affinity(pi, oi, pj, {1, 0}, 3, 0.5);
  std::printf("figure-8: W = %.17g (hand 0.3418696948385538)\n", w);
  EXPECT_NEAR(w, 0.3418696948385538, 1e-14);
  // Straight off the tangent line the offset term is infinite: 0; without it
  // (α = 0) the weight is exp(0) · |o_i · o_j|; at p_j = p_i it is |o_i · o_j|.
  EXPECT_EQ(figure8Affinity({0, 0}, {1, 0}, {0, 2}, {1, 0}, 3, 0.5), 0.0);
  EXPECT_EQ(figure8Affinity({0, 0}, {1, 0}, {0, 2}, {0.6, 0.8}, 3, 0), 0.6);
  EXPECT_EQ(figure8Affinity(pi, oi, pi, {1, 0}, 3, 0.5), 0.6);
}

// ---- the sparse matrix -----------------------------------------------------

TEST(Affinity, MatrixIsSymmetricWithoutDiagonalAndSortedRows) {
  const SampleSet set = randomSamples(400, 120, 80, 7);
  for (AffinityMeasure measure : {AffinityMeasure::CircularArc, AffinityMeasure::Figure8}) {
    AffinityParameters p;
    p.measure = measure;
    const SparseAffinity w = affinityMatrix(set, p);
    ASSERT_EQ(w.n, 400);
    ASSERT_EQ(w.rowStart.size(), 401u);
    ASSERT_EQ(std::size_t(w.rowStart.back()), w.nonZeros());
    std::size_t checked = 0;
    for (int i = 0; i < w.n; ++i)
      for (int k = w.rowStart[i]; k < w.rowStart[i + 1]; ++k) {
        const int j = w.column[k];
        EXPECT_NE(i, j);
        if (k > w.rowStart[i]) EXPECT_LT(w.column[k - 1], j);
        EXPECT_GE(w.weight[k], 1e-12);
        const auto begin = w.column.begin() + w.rowStart[j], end = w.column.begin() + w.rowStart[j + 1];
        const auto it = std::lower_bound(begin, end, i);
        ASSERT_TRUE(it != end && *it == i) << i << " -> " << j << " has no mirror";
        EXPECT_EQ(w.weight[std::size_t(it - w.column.begin())], w.weight[k]);
        ++checked;
      }
    std::printf("measure %d: %zu entries, each mirrored with the same weight\n", int(measure), checked);
    EXPECT_GT(checked, 400u);
  }
}

TEST(Affinity, PairBeyondTheRadiusGetsNoEntry) {
  auto pair = [](double distance) {
    SampleSet set;
    set.samples.resize(2);
    set.samples[0].tangent = set.samples[1].tangent = {1, 0};
    set.samples[1].position = {distance, 0};
    set.line = {0, 0};
    set.start = {0, 2};
    AffinityParameters p;
    p.radius = 10;
    return affinityMatrix(set, p);
  };
  const SparseAffinity inside = pair(9.5), outside = pair(10.5);
  ASSERT_EQ(inside.nonZeros(), 2u);
  EXPECT_NEAR(inside.weight[0], std::exp(-(9.5 / 8) * (9.5 / 8)), 1e-15);
  EXPECT_EQ(outside.nonZeros(), 0u);
  EXPECT_EQ(outside.rowStart, (std::vector<int>{0, 0, 0}));
}

TEST(Affinity, GridMatchesBruteForceForEveryThreadCount) {
  struct Case {
    int n;
    double width, height, radius;
    AffinityMeasure measure;
  };
  // The last case has far more radius-wide cells than samples, so the grid
  // widens its cells: the search must stay complete.
  for (const Case& c : {Case{1500, 300, 200, 24, AffinityMeasure::CircularArc},
                        Case{1500, 300, 200, 24, AffinityMeasure::Figure8},
                        Case{800, 50, 400, 10, AffinityMeasure::CircularArc},
                        Case{3000, 1e5, 1e5, 600, AffinityMeasure::CircularArc}}) {
    const SampleSet set = randomSamples(c.n, c.width, c.height, unsigned(c.n + c.width));
    AffinityParameters p;
    p.measure = c.measure;
    p.radius = c.radius;
    p.sigma = c.radius / 3;
    const SparseAffinity reference = bruteForce(set, p);
    const SparseAffinity grid = affinityMatrix(set, p);
    std::printf("n %d, %gx%g, radius %g: %zu entries (brute force %zu)\n", c.n, c.width, c.height, c.radius,
                grid.nonZeros(), reference.nonZeros());
    EXPECT_GT(reference.nonZeros(), 200u);
    expectSameMatrix(grid, reference);
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    expectSameMatrix(affinityMatrix(set, p), grid);
  }
}

TEST(Affinity, BadParametersThrowNamingTheParameter) {
  const SampleSet set = randomSamples(10, 10, 10, 1);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = INFINITY;
  auto messageFor = [&](double sigma, double alpha, double radius) {
    AffinityParameters p;
    p.sigma = sigma, p.alpha = alpha, p.radius = radius;
    return parameterErrorOf([&] { affinityMatrix(set, p); });
  };
  for (double bad : {-1.0, 0.0, nan, inf}) {
    EXPECT_NE(messageFor(bad, 2, 24).find("sigma"), std::string::npos) << bad;
    EXPECT_NE(messageFor(8, 2, bad).find("radius"), std::string::npos) << bad;
  }
  for (double bad : {-1.0, nan, inf}) EXPECT_NE(messageFor(8, bad, 24).find("alpha"), std::string::npos) << bad;
  EXPECT_EQ(messageFor(8, 0, 24), "");
  std::printf("message: %s\n", messageFor(-1, 2, 24).c_str());
}

// ---- samples -----------------------------------------------------------------

TEST(Samples, SpacingIsExactAlongAStraightLine) {
  // (0, 0) → (10, 5) through an uneven middle vertex; depth and |∇f| linear in
  // arc length, so their linear interpolation is exact.
  const double length = std::sqrt(125.0), spacing = 0.7;
  StrokeInputLine line = inputLine({{0, 0}, {2, 1}, {10, 5}});
  line.depth = {2, 2 + 0.5 * length / 5, 2 + 0.5 * length};
  line.gradientMagnitude = {1, 1 - 0.01 * length / 5, 1 - 0.01 * length};
  const SampleSet set = resampleLines({line}, spacing, 3);
  const std::size_t expected = std::size_t(std::floor(length / spacing)) + 1;
  ASSERT_EQ(set.size(), expected);
  EXPECT_EQ(set.start, (std::vector<int>{0, int(expected)}));
  const Vec2 direction{2 / std::sqrt(5.0), 1 / std::sqrt(5.0)};
  double worstSpacing = 0, worstTangent = 0;
  for (std::size_t m = 0; m < set.size(); ++m) {
    const StrokeSample& s = set.samples[m];
    EXPECT_NEAR(s.arcLength, double(m) * spacing, 1e-12);
    EXPECT_NEAR(s.depth, 2 + 0.5 * s.arcLength, 1e-12);
    EXPECT_NEAR(s.gradientMagnitude, 1 - 0.01 * s.arcLength, 1e-12);
    EXPECT_NEAR(norm(s.tangent), 1, 1e-12);
    worstTangent = std::max(worstTangent, angleBetweenUndirected(s.tangent, direction));
    if (m == 0) continue;
    const double chord = norm(s.position - set.samples[m - 1].position);
    worstSpacing = std::max(worstSpacing, std::abs(chord / spacing - 1));
  }
  std::printf("straight line: %zu samples, worst relative spacing error %.3g, worst tangent %.3g rad\n", set.size(),
              worstSpacing, worstTangent);
  EXPECT_LT(worstSpacing, 1e-9);
  EXPECT_LT(worstTangent, 1e-12);
}

TEST(Samples, CircleSpacingAndTangents) {
  const double r = 50, spacing = 2.5;
  const int vertices = 2000;
  std::vector<Vec2> points;
  for (int k = 0; k < vertices; ++k) {
    const double a = 2 * kPi * k / vertices;
    points.push_back({100 + r * std::cos(a), 80 + r * std::sin(a)});
  }
  const SampleSet set = resampleLines({inputLine(points, true)}, spacing, 5);
  const double edge = 2 * r * std::sin(kPi / vertices), perimeter = vertices * edge;  // the polygon's
  // Arc length along the polygon from vertex 0 to a point on it, measured
  // from the point's angle: the vertex before it, plus the rest of the way.
  auto polygonArc = [&](Vec2 p) {
    double a = std::atan2(p.y - 80, p.x - 100);
    if (a < 0) a += 2 * kPi;
    const int k = std::min(vertices - 1, int(std::floor(a / (2 * kPi / vertices))));
    return k * edge + norm(p - points[std::size_t(k)]);
  };
  ASSERT_EQ(set.size(), std::size_t(std::ceil(perimeter / spacing)));
  double worstArc = 0, worstTangent = 0, shortestChord = 1e9;
  for (std::size_t m = 0; m < set.size(); ++m) {
    const StrokeSample& s = set.samples[m];
    const Vec2 radial = s.position - Vec2{100, 80};
    EXPECT_NEAR(norm(radial), r, r * (1 - std::cos(kPi / vertices)) + 1e-9);  // on the polygon
    worstTangent = std::max(worstTangent, angleBetweenUndirected(s.tangent, {-radial.y, radial.x}));
    if (m == 0) continue;
    EXPECT_NEAR(s.arcLength - set.samples[m - 1].arcLength, spacing, 1e-12);
    const double arc = polygonArc(s.position) - polygonArc(set.samples[m - 1].position);
    worstArc = std::max(worstArc, std::abs(arc / spacing - 1));
    const double chord = norm(s.position - set.samples[m - 1].position);
    shortestChord = std::min(shortestChord, chord);
    EXPECT_LE(chord, spacing * (1 + 1e-9));
  }
  const double wrapGap = perimeter - set.samples.back().arcLength;  // last sample → first, round the loop
  std::printf("circle: %zu samples, worst relative arc spacing error %.3g, shortest chord %.12g, wrap gap %.6g, worst "
              "tangent %.3g rad\n",
              set.size(), worstArc, shortestChord, wrapGap, worstTangent);
  EXPECT_LT(worstArc, 1e-9);
  // The circle's chord over arc `spacing`, up to the polygon's sag r (1 − cos(π/N)).
  EXPECT_NEAR(shortestChord, 2 * r * std::sin(spacing / (2 * r)), 2 * r * (1 - std::cos(kPi / vertices)));
  EXPECT_GT(wrapGap, 0);
  EXPECT_LE(wrapGap, spacing);
  EXPECT_LT(worstTangent, 1e-3);
}

TEST(Samples, ClosedSquareWrapsWithoutDuplicate) {
  const std::vector<Vec2> square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  std::vector<Vec2> repeated = square;
  repeated.push_back(square.front());
  const SampleSet set = resampleLines({inputLine(square, true), inputLine(repeated, true), inputLine(square, false)},
                                      1, 2);
  std::printf("square side 10, spacing 1: closed %d, closed with first point repeated %d, open %d samples\n",
              set.start[1] - set.start[0], set.start[2] - set.start[1], set.start[3] - set.start[2]);
  EXPECT_EQ(set.start, (std::vector<int>{0, 40, 80, 111}));  // perimeter 40: s = 0 … 39; open: 30 long, 31
  EXPECT_EQ(resampleLines({inputLine(square, true)}, 3, 2).size(), 14u);  // s = 0, 3, …, 39
  // Mid-side the fit is the side; at the corner the window wraps round the
  // loop onto both arms, whose least-squares line runs across the corner.
  EXPECT_LT(angleBetweenUndirected(set.samples[5].tangent, {1, 0}), 1e-12);
  EXPECT_LT(angleBetweenUndirected(set.samples[0].tangent, {1, -1}), 1e-12);
  EXPECT_LT(angleBetweenUndirected(set.samples[80].tangent, {1, 0}), 1e-12);  // open: never past the start
  for (int m = 0; m < 80; ++m) EXPECT_EQ(set.line[std::size_t(m)], m / 40);
}

TEST(Samples, LinesShorterThanOneSpacingGetNone) {
  const SampleSet set = resampleLines({inputLine({{0, 0}, {0.9, 0}}), inputLine({{0, 0}, {0.2, 0}, {0, 0.2}}, true),
                                       inputLine({}), inputLine({{5, 5}}), inputLine({{5, 5}, {5, 5}}),
                                       inputLine({{0, 0}, {2.5, 0}})},
                                      1, 2);
  EXPECT_EQ(set.start, (std::vector<int>{0, 0, 0, 0, 0, 0, 3}));
  EXPECT_EQ(set.line, (std::vector<int>{5, 5, 5}));
  EXPECT_EQ(set.lineCount(), 6u);
}

TEST(Samples, NonFinitePointsAreSkipped) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const SampleSet clean = resampleLines({inputLine({{0, 0}, {4, 0}, {4, 4}})}, 0.5, 1.5);
  const SampleSet dirty =
      resampleLines({inputLine({{nan, 0}, {0, 0}, {INFINITY, 1}, {4, 0}, {4, nan}, {4, 4}})}, 0.5, 1.5);
  ASSERT_EQ(dirty.size(), clean.size());
  for (std::size_t m = 0; m < clean.size(); ++m) {
    EXPECT_EQ(dirty.samples[m].position, clean.samples[m].position);
    EXPECT_EQ(dirty.samples[m].tangent, clean.samples[m].tangent);
  }
  EXPECT_EQ(resampleLines({inputLine({{nan, nan}, {nan, 1}}, true)}, 1, 1).size(), 0u);
}

TEST(Samples, BadParametersThrowNamingTheParameter) {
  const std::vector<StrokeInputLine> lines{inputLine({{0, 0}, {10, 0}})};
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), double(INFINITY)}) {
    EXPECT_NE(parameterErrorOf([&] { resampleLines(lines, bad, 2); }).find("spacing"), std::string::npos) << bad;
    EXPECT_NE(parameterErrorOf([&] { resampleLines(lines, 1, bad); }).find("tangent radius"), std::string::npos)
        << bad;
  }
  std::printf("message: %s\n", parameterErrorOf([&] { resampleLines(lines, -1, 2); }).c_str());
}

// dbsc_envelope/<n>: the outlines of n disk B-spline strokes (SPEC 5.2) as
// closed contours of cubic Béziers (what SVG/PDF export will write), by the
// batch outlineContours (strokes spread over the threads); _serial, the same
// one stroke after another on one thread; _polygon, outline() polygons, one
// after another. All at a quarter-pixel tolerance with round caps. The
// strokes: the random drawing of strokes_fit (20–200 px each), every one
// approximated by a cubic DBSC with one control disk per 10 px (at least 4),
// radius 1.5 px tapering to 0.3 at both ends; the construction is outside the
// timing. Goal (issue 10): 5,000 outlines ≤ 20 ms. Counter: Béziers per stroke.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "photic/dbsc/bspline.h"
#include "photic/dbsc/envelope.h"
#include "photic/dbsc/outline.h"
#include "random_strokes.h"

using namespace photic;

namespace {

std::vector<DiskBSpline> randomDiskStrokes(int count) {
  std::vector<DiskBSpline> out;
  for (const std::vector<Vec2>& points : bench::randomStrokes(count)) {
    const int n = int(points.size());
    std::vector<double> radii(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const double f = double(i) / (n - 1);  // taper: 0.3 px at the ends, 1.5 in the middle
      radii[std::size_t(i)] = 0.3 + 1.2 * std::sin(3.14159265358979 * f);
    }
    out.push_back(approximateDisks(points, radii, 3, std::max(4, n / 10), Parameterization::ChordLength));
  }
  return out;
}

void BM_dbsc_envelope_beziers(benchmark::State& state) {
  const std::vector<DiskBSpline> strokes = randomDiskStrokes(int(state.range(0)));
  std::size_t segments = 0;
  for (auto _ : state) {
    const std::vector<std::vector<BezierContour>> outlines = outlineContours(strokes, 0.25);
    benchmark::DoNotOptimize(outlines.data());
    segments = 0;
    for (const std::vector<BezierContour>& contours : outlines)
      for (const BezierContour& c : contours) segments += c.size();
  }
  state.counters["beziers_per_stroke"] = double(segments) / double(strokes.size());
}

// One stroke after another on this thread.
template <class Outline>
void eachStroke(benchmark::State& state, Outline outlineOf) {
  const std::vector<DiskBSpline> strokes = randomDiskStrokes(int(state.range(0)));
  for (auto _ : state)
    for (const DiskBSpline& s : strokes) {
      const auto result = outlineOf(s);
      benchmark::DoNotOptimize(result.data());
    }
}

void BM_dbsc_envelope_serial(benchmark::State& state) {
  eachStroke(state, [](const DiskBSpline& s) { return outlineContours(s, 0.25); });
}

void BM_dbsc_envelope_polygons(benchmark::State& state) {
  eachStroke(state, [](const DiskBSpline& s) { return outline(s, 0.25); });
}

const int registered = [] {
  for (auto* bm : {benchmark::RegisterBenchmark("dbsc_envelope", BM_dbsc_envelope_beziers),
                   benchmark::RegisterBenchmark("dbsc_envelope_serial", BM_dbsc_envelope_serial),
                   benchmark::RegisterBenchmark("dbsc_envelope_polygon", BM_dbsc_envelope_polygons)})
    bm->Arg(5000)->Unit(benchmark::kMillisecond)->MinTime(0.5)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
  return 0;
}();

}  // namespace

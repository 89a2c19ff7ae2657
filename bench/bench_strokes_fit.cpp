// strokes_fit/1000: the spline fit with overshoot (SPEC 4.4) on a drawing's
// worth of strokes, 1,000 of 20–200 samples, each fitted with m = 4 nodes of
// overshoot at both ends and λ = 4 (the stroke stage's defaults). The strokes
// are smooth random curves with a pixel's noise, the same every run (fixed
// seed), so timings compare across builds. Goal: ≤ 20 ms for the 1,000.
#include <benchmark/benchmark.h>

#include <vector>

#include "photic/strokes/fit.h"
#include "random_strokes.h"

using namespace photic;

namespace {

void BM_strokes_fit(benchmark::State& state) {
  const auto strokes = bench::randomStrokes(int(state.range(0)));
  for (auto _ : state) {
    for (const auto& s : strokes) {
      OvershootFit f = fitWithOvershoot(s, 4, 4, 4.0);
      benchmark::DoNotOptimize(f.points.data());
    }
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

const int registered = [] {
  benchmark::RegisterBenchmark("strokes_fit", BM_strokes_fit)
      ->Arg(1000)
      ->Unit(benchmark::kMillisecond)
      ->MinTime(0.3)
      ->Repetitions(5)
      ->ReportAggregatesOnly(true);
  return 0;
}();

}  // namespace

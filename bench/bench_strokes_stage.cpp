// strokes_stage/<model>: the whole strokes stage (samples → affinities →
// eigensolve → discretisation at the four default levels → runs → fits) on
// the visible lines of a model's default drawing at 1024², the scene's
// defaults otherwise. Goal (issue 9): ≤ 0.5 s, so the GUI shows strokes a
// moment after the view stops moving. Counters: samples, strokes and the
// stage's own parts (ms, means over the iterations).
#include <benchmark/benchmark.h>

#include <string>

#include "strokes_inputs.h"

using namespace photic;

namespace {

void BM_strokes_stage(benchmark::State& state, std::string name) {
  const std::vector<StrokeInputLine> inputs = bench::defaultDrawingLines(name, 1024);
  StrokeParameters params;
  params.enabled = true;
  StrokeStats stats, sum;
  std::size_t strokes = 0;
  for (auto _ : state) {
    const StrokeSet set = sketchStrokes(inputs, params, 1024, &stats);
    strokes = set.strokes.size();
    benchmark::DoNotOptimize(set.strokes.data());
    sum.samplingMs += stats.samplingMs;
    sum.affinityMs += stats.affinityMs;
    sum.eigensolveMs += stats.eigensolveMs;
    sum.discretizationMs += stats.discretizationMs;
    sum.fitMs += stats.fitMs;
  }
  const double n = double(std::max<std::int64_t>(1, state.iterations()));
  state.counters["samples"] = double(stats.samples);
  state.counters["strokes"] = double(strokes);
  state.counters["sampling_ms"] = sum.samplingMs / n;
  state.counters["affinity_ms"] = sum.affinityMs / n;
  state.counters["eigensolve_ms"] = sum.eigensolveMs / n;
  state.counters["discretization_ms"] = sum.discretizationMs / n;
  state.counters["fit_ms"] = sum.fitMs / n;
}

const int registered = [] {
  for (const char* name : {"bunny", "nefertiti"})
    benchmark::RegisterBenchmark((std::string("strokes_stage/") + name).c_str(), BM_strokes_stage, std::string(name))
        ->Unit(benchmark::kMillisecond)
        ->MinTime(1.0)
        ->Repetitions(3)
        ->ReportAggregatesOnly(true);
  return 0;
}();

}  // namespace

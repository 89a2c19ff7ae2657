// strokes_stage/<model>: the whole strokes stage (samples → affinities →
// eigensolve → discretisation at the four default levels → runs → fits) on
// the visible lines of a model's default drawing at 1024², the scene's
// defaults otherwise. Goal (issue 9): ≤ 0.5 s, so the GUI shows strokes a
// moment after the view stops moving. Counters: samples, strokes and the
// stage's own parts (ms, means over the iterations).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>

#include "photic/scene/pipeline.h"

using namespace photic;

namespace {

std::string meshPath(const std::string& name) {
  for (const char* dir : {"assets/meshes", "../assets/meshes", "../../assets/meshes"})
    if (std::filesystem::exists(std::string(dir) + "/" + name + ".obj")) return std::string(dir) + "/" + name + ".obj";
  throw std::runtime_error("cannot find " + name + ".obj (run photic-bench from the repository root)");
}

// The default drawing's frame (pel, contours, boundaries, default view).
std::shared_ptr<const Frame> defaultFrame(const std::string& name) {
  Scene scene;
  scene.mesh.path = meshPath(name);
  RenderSession session;
  return session.render(scene).frame;
}

void BM_strokes_stage(benchmark::State& state, std::string name) {
  const auto frame = defaultFrame(name);
  const std::vector<StrokeInputLine> inputs = strokeInputs(*frame, {});
  StrokeParameters params;
  params.enabled = true;
  StrokeStats stats, sum;
  std::size_t strokes = 0;
  for (auto _ : state) {
    const StrokeSet set = sketchStrokes(inputs, params, frame->projector.width(), &stats);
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

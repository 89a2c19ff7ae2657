// style_stage/<medium>/<model>: the whole style stage of the pipeline
// (runStyle, scene/styled.h) at 2048² on a model's default view with the
// strokes stage on: the strokes' thickness schemes and modifiers (defaults:
// constant width and taper), the DBSC fit within the tolerance, outlines,
// and for a medium its render on the procedural "medium" paper. The frame
// (lines, visibility, strokes) is made once outside the timing by a
// RenderSession; what is timed is what an edit of the style recomputes.
// Goal (issue 10): a full 2048² pencil render of the nefertiti view <= 1 s.
// Counters: bodies, control disks, and the last run's fit and media times.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "photic/scene/styled.h"
#include "strokes_inputs.h"

using namespace photic;

namespace {

constexpr int kSize = 2048;

struct Prepared {
  std::unique_ptr<RenderSession> session;
  std::shared_ptr<const Frame> frame;
  Scene scene;
};

const Prepared& prepared(const std::string& model) {
  static std::map<std::string, Prepared> cache;
  auto it = cache.find(model);
  if (it != cache.end()) return it->second;
  Prepared p;
  p.scene.mesh.path = bench::meshPath(model);
  p.scene.output.width = p.scene.output.height = kSize;
  p.scene.strokes.parameters.enabled = true;
  p.session = std::make_unique<RenderSession>();
  p.frame = p.session->render(p.scene).frame;
  return cache.emplace(model, std::move(p)).first->second;
}

void BM_style_stage(benchmark::State& state, Medium medium, std::string model) {
  const Prepared& p = prepared(model);
  Scene scene = p.scene;
  scene.style.enabled = true;
  scene.style.medium = medium;
  StyleStats stats;
  for (auto _ : state) {
    const StyleResult r = runStyle(*p.frame, scene, p.session->geometry());
    stats = r.stats;
    benchmark::DoNotOptimize(r.styled.get());
  }
  state.counters["bodies"] = double(stats.bodies);
  state.counters["control_disks"] = double(stats.controlDisks);
  state.counters["fit_ms"] = stats.fitMs;
  state.counters["media_ms"] = stats.mediaMs;
}

const int registered = [] {
  for (Medium m : {Medium::Ink, Medium::Pencil, Medium::Charcoal, Medium::WetBrush})
    for (const char* model : {"bunny", "nefertiti"})
      benchmark::RegisterBenchmark(("style_stage/" + toString(m) + "/" + model).c_str(), BM_style_stage, m,
                                   std::string(model))
          ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true);
  return 0;
}();

}  // namespace

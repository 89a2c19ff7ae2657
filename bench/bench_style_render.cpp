// style_render/<medium>/<model>: renderMedia (SPEC §5.6) of every stroke of
// a model's default drawing at 2048², all strokes in one medium: per stroke
// the (t, u) triangulation at a quarter-pixel tolerance, 4 × 4-sample
// rasterisation, the medium's texture and its compositing rule, on the
// procedural "medium" paper at scale 2. The strokes: the strokes stage at its
// defaults on the default view, as DBSCs of constant radius 3 px at 2048 (a
// line 3 px wide at 1024; bench/media_strokes.h), made outside the timing.
// Goal (issue 10): the pencil render of nefertiti <= 1 s. Counters: strokes,
// triangles per stroke, inked pixels.
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

#include "media_strokes.h"
#include "photic/dbsc/outline.h"
#include "photic/style/media.h"
#include "photic/style/paper.h"

using namespace photic;

namespace {

constexpr int kSize = 2048;
constexpr double kScale = kSize / 1024.0;

const std::vector<MediaStroke>& modelStrokes(const std::string& model) {
  static std::map<std::string, std::vector<MediaStroke>> cache;
  auto it = cache.find(model);
  if (it != cache.end()) return it->second;
  std::vector<MediaStroke> strokes;
  std::uint64_t seed = 1;
  for (DiskBSpline& curve : bench::defaultDrawingCurves(model, kSize, 1.5 * kScale)) {
    MediaStroke s;
    s.curve = std::move(curve);
    s.colour = {0.12, 0.12, 0.14};
    s.grade = PencilGrade::B2;
    s.pressure = 0.8;
    s.seed = seed++;
    strokes.push_back(std::move(s));
  }
  return cache.emplace(model, std::move(strokes)).first->second;
}

void BM_style_render(benchmark::State& state, Medium medium, std::string model) {
  std::vector<MediaStroke> strokes = modelStrokes(model);
  for (MediaStroke& s : strokes) s.medium = medium;
  static const Paper paper = proceduralPaper("medium", 1);
  MediaOptions options;
  options.width = options.height = kSize;
  options.scale = kScale;
  options.paper = &paper;
  std::size_t inked = 0;
  for (auto _ : state) {
    const RasterImage image = renderMedia(strokes, options);
    benchmark::DoNotOptimize(image.rgba.data());
    state.PauseTiming();
    inked = 0;
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) inked += image.rgba[i] != 0;
    state.ResumeTiming();
  }
  std::size_t triangles = 0;
  for (const MediaStroke& s : strokes) triangles += triangulate(s.curve, options.tolerance).triangles.size() / 3;
  state.counters["strokes"] = double(strokes.size());
  state.counters["triangles_per_stroke"] = strokes.empty() ? 0.0 : double(triangles) / double(strokes.size());
  state.counters["inked_pixels"] = double(inked);
}

const int registered = [] {
  for (Medium m : {Medium::Ink, Medium::DryBrush, Medium::WetBrush, Medium::ThickBrush, Medium::Charcoal,
                   Medium::Pencil})
    for (const char* model : {"bunny", "nefertiti"})
      benchmark::RegisterBenchmark(("style_render/" + toString(m) + "/" + model).c_str(), BM_style_render, m,
                                   std::string(model))
          ->Unit(benchmark::kMillisecond)->MinTime(1.0)->Repetitions(3)->ReportAggregatesOnly(true);
  return 0;
}();

}  // namespace

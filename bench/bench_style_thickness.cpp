// style_thickness/<config>/<n>: strokeBodies (docs/thickness.md) on the
// random drawing of strokes_fit (n strokes of 20–200 px, ~1 px steps), with
// per-point depth and strength, at 1024 px: "default" is the defaults
// (constant, taper, subdivision to 2 px); "all" every scheme and every
// modifier on (smoothing, stretch, tip removal, displacement, dashes).
// style_isophote/<size>: isophoteDistances of a size² shading-like image
// (a lit sphere's n·l, 4 levels, background outside) and the lookup at
// 100,000 points. Counter: bodies (or pixels) per call.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "photic/style/modifiers.h"
#include "photic/style/thickness.h"
#include "random_strokes.h"

using namespace photic;

namespace {

std::vector<ThicknessInput> randomInputs(int count) {
  std::vector<ThicknessInput> out;
  std::uint64_t id = 0;
  for (const std::vector<Vec2>& points : bench::randomStrokes(count)) {
    ThicknessInput in;
    in.points = points;
    for (const Vec2& p : points) {
      in.depth.push_back(2 + p.y / 1000);
      in.strength.push_back(0.5 + 0.5 * std::sin(p.x / 50));
    }
    in.id = id++;
    out.push_back(std::move(in));
  }
  return out;
}

void BM_style_thickness(benchmark::State& state, bool everything) {
  const std::vector<ThicknessInput> inputs = randomInputs(int(state.range(0)));
  ThicknessParameters params;
  StrokeModifiers modifiers;
  if (everything) {
    for (ThicknessScheme s : allThicknessSchemes())
      if (s != ThicknessScheme::Isophote) setEnabled(params, s, true);  // no isophote data in this drawing
    for (StrokeModifierKind k : allStrokeModifiers()) setEnabled(modifiers, k, true);
  }
  ThicknessContext context;
  context.nearDepth = 2;
  context.farDepth = 3;
  std::size_t bodies = 0;
  for (auto _ : state) {
    const std::vector<StrokeBody> out = strokeBodies(inputs, params, modifiers, context);
    bodies = out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["bodies"] = double(bodies);
}

void BM_style_isophote(benchmark::State& state) {
  const int n = int(state.range(0));
  std::vector<float> shading(std::size_t(n) * n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double u = (x + 0.5) / n * 2 - 1, v = (y + 0.5) / n * 2 - 1, r2 = u * u + v * v;
      // n·l of a unit sphere lit from the upper left, -1 off the sphere.
      const double z = std::sqrt(std::max(0.0, 1 - r2 / 0.81));
      shading[std::size_t(y) * n + x] =
          r2 < 0.81 ? float(std::max(0.0, (-0.4 * u / 0.9 - 0.4 * v / 0.9 + 0.82 * z))) : -1.0f;
    }
  std::vector<Vec2> points;
  for (int k = 0; k < 100000; ++k) points.push_back({(k * 0.6180339887 - std::floor(k * 0.6180339887)) * n, (k % n) + 0.25});
  for (auto _ : state) {
    const std::vector<float> field = isophoteDistances(shading, n, n, 4);
    const std::vector<double> at = sampleGrid(field, n, n, points);
    benchmark::DoNotOptimize(at.data());
  }
  state.counters["pixels"] = double(n) * n;
}

const int registered = [] {
  for (int n : {2000, 10000}) {
    benchmark::RegisterBenchmark("style_thickness/default", BM_style_thickness, false)->Arg(n)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("style_thickness/all", BM_style_thickness, true)->Arg(n)->Unit(benchmark::kMillisecond);
  }
  for (int n : {1024, 2048})
    benchmark::RegisterBenchmark("style_isophote", BM_style_isophote)->Arg(n)->Unit(benchmark::kMillisecond);
  return 0;
}();

}  // namespace

// strokes_ncut/<n>: N-way normalized cuts (SPEC 4.3) at K = 90, the
// eigensolve and the rotation discretisation, on n = 2000, 5000, 20000
// samples. Counters: eigen_ms and discretize_ms (mean per run), components,
// Lanczos restarts, plain_lanczos (problems solved by plain, not
// shift-invert, Lanczos), entries of W.
//
// The samples are those of a real drawing: bunny's default drawing (pel,
// contours, boundaries) with its lines scaled so that the strokes stage's
// 2 px spacing gives n samples (the drawing at about 190, 470 and 1,880
// pixels wide), and W is photic::affinityMatrix with the arc measure, σ =
// 8 px, pairs within 24 px (3σ), as scikit-learn's anchor figures were taken.
//
// PHOTIC_WRITE_AFFINITY=<dir> also writes each W to <dir>/W_<n>.txt (first
// line n, then "i j w" per entry, both directions) for
// scripts/sklearn-ncut.py, so scikit-learn runs on the same matrix.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "photic/strokes/affinity.h"
#include "photic/strokes/ncut.h"
#include "strokes_inputs.h"

using namespace photic;

namespace {

// The drawing's samples at about n, and their affinity.
SparseAffinity drawingAffinity(int n) {
  std::vector<StrokeInputLine> lines = bench::defaultDrawingLines("bunny", 1024);
  double length = 0;
  for (const StrokeInputLine& l : lines)
    for (std::size_t k = 1; k < l.points.size(); ++k) length += norm(l.points[k] - l.points[k - 1]);
  const double scale = 2.0 * n / length;
  for (StrokeInputLine& l : lines)
    for (Vec2& p : l.points) p = p * scale;
  AffinityParameters a;  // arc, σ = 8, radius 24
  return affinityMatrix(resampleLines(lines, 2.0, 4.0), a);
}

void writeAffinity(const SparseAffinity& W, const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return;
  std::fprintf(f, "%d\n", W.n);
  for (int i = 0; i < W.n; ++i)
    for (int e = W.rowStart[i]; e < W.rowStart[i + 1]; ++e) std::fprintf(f, "%d %d %.17g\n", i, W.column[e], W.weight[e]);
  std::fclose(f);
}

void BM_strokes_ncut(benchmark::State& state, int n) {
  const int K = 90;
  const SparseAffinity W = drawingAffinity(n);
  if (const char* dir = std::getenv("PHOTIC_WRITE_AFFINITY"))
    writeAffinity(W, std::string(dir) + "/W_" + std::to_string(n) + ".txt");
  using Clock = std::chrono::steady_clock;
  double eigenMs = 0, discretizeMs = 0;
  SpectralEmbedding e;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    e = spectralEmbedding(W, K);
    const auto t1 = Clock::now();
    const std::vector<int> labels = discretize(e, K, Discretization::Rotation, 0);
    const auto t2 = Clock::now();
    benchmark::DoNotOptimize(labels.data());
    eigenMs += std::chrono::duration<double, std::milli>(t1 - t0).count();
    discretizeMs += std::chrono::duration<double, std::milli>(t2 - t1).count();
  }
  const double runs = double(std::max<std::int64_t>(1, state.iterations()));
  state.counters["eigen_ms"] = eigenMs / runs;
  state.counters["discretize_ms"] = discretizeMs / runs;
  state.counters["components"] = e.components;
  state.counters["restarts"] = e.iterations;
  state.counters["plain_lanczos"] = e.plainLanczos;
  state.counters["entries"] = double(W.nonZeros());
  state.counters["samples"] = double(W.n);
}

const int registered = [] {
  for (const int n : {2000, 5000, 20000})
    benchmark::RegisterBenchmark(("strokes_ncut/" + std::to_string(n)).c_str(), BM_strokes_ncut, n)
        ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
  return 0;
}();

}  // namespace

// strokes_ncut/<n>: N-way normalized cuts (SPEC 4.3) at K = 90, the
// eigensolve and the rotation discretisation, on n = 2000, 5000, 20000
// samples. Counters: eigen_ms and discretize_ms (mean per run), components,
// Lanczos restarts, entries of W.
//
// FOR NOW the affinity comes from synthetic samples along random smooth
// curves and a local arc-affinity (σ = 8 px, radius 24 px, SPEC 4.2) on a
// simple grid, because photic::affinityMatrix is being written at the same
// time; the lead will switch this to real drawings and photic::affinityMatrix.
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

using namespace photic;

namespace {

struct Sample {
  double x, y, tx, ty;  // position (px), unit undirected tangent
};

// Curves of 50 – 400 samples 2 px apart whose curvature wanders smoothly,
// started at random in a square sized so that the ink density does not
// depend on n (about one sample per 100 px²).
std::vector<Sample> curveSamples(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double side = 10 * std::sqrt(double(n)), spacing = 2;
  std::vector<Sample> out;
  out.reserve(n);
  while (int(out.size()) < n) {
    double x = side * unit(rng), y = side * unit(rng), heading = 2 * M_PI * unit(rng), curvature = 0;
    const int length = std::min(n - int(out.size()), 50 + int(350 * unit(rng)));
    for (int s = 0; s < length; ++s) {
      out.push_back({x, y, std::cos(heading), std::sin(heading)});
      curvature = std::clamp(curvature + 0.004 * (unit(rng) - 0.5), -0.02, 0.02);  // radius ≥ 50 px
      heading += curvature * spacing;
      x += spacing * std::cos(heading);
      y += spacing * std::sin(heading);
    }
  }
  return out;
}

// SPEC 4.2's circular-arc measure from i towards j.
double arcWeight(const Sample& a, const Sample& b, double sigma) {
  const double cx = b.x - a.x, cy = b.y - a.y, c = std::hypot(cx, cy);
  const double cosTheta = std::min(1.0, std::abs(a.tx * cx + a.ty * cy) / c);
  const double theta = std::acos(cosTheta);
  const double l = theta < 1e-9 ? c : c * theta / std::sin(theta);
  const double o = a.tx * b.tx + a.ty * b.ty;
  return o * o * std::exp(-l * l / (sigma * sigma));
}

// W over the samples: pairs within `radius` by a grid of cells of that size,
// made symmetric by the geometric mean of the two directions.
SparseAffinity arcAffinity(const std::vector<Sample>& s, double sigma, double radius) {
  double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
  for (const Sample& p : s) {
    minX = std::min(minX, p.x), minY = std::min(minY, p.y);
    maxX = std::max(maxX, p.x), maxY = std::max(maxY, p.y);
  }
  const int nx = int((maxX - minX) / radius) + 1, ny = int((maxY - minY) / radius) + 1;
  auto cellOf = [&](const Sample& p) {
    return std::pair{int((p.x - minX) / radius), int((p.y - minY) / radius)};
  };
  std::vector<std::vector<int>> cells(std::size_t(nx) * ny);
  for (int i = 0; i < int(s.size()); ++i) {
    const auto [cx, cy] = cellOf(s[i]);
    cells[std::size_t(cy) * nx + cx].push_back(i);
  }
  SparseAffinity W;
  W.n = int(s.size());
  std::vector<std::pair<int, double>> row;
  for (int i = 0; i < W.n; ++i) {
    row.clear();
    const auto [cx, cy] = cellOf(s[i]);
    for (int y = std::max(0, cy - 1); y <= std::min(ny - 1, cy + 1); ++y)
      for (int x = std::max(0, cx - 1); x <= std::min(nx - 1, cx + 1); ++x)
        for (const int j : cells[std::size_t(y) * nx + x]) {
          if (j == i || std::hypot(s[j].x - s[i].x, s[j].y - s[i].y) > radius) continue;
          const double w = std::sqrt(arcWeight(s[i], s[j], sigma) * arcWeight(s[j], s[i], sigma));
          if (w >= 1e-12) row.emplace_back(j, w);
        }
    std::sort(row.begin(), row.end());
    for (const auto& [j, w] : row) {
      W.column.push_back(j);
      W.weight.push_back(w);
    }
    W.rowStart.push_back(int(W.column.size()));
  }
  return W;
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
  const SparseAffinity W = arcAffinity(curveSamples(n, 1), 8, 24);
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
  state.counters["entries"] = double(W.nonZeros());
}

const int registered = [] {
  for (const int n : {2000, 5000, 20000})
    benchmark::RegisterBenchmark(("strokes_ncut/" + std::to_string(n)).c_str(), BM_strokes_ncut, n)
        ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
  return 0;
}();

}  // namespace

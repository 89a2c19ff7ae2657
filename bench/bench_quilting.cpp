// synthesis_quilting/<size> (label: the inputs): imageQuilting
// (docs/synthesis.md ("Image quilting")) with the default parameters, A, A′ and B all
// size × size, one call per repetition. synthesis_example_source/<size>:
// exampleSource (the default Perona–Malik diffusion) on that A′. Inputs: the
// StyLit set (A the source scene's full render, A′ the artist's drawing, B
// the target's render; SPEC §6, shared/styles/README.md) from
// $PHOTIC_STYLIT_DIR or the folders bench_synthesis.cpp tries, the central
// square resized to size × size; without one, "synthetic": tone fields made
// here and A′ hatched from A (fixed seed), so no file outside the repository
// is needed. Counters: the channels of A′, and the candidate blocks scored
// per call (every position of A′, for every block of B′).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "photic/photo/photograph.h"
#include "photic/synthesis/example_source.h"
#include "photic/synthesis/image.h"
#include "photic/synthesis/quilting.h"

using namespace photic;

namespace {

struct Analogy {
  FloatImage a, aPrime, b;
};

// A smooth tone field: a lit ball over a graded floor, the ball placed by
// the seed.
FloatImage toneField(int size, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.3, 0.7);
  const double cx = u(rng) * size, cy = u(rng) * size, r = 0.25 * size;
  FloatImage im(size, size, 1);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double dx = (x - cx) / r, dy = (y - cy) / r, d2 = dx * dx + dy * dy;
      double v = 0.35 + 0.5 * double(y) / size;
      if (d2 < 1) v = std::clamp(0.15 + 0.8 * (std::sqrt(1 - d2) * 0.6 - dx * 0.3 - dy * 0.4), 0.0, 1.0);
      im.at(x, y) = float(v);
    }
  return im;
}

// Pencil hatching of a tone field: horizontal strokes every 4 px, crossed by
// vertical ones where the tone is below 0.45, each pixel inked where the
// tone asks for it (a fixed-seed jitter breaks the rows into strokes).
FloatImage hatch(const FloatImage& tone, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  FloatImage out(tone.width, tone.height, 1);
  for (int y = 0; y < tone.height; ++y)
    for (int x = 0; x < tone.width; ++x) {
      const float t = tone.at(x, y);
      const bool row = y % 4 == 0 && u(rng) < 1.2f - t, column = t < 0.45f && x % 4 == 0 && u(rng) < 1.0f - t;
      out.at(x, y) = row || column ? 0.15f + 0.2f * u(rng) : 0.95f;
    }
  return out;
}

FloatImage squeezed(const std::string& path, int size) {
  // resizePhotograph keeps the aspect ratio; the bench wants size × size, so
  // the picture is cut to its central square first.
  RasterImage im = readPhotograph(path);
  const int side = std::min(im.width, im.height), x0 = (im.width - side) / 2, y0 = (im.height - side) / 2;
  RasterImage square;
  square.width = square.height = side;
  square.rgba.resize(std::size_t(side) * std::size_t(side) * 4);
  for (int y = 0; y < side; ++y)
    std::copy_n(&im.rgba[(std::size_t(y + y0) * std::size_t(im.width) + std::size_t(x0)) * 4], std::size_t(side) * 4,
                &square.rgba[std::size_t(y) * std::size_t(side) * 4]);
  return toFloatImage(resizePhotograph(square, size), ColourMode::Colour);
}

// $PHOTIC_STYLIT_DIR, else where bench_synthesis.cpp looks; "" for none.
std::string stylitFolder() {
  std::vector<std::string> dirs;
  if (const char* e = std::getenv("PHOTIC_STYLIT_DIR")) dirs.push_back(e);
  for (const char* d : {"../shared/styles/stylit", "../../shared/styles/stylit", "/work/shared/styles/stylit"})
    dirs.push_back(d);
  for (const std::string& d : dirs)
    if (std::filesystem::is_regular_file(d + "/source_style.png")) return d;
  return "";
}

const Analogy& analogy(int size) {
  static std::map<int, Analogy> cache;
  auto it = cache.find(size);
  if (it != cache.end()) return it->second;
  Analogy an;
  const std::string dir = stylitFolder();
  if (!dir.empty()) {
    an.a = squeezed(dir + "/source_fullgi.png", size);
    an.aPrime = squeezed(dir + "/source_style.png", size);
    an.b = squeezed(dir + "/target_fullgi.png", size);
  } else {
    an.a = toneField(size, 1);
    an.aPrime = hatch(an.a, 2);
    an.b = toneField(size, 3);
  }
  return cache.emplace(size, std::move(an)).first->second;
}

const std::string& source() {
  static const std::string s = stylitFolder().empty() ? "synthetic" : "stylit";
  return s;
}

void BM_quilting(benchmark::State& state, int size) {
  const Analogy& an = analogy(size);
  state.SetLabel(source());
  FloatImage out;
  for (auto _ : state) {
    out = imageQuilting(an.a, an.aPrime, an.b);
    benchmark::DoNotOptimize(out.data.data());
  }
  // Default parameters: 24 px blocks, 4 px overlap, one pass.
  const double perSide = std::ceil(double(size - 24) / 20) + 1, positions = size - 24 + 1;
  state.counters["channels"] = double(an.aPrime.channels);
  state.counters["candidates"] = perSide * perSide * positions * positions;
}

void BM_example_source(benchmark::State& state, int size) {
  const Analogy& an = analogy(size);
  state.SetLabel(source());
  for (auto _ : state) {
    const FloatImage a = exampleSource(an.aPrime);
    benchmark::DoNotOptimize(a.data.data());
  }
}

const int registered = [] {
  for (int size : {256, 512}) {
    benchmark::RegisterBenchmark(("synthesis_quilting/" + std::to_string(size)).c_str(), BM_quilting, size)
        ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
    benchmark::RegisterBenchmark(("synthesis_example_source/" + std::to_string(size)).c_str(), BM_example_source, size)
        ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
  }
  return 0;
}();

}  // namespace

// synthesis/<method>/<size>: image analogies (analogy.h, SPEC §6) of the
// StyLit example at size × size: A = the source scene's full render, A′ the
// artist's drawing of it, B the target scene's full render. With
// $PHOTIC_SYNTHESIS_INPUTS the files ebsynth is timed on are read:
// <dir>/<size>/{source,style,target}.png as scripts/ebsynth-anchor.sh writes
// them (the centred square cropped, then resized); otherwise the StyLit set
// ($PHOTIC_STYLIT_DIR or ../shared/styles/stylit) is resized here (aspect
// kept, then the centre cropped); without either a synthetic pair stands
// in, labelled "synthetic". Methods:
// "analogy" (plain: global κ, Gaussian L2) and "feature-guided" (κ(v) and the
// feature-weighted distance; v from the distance to B's edges). The anchor
// is ebsynth on the same files in the same run (scripts/ebsynth-anchor.sh;
// docs/performance.md). Counters: levels, the coherent share at the finest
// level.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "photic/photo/photograph.h"
#include "photic/synthesis/analogy.h"

using namespace photic;

namespace {

std::string stylitDir() {
  if (const char* e = std::getenv("PHOTIC_STYLIT_DIR")) return e;
  for (const char* d : {"../shared/styles/stylit", "../../shared/styles/stylit", "/work/shared/styles/stylit"})
    if (std::filesystem::exists(std::string(d) + "/source_style.png")) return d;
  return "";
}

FloatImage squareOf(const RasterImage& image, int size) {
  const int longer = image.width * size >= image.height * size ? image.width : image.height;
  const int shorter = std::min(image.width, image.height);
  const RasterImage big = resizePhotograph(image, int(std::lround(double(image.width) * size / shorter)));
  (void)longer;
  FloatImage f = toFloatImage(big, ColourMode::Colour), out(size, size, 3);
  const int x0 = (f.width - size) / 2, y0 = (f.height - size) / 2;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = f.at(x0 + x, y0 + y, c);
  return out;
}

struct Inputs {
  FloatImage a, ap, b;
  FeatureGuide guide;
  std::string label;
};

// v from the distance to B's strongest luminance steps (a stand-in for the
// stage's Canny + chamfer field: the same shape of weights).
FeatureGuide edgeGuide(const FloatImage& b) {
  const FloatImage y = luminanceOf(b);
  FeatureGuide g;
  const int w = y.width, h = y.height;
  std::vector<float> d(std::size_t(w) * std::size_t(h), 1e9f);
  for (int j = 1; j + 1 < h; ++j)
    for (int i = 1; i + 1 < w; ++i) {
      const float gx = y.at(i + 1, j) - y.at(i - 1, j), gy = y.at(i, j + 1) - y.at(i, j - 1);
      if (gx * gx + gy * gy > 0.01f) d[std::size_t(j) * std::size_t(w) + std::size_t(i)] = 0;
    }
  for (int pass = 0; pass < 2; ++pass)
    for (int k = 0; k < w * h; ++k) {
      const int idx = pass == 0 ? k : w * h - 1 - k, i = idx % w, j = idx / w, s = pass == 0 ? -1 : 1;
      float best = d[std::size_t(idx)];
      if (i + s >= 0 && i + s < w) best = std::min(best, d[std::size_t(idx + s)] + 1);
      if (j + s >= 0 && j + s < h) best = std::min(best, d[std::size_t(idx + s * w)] + 1);
      d[std::size_t(idx)] = best;
    }
  for (float x : d) {
    const double v = std::exp(-(0.2 * x) * (0.2 * x) / (2 * 7.0 * 7.0));
    g.v.push_back(float(v));
    g.kappa.push_back(float(25 + (0.5 - 25) * v));
  }
  return g;
}

const Inputs& inputs(int size) {
  static std::map<int, Inputs> cache;
  auto it = cache.find(size);
  if (it != cache.end()) return it->second;
  Inputs in;
  const std::string dir = stylitDir();
  const char* prepared = std::getenv("PHOTIC_SYNTHESIS_INPUTS");
  const std::string sized = prepared ? std::string(prepared) + "/" + std::to_string(size) : "";
  in.label = prepared ? "ebsynth-inputs" : dir.empty() ? "synthetic" : "stylit";
  if (prepared) {
    in.a = toFloatImage(readPhotograph(sized + "/source.png"), ColourMode::Colour);
    in.ap = toFloatImage(readPhotograph(sized + "/style.png"), ColourMode::Colour);
    in.b = toFloatImage(readPhotograph(sized + "/target.png"), ColourMode::Colour);
  } else if (!dir.empty()) {
    in.a = squareOf(readPhotograph(dir + "/source_fullgi.png"), size);
    in.ap = squareOf(readPhotograph(dir + "/source_style.png"), size);
    in.b = squareOf(readPhotograph(dir + "/target_fullgi.png"), size);
  } else {
    in.a = FloatImage(size, size, 3);
    in.b = FloatImage(size, size, 3);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x)
        for (int c = 0; c < 3; ++c) {
          in.a.at(x, y, c) = float(0.5 + 0.5 * std::sin(x * 0.11 + c) * std::cos(y * 0.07));
          in.b.at(x, y, c) = float(0.5 + 0.5 * std::sin(y * 0.09 + c) * std::cos(x * 0.13));
        }
    in.ap = in.a;
    for (float& v : in.ap.data) v = v * v;
  }
  in.guide = edgeGuide(in.b);
  return cache.emplace(size, std::move(in)).first->second;
}

void BM_synthesis(benchmark::State& state, bool guided) {
  const Inputs& in = inputs(int(state.range(0)));
  AnalogyResult r;
  for (auto _ : state) {
    r = imageAnalogy(in.a, in.ap, in.b, AnalogyParameters{}, guided ? &in.guide : nullptr);
    benchmark::DoNotOptimize(r.bPrime.data.data());
  }
  state.SetLabel(in.label);
  state.counters["levels"] = r.stats.levels;
  state.counters["coherent_share"] =
      double(r.stats.coherent) / double(std::max<std::size_t>(1, r.stats.coherent + r.stats.approximate));
}

const int registered = [] {
  for (const auto& [name, guided] : {std::pair{"analogy", false}, {"feature-guided", true}})
    benchmark::RegisterBenchmark((std::string("synthesis/") + name).c_str(), BM_synthesis, guided)
        ->Arg(256)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)
        ->ReportAggregatesOnly(true);
  return 0;
}();

}  // namespace

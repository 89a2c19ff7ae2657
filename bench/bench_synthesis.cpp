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
// feature-weighted distance; v from Canny edges of B, timed outside). The anchor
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
#include "photic/synthesis/feature_field.h"

using namespace photic;

namespace {

std::string stylitDir() {
  if (const char* e = std::getenv("PHOTIC_STYLIT_DIR")) return e;
  for (const char* d : {"../shared/styles/stylit", "../../shared/styles/stylit", "/work/shared/styles/stylit"})
    if (std::filesystem::exists(std::string(d) + "/source_style.png")) return d;
  return "";
}

FloatImage squareOf(const RasterImage& image, int size) {
  // The shorter side to `size`, then the centre cropped.
  const int shorter = std::min(image.width, image.height);
  const RasterImage big = resizePhotograph(image, int(std::lround(double(image.width) * size / shorter)));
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

// The feature-guided method's maps as the pipeline makes them for an image
// B: Canny edges of B (automatic thresholds), the 3-4 chamfer distance, v
// and κ at their defaults, w scaled to a 1024-pixel width.
FeatureGuide edgeGuide(const FloatImage& b) {
  FeatureFieldParameters f;
  f.w *= 1024.0 / b.width;
  FeatureMaps maps = featureMaps(cannyFeaturePoints(b, 0, 0, 1.0), b.width, b.height, f);
  return {std::move(maps.v), std::move(maps.kappa)};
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

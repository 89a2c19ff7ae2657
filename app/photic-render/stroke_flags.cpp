#include "stroke_flags.h"

#include <cmath>

#include "parse.h"

namespace photic::cli {

const std::vector<StrokeFlagInfo>& strokeFlagTable() {
  using F = StrokeFlags;
  static const std::vector<StrokeFlagInfo> table{
      {"--segmentation", &F::segmentation, "ncut (normalized cuts, default) or curvature-breaks (the baseline)"},
      {"--affinity", &F::affinity, "arc (circular arc, default) or figure8"},
      {"--sigma", &F::sigma, "affinity scale in pixels at 1024 px width (default 8)"},
      {"--alpha", &F::alpha, "figure8: weight of the offset from the tangent line (default 2)"},
      {"--affinity-radius", &F::radius, "pairs within this many pixels get an affinity (default 24)"},
      {"--discretization", &F::discretization, "rotation (Yu & Shi, default) or kmeans"},
      {"--levels", &F::levels, "K of each level, coarse to fine, for 2000 samples (default 60,70,80,90)"},
      {"--spacing", &F::spacing, "sample spacing in pixels at 1024 px width (default 2)"},
      {"--overshoot", &F::overshoot, "most a stroke runs past each end, pixels (default 6)"},
      {"--lambda", &F::lambda, "smoothing of the stroke fit (default 4)"},
      {"--perturbation", &F::perturbation, "random smooth offset of strokes, pixels (default 0.4)"},
      {"--seed", &F::seed, "seed of overshoot, perturbation and discretization (default 1)"},
      {"--min-stroke-length", &F::minLength, "strokes shorter than this many pixels are dropped (default 6)"},
      {"--stroke-order", &F::order, "draw order: segmentation, depth (far first) or length (long first)"},
      {"--sketchy-rounds", &F::sketchyRounds, "draw each stroke this many times, jittered (1..16, default 1)"},
      {"--stroke-types", &F::types, "line types cut into strokes, comma-separated (default: all drawn)"},
      {"--stroke-opacity", &F::opacity, "opacity of each stroke, 0..1 (default 0.7)"},
      {"--curvature-continuation", &F::continuation, "on or off: overshoot keeps the end's bend, decaying (default off: straight on)"},
  };
  return table;
}


void applyStrokeFlags(const StrokeFlags& f, const std::function<bool(const char*)>& given, SceneStrokes& strokes) {
  StrokeParameters& p = strokes.parameters;
  if (f.strokes) p.enabled = true;
  if (!p.enabled)
    for (const StrokeFlagInfo& info : strokeFlagTable())
      if (given(info.name)) throw UsageError(std::string(info.name) + ": needs --strokes");
  if (!p.enabled && (f.colorStrokes || f.layersPerType))
    throw UsageError(std::string(f.colorStrokes ? "--color-strokes" : "--stroke-layers-per-type") + ": needs --strokes");
  if (f.colorStrokes) p.colorByStroke = true;
  if (f.layersPerType) strokes.layerPerType = true;
  if (given("--segmentation")) p.segmentation = named(f.segmentation, "--segmentation", segmentationFromString);
  if (given("--affinity")) p.affinity.measure = named(f.affinity, "--affinity", affinityMeasureFromString);
  if (given("--sigma")) p.affinity.sigma = positive(f.sigma, "--sigma");
  if (given("--alpha")) p.affinity.alpha = nonNegative(f.alpha, "--alpha");
  if (given("--affinity-radius")) p.affinity.radius = positive(f.radius, "--affinity-radius");
  if (given("--discretization")) p.discretization = named(f.discretization, "--discretization", discretizationFromString);
  if (given("--levels")) {
    p.levels.clear();
    for (double K : numbers(f.levels, "--levels", 1, 64, "K1,K2,... (whole numbers >= 1)"))
      p.levels.push_back(checked("--levels", int(K), K == std::floor(K) && K >= 1 && K <= kMaxStrokeLevel,
                                 ("whole numbers in 1.." + std::to_string(kMaxStrokeLevel) + " (got " + f.levels + ")").c_str()));
  }
  if (given("--spacing")) p.spacing = positive(f.spacing, "--spacing");
  if (given("--overshoot")) p.overshoot = nonNegative(f.overshoot, "--overshoot");
  if (given("--lambda")) p.lambda = nonNegative(f.lambda, "--lambda");
  if (given("--perturbation")) p.perturbation = nonNegative(f.perturbation, "--perturbation");
  if (given("--seed")) p.seed = std::uint64_t(wholeNumber(f.seed, "--seed", 0, 2147483647));
  if (given("--min-stroke-length")) p.minLength = nonNegative(f.minLength, "--min-stroke-length");
  if (given("--stroke-order")) p.order = named(f.order, "--stroke-order", strokeOrderFromString);
  if (given("--sketchy-rounds")) p.sketchyRounds = wholeNumber(f.sketchyRounds, "--sketchy-rounds", 1, 16);
  if (given("--stroke-types")) {
    p.types.clear();
    for (const std::string& name : split(f.types, ','))
      p.types.push_back(named(name, "--stroke-types", lineTypeFromString));
  }
  if (given("--stroke-opacity")) {
    const double a = number(f.opacity, "--stroke-opacity");
    p.opacity = checked("--stroke-opacity", a, a >= 0 && a <= 1, ("a number in 0..1 (got " + f.opacity + ")").c_str());
  }
  if (given("--curvature-continuation")) {
    const std::string v = lower(f.continuation);
    p.curvatureContinuation =
        checked("--curvature-continuation", v == "on", v == "on" || v == "off", ("on or off (got " + f.continuation + ")").c_str());
  }
}

}  // namespace photic::cli

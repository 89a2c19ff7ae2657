#include "example_flags.h"

#include <filesystem>
#include <iostream>

#include "parse.h"
#include "photic/output/writers.h"
#include "photic/scene/example_shading.h"

namespace photic::cli {

const std::vector<ExampleFlagInfo>& exampleFlagTable() {
  using F = ExampleFlags;
  static const std::vector<ExampleFlagInfo> table{
      {"--shading-example", &F::style,
       "shade the model as this example drawing A' shows (PNG, JPEG; docs/synthesis.md); turns the shading on"},
      {"--example-source", &F::source, "the example's unfiltered version A (default: A' smoothed)"},
      {"--example-method", &F::method, "feature-guided (default), analogy (Hertzmann 2001) or quilting (Efros & Freeman)"},
      {"--example-features", &F::features, "features of the field: lines+edges (default), lines or edges"},
      {"--kappa-near", &F::kappaNear, "feature-guided coherence on a feature, 0..1000 (default 0.5)"},
      {"--kappa-far", &F::kappaFar, "feature-guided coherence far from features, 0..1000 (default 25)"},
      {"--kappa", &F::kappa, "analogy: the global coherence weight, 0..1000 (default 2)"},
      {"--feature-w", &F::w, "feature field scale w, per px at 1024, 0.01..10 (default 0.2)"},
      {"--feature-sigma", &F::sigma, "feature field sigma, 0.1..100 (default 7)"},
      {"--example-levels", &F::levels, "pyramid levels, 0 = automatic (default), up to 1 + log2 of the shorter side"},
      {"--example-neighbourhood", &F::neighbourhood, "analogy window side, odd 3..11 (default 5)"},
      {"--example-patch", &F::patch, "quilting block side in px, 4..256 (default 24)"},
      {"--example-seed", &F::seed, "quilting's seed (default 1)"},
      {"--feature-lines", &F::featureLines,
       "feature lines of your own, 'X,Y X,Y ...;X,Y ...' in pixels of a 1024-wide drawing (added to the scene's)"},
  };
  return table;
}

void applyExampleFlags(const ExampleFlags& f, const std::function<bool(const char*)>& given, bool shadingGiven,
                       SceneShading& shading) {
  SceneShadingExample& e = shading.example;
  const auto existingFile = [](const std::string& path, const char* flag) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      throw UsageError(std::string(flag) + ": " + path + ": no such file");
    return path;
  };
  if (given("--shading-example")) {
    e.style = existingFile(f.style, "--shading-example");
    if (!shadingGiven) shading.enabled = true;
    if (!shading.enabled) throw UsageError("--shading-example: restyles the shading, so not with --shading none");
  }
  if (!e.enabled()) {
    for (const ExampleFlagInfo& info : exampleFlagTable())
      if (given(info.name)) throw UsageError(std::string(info.name) + ": needs --shading-example");
    if (f.luminance || f.remap)
      throw UsageError(std::string(f.luminance ? "--example-luminance" : "--example-remap") + ": needs --shading-example");
    return;
  }
  if (given("--example-source")) e.source = existingFile(f.source, "--example-source");
  if (given("--example-method")) e.method = named(f.method, "--example-method", exampleMethodFromString);
  if (given("--example-features")) e.features = named(f.features, "--example-features", exampleFeaturesFromString);
  if (given("--kappa-near")) e.kappaNear = within(f.kappaNear, "--kappa-near", 0, 1000);
  if (given("--kappa-far")) e.kappaFar = within(f.kappaFar, "--kappa-far", 0, 1000);
  if (e.kappaNear > e.kappaFar)
    throw UsageError("--kappa-near: must not exceed --kappa-far (" + std::to_string(e.kappaNear) + " > " +
                     std::to_string(e.kappaFar) + ")");
  if (given("--kappa")) e.kappa = within(f.kappa, "--kappa", 0, 1000);
  if (given("--feature-w")) e.w = within(f.w, "--feature-w", 0.01, 10);
  if (given("--feature-sigma")) e.sigma = within(f.sigma, "--feature-sigma", 0.1, 100);
  if (given("--example-levels")) e.levels = wholeNumber(f.levels, "--example-levels", 0, 12);
  if (given("--example-neighbourhood")) {
    e.neighbourhood = wholeNumber(f.neighbourhood, "--example-neighbourhood", 3, 11);
    checked("--example-neighbourhood", 0, e.neighbourhood % 2 == 1, ("an odd number (got " + f.neighbourhood + ")").c_str());
  }
  if (given("--example-patch")) e.patch = wholeNumber(f.patch, "--example-patch", 4, 256);
  if (given("--example-seed")) e.seed = std::uint64_t(wholeNumber(f.seed, "--example-seed", 0, 2147483647));
  if (f.luminance) e.colour = false;
  if (f.remap) e.remapLuminance = true;
  if (given("--feature-lines")) {
    for (const std::string& line : split(f.featureLines, ';')) {
      std::vector<Vec2> points;
      for (const std::string& pt : split(line, ' ')) {
        if (pt.empty()) continue;
        const std::vector<double> xy = numbers(pt, "--feature-lines", 2, 2, "X,Y points (pixels at 1024)");
        points.push_back({xy[0], xy[1]});
      }
      checked("--feature-lines", 0, points.size() >= 2, ("lines of two points or more (got '" + line + "')").c_str());
      e.featureLines.push_back(std::move(points));
    }
  }
}

// --example-maps PREFIX: the feature-guided method's feature pixels, v and κ
// for this render's B (the shading without the example: the session's cached
// shading), as PREFIX-features.png, PREFIX-v.png, PREFIX-kappa.png.
void writeExampleMaps(RenderSession& session, const Scene& scene, const std::string& prefix) {
  if (!scene.shading.enabled || !scene.shading.example.enabled())
    throw UsageError("--example-maps: needs --shading-example (or a scene with an example)");
  Scene plain = scene;
  plain.shading.example.style.clear();
  const RenderResult b = session.render(plain);
  const ExampleMaps maps = exampleFeatureMaps(*b.frame->shading, visibleFeatureLines(*b.frame), scene.shading.example);
  for (const auto& [name, image] : {std::pair{"features", &maps.features}, {"v", &maps.v}, {"kappa", &maps.kappa}}) {
    const std::string path = prefix + "-" + name + ".png";
    writePng(*image, path);
    std::cout << "wrote " << path << "\n";
  }
}

}  // namespace photic::cli

// photic-render's example-shading flags (docs/cli.md, "Shading from an
// example"): their values as given, and how they land in the scene's
// shading.example.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "photic/scene/Scene.h"
#include "photic/scene/pipeline.h"

namespace photic::cli {

struct ExampleFlags {
  std::string style, source, method, features, kappaNear, kappaFar, kappa, w, sigma, levels, neighbourhood, patch,
      seed, featureLines;
  bool luminance = false, remap = false;
};

struct ExampleFlagInfo {
  const char* name;
  std::string ExampleFlags::*value;
  const char* help;
};
const std::vector<ExampleFlagInfo>& exampleFlagTable();

// Applies the given flags to scene.shading; --shading-example turns the
// shading on (Lambert unless --shading says otherwise). Throws UsageError
// naming the flag: a bad value, a missing file, or an example flag without
// --shading-example and without an example in the scene.
void applyExampleFlags(const ExampleFlags& f, const std::function<bool(const char*)>& given, bool shadingGiven,
                       SceneShading& shading);

// --example-maps PREFIX: the feature-guided method's feature pixels, v and κ
// for the scene's B, as PREFIX-features.png, PREFIX-v.png, PREFIX-kappa.png.
void writeExampleMaps(RenderSession& session, const Scene& scene, const std::string& prefix);

}  // namespace photic::cli

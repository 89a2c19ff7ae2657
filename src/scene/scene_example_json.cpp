// The scene file's "shading.example" object (docs/scene-format.md,
// docs/synthesis.md): one description of its fields for reading and writing.
#include "json_fields.h"
#include "json_reader.h"
#include "photic/scene/Scene.h"

namespace photic::detail {

namespace {

template <class F>
void describeExample(F& f, SceneShadingExample& e) {
  f.text("style", e.style), f.text("source", e.source);
  f.name("method", e.method, static_cast<std::string (*)(ExampleMethod)>(toString), exampleMethodFromString);
  f.name("features", e.features, static_cast<std::string (*)(ExampleFeatures)>(toString), exampleFeaturesFromString);
  f.number("kappa_near", e.kappaNear), f.number("kappa_far", e.kappaFar), f.number("kappa", e.kappa);
  f.number("w", e.w), f.number("sigma", e.sigma);
  f.integer("levels", e.levels), f.integer("neighbourhood", e.neighbourhood), f.integer("patch", e.patch);
  f.flag("colour", e.colour), f.seed("seed", e.seed);
}

}  // namespace

void readShadingExample(Reader& shading, SceneShadingExample& out) {
  ReadFields fields(shading);
  fields.object("example", [&](ReadFields& f) { describeExample(f, out); });
}

ojson shadingExampleJson(const SceneShadingExample& example) {
  SceneShadingExample copy = example;
  WriteFields fields;
  describeExample(fields, copy);
  return std::move(fields.json());
}

}  // namespace photic::detail

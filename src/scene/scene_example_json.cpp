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
  f.flag("colour", e.colour), f.flag("remap_luminance", e.remapLuminance), f.seed("seed", e.seed);
}

// "feature_lines": [[[x, y], ...], ...], read and written by hand (nested lists).
void readFeatureLines(Reader& r, std::vector<std::vector<Vec2>>& lines) {
  const json* j = r.find("feature_lines");
  if (!j) return;
  const std::string field = r.field("feature_lines");
  if (!j->is_array()) r.fail(field + " must be a list of polylines");
  lines.clear();
  for (std::size_t i = 0; i < j->size(); ++i) {
    const json& line = (*j)[i];
    const std::string name = field + "[" + std::to_string(i) + "]";
    if (!line.is_array()) r.fail(name + " must be a list of [x, y] points");
    std::vector<Vec2> points;
    for (std::size_t k = 0; k < line.size(); ++k) {
      const std::string pt = name + "[" + std::to_string(k) + "]";
      if (!line[k].is_array() || line[k].size() != 2) r.fail(pt + " must be a pair of numbers");
      points.push_back({r.toNumber(line[k][0], pt + "[0]"), r.toNumber(line[k][1], pt + "[1]")});
    }
    lines.push_back(std::move(points));
  }
}

}  // namespace

void readShadingExample(Reader& shading, SceneShadingExample& out) {
  ReadFields fields(shading);
  fields.object("example", [&](ReadFields& f) {
    describeExample(f, out);
    readFeatureLines(f.reader(), out.featureLines);
  });
}

ojson shadingExampleJson(const SceneShadingExample& example) {
  SceneShadingExample copy = example;
  WriteFields fields;
  describeExample(fields, copy);
  ojson lines = ojson::array();
  for (const std::vector<Vec2>& line : example.featureLines) {
    ojson points = ojson::array();
    for (const Vec2& p : line) points.push_back({p.x, p.y});
    lines.push_back(std::move(points));
  }
  fields.json()["feature_lines"] = std::move(lines);
  return std::move(fields.json());
}

}  // namespace photic::detail

// The scene file's "strokes" section (docs/scene-format.md): every field of
// SceneStrokes, read with the checked reader and written back in the same
// names, so a scene saved by the GUI renders the same strokes from the CLI.
#include "json_reader.h"
#include "photic/scene/Scene.h"

namespace photic::detail {

void readStrokes(Reader& root, SceneStrokes& out) {
  const json* j = root.find("strokes");
  if (!j) return;
  Reader r(*j, "strokes", root.file());
  StrokeParameters& p = out.parameters;
  r.boolean("enabled", p.enabled);
  r.enumeration("segmentation", p.segmentation, segmentationFromString, "ncut or curvature-breaks");
  r.enumeration("affinity", p.affinity.measure, affinityMeasureFromString, "arc or figure8");
  r.number("sigma", p.affinity.sigma);
  r.number("alpha", p.affinity.alpha);
  r.number("radius", p.affinity.radius);
  r.enumeration("discretization", p.discretization, discretizationFromString, "rotation or kmeans");
  if (const json* levels = r.find("levels")) {
    if (!levels->is_array()) r.fail("strokes.levels must be an array of integers");
    p.levels.clear();
    for (std::size_t i = 0; i < levels->size(); ++i)
      p.levels.push_back(r.toInteger((*levels)[i], "strokes.levels[" + std::to_string(i) + "]"));
  }
  r.integer("reference_samples", p.referenceSamples);
  r.integer("min_samples_per_stroke", p.minSamplesPerStroke);
  r.number("spacing", p.spacing);
  r.number("tangent_radius", p.tangentRadius);
  r.number("lambda", p.lambda);
  r.number("overshoot", p.overshoot);
  r.boolean("curvature_continuation", p.curvatureContinuation);
  r.number("perturbation", p.perturbation);
  if (const json* seed = r.find("seed")) {
    if (!seed->is_number_unsigned()) r.fail("strokes.seed must be an integer >= 0 (got " + seed->dump() + ")");
    p.seed = seed->get<std::uint64_t>();
  }
  r.number("min_length", p.minLength);
  r.enumeration("order", p.order, strokeOrderFromString, "segmentation, depth or length");
  r.integer("sketchy_rounds", p.sketchyRounds);
  r.number("opacity", p.opacity);
  r.boolean("color_by_stroke", p.colorByStroke);
  if (const json* types = r.find("types")) {
    if (!types->is_array()) r.fail("strokes.types must be an array of line type names");
    p.types.clear();
    for (std::size_t i = 0; i < types->size(); ++i) {
      const json& t = (*types)[i];
      if (!t.is_string()) r.fail("strokes.types[" + std::to_string(i) + "] must be a line type name");
      try {
        p.types.push_back(lineTypeFromString(t.get<std::string>()));
      } catch (const std::exception& e) {
        r.fail("strokes.types[" + std::to_string(i) + "]: " + e.what());
      }
    }
  }
  r.integer("break_window", p.breakWindow);
  r.number("break_angle", p.breakAngleDegrees);
  readStyle(r, "style", out.style);
  r.boolean("layer_per_type", out.layerPerType);
  if (const json* hidden = r.find("hidden_levels")) {
    if (!hidden->is_array()) r.fail("strokes.hidden_levels must be an array of level indices");
    out.hiddenLevels.clear();
    for (std::size_t i = 0; i < hidden->size(); ++i)
      out.hiddenLevels.push_back(r.toInteger((*hidden)[i], "strokes.hidden_levels[" + std::to_string(i) + "]"));
  }
  r.finish();
}

ojson strokesJson(const SceneStrokes& s) {
  const StrokeParameters& p = s.parameters;
  ojson types = ojson::array();
  for (LineType t : p.types) types.push_back(toString(t));
  return {{"enabled", p.enabled},
          {"segmentation", toString(p.segmentation)},
          {"affinity", toString(p.affinity.measure)},
          {"sigma", p.affinity.sigma},
          {"alpha", p.affinity.alpha},
          {"radius", p.affinity.radius},
          {"discretization", toString(p.discretization)},
          {"levels", p.levels},
          {"reference_samples", p.referenceSamples},
          {"min_samples_per_stroke", p.minSamplesPerStroke},
          {"spacing", p.spacing},
          {"tangent_radius", p.tangentRadius},
          {"lambda", p.lambda},
          {"overshoot", p.overshoot},
          {"curvature_continuation", p.curvatureContinuation},
          {"perturbation", p.perturbation},
          {"seed", p.seed},
          {"min_length", p.minLength},
          {"order", toString(p.order)},
          {"sketchy_rounds", p.sketchyRounds},
          {"opacity", p.opacity},
          {"color_by_stroke", p.colorByStroke},
          {"types", types},
          {"break_window", p.breakWindow},
          {"break_angle", p.breakAngleDegrees},
          {"style", style(s.style)},
          {"layer_per_type", s.layerPerType},
          {"hidden_levels", s.hiddenLevels}};
}

}  // namespace photic::detail

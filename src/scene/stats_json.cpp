// Render statistics as JSON, for scripts that track line counts and timings.
#include <nlohmann/json.hpp>

#include "photic/core/atomic_file.h"
#include "photic/scene/pipeline.h"

namespace photic {

std::string statsJson(const RenderResult& r) {
  using ojson = nlohmann::ordered_json;
  ojson j;
  j["mesh"] = {{"path", r.mesh.path},
               {"vertices", r.mesh.vertices},
               {"faces", r.mesh.faces},
               {"warnings", r.mesh.warnings}};
  j["image"] = {{"width", r.drawing.width}, {"height", r.drawing.height}};
  auto linesJson = [](const std::vector<LineTypeStats>& stats) {
    ojson lines = ojson::object();
    for (const LineTypeStats& s : stats) {
      lines[toString(s.type)] = {{"candidates", s.candidates},
                                 {"polylines", s.polylines},
                                 {"visible_pieces", s.visiblePieces},
                                 {"hidden_pieces", s.hiddenPieces},
                                 {"vertices", s.vertices},
                                 {"threshold", s.threshold},
                                 {"visible_length_model", s.visibleLengthModel},
                                 {"hidden_length_model", s.hiddenLengthModel},
                                 {"visible_length_px", s.visibleLengthPixels},
                                 {"hidden_length_px", s.hiddenLengthPixels}};
    }
    return lines;
  };
  j["lines"] = linesJson(r.lines);
  if (!r.surfaces.empty()) {
    ojson surfaces = ojson::array();
    for (const SurfaceResult& s : r.surfaces)
      surfaces.push_back({{"label", s.label},
                          {"vertices", s.mesh.vertices},
                          {"faces", s.mesh.faces},
                          {"lines", linesJson(s.lines)}});
    j["surfaces"] = surfaces;
  }
  if (r.strokes) {
    const StrokeStats& s = *r.strokes;
    ojson levels = ojson::array();
    for (const StrokeLevelStats& l : s.levels)
      levels.push_back({{"K", l.K}, {"clusters", l.clusters}, {"strokes", l.strokes}});
    j["strokes"] = {{"samples", s.samples},
                    {"affinity_entries", s.affinityEntries},
                    {"components", s.components},
                    {"strokes", s.strokes},
                    {"levels", levels},
                    {"warnings", s.warnings},
                    {"timings_ms",
                     {{"sampling", s.samplingMs},
                      {"affinity", s.affinityMs},
                      {"eigensolve", s.eigensolveMs},
                      {"discretization", s.discretizationMs},
                      {"fit", s.fitMs}}}};
  }
  if (r.style) {
    const StyleStats& s = *r.style;
    j["style"] = {{"inputs", s.inputs},
                  {"bodies", s.bodies},
                  {"control_disks", s.controlDisks},
                  {"media_strokes", s.mediaStrokes},
                  {"timings_ms",
                   {{"bodies", s.bodiesMs}, {"fit", s.fitMs}, {"outline", s.outlineMs}, {"media", s.mediaMs}}}};
  }
  if (r.example) {
    const ExampleStats& e = *r.example;
    const std::size_t chosen = e.coherent + e.approximate;
    j["example"] = {{"method", e.method},
                    {"levels", e.levels},
                    {"level_ms", e.levelMs},
                    {"feature_pixels", e.featurePixels},
                    {"coherent_share", chosen ? double(e.coherent) / double(chosen) : 0.0},
                    {"approximate_share", chosen ? double(e.approximate) / double(chosen) : 0.0},
                    {"timings_ms", {{"features", e.featuresMs}, {"synthesis", e.synthesisMs}}}};
  }
  ojson timings = ojson::object();
  for (const auto& [stage, ms] : r.timingsMs) timings[stage] = ms;
  j["timings_ms"] = timings;
  // Stages a RenderSession reused from an earlier render (0 ms above).
  j["cached_stages"] = r.cachedStages;
  return j.dump(2) + "\n";
}

void writeStats(const RenderResult& result, const std::string& path) {
  writeFileAtomically(path, statsJson(result));
}

}  // namespace photic

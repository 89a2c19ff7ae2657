// photic-render's flag values as given (main.cpp parses them, the flag
// files apply them) and what its drawing paths share: the model's
// (main.cpp) and the photograph's (from_image.cpp).
#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "photic/scene/pipeline.h"
#include "stroke_flags.h"
#include "example_flags.h"
#include "style_flags.h"
#include "volume_flags.h"

namespace photic::cli {

struct Flags {
  std::string input;
  std::vector<std::string> outputs;
  std::string size, view, eye, target, up, fov, ortho, lines, pelThreshold, smooth, background, stats, saveScene;
  std::string shading, isophoteLevels, smoothCurvatures, contoursOnCreases, dpi, gimResolution;
  std::vector<std::string> lights, trims, thresholds, optimizeLights;
  bool hidden = false, rejectNonManifold = false, noWeld = false, compare = false;
  int threads = 0;
  StrokeFlags strokes;
  StyleFlags style;
  ExampleFlags example;
  VolumeFlags volume;
  std::string fromImage, edgeBlur, edgeThresholds, minChain, exampleMaps;
};

enum class Format { Svg, Png, Pdf };

// Every flag that sets a scene field, applied to `scene` (UsageError naming the flag).
void applyFlags(const Flags& f, CLI::App& app, Scene& scene);
// One warning line on standard error.
void warn(const std::string& message);
// Every -o, then --save-scene and --stats: each written atomically.
void writeOutputs(const Flags& f, const std::vector<Format>& formats, double dpi, const Scene& scene,
                  RenderResult& result);
// --from-image: a photograph's edges as DBSC strokes in a medium
// (scene/photo_drawing.h); the scene (INPUT, if given) supplies strokes and style.
int drawFromImage(const Flags& f, CLI::App& app, const std::vector<Format>& formats, double dpi);

}  // namespace photic::cli

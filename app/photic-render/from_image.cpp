#include <cmath>

#include "parse.h"
#include "photic/core/error.h"
#include "photic/photo/photograph.h"
#include "photic/scene/photo_drawing.h"
#include "photic/scene/scene_io.h"
#include "render_flags.h"

namespace photic::cli {

// --from-image: a photograph's edges as DBSC strokes in a medium
// (photo_drawing.h); the scene (INPUT, if given) supplies strokes and style.
namespace {

EdgeParameters edgeParameters(const Flags& f, CLI::App& app) {
  EdgeParameters e;
  if (app.count("--edge-blur")) e.blurSigma = within(f.edgeBlur, "--edge-blur", 0, 100);
  if (app.count("--edge-thresholds")) {
    const auto v = numbers(f.edgeThresholds, "--edge-thresholds", 2, 2, "LOW,HIGH");
    checked("--edge-thresholds", 0, v[0] >= 0 && v[0] <= v[1] && v[1] <= 10,
            ("0 <= LOW <= HIGH <= 10 (got " + f.edgeThresholds + ")").c_str());
    e.lowThreshold = v[0], e.highThreshold = v[1];
  }
  if (app.count("--min-chain")) e.minChainPixels = wholeNumber(f.minChain, "--min-chain", 1, 100000);
  return e;
}

}  // namespace

int drawFromImage(const Flags& f, CLI::App& app, const std::vector<Format>& formats, double dpi) {
  const EdgeParameters edges = edgeParameters(f, app);
  const RasterImage photo = readPhotograph(f.fromImage);
  Scene scene;
  if (!f.input.empty()) scene = loadScene(f.input);
  if (!scene.style.enabled && !app.count("--medium")) scene.style.medium = Medium::Pencil;
  scene.style.enabled = true;
  if (!app.count("--size")) scene.output.width = photo.width, scene.output.height = photo.height;
  applyFlags(f, app, scene);
  try {
    Scene check = scene;
    if (check.mesh.path.empty()) check.mesh.path = f.fromImage;  // the photograph stands in for the mesh
    validateScene(check);
  } catch (const ParameterError& e) {
    throw UsageError(e.what());
  }
  RenderResult result = drawPhotograph(photo, scene, edges);
  if (result.style && result.style->bodies == 0)
    warn(f.fromImage + ": no edges found; try lower --edge-thresholds or a smaller --edge-blur");
  writeOutputs(f, formats, dpi, scene, result);
  return 0;
}

}  // namespace photic::cli

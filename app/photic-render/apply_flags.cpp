// photic-render's flags that set scene fields, applied to a Scene
// (render_flags.h: applyFlags); each bad value a UsageError naming the flag.
#include <cmath>
#include <tuple>
#include <variant>

#include "parse.h"
#include "render_flags.h"

namespace photic::cli {

namespace {

StrengthThreshold strengthThreshold(const std::string& text, const std::string& flag) {
  StrengthThreshold t;
  try {
    t = parseStrengthThreshold(text);
  } catch (const std::exception& e) {
    throw UsageError(flag + ": " + std::string(e.what()));
  }
  const bool percentile = t.mode == StrengthThreshold::Mode::Percentile;
  if (!std::isfinite(t.value) || t.value < 0 || (percentile && t.value > 100))
    throw UsageError(flag + ": expected a strength >= 0 or pPERCENTILE with 0..100 (got '" + text + "')");
  return t;
}

}  // namespace

void applyFlags(const Flags& f, CLI::App& app, Scene& scene) {
  auto given = [&](const char* name) { return app.count(name) > 0; };
  if (given("--size")) std::tie(scene.output.width, scene.output.height) = imageSize(f.size);
  if (given("--view")) {
    const auto v = numbers(f.view, "--view", 2, 3, "AZIMUTH,ELEVATION[,DISTANCE]");
    OrbitView o;
    if (const auto* old = std::get_if<OrbitView>(&scene.camera.view)) o = *old;
    o.azimuthDegrees = v[0];
    o.elevationDegrees = v[1];
    if (v.size() == 3) {
      if (v[2] < 0) throw UsageError("--view: DISTANCE must be >= 0 (0 = frame the model)");
      o.distance = v[2];
    }
    scene.camera.view = o;
  }
  if (given("--eye")) {
    LookAtView l;
    l.eye = vec3(f.eye, "--eye");
    // The target defaults to the bounding centre; main() fills it in once the mesh is loaded.
    l.target = l.eye;
    if (const auto* old = std::get_if<LookAtView>(&scene.camera.view)) l.up = old->up;
    scene.camera.view = l;
  }
  if (given("--target") || given("--up")) {
    auto* l = std::get_if<LookAtView>(&scene.camera.view);
    if (!l) throw UsageError(std::string(given("--target") ? "--target" : "--up") + " needs --eye");
    if (given("--target")) l->target = vec3(f.target, "--target");
    if (given("--up")) {
      l->up = vec3(f.up, "--up");
      if (squaredNorm(l->up) == 0) throw UsageError("--up: must be a non-zero vector");
    }
  }
  if (given("--fov")) {
    const double fov = number(f.fov, "--fov");
    if (!(fov > 0 && fov < 180)) throw UsageError("--fov: must be in (0, 180) degrees (got " + f.fov + ")");
    scene.camera.projection = Camera::Projection::Perspective;
    scene.camera.fovYDegrees = fov;
  }
  if (given("--ortho")) {
    const double h = number(f.ortho, "--ortho");
    if (!(h > 0)) throw UsageError("--ortho: HEIGHT must be > 0 (got " + f.ortho + ")");
    scene.camera.projection = Camera::Projection::Orthographic;
    scene.camera.orthoHeight = h;
  }
  if (given("--lines")) {
    for (LineType t : sceneLineTypes()) scene.lineType(t).enabled = false;
    for (const auto& name : split(f.lines, ',')) {
      try {
        scene.lineType(lineTypeFromString(name)).enabled = true;
      } catch (const std::exception& e) {
        throw UsageError(std::string("--lines: ") + e.what());
      }
    }
  }
  if (given("--pel-threshold"))
    scene.lineType(LineType::Pel).threshold = strengthThreshold(f.pelThreshold, "--pel-threshold");
  for (const auto& text : f.thresholds) {
    const auto [type, value] = typedValue(text, "--threshold");
    scene.lineType(type).threshold = strengthThreshold(value, "--threshold " + text);
  }
  for (const auto& text : f.trims) {
    const auto [type, value] = typedValue(text, "--trim");
    if (!hasTrim(type)) throw UsageError("--trim " + text + ": " + toString(type) + " has no trim");
    const double v = number(value, "--trim " + text);
    if (v < 0) throw UsageError("--trim " + text + ": must be >= 0");
    scene.lineType(type).trim = v;
  }
  if (given("--isophote-levels")) {
    auto& levels = scene.lineType(LineType::Isophote).levels;
    levels = numbers(f.isophoteLevels, "--isophote-levels", 1, 1000, "L1,L2,... (values of f in [-1, 1])");
    for (double l : levels)
      if (l < -1 || l > 1) throw UsageError("--isophote-levels: levels must lie in [-1, 1] (got " + f.isophoteLevels + ")");
  }
  if (given("--contours-on-creases")) {
    const std::string v = lower(f.contoursOnCreases);
    if (v != "on" && v != "off")
      throw UsageError("--contours-on-creases: expected on or off (got '" + f.contoursOnCreases + "')");
    scene.lineType(LineType::Contour).onCreases = v == "on";
  }
  if (given("--gim-resolution")) {
    const int n = wholeNumber(f.gimResolution, "--gim-resolution", 0, 4096);
    if (n != 0 && n < 16) throw UsageError("--gim-resolution: N must be 0 (automatic) or 16..4096 (got " + f.gimResolution + ")");
    scene.lineType(LineType::PelGeometryImage).resolution = n;
  }
  if (given("--shading")) {
    if (lower(f.shading) == "none") {
      scene.shading.enabled = false;
    } else {
      try {
        scene.shading.style = shadingStyleFromString(lower(f.shading));
      } catch (const std::exception& e) {
        throw UsageError("--shading: " + std::string(e.what()) + " or none");
      }
      scene.shading.enabled = true;
    }
  }
  if (given("--smooth-curvatures")) {
    const double sigma = number(f.smoothCurvatures, "--smooth-curvatures");
    if (sigma < 0 || sigma > 20) throw UsageError("--smooth-curvatures: SIGMA must be in 0..20 mean edge lengths (got " + f.smoothCurvatures + ")");
    scene.geometry.curvatureSmoothing = sigma;
  }
  if (given("--smooth-normals")) {
    scene.geometry.smoothNormals = true;
    scene.geometry.smoothingRadius = 0;
    if (f.smooth != "auto") {
      const double r = number(f.smooth, "--smooth-normals");
      if (r < 0) throw UsageError("--smooth-normals: RADIUS must be >= 0 (got " + f.smooth + ")");
      scene.geometry.smoothingRadius = r;
    }
  }
  if (given("--light")) {
    scene.lights.auxiliary.clear();
    for (const auto& spec : f.lights) scene.lights.auxiliary.push_back(parseLight(spec));
  }
  for (const auto& spec : f.optimizeLights) parseOptimizeLight(spec);  // checked here, placed after loading
  if (f.hidden) scene.output.hiddenLines = true;
  if (given("--background")) {
    if (f.background == "white") scene.output.background = Background::White;
    else if (f.background == "transparent") scene.output.background = Background::Transparent;
    else throw UsageError("--background: expected white or transparent (got '" + f.background + "')");
  }
  if (f.rejectNonManifold) scene.mesh.rejectNonManifold = true;
  if (f.noWeld) scene.mesh.weldVertices = false;
  applyStrokeFlags(f.strokes, given, scene.strokes);
  applyStyleFlags(f.style, given, scene.style);
  applyExampleFlags(f.example, given, given("--shading"), scene.shading);
  applyVolumeFlags(f.volume, f.input, given, scene);
}

}  // namespace photic::cli

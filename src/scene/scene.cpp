#include "photic/scene/Scene.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "photic/core/error.h"

namespace photic {

namespace {

LineStyle lineStyle(const char* color, double width, bool dashed) {
  LineStyle s;
  s.color = color;
  s.width = width;
  s.opacity = 1.0;
  s.dashed = dashed;
  return s;
}

// Hidden parts are drawn the same way for every type: thin, grey, dashed, so
// they read as construction lines under the drawing.
LineStyle hiddenStyle() { return lineStyle("#9a9a9a", 0.8, true); }

// The shortest text that reads back as v.
std::string str(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void requireFinite(double v, const std::string& field) {
  if (!std::isfinite(v)) throw ParameterError(field + " must be a finite number");
}

void requireFinite(Vec3 v, const std::string& field) {
  if (!isFinite(v)) throw ParameterError(field + " must be finite");
}

void requireAtLeast(double v, double low, const std::string& field) {
  requireFinite(v, field);
  if (v < low) throw ParameterError(field + " must be >= " + str(low) + " (got " + str(v) + ")");
}

void validateStyle(const LineStyle& s, const std::string& field) {
  try {
    parseColor(s.color);
  } catch (const std::exception&) {
    throw ParameterError(field + ".color must be \"#rrggbb\" (got \"" + s.color + "\")");
  }
  requireAtLeast(s.width, 0, field + ".width");
  requireAtLeast(s.opacity, 0, field + ".opacity");
  if (s.opacity > 1) throw ParameterError(field + ".opacity must be <= 1 (got " + str(s.opacity) + ")");
}

void requireWithin(double v, double low, double high, const std::string& field) {
  requireAtLeast(v, low, field);
  if (v > high) throw ParameterError(field + " must be <= " + str(high) + " (got " + str(v) + ")");
}

// The style section (docs/style.md): the stage's own checks (thickness,
// modifiers, paper kind) with the section's field names in front.
void validateSceneStyle(const SceneStyle& s) {
  auto within = [](const char* prefix, auto check) {
    try {
      check();
    } catch (const ParameterError& e) {
      throw ParameterError(std::string(prefix) + e.what());
    }
  };
  within("style.", [&] { validateThicknessParameters(s.thickness); });
  within("style.", [&] { validateStrokeModifiers(s.modifiers); });
  requireWithin(s.pressure, 0, 1, "style.pressure");
  requireWithin(s.tolerance, 0.01, 10, "style.tolerance");
  requireWithin(s.jitter, 0, 50, "style.jitter");
  requireWithin(s.paper.roughness, 0, 1, "style.paper.roughness");
  if (s.paper.image.empty()) within("style.paper.kind: ", [&] { paperParameters(s.paper.kind); });
  for (std::size_t i = 0; i < s.overrides.size(); ++i) {
    const StyleOverride& o = s.overrides[i];
    const std::string field = "style.overrides[" + std::to_string(i) + "]";
    if (o.level && *o.level < 0) throw ParameterError(field + ".level must be >= 0 (got " + std::to_string(*o.level) + ")");
    if (!o.color.empty()) {
      try {
        parseColor(o.color);
      } catch (const std::exception&) {
        throw ParameterError(field + ".color must be \"#rrggbb\" (got \"" + o.color + "\")");
      }
    }
    if (o.opacity) requireWithin(*o.opacity, 0, 1, field + ".opacity");
    if (o.widthFactor) requireWithin(*o.widthFactor, 0.01, 100, field + ".width_factor");
    if (o.pressure) requireWithin(*o.pressure, 0, 1, field + ".pressure");
  }
}

void validateThreshold(const StrengthThreshold& t, const std::string& field) {
  requireFinite(t.value, field);
  if (t.value < 0) throw ParameterError(field + " must be >= 0 (got " + toString(t) + ")");
  if (t.mode == StrengthThreshold::Mode::Percentile && t.value > 100)
    throw ParameterError(field + " percentile must be in 0..100 (got " + toString(t) + ")");
}

void validateLight(const SceneLight& l, const std::string& field) {
  requireFinite(l.position, field + ".position");
  requireFinite(l.direction, field + ".direction");
  if (l.type == AuxiliaryLight::Type::Directional && squaredNorm(l.direction) == 0)
    throw ParameterError(field + ".direction of a directional light must be non-zero");
  requireFinite(l.intensity, field + ".intensity");
  requireAtLeast(l.kc, 0, field + ".attenuation[0]");
  requireAtLeast(l.kl, 0, field + ".attenuation[1]");
  requireAtLeast(l.kq, 0, field + ".attenuation[2]");
  if (l.kc + l.kl + l.kq <= 0) throw ParameterError(field + ".attenuation must not be all zero");
  requireAtLeast(l.cutoffDegrees, 0, field + ".cutoff");
  if (l.cutoffDegrees > 180) throw ParameterError(field + ".cutoff must be <= 180 (got " + str(l.cutoffDegrees) + ")");
  if (const auto* s = std::get_if<SphereRegion>(&l.region)) {
    requireFinite(s->center, field + ".region.center");
    requireFinite(s->radius, field + ".region.radius");
    if (!(s->radius > 0)) throw ParameterError(field + ".region.radius must be > 0 (got " + str(s->radius) + ")");
  } else {
    const auto& v = std::get<VertexRegion>(l.region);
    if (v.empty()) throw ParameterError(field + ".region.vertices must not be empty");
    for (int i : v)
      if (i < 0) throw ParameterError(field + ".region.vertices has a negative index (" + std::to_string(i) + ")");
  }
}

// shading.example (docs/synthesis.md): ranges as the synthesis stage
// checks them, named by the scene's fields.
void validateShadingExample(const SceneShadingExample& e) {
  const std::string f = "shading.example.";
  requireWithin(e.kappaNear, 0, 1000, f + "kappa_near");
  requireWithin(e.kappaFar, 0, 1000, f + "kappa_far");
  if (e.kappaNear > e.kappaFar)
    throw ParameterError(f + "kappa_near must be <= kappa_far (got " + str(e.kappaNear) + " and " + str(e.kappaFar) + ")");
  requireWithin(e.kappa, 0, 1000, f + "kappa");
  requireWithin(e.w, 0.01, 10, f + "w");
  requireWithin(e.sigma, 0.1, 100, f + "sigma");
  if (e.levels < 0 || e.levels > 12)
    throw ParameterError(f + "levels must be 0 (automatic) or 1..12 (got " + std::to_string(e.levels) + ")");
  if (e.neighbourhood < 3 || e.neighbourhood > 11 || e.neighbourhood % 2 == 0)
    throw ParameterError(f + "neighbourhood must be odd, 3..11 (got " + std::to_string(e.neighbourhood) + ")");
  if (e.patch < 4 || e.patch > 256) throw ParameterError(f + "patch must be in 4..256 (got " + std::to_string(e.patch) + ")");
  for (std::size_t i = 0; i < e.featureLines.size(); ++i)
    for (const Vec2& p : e.featureLines[i])
      if (!std::isfinite(p.x) || !std::isfinite(p.y))
        throw ParameterError(f + "feature_lines[" + std::to_string(i) + "] has a point that is not finite");
}

}  // namespace

namespace {

// The names of the example's enumerations, in the order of their values.
constexpr const char* kExampleMethods[] = {"feature-guided", "analogy", "quilting"};
constexpr const char* kExampleFeatures[] = {"lines+edges", "lines", "edges"};

template <class Enum, std::size_t N>
Enum fromName(const std::string& s, const char* const (&names)[N], const char* what, const char* expected) {
  for (std::size_t i = 0; i < N; ++i)
    if (s == names[i]) return Enum(i);
  throw ParameterError(std::string(what) + ": unknown '" + s + "' (expected " + expected + ")");
}

}  // namespace

std::string toString(ExampleMethod m) { return kExampleMethods[std::size_t(m)]; }
ExampleMethod exampleMethodFromString(const std::string& s) {
  return fromName<ExampleMethod>(s, kExampleMethods, "example method", "feature-guided, analogy or quilting");
}
std::string toString(ExampleFeatures f) { return kExampleFeatures[std::size_t(f)]; }
ExampleFeatures exampleFeaturesFromString(const std::string& s) {
  return fromName<ExampleFeatures>(s, kExampleFeatures, "example features", "lines+edges, lines or edges");
}

LineSettings defaultLineSettings() {
  LineSettings lines;
  for (LineTypeSettings& l : lines) {
    l.visible = lineStyle("#000000", 1.2, false);
    l.hidden = hiddenStyle();
  }
  // Each type's defaults are its row of the line-type table (lines/extract.h).
  for (const LineTypeInfo& info : lineTypeTable()) {
    LineTypeSettings& l = lines[std::size_t(info.type)];
    l.visible = lineStyle(info.color, info.width, false);
    l.enabled = info.enabledByDefault;
    l.threshold = info.threshold;
    l.trim = info.trim;
  }
  return lines;
}

Scene::Scene() : lines(defaultLineSettings()) {}

std::string SceneSurface::label() const {
  if (!name.empty()) return name;
  std::ostringstream out;
  out << "iso " << isovalue;
  return out.str();
}

LineTypeSettings& Scene::lineType(LineType type) { return lines[std::size_t(type)]; }

const LineTypeSettings& Scene::lineType(LineType type) const {
  return const_cast<Scene*>(this)->lineType(type);
}

namespace {

void validateLines(const LineSettings& lines, const std::string& prefix) {
  for (LineType t : sceneLineTypes()) {
    const std::string field = prefix + toString(t);
    const LineTypeSettings& l = lines[std::size_t(t)];
    validateThreshold(l.threshold, field + ".threshold");
    requireFinite(l.trim, field + ".trim");
    for (double level : l.levels) requireFinite(level, field + ".levels");
    if (l.resolution != 0 && (l.resolution < 16 || l.resolution > 4096))
      throw ParameterError(field + ".resolution must be 0 (automatic) or in 16..4096 (got " +
                           std::to_string(l.resolution) + ")");
    validateStyle(l.visible, field + ".visible");
    validateStyle(l.hidden, field + ".hidden");
  }
}

void validateVolume(const SceneVolume& v) {
  if (!v.enabled()) return;
  if (v.step < 1 || v.step > 16) throw ParameterError("volume.step must be in 1..16 (got " + std::to_string(v.step) + ")");
  if (v.surfaces.empty()) throw ParameterError("volume.surfaces must hold at least one isosurface");
  for (std::size_t i = 0; i < v.surfaces.size(); ++i) {
    const SceneSurface& surface = v.surfaces[i];
    const std::string field = "volume.surfaces[" + std::to_string(i) + "].";
    requireFinite(surface.isovalue, field + "isovalue");
    if (surface.smoothing < 0 || surface.smoothing > 1000)
      throw ParameterError(field + "smoothing must be in 0..1000 passes (got " + std::to_string(surface.smoothing) + ")");
    validateLines(surface.lines, field + "lines.");
  }
  if (v.raw) {
    for (int d : v.raw->dims)
      if (d < 1) throw ParameterError("volume.raw.dims must all be >= 1 (got " + std::to_string(d) + ")");
    requireFinite(v.raw->spacing, "volume.raw.spacing");
    if (!(v.raw->spacing.x > 0 && v.raw->spacing.y > 0 && v.raw->spacing.z > 0))
      throw ParameterError("volume.raw.spacing must be > 0 on every axis");
  }
}

}  // namespace

void validateScene(const Scene& s) {
  if (s.mesh.path.empty() && !s.volume.enabled())
    throw ParameterError("mesh.path must not be empty (or give a volume)");
  if (s.shading.toonBands < 1 || s.shading.toonBands > 64)
    throw ParameterError("shading.toon_bands must be in 1..64 (got " + std::to_string(s.shading.toonBands) + ")");
  requireAtLeast(s.shading.ambient, 0, "shading.ambient");
  if (s.shading.ambient > 1) throw ParameterError("shading.ambient must be <= 1 (got " + str(s.shading.ambient) + ")");
  validateShadingExample(s.shading.example);
  requireAtLeast(s.geometry.smoothingRadius, 0, "geometry.smoothing_radius");
  requireAtLeast(s.geometry.curvatureSmoothing, 0, "geometry.curvature_smoothing");
  if (s.geometry.curvatureSmoothing > 20)
    throw ParameterError("geometry.curvature_smoothing must be <= 20 mean edge lengths (got " +
                         str(s.geometry.curvatureSmoothing) + ")");

  const SceneCamera& c = s.camera;
  if (const auto* o = std::get_if<OrbitView>(&c.view)) {
    requireFinite(o->azimuthDegrees, "camera.orbit.azimuth");
    requireFinite(o->elevationDegrees, "camera.orbit.elevation");
    requireAtLeast(o->distance, 0, "camera.orbit.distance");
  } else {
    const auto& v = std::get<LookAtView>(c.view);
    requireFinite(v.eye, "camera.look_at.eye");
    requireFinite(v.target, "camera.look_at.target");
    requireFinite(v.up, "camera.look_at.up");
    if (v.eye == v.target) throw ParameterError("camera.look_at.eye and target must differ");
    if (squaredNorm(v.up) == 0) throw ParameterError("camera.look_at.up must be non-zero");
  }
  requireFinite(c.fovYDegrees, "camera.fov");
  if (!(c.fovYDegrees > 0 && c.fovYDegrees < 180))
    throw ParameterError("camera.fov must be in (0, 180) degrees (got " + str(c.fovYDegrees) + ")");
  requireAtLeast(c.orthoHeight, 0, "camera.ortho_height");

  requireFinite(s.lights.mainIntensity, "lights.main.intensity");
  for (std::size_t i = 0; i < s.lights.auxiliary.size(); ++i)
    validateLight(s.lights.auxiliary[i], "lights.auxiliary[" + std::to_string(i) + "]");

  validateLines(s.lines, "lines.");
  validateVolume(s.volume);

  // Large enough for print, small enough that a typo cannot ask cairo for terabytes.
  constexpr int kMaxSide = 32768;
  for (auto [v, name] : {std::pair{s.output.width, "output.width"}, std::pair{s.output.height, "output.height"}}) {
    if (v < 1) throw ParameterError(std::string(name) + " must be >= 1 (got " + std::to_string(v) + ")");
    if (v > kMaxSide)
      throw ParameterError(std::string(name) + " must be <= " + std::to_string(kMaxSide) + " (got " +
                           std::to_string(v) + ")");
  }

  validateStrokeParameters(s.strokes.parameters);
  validateStyle(s.strokes.style, "strokes.style");
  validateSceneStyle(s.style);

  requireAtLeast(s.visibility.offset, 0, "visibility.offset");
  requireAtLeast(s.visibility.contourOffset, 0, "visibility.contour_offset");
  if (s.visibility.refinementSteps < 0 || s.visibility.refinementSteps > 60)
    throw ParameterError("visibility.refinement_steps must be in 0..60 (got " +
                         std::to_string(s.visibility.refinementSteps) + ")");
}

}  // namespace photic

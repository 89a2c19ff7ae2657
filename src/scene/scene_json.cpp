// Scene <-> JSON. Reading goes through a small checked-object helper that
// records which keys were consumed, so that every object can reject the keys
// it does not know, naming them with their full path ("lines.pel.widht").
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <set>

#include "photic/core/atomic_file.h"
#include "photic/core/error.h"
#include "photic/scene/scene_io.h"
#include "json_reader.h"

namespace photic {

namespace fs = std::filesystem;
using detail::json;
using detail::ojson;
using detail::Reader;
using detail::readStyle;
using detail::style;

namespace {

constexpr int kFormatVersion = 1;


Camera::Projection projectionFromString(const std::string& s) {
  if (s == "perspective") return Camera::Projection::Perspective;
  if (s == "orthographic") return Camera::Projection::Orthographic;
  throw ParameterError(s);
}
const char* toString(Camera::Projection p) {
  return p == Camera::Projection::Perspective ? "perspective" : "orthographic";
}
MainLight mainLightFromString(const std::string& s) {
  if (s == "headlight") return MainLight::Headlight;
  if (s == "eye-point") return MainLight::EyePoint;
  throw ParameterError(s);
}
const char* toString(MainLight m) { return m == MainLight::Headlight ? "headlight" : "eye-point"; }
Background backgroundFromString(const std::string& s) {
  if (s == "white") return Background::White;
  if (s == "transparent") return Background::Transparent;
  throw ParameterError(s);
}
const char* toString(Background b) { return b == Background::White ? "white" : "transparent"; }


void readCamera(Reader& parent, SceneCamera& c) {
  const json* j = parent.find("camera");
  if (!j) return;
  Reader r(*j, "camera", parent.file());
  r.enumeration("projection", c.projection, projectionFromString, "perspective or orthographic");
  r.number("fov", c.fovYDegrees);
  r.number("ortho_height", c.orthoHeight);
  if (r.has("orbit") && r.has("look_at")) r.fail("camera: give either \"orbit\" or \"look_at\", not both");
  if (const json* o = r.find("orbit")) {
    OrbitView v;
    Reader ro(*o, "camera.orbit", parent.file());
    ro.number("azimuth", v.azimuthDegrees);
    ro.number("elevation", v.elevationDegrees);
    ro.number("distance", v.distance);
    ro.finish();
    c.view = v;
  } else if (const json* l = r.find("look_at")) {
    LookAtView v;
    Reader rl(*l, "camera.look_at", parent.file());
    rl.vec3("eye", v.eye);
    rl.vec3("target", v.target);
    rl.vec3("up", v.up);
    rl.finish();
    c.view = v;
  }
  r.finish();
}

SceneLight readLight(const json& j, const std::string& where, const std::string& file) {
  SceneLight l;
  Reader r(j, where, file);
  r.string("name", l.name);
  r.boolean("enabled", l.enabled);
  r.enumeration("type", l.type, auxiliaryLightTypeFromString, "spot, point or directional");
  r.vec3("position", l.position);
  r.vec3("direction", l.direction);
  r.number("intensity", l.intensity);
  Vec3 atten{l.kc, l.kl, l.kq};
  r.vec3("attenuation", atten);
  l.kc = atten.x, l.kl = atten.y, l.kq = atten.z;
  r.number("cutoff", l.cutoffDegrees);
  const json* region = r.find("region");
  if (!region) r.fail(where + ".region is required");
  Reader rr(*region, where + ".region", file);
  if (rr.has("vertices")) {
    if (rr.has("center") || rr.has("radius")) rr.fail(where + ".region: give either \"vertices\" or \"center\"/\"radius\"");
    const json& v = *rr.find("vertices");
    if (!v.is_array()) rr.fail(where + ".region.vertices must be an array of vertex indices");
    VertexRegion ids;
    for (std::size_t i = 0; i < v.size(); ++i)
      ids.push_back(rr.toInteger(v[i], where + ".region.vertices[" + std::to_string(i) + "]"));
    l.region = std::move(ids);
  } else {
    if (!rr.has("center") || !rr.has("radius")) rr.fail(where + ".region needs \"center\" and \"radius\" (or \"vertices\")");
    SphereRegion s;
    rr.vec3("center", s.center);
    rr.number("radius", s.radius);
    l.region = s;
  }
  rr.finish();
  r.finish();
  return l;
}

void readLights(Reader& parent, SceneLights& lights) {
  const json* j = parent.find("lights");
  if (!j) return;
  Reader r(*j, "lights", parent.file());
  if (const json* m = r.find("main")) {
    Reader rm(*m, "lights.main", parent.file());
    rm.enumeration("type", lights.main, mainLightFromString, "headlight or eye-point");
    rm.number("intensity", lights.mainIntensity);
    rm.finish();
  }
  if (const json* a = r.find("auxiliary")) {
    if (!a->is_array()) r.fail("lights.auxiliary must be an array");
    lights.auxiliary.clear();
    for (std::size_t i = 0; i < a->size(); ++i)
      lights.auxiliary.push_back(readLight((*a)[i], "lights.auxiliary[" + std::to_string(i) + "]", parent.file()));
  }
  r.finish();
}

Scene readScene(const json& root, const std::string& file, const std::string& baseDir) {
  Reader r(root, "", file);
  const json* version = r.find("photic_scene");
  if (!version) r.fail("not a Photic scene (no \"photic_scene\" key)");
  if (r.toInteger(*version, "photic_scene") != kFormatVersion)
    r.fail("unsupported scene format version " + version->dump() + " (this build reads version 1)");

  Scene s;
  detail::readVolume(r, s.volume);
  const json* mesh = r.find("mesh");
  if (!mesh && !s.volume.enabled()) r.fail("mesh is required (or a volume)");
  if (mesh) {
    Reader rm(*mesh, "mesh", file);
    if (!rm.has("path")) rm.fail("mesh.path is required");
    rm.string("path", s.mesh.path);
    rm.boolean("reject_non_manifold", s.mesh.rejectNonManifold);
    rm.boolean("weld_vertices", s.mesh.weldVertices);
    rm.finish();
  }
  if (const json* g = r.find("geometry")) {
    Reader rg(*g, "geometry", file);
    rg.boolean("smooth_normals", s.geometry.smoothNormals);
    rg.number("smoothing_radius", s.geometry.smoothingRadius);
    rg.number("curvature_smoothing", s.geometry.curvatureSmoothing);
    rg.finish();
  }
  readCamera(r, s.camera);
  readLights(r, s.lights);
  detail::readLines(r, s.lines);
  if (const json* o = r.find("output")) {
    Reader ro(*o, "output", file);
    ro.integer("width", s.output.width);
    ro.integer("height", s.output.height);
    ro.enumeration("background", s.output.background, backgroundFromString, "white or transparent");
    ro.boolean("hidden_lines", s.output.hiddenLines);
    ro.finish();
  }
  if (const json* sh = r.find("shading")) {
    Reader rs(*sh, "shading", file);
    rs.boolean("enabled", s.shading.enabled);
    rs.enumeration("style", s.shading.style, shadingStyleFromString, "lambert, toon, gooch, hemisphere or flat");
    rs.integer("toon_bands", s.shading.toonBands);
    rs.number("ambient", s.shading.ambient);
    detail::readShadingExample(rs, s.shading.example);
    rs.finish();
  }
  if (const json* v = r.find("visibility")) {
    Reader rv(*v, "visibility", file);
    rv.number("offset", s.visibility.offset);
    rv.number("contour_offset", s.visibility.contourOffset);
    rv.integer("refinement_steps", s.visibility.refinementSteps);
    rv.finish();
  }
  detail::readStrokes(r, s.strokes);
  detail::readSceneStyle(r, s.style);
  r.finish();

  try {
    validateScene(s);
  } catch (const ParameterError& e) {
    throw InputError(file + ": " + e.what());
  }
  if (!baseDir.empty() && !s.mesh.path.empty() && fs::path(s.mesh.path).is_relative())
    s.mesh.path = (fs::path(baseDir) / s.mesh.path).lexically_normal().string();
  for (std::string* path :
       {&s.style.paper.image, &s.shading.example.style, &s.shading.example.source, &s.volume.path})
    if (!baseDir.empty() && !path->empty() && fs::path(*path).is_relative())
      *path = (fs::path(baseDir) / *path).lexically_normal().string();
  return s;
}

ojson vec(Vec3 v) { return ojson::array({v.x, v.y, v.z}); }


ojson light(const SceneLight& l) {
  ojson j;
  j["name"] = l.name;
  j["enabled"] = l.enabled;
  j["type"] = toString(l.type);
  j["position"] = vec(l.position);
  j["direction"] = vec(l.direction);
  j["intensity"] = l.intensity;
  j["attenuation"] = ojson::array({l.kc, l.kl, l.kq});
  j["cutoff"] = l.cutoffDegrees;
  if (const auto* s = std::get_if<SphereRegion>(&l.region))
    j["region"] = {{"center", vec(s->center)}, {"radius", s->radius}};
  else
    j["region"] = {{"vertices", std::get<VertexRegion>(l.region)}};
  return j;
}

// A file path (the mesh, a paper image) as it should appear in a file stored in baseDir.
std::string relativeFilePath(const std::string& mesh, const std::string& baseDir) {
  if (baseDir.empty()) return mesh;
  std::error_code ec;
  const fs::path abs = fs::absolute(mesh, ec).lexically_normal();
  const fs::path base = fs::absolute(baseDir, ec).lexically_normal();
  if (ec) return mesh;
  // A path that would climb all the way to the root is no more portable than
  // the absolute one, and harder to read.
  auto a = abs.begin(), b = base.begin();
  int shared = 0;
  for (; a != abs.end() && b != base.end() && *a == *b; ++a, ++b) ++shared;
  if (shared <= 1) return abs.generic_string();
  const fs::path rel = abs.lexically_relative(base);
  return rel.empty() ? abs.generic_string() : rel.generic_string();
}

// nlohmann's indented output puts every number of a vector on its own line;
// arrays of plain numbers read better on one line ("[0.5, 1, 2]").
std::string compactNumberArrays(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      out += c;
      if (c == '\\' && i + 1 < text.size()) out += text[++i];
      else if (c == '"') inString = false;
      continue;
    }
    if (c == '"') inString = true;
    if (c == '[') {
      const std::size_t close = text.find_first_of("[]{}\"", i + 1);
      if (close != std::string::npos && text[close] == ']') {
        std::string inner;
        for (std::size_t k = i + 1; k < close; ++k)
          if (!std::isspace(static_cast<unsigned char>(text[k]))) inner += text[k] == ',' ? ", " : std::string(1, text[k]);
        out += "[" + inner + "]";
        i = close;
        continue;
      }
    }
    out += c;
  }
  return out;
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

namespace detail {

namespace {
void readLineType(Reader& parent, LineType type, LineTypeSettings& l) {
  const std::string name = toString(type);
  const char* key = name.c_str();
  const json* j = parent.find(key);
  if (!j) return;
  Reader r(*j, parent.field(key), parent.file());
  r.boolean("enabled", l.enabled);
  // Only the types that have a trim, levels or on_creases accept those keys.
  if (hasTrim(type)) r.number("trim", l.trim);
  if (lineTypeInfo(type).hasLevels) r.numbers("levels", l.levels);
  if (lineTypeInfo(type).hasOnCreases) r.boolean("on_creases", l.onCreases);
  if (lineTypeInfo(type).hasResolution) r.integer("resolution", l.resolution);
  r.boolean("fade_by_strength", l.fadeByStrength);
  if (const json* t = r.find("threshold")) {
    const std::string name = r.field("threshold");
    if (t->is_number()) {
      l.threshold = {StrengthThreshold::Mode::Absolute, r.toNumber(*t, name)};
    } else if (t->is_string()) {
      try {
        l.threshold = parseStrengthThreshold(t->get<std::string>());
      } catch (const std::exception& e) {
        r.fail(name + ": " + e.what());
      }
    } else {
      r.fail(name + " must be a number or a string such as \"0.2\" or \"p60\" (got " + t->dump() + ")");
    }
  }
  readStyle(r, "visible", l.visible);
  readStyle(r, "hidden", l.hidden);
  r.finish();
}

}  // namespace

void readLines(Reader& parent, LineSettings& lines) {
  const json* l = parent.find("lines");
  if (!l) return;
  Reader r(*l, parent.field("lines"), parent.file());
  for (LineType t : sceneLineTypes()) readLineType(r, t, lines[std::size_t(t)]);
  r.finish();
}

ojson linesJson(const LineSettings& lines) {
  ojson out;
  for (LineType t : sceneLineTypes()) {
    const LineTypeSettings& l = lines[std::size_t(t)];
    ojson& entry = out[toString(t)];
    entry = {{"enabled", l.enabled},
             {"threshold", toString(l.threshold)},
             {"visible", style(l.visible)},
             {"hidden", style(l.hidden)}};
    if (hasTrim(t)) entry["trim"] = l.trim;
    if (lineTypeInfo(t).hasLevels) entry["levels"] = l.levels;
    if (lineTypeInfo(t).hasOnCreases) entry["on_creases"] = l.onCreases;
    if (lineTypeInfo(t).hasResolution) entry["resolution"] = l.resolution;
    entry["fade_by_strength"] = l.fadeByStrength;
  }
  return out;
}

}  // namespace detail

std::string toJson(const Scene& s, const std::string& baseDir) {
  ojson j;
  j["photic_scene"] = kFormatVersion;
  // A volume scene has no mesh file: its surfaces stand in for it.
  if (!s.volume.enabled() || !s.mesh.path.empty())
    j["mesh"] = {{"path", relativeFilePath(s.mesh.path, baseDir)},
                 {"reject_non_manifold", s.mesh.rejectNonManifold},
                 {"weld_vertices", s.mesh.weldVertices}};
  j["geometry"] = {{"smooth_normals", s.geometry.smoothNormals},
                   {"smoothing_radius", s.geometry.smoothingRadius},
                   {"curvature_smoothing", s.geometry.curvatureSmoothing}};

  ojson cam;
  cam["projection"] = toString(s.camera.projection);
  cam["fov"] = s.camera.fovYDegrees;
  cam["ortho_height"] = s.camera.orthoHeight;
  if (const auto* o = std::get_if<OrbitView>(&s.camera.view)) {
    cam["orbit"] = {{"azimuth", o->azimuthDegrees}, {"elevation", o->elevationDegrees}, {"distance", o->distance}};
  } else {
    const auto& v = std::get<LookAtView>(s.camera.view);
    cam["look_at"] = {{"eye", vec(v.eye)}, {"target", vec(v.target)}, {"up", vec(v.up)}};
  }
  j["camera"] = cam;

  ojson aux = ojson::array();
  for (const SceneLight& l : s.lights.auxiliary) aux.push_back(light(l));
  j["lights"] = {{"main", {{"type", toString(s.lights.main)}, {"intensity", s.lights.mainIntensity}}},
                 {"auxiliary", aux}};

  j["lines"] = detail::linesJson(s.lines);
  j["output"] = {{"width", s.output.width},
                 {"height", s.output.height},
                 {"background", toString(s.output.background)},
                 {"hidden_lines", s.output.hiddenLines}};
  j["shading"] = {{"enabled", s.shading.enabled},
                  {"style", toString(s.shading.style)},
                  {"toon_bands", s.shading.toonBands},
                  {"ambient", s.shading.ambient}};
  j["shading"]["example"] = detail::shadingExampleJson(s.shading.example);
  for (const auto& [key, path] : {std::pair{"style", &s.shading.example.style}, {"source", &s.shading.example.source}})
    if (!path->empty()) j["shading"]["example"][key] = relativeFilePath(*path, baseDir);
  j["visibility"] = {{"offset", s.visibility.offset},
                     {"contour_offset", s.visibility.contourOffset},
                     {"refinement_steps", s.visibility.refinementSteps}};
  j["strokes"] = detail::strokesJson(s.strokes);
  j["style"] = detail::sceneStyleJson(s.style);
  if (!s.style.paper.image.empty()) j["style"]["paper"]["image"] = relativeFilePath(s.style.paper.image, baseDir);
  if (s.volume.enabled()) {
    j["volume"] = detail::volumeJson(s.volume);
    j["volume"]["path"] = relativeFilePath(s.volume.path, baseDir);
  }
  return compactNumberArrays(j.dump(2)) + "\n";
}

Scene fromJson(const std::string& text, const std::string& name, const std::string& baseDir) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(name + ": file is empty");
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    std::string what = e.what();
    // Drop nlohmann's "[json.exception.parse_error.101] " tag: the user wants the position and the problem.
    if (const auto p = what.find("] "); what.rfind("[json.exception", 0) == 0 && p != std::string::npos)
      what = what.substr(p + 2);
    throw InputError(name + ": not valid JSON (" + oneLine(what) + ")");
  }
  try {
    return readScene(root, name, baseDir);
  } catch (const json::exception& e) {
    throw InputError(name + ": " + oneLine(e.what()));
  }
}

Scene loadScene(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not a scene file");
  if (!fs::exists(path, ec)) throw InputError(path + ": no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  const fs::path parent = fs::path(path).parent_path();
  Scene scene = fromJson(text.str(), path, parent.empty() ? "." : parent.string());
  scene.mesh.sceneFile = path;
  return scene;
}

void saveScene(const Scene& scene, const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  writeFileAtomically(path, toJson(scene, parent.empty() ? "." : parent.string()));
}

}  // namespace photic

// Internal to scene/: the checked JSON object reader the scene file's
// sections share (scene_json.cpp, scene_strokes_json.cpp), and the style
// record both directions use.
#pragma once
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "photic/core/error.h"
#include "photic/output/Drawing.h"

namespace photic::detail {

using ojson = nlohmann::ordered_json;
using json = nlohmann::json;

// One JSON object being read. `where` is its path for messages ("" = top level).
class Reader {
 public:
  Reader(const json& j, std::string where, const std::string& file) : j_(j), where_(std::move(where)), file_(file) {
    if (!j_.is_object()) fail(where_.empty() ? "the top level must be a JSON object" : where_ + " must be an object");
  }

  [[noreturn]] void fail(const std::string& problem) const { throw InputError(file_ + ": " + problem); }
  std::string field(const char* key) const { return where_.empty() ? key : where_ + "." + key; }

  const json* find(const char* key) {
    const auto it = j_.find(key);
    if (it == j_.end()) return nullptr;
    used_.insert(key);
    return &*it;
  }
  bool has(const char* key) const { return j_.contains(key); }

  void number(const char* key, double& out) {
    if (const json* v = find(key)) out = toNumber(*v, field(key));
  }
  void integer(const char* key, int& out) {
    if (const json* v = find(key)) out = toInteger(*v, field(key));
  }
  void boolean(const char* key, bool& out) {
    if (const json* v = find(key)) {
      if (!v->is_boolean()) fail(field(key) + " must be true or false (got " + v->dump() + ")");
      out = v->get<bool>();
    }
  }
  void string(const char* key, std::string& out) {
    if (const json* v = find(key)) {
      if (!v->is_string()) fail(field(key) + " must be a string (got " + v->dump() + ")");
      out = v->get<std::string>();
    }
  }
  void numbers(const char* key, std::vector<double>& out) {
    if (const json* v = find(key)) {
      if (!v->is_array()) fail(field(key) + " must be an array of numbers");
      out.clear();
      for (std::size_t i = 0; i < v->size(); ++i) out.push_back(toNumber((*v)[i], field(key) + "[" + std::to_string(i) + "]"));
    }
  }
  void vec3(const char* key, Vec3& out) {
    if (const json* v = find(key)) {
      if (!v->is_array() || v->size() != 3) fail(field(key) + " must be an array of 3 numbers");
      for (int i = 0; i < 3; ++i) out[i] = toNumber((*v)[i], field(key) + "[" + std::to_string(i) + "]");
    }
  }
  template <class Enum, class Parse>
  void enumeration(const char* key, Enum& out, Parse parse, const char* expected) {
    std::string s;
    if (!has(key)) return;
    string(key, s);
    try {
      out = parse(s);
    } catch (const std::exception&) {
      fail(field(key) + ": unknown value \"" + s + "\" (expected " + expected + ")");
    }
  }

  double toNumber(const json& v, const std::string& name) const {
    if (!v.is_number()) fail(name + " must be a number (got " + v.dump() + ")");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(name + " must be a finite number");
    return d;
  }
  int toInteger(const json& v, const std::string& name) const {
    const double d = toNumber(v, name);
    if (d != std::floor(d) || std::abs(d) > std::numeric_limits<int>::max())
      fail(name + " must be an integer (got " + v.dump() + ")");
    return static_cast<int>(d);
  }

  // Every key not consumed is a typo or a field of a newer format.
  void finish() const {
    for (const auto& [key, value] : j_.items())
      if (!used_.count(key)) fail("unknown key \"" + field(key.c_str()) + "\"");
  }

  const std::string& file() const { return file_; }

 private:
  const json& j_;
  std::string where_;
  const std::string& file_;
  std::set<std::string> used_;
};

inline void readStyle(Reader& parent, const char* key, LineStyle& s) {
  const json* j = parent.find(key);
  if (!j) return;
  Reader r(*j, parent.field(key), parent.file());
  r.string("color", s.color);
  r.number("width", s.width);
  r.number("opacity", s.opacity);
  r.boolean("dashed", s.dashed);
  r.finish();
}

inline ojson style(const LineStyle& s) {
  return {{"color", s.color}, {"width", s.width}, {"opacity", s.opacity}, {"dashed", s.dashed}};
}

}  // namespace photic::detail

namespace photic {
struct SceneStrokes;
struct SceneStyle;
struct SceneShadingExample;
struct SceneVolume;
struct LineTypeSettings;
namespace detail {
// A "lines" object (the scene's, a volume surface's): every line type's settings.
void readLines(Reader& parent, std::array<LineTypeSettings, kLineTypeCount>& lines);
ojson linesJson(const std::array<LineTypeSettings, kLineTypeCount>& lines);
// The scene file's "volume" section (scene_volume_json.cpp, docs/volumes.md);
// volumeJson leaves "path" as given (the caller makes it relative).
void readVolume(Reader& root, SceneVolume& volume);
ojson volumeJson(const SceneVolume& volume);
// The scene file's "strokes" section (scene_strokes_json.cpp, docs/scene-format.md).
void readStrokes(Reader& root, SceneStrokes& strokes);
ojson strokesJson(const SceneStrokes& strokes);
// The scene file's "style" section (scene_style_json.cpp, docs/style.md).
void readSceneStyle(Reader& root, SceneStyle& style);
ojson sceneStyleJson(const SceneStyle& style);
// shading.example (scene_example_json.cpp): read from the shading object's reader.
void readShadingExample(Reader& shading, SceneShadingExample& example);
ojson shadingExampleJson(const SceneShadingExample& example);
}  // namespace detail
}  // namespace photic

// The scene file's "style" section (docs/scene-format.md, docs/style.md):
// every field of SceneStyle. One description of the fields (describeStyle)
// serves both directions: a reading visitor over the checked Reader and a
// writing visitor building the JSON, so the names cannot drift apart.
#include <functional>

#include "json_fields.h"
#include "json_reader.h"
#include "photic/scene/Scene.h"

namespace photic::detail {

namespace {

// Optional fields of an override: present in the file only when set.
template <class T>
void optionalNumber(ReadFields& f, const char* key, std::optional<T>& v) {
  if (!f.reader().has(key)) return;
  double d = 0;
  f.number(key, d);
  v = T(d);
}

template <class F>
void describeThickness(F& f, ThicknessParameters& t) {
  f.object("constant", [&](F& g) { g.flag("enabled", t.constant.enabled), g.number("width", t.constant.width); });
  f.object("random", [&](F& g) {
    g.flag("enabled", t.random.enabled), g.number("stroke_amplitude", t.random.strokeAmplitude);
    g.number("along_amplitude", t.random.alongAmplitude), g.number("period", t.random.period);
  });
  f.object("depth", [&](F& g) {
    g.flag("enabled", t.depth.enabled), g.number("min_factor", t.depth.minFactor), g.number("max_factor", t.depth.maxFactor);
    g.name("range", t.depth.range, static_cast<std::string (*)(DepthRange)>(toString), depthRangeFromString);
  });
  f.object("curvature", [&](F& g) {
    g.flag("enabled", t.curvature.enabled), g.number("bend_factor", t.curvature.bendFactor);
    g.number("radius", t.curvature.radius);
  });
  f.object("strength", [&](F& g) {
    g.flag("enabled", t.strength.enabled), g.number("reference", t.strength.reference);
    g.number("min_factor", t.strength.minFactor), g.number("max_factor", t.strength.maxFactor);
  });
  f.object("isophote", [&](F& g) {
    g.flag("enabled", t.isophote.enabled), g.number("threshold", t.isophote.threshold);
    g.number("reference_distance", t.isophote.referenceDistance);
    g.number("min_factor", t.isophote.minFactor), g.number("max_factor", t.isophote.maxFactor);
  });
  f.object("taper", [&](F& g) {
    g.flag("enabled", t.taper.enabled), g.number("start_length", t.taper.startLength);
    g.number("end_length", t.taper.endLength);
    g.name("shape", t.taper.shape, static_cast<std::string (*)(TaperShape)>(toString), taperShapeFromString);
    g.number("exponent", t.taper.exponent);
  });
  f.object("along_stroke", [&](F& g) {
    g.flag("enabled", t.alongStroke.enabled), g.pairs("curve", t.alongStroke.curve, &CurvePoint::t, &CurvePoint::factor);
  });
  f.object("calligraphy", [&](F& g) {
    g.flag("enabled", t.calligraphy.enabled), g.number("pen_angle", t.calligraphy.penAngle);
    g.number("min_factor", t.calligraphy.minFactor), g.number("max_factor", t.calligraphy.maxFactor);
  });
  f.object("noise", [&](F& g) {
    g.flag("enabled", t.noise.enabled), g.number("amplitude", t.noise.amplitude), g.number("period", t.noise.period);
  });
  f.number("window", t.window);
  f.number("min_radius", t.minRadius);
}

template <class F>
void describeModifiers(F& f, StrokeModifiers& m) {
  f.object("tip_remove", [&](F& g) { g.flag("enabled", m.tipRemove.enabled), g.number("length", m.tipRemove.length); });
  f.object("stretch", [&](F& g) { g.flag("enabled", m.stretch.enabled), g.number("length", m.stretch.length); });
  f.object("smooth", [&](F& g) {
    g.flag("enabled", m.smooth.enabled), g.integer("iterations", m.smooth.iterations);
    g.number("strength", m.smooth.strength);
  });
  f.number("spacing", m.spacing);
  f.object("displace", [&](F& g) {
    g.flag("enabled", m.displace.enabled), g.number("amplitude", m.displace.amplitude);
    g.number("period", m.displace.period);
  });
  f.object("dash", [&](F& g) {
    g.flag("enabled", m.dash.enabled), g.pairs("pattern", m.dash.pattern, &DashGap::dash, &DashGap::gap);
  });
  f.name("cap", m.cap, static_cast<std::string (*)(CapStyle)>(toString), capStyleFromString);
}

template <class F>
void describePaper(F& f, ScenePaper& p) {
  f.text("kind", p.kind), f.text("image", p.image), f.number("roughness", p.roughness);
  f.flag("visible", p.visible), f.seed("seed", p.seed);
}

template <class F>
void describeStyle(F& f, SceneStyle& s) {
  f.flag("enabled", s.enabled);
  f.name("medium", s.medium, static_cast<std::string (*)(Medium)>(toString), mediumFromString);
  f.name("grade", s.grade, static_cast<std::string (*)(PencilGrade)>(toString), pencilGradeFromString);
  f.number("pressure", s.pressure);
  f.number("tolerance", s.tolerance);
  f.number("jitter", s.jitter);
  f.seed("seed", s.seed);
  f.flag("media_in_svg", s.mediaInSvg);
  f.object("paper", [&](F& g) { describePaper(g, s.paper); });
  f.object("thickness", [&](F& g) { describeThickness(g, s.thickness); });
  f.object("modifiers", [&](F& g) { describeModifiers(g, s.modifiers); });
}

// Overrides: an array of objects whose fields are optional, read and
// written by hand.
void readOverrides(Reader& style, SceneStyle& s) {
  if (const json* o = style.find("overrides")) {
    if (!o->is_array()) style.fail(style.field("overrides") + " must be an array of objects");
    s.overrides.clear();
    for (std::size_t i = 0; i < o->size(); ++i) {
      Reader r((*o)[i], style.field("overrides") + "[" + std::to_string(i) + "]", style.file());
      ReadFields f(r);
      StyleOverride v;
      if (r.has("type")) {
        LineType type = LineType::Pel;
        f.name("type", type, static_cast<std::string (*)(LineType)>(toString), lineTypeFromString);
        v.type = type;
      }
      if (r.has("level")) {
        int level = 0;
        r.integer("level", level);
        v.level = level;
      }
      if (r.has("medium")) {
        Medium m = Medium::Ink;
        f.name("medium", m, static_cast<std::string (*)(Medium)>(toString), mediumFromString);
        v.medium = m;
      }
      if (r.has("grade")) {
        PencilGrade g = PencilGrade::HB;
        f.name("grade", g, static_cast<std::string (*)(PencilGrade)>(toString), pencilGradeFromString);
        v.grade = g;
      }
      r.string("color", v.color);
      optionalNumber(f, "opacity", v.opacity);
      optionalNumber(f, "width_factor", v.widthFactor);
      optionalNumber(f, "pressure", v.pressure);
      r.finish();
      s.overrides.push_back(v);
    }
  }
}

void writeOverrides(ojson& j, const SceneStyle& s) {
  ojson overrides = ojson::array();
  for (const StyleOverride& o : s.overrides) {
    ojson v = ojson::object();
    if (o.type) v["type"] = toString(*o.type);
    if (o.level) v["level"] = *o.level;
    if (o.medium) v["medium"] = toString(*o.medium);
    if (!o.color.empty()) v["color"] = o.color;
    if (o.opacity) v["opacity"] = *o.opacity;
    if (o.widthFactor) v["width_factor"] = *o.widthFactor;
    if (o.grade) v["grade"] = toString(*o.grade);
    if (o.pressure) v["pressure"] = *o.pressure;
    overrides.push_back(std::move(v));
  }
  j["overrides"] = std::move(overrides);
}

}  // namespace

void readSceneStyle(Reader& root, SceneStyle& out) {
  const json* j = root.find("style");
  if (!j) return;
  Reader r(*j, "style", root.file());
  ReadFields fields(r);
  describeStyle(fields, out);
  readOverrides(r, out);
  r.finish();
}

ojson sceneStyleJson(const SceneStyle& style) {
  SceneStyle copy = style;
  WriteFields fields;
  describeStyle(fields, copy);
  writeOverrides(fields.json(), style);
  return std::move(fields.json());
}

}  // namespace photic::detail

#include "style_flags.h"

#include <filesystem>

#include "parse.h"
#include "photic/output/Drawing.h"

namespace photic::cli {

const std::vector<StyleFlagInfo>& styleFlagTable() {
  using F = StyleFlags;
  static const std::vector<StyleFlagInfo> table{
      {"--medium", &F::medium, "ink (default), dry-brush, wet-brush, thick-brush, charcoal or pencil"},
      {"--grade", &F::grade, "pencil grade 9H ... H, F, HB (default), B ... 8B"},
      {"--pressure", &F::pressure, "pencil and charcoal pressure, dry brush paint load, 0..1 (default 1)"},
      {"--paper", &F::paper, "smooth, medium (default), rough, or a paper tile image (.png, .jpg)"},
      {"--paper-roughness", &F::paperRoughness, "roughness of an image paper, 0..1 (default 1)"},
      {"--jitter", &F::jitter, "pencil d_rnd: stroke points shown displaced up to this, px at 1024 (default 0)"},
      {"--style-seed", &F::seed, "seed of the thickness randomness and the media textures (default 1)"},
      {"--tolerance", &F::tolerance, "DBSC fit and outline tolerance, px at 1024 (default 0.25)"},
      {"--stroke-width", &F::width, "base stroke width, px at 1024 (default 2.5)"},
      {"--thickness", &F::thickness,
       "thickness schemes on, comma-separated: constant, random, depth, curvature, strength, isophote, taper, "
       "along-stroke, calligraphy, noise (default constant,taper)"},
      {"--taper", &F::taper, "taper length at both ends, px at 1024 (0: no taper; default 8)"},
      {"--cap", &F::cap, "round (default), butt or square"},
      {"--dash", &F::dash, "dash pattern D1,G1[,D2,G2[,D3,G3]] in px at 1024"},
      {"--modifiers", &F::modifiers, "geometry modifiers on, comma-separated: smooth, displace, stretch, tip-remove"},
      {"--medium-for", &F::mediumFor, "per line type media, TYPE=MEDIUM,... (e.g. contours=pencil,pel=ink)"},
      {"--override", &F::overrides,
       "per type and strokes level looks, SELECTOR:KEY=VALUE,...;... with SELECTOR TYPE, TYPE@LEVEL, @LEVEL or *, "
       "KEY medium, grade, pressure, color, opacity, width_factor (e.g. 'contours@0:medium=pencil,grade=6B;pel:"
       "color=#803020')"},
  };
  return table;
}

namespace {

// One --override entry: SELECTOR:KEY=VALUE,... (docs/cli.md, "Style").
StyleOverride parseOverride(const std::string& entry) {
  const char* flag = "--override";
  const auto colon = entry.find(':');
  checked(flag, 0, colon != std::string::npos,
          ("SELECTOR:KEY=VALUE,... (got '" + entry + "')").c_str());
  StyleOverride o;
  const std::string selector = entry.substr(0, colon);
  const auto at = selector.find('@');
  const std::string type = selector.substr(0, at);
  if (!type.empty() && type != "*") o.type = named(type, flag, lineTypeFromString);
  if (at != std::string::npos) o.level = wholeNumber(selector.substr(at + 1), flag, 0, 1000);
  for (const std::string& item : split(entry.substr(colon + 1), ',')) {
    const auto eq = item.find('=');
    checked(flag, 0, eq != std::string::npos && eq > 0, ("KEY=VALUE (got '" + item + "' in '" + entry + "')").c_str());
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    if (key == "medium") o.medium = named(value, flag, mediumFromString);
    else if (key == "grade") o.grade = named(value, flag, pencilGradeFromString);
    else if (key == "pressure") o.pressure = within(value, flag, 0, 1);
    else if (key == "opacity") o.opacity = within(value, flag, 0, 1);
    else if (key == "width_factor") o.widthFactor = within(value, flag, 0.01, 100);
    else if (key == "color" || key == "colour") {
      try {
        parseColor(value);
      } catch (const std::exception&) {
        throw UsageError(std::string(flag) + ": color must be #rrggbb (got '" + value + "')");
      }
      o.color = value;
    } else {
      throw UsageError(std::string(flag) + ": unknown key '" + key +
                       "' (expected medium, grade, pressure, color, opacity or width_factor)");
    }
  }
  return o;
}

}  // namespace

void applyStyleFlags(const StyleFlags& f, const std::function<bool(const char*)>& given, SceneStyle& style) {
  if (f.style) style.enabled = true;
  if (!style.enabled) {
    for (const StyleFlagInfo& info : styleFlagTable())
      if (given(info.name)) throw UsageError(std::string(info.name) + ": needs --style");
    if (f.noPaper || f.mediaInSvg) throw UsageError(std::string(f.noPaper ? "--no-paper" : "--media-in-svg") + ": needs --style");
  }
  if (given("--medium")) style.medium = named(f.medium, "--medium", mediumFromString);
  if (given("--grade")) style.grade = named(f.grade, "--grade", pencilGradeFromString);
  if (given("--pressure")) style.pressure = within(f.pressure, "--pressure", 0, 1);
  if (given("--paper")) {
    const std::string ext = lower(std::filesystem::path(f.paper).extension().string());
    if (!ext.empty()) {
      checked("--paper", 0, std::filesystem::exists(f.paper), ("an existing image file (got " + f.paper + ")").c_str());
      style.paper.image = f.paper;
    } else {
      named(f.paper, "--paper", paperParameters);
      style.paper.kind = f.paper;
      style.paper.image.clear();
    }
  }
  if (given("--paper-roughness")) style.paper.roughness = within(f.paperRoughness, "--paper-roughness", 0, 1);
  if (f.noPaper) style.paper.visible = false;
  if (f.mediaInSvg) style.mediaInSvg = true;
  if (given("--jitter")) style.jitter = within(f.jitter, "--jitter", 0, 50);
  if (given("--style-seed")) style.seed = std::uint64_t(wholeNumber(f.seed, "--style-seed", 0, 2147483647));
  if (given("--tolerance")) style.tolerance = within(f.tolerance, "--tolerance", 0.01, 10);
  if (given("--stroke-width")) style.thickness.constant.width = within(f.width, "--stroke-width", 0.01, 500);
  if (given("--thickness")) {
    for (ThicknessScheme s : allThicknessSchemes()) setEnabled(style.thickness, s, false);
    for (const std::string& name : split(f.thickness, ','))
      setEnabled(style.thickness, named(name, "--thickness", thicknessSchemeFromString), true);
  }
  if (given("--taper")) {
    const double length = within(f.taper, "--taper", 0, 1000);
    style.thickness.taper.enabled = length > 0;
    if (length > 0) style.thickness.taper.startLength = style.thickness.taper.endLength = length;
  }
  if (given("--cap")) style.modifiers.cap = named(f.cap, "--cap", capStyleFromString);
  if (given("--dash")) {
    const std::vector<double> v = numbers(f.dash, "--dash", 2, 6, "D1,G1[,D2,G2[,D3,G3]] (pixels)");
    checked("--dash", 0, v.size() % 2 == 0, ("dash and gap pairs (got " + f.dash + ")").c_str());
    style.modifiers.dash.enabled = true;
    style.modifiers.dash.pattern.clear();
    for (std::size_t i = 0; i < v.size(); i += 2) {
      checked("--dash", 0, v[i] >= 0.1 && v[i + 1] >= 0.1, ("lengths >= 0.1 (got " + f.dash + ")").c_str());
      style.modifiers.dash.pattern.push_back({v[i], v[i + 1]});
    }
  }
  if (given("--modifiers")) {
    for (StrokeModifierKind k : allStrokeModifiers())
      if (k != StrokeModifierKind::Dash) setEnabled(style.modifiers, k, false);
    for (const std::string& name : split(f.modifiers, ','))
      setEnabled(style.modifiers, named(name, "--modifiers", strokeModifierFromString), true);
  }
  // The command line's overrides come before the scene file's: the first
  // that matches a body sets a field, so a flag wins over the file.
  std::vector<StyleOverride> fromFlags;
  if (given("--override"))
    for (const std::string& entry : split(f.overrides, ';')) fromFlags.push_back(parseOverride(entry));
  if (given("--medium-for")) {
    for (const std::string& item : split(f.mediumFor, ',')) {
      const auto [type, medium] = typedValue(item, "--medium-for");
      StyleOverride o;
      o.type = type;
      o.medium = named(medium, "--medium-for", mediumFromString);
      fromFlags.push_back(o);
    }
  }
  style.overrides.insert(style.overrides.begin(), fromFlags.begin(), fromFlags.end());
}

}  // namespace photic::cli

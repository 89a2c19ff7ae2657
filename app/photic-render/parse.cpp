#include "parse.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace photic::cli {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!s.empty() && s.back() == sep) parts.emplace_back();
  return parts;
}

double number(const std::string& text, const std::string& flag) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || !std::isfinite(v))
    throw UsageError(flag + ": '" + text + "' is not a finite number");
  return v;
}

std::vector<double> numbers(const std::string& text, const std::string& flag, std::size_t minCount,
                            std::size_t maxCount, const char* form) {
  const auto parts = split(text, ',');
  if (parts.size() < minCount || parts.size() > maxCount)
    throw UsageError(flag + ": expected " + form + " (got '" + text + "')");
  std::vector<double> v;
  for (const auto& p : parts) v.push_back(number(p, flag));
  return v;
}

Vec3 vec3(const std::string& text, const std::string& flag) {
  const auto v = numbers(text, flag, 3, 3, "X,Y,Z");
  return {v[0], v[1], v[2]};
}

double pdfDpi(const std::string& text) {
  const double dpi = number(text, "--dpi");
  if (!(dpi > 0)) throw UsageError("--dpi: '" + text + "' must be > 0 (pixels per inch)");
  return dpi;
}

std::pair<int, int> imageSize(const std::string& text) {
  const auto x = lower(text).find('x');
  auto whole = [&](const std::string& s) {
    if (s.empty() || s.size() > 6 || !std::all_of(s.begin(), s.end(), ::isdigit))
      throw UsageError("--size: expected WIDTHxHEIGHT in pixels, e.g. 1024x768 (got '" + text + "')");
    return std::stoi(s);
  };
  if (x == std::string::npos)
    throw UsageError("--size: expected WIDTHxHEIGHT in pixels, e.g. 1024x768 (got '" + text + "')");
  const int w = whole(text.substr(0, x)), h = whole(text.substr(x + 1));
  if (w < 1 || h < 1) throw UsageError("--size: width and height must be >= 1 (got '" + text + "')");
  if (w > 32768 || h > 32768) throw UsageError("--size: width and height must be <= 32768 (got '" + text + "')");
  return {w, h};
}

namespace {
std::vector<std::string> tokensOf(const std::string& spec, const std::string& flagName) {
  std::istringstream in(spec);
  std::vector<std::string> tokens;
  for (std::string t; in >> t;) tokens.push_back(t);
  if (tokens.empty()) throw UsageError(flagName + ": empty light specification");
  return tokens;
}

// The key=value pairs of a light from tokens[first..]. `placed`: pos and dir
// are allowed and required as the type needs them (--light); otherwise the
// optimiser places the light and they are refused (--optimize-light).
void readLightKeys(const std::vector<std::string>& tokens, std::size_t first, const std::string& flag, bool placed,
                   SceneLight& light) {
  bool hasPos = false, hasDir = false, hasRegion = false;
  std::vector<std::string> seen;
  for (std::size_t i = first; i < tokens.size(); ++i) {
    const auto eq = tokens[i].find('=');
    if (eq == std::string::npos) throw UsageError(flag + ": expected key=value, got '" + tokens[i] + "'");
    const std::string key = tokens[i].substr(0, eq), value = tokens[i].substr(eq + 1);
    if (std::find(seen.begin(), seen.end(), key) != seen.end())
      throw UsageError(flag + ": '" + key + "' given twice");
    seen.push_back(key);
    const std::string where = flag + " " + key;
    if (!placed && (key == "pos" || key == "position" || key == "dir" || key == "direction")) {
      throw UsageError(flag + ": '" + key + "' is chosen by the optimiser");
    } else if (key == "pos" || key == "position") {
      light.position = vec3(value, where);
      hasPos = true;
    } else if (key == "dir" || key == "direction") {
      light.direction = vec3(value, where);
      hasDir = true;
    } else if (key == "region") {
      const auto v = numbers(value, where, 4, 4, "CX,CY,CZ,RADIUS");
      if (!(v[3] > 0)) throw UsageError(where + ": the radius must be > 0");
      light.region = SphereRegion{{v[0], v[1], v[2]}, v[3]};
      hasRegion = true;
    } else if (key == "vertices") {
      VertexRegion ids;
      for (double d : numbers(value, where, 1, 100000000, "I,J,K,..."))
        if (d < 0 || d != std::floor(d) || d > 2e9) throw UsageError(where + ": vertex indices must be integers >= 0");
        else ids.push_back(static_cast<int>(d));
      light.region = std::move(ids);
      hasRegion = true;
    } else if (key == "intensity") {
      light.intensity = number(value, where);
    } else if (key == "atten" || key == "attenuation") {
      const auto v = numbers(value, where, 3, 3, "KC,KL,KQ");
      light.kc = v[0], light.kl = v[1], light.kq = v[2];
    } else if (key == "cutoff") {
      light.cutoffDegrees = number(value, where);
    } else {
      throw UsageError(flag + ": unknown key '" + key +
                       "' (expected pos, dir, region, vertices, intensity, atten, cutoff)");
    }
  }
  if (!hasRegion) throw UsageError(flag + ": region=CX,CY,CZ,RADIUS is required");
  if (!placed) return;
  if (light.type == AuxiliaryLight::Type::Directional && !hasDir)
    throw UsageError(flag + ": a directional light needs dir=X,Y,Z");
  if (light.type != AuxiliaryLight::Type::Directional && !hasPos)
    throw UsageError(flag + ": a " + toString(light.type) + " light needs pos=X,Y,Z");
}

AuxiliaryLight::Type lightType(const std::string& token, const std::string& flag) {
  try {
    return auxiliaryLightTypeFromString(token);
  } catch (const std::exception& e) {
    throw UsageError(flag + ": " + e.what());
  }
}
}  // namespace

SceneLight parseLight(const std::string& spec) {
  const std::string flag = "--light '" + spec + "'";
  const auto tokens = tokensOf(spec, "--light");
  SceneLight light;
  std::size_t first = 0;
  if (tokens[0].find('=') == std::string::npos) {
    light.type = lightType(tokens[0], flag);
    first = 1;
  }
  readLightKeys(tokens, first, flag, true, light);
  return light;
}

OptimizeLightSpec parseOptimizeLight(const std::string& spec) {
  const std::string flag = "--optimize-light '" + spec + "'";
  const auto tokens = tokensOf(spec, "--optimize-light");
  if (tokens.size() < 3 || tokens[0].find('=') != std::string::npos || tokens[1].find('=') != std::string::npos)
    throw UsageError(flag + ": expected 'TYPE GOAL region=CX,CY,CZ,R ...' with GOAL add-detail or remove-lines");
  SceneLight light;
  light.type = lightType(tokens[0], flag);
  OptimizeLightSpec out;
  try {
    out.goal = lightGoalFromString(tokens[1]);
  } catch (const std::exception& e) {
    throw UsageError(flag + ": " + e.what());
  }
  readLightKeys(tokens, 2, flag, false, light);
  out.type = light.type;
  out.region = light.region;
  out.intensity = light.intensity;
  out.kc = light.kc, out.kl = light.kl, out.kq = light.kq;
  return out;
}

std::pair<LineType, std::string> typedValue(const std::string& text, const std::string& flag) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw UsageError(flag + ": expected TYPE=VALUE (got '" + text + "')");
  try {
    return {lineTypeFromString(text.substr(0, eq)), text.substr(eq + 1)};
  } catch (const std::exception& e) {
    throw UsageError(flag + " " + text + ": " + e.what());
  }
}

double positive(const std::string& text, const char* flag) {
  const double v = number(text, flag);
  return checked(flag, v, v > 0, ("a number > 0 (got " + text + ")").c_str());
}

double nonNegative(const std::string& text, const char* flag) {
  const double v = number(text, flag);
  return checked(flag, v, v >= 0, ("a number >= 0 (got " + text + ")").c_str());
}

double within(const std::string& text, const char* flag, double least, double most) {
  const double v = number(text, flag);
  std::ostringstream range;
  range << "a number in " << least << ".." << most << " (got " << text << ")";
  return checked(flag, v, v >= least && v <= most, range.str().c_str());
}

int wholeNumber(const std::string& text, const char* flag, int least, int most) {
  const double v = number(text, flag);
  const std::string range = "a whole number in " + std::to_string(least) + ".." + std::to_string(most) + " (got " + text + ")";
  return checked(flag, int(v), v == std::floor(v) && v >= least && v <= most, range.c_str());
}

}  // namespace photic::cli

#include "photic/lines/strength.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "photic/core/error.h"

namespace photic {

double lineStrength(const Polyline& line) {
  const auto& v = line.vertices;
  auto piece = [&](const LineVertex& a, const LineVertex& b) {
    return 0.5 * (a.gradientMagnitude + b.gradientMagnitude) * norm(a.position - b.position);
  };
  double s = 0;
  for (std::size_t i = 1; i < v.size(); ++i) s += piece(v[i - 1], v[i]);
  if (line.closed && v.size() > 2) s += piece(v.back(), v.front());
  return s;
}

void computeStrengths(std::vector<Polyline>& lines) {
  for (auto& l : lines) l.strength = lineStrength(l);
}

StrengthThreshold parseStrengthThreshold(const std::string& text) {
  StrengthThreshold t;
  std::string number = text;
  if (!text.empty() && (text[0] == 'p' || text[0] == 'P')) {
    t.mode = StrengthThreshold::Mode::Percentile;
    number = text.substr(1);
  }
  double value = 0;
  const char* end = number.data() + number.size();
  const auto res = std::from_chars(number.data(), end, value);
  if (number.empty() || res.ec != std::errc() || res.ptr != end || !std::isfinite(value))
    throw ParameterError("bad strength threshold '" + text + "' (expected a number such as 0.5 or a percentile such as p60)");
  if (t.mode == StrengthThreshold::Mode::Percentile && (value < 0 || value > 100))
    throw ParameterError("bad strength threshold '" + text + "': a percentile must lie in 0..100");
  if (t.mode == StrengthThreshold::Mode::Absolute && value < 0)
    throw ParameterError("bad strength threshold '" + text + "': must be >= 0");
  t.value = value;
  return t;
}

std::string toString(const StrengthThreshold& t) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, t.value);
  const std::string number(buf, res.ptr);
  return t.mode == StrengthThreshold::Mode::Percentile ? "p" + number : number;
}

double resolveThreshold(const StrengthThreshold& t, const std::vector<Polyline>& lines) {
  if (t.mode == StrengthThreshold::Mode::Absolute) return t.value;
  std::vector<double> s;
  s.reserve(lines.size());
  for (const auto& l : lines) s.push_back(l.strength);
  return resolveThreshold(t, std::move(s));
}

double resolveThreshold(const StrengthThreshold& t, std::vector<double> s) {
  if (t.mode == StrengthThreshold::Mode::Absolute) return t.value;
  if (s.empty()) return 0;
  // Linear interpolation between order statistics i and i + 1, found by
  // selection (linear) rather than by sorting every strength.
  const double pos = t.value / 100.0 * double(s.size() - 1);
  const std::size_t i = std::min(s.size() - 1, std::size_t(std::floor(pos)));
  const double frac = pos - double(i);
  std::nth_element(s.begin(), s.begin() + std::ptrdiff_t(i), s.end());
  if (i + 1 >= s.size()) return s[i];
  const double next = *std::min_element(s.begin() + std::ptrdiff_t(i) + 1, s.end());
  return s[i] * (1 - frac) + next * frac;
}

double applyThreshold(std::vector<Polyline>& lines, const StrengthThreshold& t) {
  const double threshold = resolveThreshold(t, lines);
  lines.erase(std::remove_if(lines.begin(), lines.end(), [&](const Polyline& l) { return l.strength < threshold; }),
              lines.end());
  return threshold;
}

}  // namespace photic

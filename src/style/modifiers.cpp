// The stroke modifiers' parameters: names, enabled flags, checks
// (include/photic/style/modifiers.h).
#include "photic/style/modifiers.h"

#include "thickness_checks.h"
#include "thickness_names.h"

namespace photic {

namespace {

constexpr double kShortestStep = 0.1;  // px at 1024

const detail::EnumNames<StrokeModifierKind>& modifierNames() {
  static const detail::EnumNames<StrokeModifierKind> names(
      "stroke modifier", {{StrokeModifierKind::Smooth, "smooth"},
                          {StrokeModifierKind::Displace, "displace"},
                          {StrokeModifierKind::Stretch, "stretch"},
                          {StrokeModifierKind::TipRemove, "tip-remove"},
                          {StrokeModifierKind::Dash, "dash"}});
  return names;
}

const detail::EnumNames<CapStyle>& capNames() {
  static const detail::EnumNames<CapStyle> names(
      "cap style", {{CapStyle::Round, "round"}, {CapStyle::Butt, "butt"}, {CapStyle::Square, "square"}});
  return names;
}

template <class Modifiers>
auto& enabledFlag(Modifiers& m, StrokeModifierKind kind) {
  switch (kind) {
    case StrokeModifierKind::Smooth: return m.smooth.enabled;
    case StrokeModifierKind::Displace: return m.displace.enabled;
    case StrokeModifierKind::Stretch: return m.stretch.enabled;
    case StrokeModifierKind::TipRemove: return m.tipRemove.enabled;
    case StrokeModifierKind::Dash: break;
  }
  return m.dash.enabled;
}

}  // namespace

std::string toString(StrokeModifierKind kind) { return modifierNames().name(kind); }
std::string toString(CapStyle cap) { return capNames().name(cap); }
StrokeModifierKind strokeModifierFromString(const std::string& s) { return modifierNames().parse(s); }
CapStyle capStyleFromString(const std::string& s) { return capNames().parse(s); }

const std::vector<StrokeModifierKind>& allStrokeModifiers() {
  static const std::vector<StrokeModifierKind> all = modifierNames().values();
  return all;
}

bool isEnabled(const StrokeModifiers& modifiers, StrokeModifierKind kind) { return enabledFlag(modifiers, kind); }
void setEnabled(StrokeModifiers& modifiers, StrokeModifierKind kind, bool enabled) {
  enabledFlag(modifiers, kind) = enabled;
}

void validateStrokeModifiers(const StrokeModifiers& m) {
  const detail::FieldChecks check("modifiers");
  check.nonNegative("tipRemove.length", m.tipRemove.length);
  check.nonNegative("stretch.length", m.stretch.length);
  if (m.smooth.iterations < 0 || m.smooth.iterations > 1000)
    check.fail("smooth.iterations", "must be in 0..1000 (got " + std::to_string(m.smooth.iterations) + ")");
  if (!(m.smooth.strength > 0 && m.smooth.strength <= 1))
    check.fail("smooth.strength", "must be in (0, 1] (got " + detail::numberText(m.smooth.strength) + ")");
  // Lower bounds on the lengths that set how many points or dashes a stroke
  // gets, so no value makes the stage run out of memory or time.
  check.atLeast("spacing", m.spacing, kShortestStep);
  check.nonNegative("displace.amplitude", m.displace.amplitude);
  check.positive("displace.period", m.displace.period);
  const auto& pattern = m.dash.pattern;
  if (pattern.empty() || pattern.size() > 3)
    check.fail("dash.pattern", "must hold 1 to 3 dash/gap pairs (got " + std::to_string(pattern.size()) + ")");
  for (std::size_t k = 0; k < pattern.size(); ++k) {
    const std::string at = "dash.pattern[" + std::to_string(k) + "]";
    check.atLeast(at + ".dash", pattern[k].dash, kShortestStep);
    check.atLeast(at + ".gap", pattern[k].gap, kShortestStep);
  }
  if (m.cap != CapStyle::Round && m.cap != CapStyle::Butt && m.cap != CapStyle::Square)
    check.fail("cap", "is not a cap style (" + std::to_string(int(m.cap)) + ")");
}

}  // namespace photic

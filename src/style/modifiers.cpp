// The stroke modifiers' parameters: names, enabled flags, checks
// (include/photic/style/modifiers.h).
#include "photic/style/modifiers.h"

#include "thickness_checks.h"
#include "thickness_names.h"

namespace photic {

namespace {

constexpr double kShortestStep = 0.1;  // px at 1024

using ModifierSwitches = detail::Switches<StrokeModifierKind, StrokeModifiers>;
const ModifierSwitches& modifierNames() {
  using M = const StrokeModifiers&;
  static const ModifierSwitches names(
      "stroke modifier",
      {{StrokeModifierKind::Smooth, "smooth", [](M m) -> const bool& { return m.smooth.enabled; }},
       {StrokeModifierKind::Displace, "displace", [](M m) -> const bool& { return m.displace.enabled; }},
       {StrokeModifierKind::Stretch, "stretch", [](M m) -> const bool& { return m.stretch.enabled; }},
       {StrokeModifierKind::TipRemove, "tip-remove", [](M m) -> const bool& { return m.tipRemove.enabled; }},
       {StrokeModifierKind::Dash, "dash", [](M m) -> const bool& { return m.dash.enabled; }}});
  return names;
}

const detail::EnumNames<CapStyle>& capNames() {
  static const detail::EnumNames<CapStyle> names(
      "cap style", {{CapStyle::Round, "round"}, {CapStyle::Butt, "butt"}, {CapStyle::Square, "square"}});
  return names;
}

}  // namespace

std::string toString(StrokeModifierKind kind) { return modifierNames().name(kind); }
std::string toString(CapStyle cap) { return capNames().name(cap); }
StrokeModifierKind strokeModifierFromString(const std::string& s) { return modifierNames().parse(s); }
CapStyle capStyleFromString(const std::string& s) { return capNames().parse(s); }

const std::vector<StrokeModifierKind>& allStrokeModifiers() { return modifierNames().values(); }
bool isEnabled(const StrokeModifiers& m, StrokeModifierKind kind) { return modifierNames().enabled(m, kind); }
void setEnabled(StrokeModifiers& m, StrokeModifierKind kind, bool on) { modifierNames().set(m, kind, on); }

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
  if (!capNames().contains(m.cap))
    check.fail("cap", "is not a cap style (" + std::to_string(int(m.cap)) + ")");
}

}  // namespace photic

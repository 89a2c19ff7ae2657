// Pencil grades and the graphite deposit (SPEC §5.6, dissertation 6.3.3).
#include "photic/style/pencil.h"

#include <algorithm>
#include <cmath>

#include "photic/core/error.h"

namespace photic {

namespace {

constexpr const char* kGradeNames[kPencilGradeCount] = {"9H", "8H", "7H", "6H", "5H", "4H", "3H", "2H", "H", "F",
                                                        "HB", "B",  "2B", "3B", "4B", "5B", "6B", "7B", "8B"};

// Clamped to [0, 1], NaN to 0, so no input makes a NaN deposit.
double unitClamp(double v) { return v > 0 ? std::min(v, 1.0) : 0.0; }

// Width in height units of the band where a cell goes from no contact to
// full contact: wide enough that the grain has soft edges, narrow enough
// that the valleys stay white under a light tip.
constexpr double kContactBand = 0.15;

}  // namespace

std::string toString(PencilGrade grade) {
  const int i = static_cast<int>(grade);
  return i >= 0 && i < kPencilGradeCount ? kGradeNames[i] : "HB";
}

PencilGrade pencilGradeFromString(const std::string& name) {
  for (int i = 0; i < kPencilGradeCount; ++i)
    if (name == kGradeNames[i]) return static_cast<PencilGrade>(i);
  std::string accepted;
  for (int i = 0; i < kPencilGradeCount; ++i) accepted += std::string(i ? ", " : "") + kGradeNames[i];
  throw ParameterError("pencil grade: unknown '" + name + "' (expected one of " + accepted + ")");
}

PencilGradeInfo pencilGradeInfo(PencilGrade grade) {
  const int i = std::clamp(static_cast<int>(grade), 0, kPencilGradeCount - 1);
  PencilGradeInfo info;
  info.softness = double(i) / (kPencilGradeCount - 1);
  info.hardness = 1 - info.softness;
  info.darkness = 0.08 + 0.9 * info.softness * info.softness;
  info.reach = 0.45 + 0.45 * info.softness;
  info.tipWidth = 0.6 + 0.4 * info.softness;
  return info;
}

double pencilPressure(double strokePressure, double rho) {
  return unitClamp(strokePressure) * (1 - 0.8 * unitClamp(rho));
}

double graphiteDeposit(double height, double pressure, PencilGrade grade) {
  const PencilGradeInfo g = pencilGradeInfo(grade);
  const double p = unitClamp(pressure), h = unitClamp(height);
  const double level = 1 - g.reach * std::sqrt(p);
  const double contact = std::clamp((h - level) / kContactBand, 0.0, 1.0);
  return g.darkness * (0.5 + 0.5 * p) * contact;
}

double pencilMark(double height, double strokePressure, double rho, PencilGrade grade) {
  const double tip = pencilGradeInfo(grade).tipWidth, r = unitClamp(rho);
  if (r >= tip) return 0;
  return graphiteDeposit(height, pencilPressure(strokePressure, r / tip), grade);
}

}  // namespace photic

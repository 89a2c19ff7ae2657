// Line strength and thresholds (SPEC 1.4 step 7).
#pragma once
#include <string>
#include <vector>

#include "photic/lines/LineSet.h"

namespace photic {

// S = ∫ |∇f| ds ≈ Σ_i (g_i + g_{i+1})/2 · |p_i - p_{i+1}| (closing segment
// included for loops). Dimensionless for PELs (|∇f| is 1/length), so one
// threshold value means the same on any model scale.
double lineStrength(const Polyline& line);
void computeStrengths(std::vector<Polyline>& lines);

// A threshold on strength: an absolute value, or a percentile (0..100) of the
// strengths of the lines found in the current frame.
struct StrengthThreshold {
  enum class Mode { Absolute, Percentile };
  Mode mode = Mode::Absolute;
  double value = 0;

  bool operator==(const StrengthThreshold&) const = default;
};

// "0.25" → absolute 0.25; "p60" → 60th percentile. Throws ParameterError.
StrengthThreshold parseStrengthThreshold(const std::string& text);
// The shortest text that parses back to the same threshold: "0.2", "p60".
std::string toString(const StrengthThreshold& t);

// The absolute strength the threshold stands for on these lines.
double resolveThreshold(const StrengthThreshold& t, const std::vector<Polyline>& lines);
double resolveThreshold(const StrengthThreshold& t, std::vector<double> strengths);
// Drops lines whose strength is below the resolved threshold; returns it.
double applyThreshold(std::vector<Polyline>& lines, const StrengthThreshold& t);

}  // namespace photic

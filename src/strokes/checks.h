// Internal: the strokes stage's parameter checks, one message shape for all:
// "strokes: <name> must be finite and > 0 (got <value>)" (error.h: a message
// names the parameter and the problem on one line).
#pragma once
#include <cmath>
#include <string>

#include "photic/core/error.h"
#include "../core/number_text.h"

namespace photic::detail {

inline void requirePositive(double v, const char* name) {
  if (!std::isfinite(v) || v <= 0)
    throw ParameterError(std::string("strokes: ") + name + " must be finite and > 0 (got " + numberText(v) + ")");
}

inline void requireNonNegative(double v, const char* name) {
  if (!std::isfinite(v) || v < 0)
    throw ParameterError(std::string("strokes: ") + name + " must be finite and >= 0 (got " + numberText(v) + ")");
}

}  // namespace photic::detail

// Internal: the strokes stage's parameter checks, one message shape for all:
// "strokes: <name> must be finite and > 0 (got <value>)" (error.h: a message
// names the parameter and the problem on one line).
#pragma once
#include <charconv>
#include <cmath>
#include <string>

#include "photic/core/error.h"

namespace photic::detail {

// The shortest text that reads back as v (nan, inf included).
inline std::string strokesNumber(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

inline void requirePositive(double v, const char* name) {
  if (!std::isfinite(v) || v <= 0)
    throw ParameterError(std::string("strokes: ") + name + " must be finite and > 0 (got " + strokesNumber(v) + ")");
}

inline void requireNonNegative(double v, const char* name) {
  if (!std::isfinite(v) || v < 0)
    throw ParameterError(std::string("strokes: ") + name + " must be finite and >= 0 (got " + strokesNumber(v) + ")");
}

}  // namespace photic::detail

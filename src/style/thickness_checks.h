// Internal: the parameter checks of thickness.cpp and modifiers.cpp, one
// message shape, "<what>: <field> must be ... (got <value>)" (error.h: one
// line naming the field and the problem).
#pragma once
#include <cmath>
#include <string>
#include <utility>

#include "photic/core/error.h"
#include "../core/number_text.h"

namespace photic::detail {

// Checks the fields of one parameter struct; `what` prefixes every message.
class FieldChecks {
 public:
  explicit FieldChecks(std::string what) : what_(std::move(what)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw ParameterError(what_ + ": " + field + " " + problem);
  }
  void positive(const std::string& field, double v) const {
    if (!(std::isfinite(v) && v > 0)) fail(field, "must be finite and > 0 (got " + numberText(v) + ")");
  }
  void nonNegative(const std::string& field, double v) const {
    if (!(std::isfinite(v) && v >= 0)) fail(field, "must be finite and >= 0 (got " + numberText(v) + ")");
  }
  void atLeast(const std::string& field, double v, double lo) const {
    if (!(std::isfinite(v) && v >= lo)) fail(field, "must be finite and >= " + numberText(lo) + " (got " + numberText(v) + ")");
  }
  void finite(const std::string& field, double v) const {
    if (!std::isfinite(v)) fail(field, "must be finite (got " + numberText(v) + ")");
  }
  void within(const std::string& field, double v, double lo, double hi) const {
    if (!(std::isfinite(v) && v >= lo && v <= hi))
      fail(field, "must be in [" + numberText(lo) + ", " + numberText(hi) + "] (got " + numberText(v) + ")");
  }
  // A factor range: 0 <= min <= max, both finite.
  void factorRange(const std::string& prefix, double lo, double hi) const {
    nonNegative(prefix + ".minFactor", lo);
    nonNegative(prefix + ".maxFactor", hi);
    if (hi < lo)
      fail(prefix + ".maxFactor", "must be >= minFactor (got " + numberText(hi) + " < " + numberText(lo) + ")");
  }

 private:
  std::string what_;
};

}  // namespace photic::detail

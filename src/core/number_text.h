// Internal: numbers as error messages show them, one way for every module
// (error.h: a message names the value it refuses).
#pragma once
#include <charconv>
#include <string>

namespace photic::detail {

// The shortest text that reads back as v (nan, inf included).
inline std::string numberText(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace photic::detail

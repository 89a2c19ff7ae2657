// Internal: the style stage's enumerations by name, read both ways from one
// table each, so the scene file, photic-render and the GUI agree.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "photic/core/error.h"

namespace photic::detail {

template <class Enum>
class EnumNames {
 public:
  EnumNames(const char* what, std::vector<std::pair<Enum, std::string>> names) : what_(what), names_(std::move(names)) {}

  std::string name(Enum value) const {
    for (const auto& entry : names_)
      if (entry.first == value) return entry.second;
    return "?";
  }

  // Throws ParameterError listing every accepted name.
  Enum parse(const std::string& text) const {
    for (const auto& entry : names_)
      if (entry.second == text) return entry.first;
    std::string accepted;
    for (const auto& entry : names_) accepted += (accepted.empty() ? "" : ", ") + entry.second;
    throw ParameterError(std::string("unknown ") + what_ + " '" + text + "' (accepted: " + accepted + ")");
  }

  std::vector<Enum> values() const {
    std::vector<Enum> out;
    for (const auto& entry : names_) out.push_back(entry.first);
    return out;
  }

 private:
  const char* what_;
  std::vector<std::pair<Enum, std::string>> names_;
};

}  // namespace photic::detail

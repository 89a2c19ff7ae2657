// Internal: the style stage's enumerations by name, read both ways from one
// table each, so the scene file, photic-render and the GUI agree.
#pragma once
#include <algorithm>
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

  bool contains(Enum value) const { return std::find(values_.begin(), values_.end(), value) != values_.end(); }

  // Every value, in the table's order.
  const std::vector<Enum>& values() const { return values_; }

 private:
  const char* what_;
  std::vector<std::pair<Enum, std::string>> names_;
  std::vector<Enum> values_ = [this] {
    std::vector<Enum> out;
    for (const auto& entry : names_) out.push_back(entry.first);
    return out;
  }();
};

// The parts of a parameter set that can be switched on and off (thickness
// schemes, stroke modifiers): each part's name and its `enabled` flag.
template <class Enum, class Params>
class Switches : public EnumNames<Enum> {
 public:
  using Flag = const bool& (*)(const Params&);
  struct Part {
    Enum value;
    std::string name;
    Flag flag;
  };
  Switches(const char* what, const std::vector<Part>& parts) : EnumNames<Enum>(what, namesOf(parts)), parts_(parts) {}

  bool enabled(const Params& params, Enum value) const { return flagOf(value)(params); }
  // The flag read through the const accessor belongs to a non-const object.
  void set(Params& params, Enum value, bool on) const { const_cast<bool&>(flagOf(value)(params)) = on; }

 private:
  static std::vector<std::pair<Enum, std::string>> namesOf(const std::vector<Part>& parts) {
    std::vector<std::pair<Enum, std::string>> out;
    for (const Part& p : parts) out.push_back({p.value, p.name});
    return out;
  }
  Flag flagOf(Enum value) const {
    for (const Part& p : parts_)
      if (p.value == value) return p.flag;
    return parts_.front().flag;
  }
  std::vector<Part> parts_;
};

}  // namespace photic::detail

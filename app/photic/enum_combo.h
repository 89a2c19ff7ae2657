// Internal to the panels: a combo box over an enumeration's names
// (toString), shared by the Strokes and Style sections.
#pragma once
#include <imgui.h>

#include <vector>

namespace photic::gui {

// Returns true when the choice changed.
template <class Enum>
bool enumCombo(const char* label, Enum& value, const std::vector<Enum>& values) {
  bool changed = false;
  ImGui::SetNextItemWidth(150);
  if (ImGui::BeginCombo(label, toString(value).c_str())) {
    for (Enum v : values)
      if (ImGui::Selectable(toString(v).c_str(), v == value)) changed = v != value, value = v;
    ImGui::EndCombo();
  }
  return changed;
}

}  // namespace photic::gui

#include "file_dialog.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>

namespace photic::gui {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

const char* title(FileDialog::Mode mode) {
  switch (mode) {
    case FileDialog::Mode::Open: return "Open mesh or scene###filedialog";
    case FileDialog::Mode::SaveScene: return "Save scene as###filedialog";
    case FileDialog::Mode::Export: return "Export drawing###filedialog";
    case FileDialog::Mode::OpenImage: return "Open image###filedialog";
  }
  return "File###filedialog";
}

}  // namespace

std::vector<std::string> FileDialog::extensions(Mode mode) {
  switch (mode) {
    case Mode::Open: return {".obj", ".off", ".ply", ".stl", ".om", ".json", ".nii", ".gz", ".mhd", ".mha", ".vti", ".vtk", ".inr"};
    case Mode::SaveScene: return {".json"};
    case Mode::Export: return {".png", ".svg", ".pdf"};
    case Mode::OpenImage: return {".png", ".jpg", ".jpeg"};
  }
  return {};
}

void FileDialog::show(Mode mode, const std::string& start, std::function<void(const std::string&)> onAccept,
                      std::function<void()> extra) {
  mode_ = mode;
  onAccept_ = std::move(onAccept);
  extra_ = std::move(extra);
  error_.clear();
  std::error_code ec;
  fs::path p = start.empty() ? fs::current_path(ec) : fs::absolute(start, ec);
  if (fs::is_directory(p, ec)) {
    enter(p);
    path_ = (p / "").string();
  } else {
    enter(p.parent_path());
    path_ = p.string();
  }
  visible_ = opening_ = true;
}

void FileDialog::enter(const fs::path& folder) {
  std::error_code ec;
  folder_ = fs::absolute(folder, ec).lexically_normal();
  entries_.clear();
  const auto wanted = extensions(mode_);
  for (fs::directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;  // hidden files
    std::error_code e2;
    const bool folder = it->is_directory(e2);
    if (!folder && !showAll_ &&
        std::find(wanted.begin(), wanted.end(), lower(it->path().extension().string())) == wanted.end())
      continue;
    entries_.push_back({name, folder});
  }
  if (ec) error_ = folder_.string() + ": " + ec.message();
  std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
    if (a.folder != b.folder) return a.folder;
    return lower(a.name) < lower(b.name);
  });
}

void FileDialog::accept(const std::string& typed) {
  std::error_code ec;
  fs::path p = fs::absolute(typed, ec);
  if (fs::is_directory(p, ec)) {
    enter(p);
    path_ = (folder_ / "").string();
    return;
  }
  const bool opening = mode_ == Mode::Open || mode_ == Mode::OpenImage;
  if (opening && !fs::is_regular_file(p, ec)) {
    error_ = p.string() + ": no such file";
    return;
  }
  // Saving: give the file the mode's extension when it has none of them.
  const auto wanted = extensions(mode_);
  if (mode_ == Mode::SaveScene && lower(p.extension().string()) != ".json") p += ".json";
  if (mode_ == Mode::Export && std::find(wanted.begin(), wanted.end(), lower(p.extension().string())) == wanted.end()) {
    error_ = "export to a .png, .svg or .pdf file";
    return;
  }
  if (!opening && !fs::is_directory(p.parent_path(), ec)) {
    error_ = p.parent_path().string() + ": folder does not exist";
    return;
  }
  visible_ = false;
  ImGui::CloseCurrentPopup();
  if (onAccept_) onAccept_(p.string());
}

void FileDialog::draw() {
  if (!visible_) return;
  if (opening_) {
    ImGui::OpenPopup(title(mode_));
    opening_ = false;
  }
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowSize(ImVec2(std::min(640.f, display.x - 40), std::min(480.f, display.y - 40)), ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImVec2(display.x / 2, display.y / 2), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  bool open = true;
  if (!ImGui::BeginPopupModal(title(mode_), &open)) {
    if (!open) visible_ = false;
    return;
  }
  ImGui::TextUnformatted(folder_.string().c_str());
  ImGui::SameLine();
  if (ImGui::SmallButton("Up")) enter(folder_.parent_path());
  ImGui::SameLine();
  if (ImGui::Checkbox("All files", &showAll_)) enter(folder_);

  const float footer = ImGui::GetFrameHeightWithSpacing() * (extra_ ? 5.5f : 2.5f) + (error_.empty() ? 0 : 20);
  ImGui::BeginChild("listing", ImVec2(0, -footer), true);
  std::string chosen;
  for (const Entry& e : entries_) {
    const std::string label = e.folder ? "[" + e.name + "]" : e.name;
    const bool selected = !e.folder && fs::path(path_).filename() == e.name;
    if (ImGui::Selectable(label.c_str(), selected, ImGuiSelectableFlags_AllowDoubleClick)) {
      if (e.folder) {
        chosen = (folder_ / e.name).string();  // one click enters a folder
      } else {
        path_ = (folder_ / e.name).string();
        if (ImGui::IsMouseDoubleClicked(0)) chosen = path_;
      }
    }
  }
  ImGui::EndChild();
  if (!chosen.empty()) accept(chosen);

  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputText("##path", &path_, ImGuiInputTextFlags_EnterReturnsTrue)) accept(path_);
  if (!error_.empty()) ImGui::TextColored(ImVec4(0.9f, 0.2f, 0.2f, 1), "%s", error_.c_str());
  if (extra_) extra_();
  const char* ok = mode_ == Mode::Open || mode_ == Mode::OpenImage ? "Open" : mode_ == Mode::SaveScene ? "Save" : "Export";
  if (ImGui::Button(ok, ImVec2(100, 0))) accept(path_);
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(100, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
    visible_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace photic::gui

// A small file browser in Dear ImGui (modal): the folder's listing (folders
// first, files filtered by the extensions the action accepts), a path field
// that takes a typed or pasted path, and OK/Cancel.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace photic::gui {

class FileDialog {
 public:
  enum class Mode { Open, SaveScene, Export, OpenImage };

  // Shows the dialog from the next frame on. `start` is a file or folder to
  // begin in ("" = the current folder). `extra` (optional) draws additional
  // widgets above the buttons (the export size).
  void show(Mode mode, const std::string& start, std::function<void(const std::string&)> onAccept,
            std::function<void()> extra = {});
  void draw();
  bool visible() const { return visible_; }

  // The extensions a mode lists (lower case, with the dot).
  static std::vector<std::string> extensions(Mode mode);

 private:
  struct Entry {
    std::string name;
    bool folder = false;
  };
  void enter(const std::filesystem::path& folder);
  void accept(const std::string& path);

  Mode mode_ = Mode::Open;
  bool visible_ = false, opening_ = false, showAll_ = false;
  std::filesystem::path folder_;
  std::string path_;  // the path field
  std::vector<Entry> entries_;
  std::string error_;
  std::function<void(const std::string&)> onAccept_;
  std::function<void()> extra_;
};

}  // namespace photic::gui

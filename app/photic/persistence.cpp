#include "persistence.h"

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "app_state.h"
#include "photic/core/atomic_file.h"
#include "photic/scene/scene_io.h"

namespace photic::gui {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kRecentLimit = 10;

// $VAR/photic when VAR is set to an absolute path (the XDG rule), else
// $HOME/<fallback>/photic, else a folder under the temporary directory.
fs::path xdgFolder(const char* var, const char* fallback) {
  if (const char* v = std::getenv(var); v && *v && fs::path(v).is_absolute()) return fs::path(v) / "photic";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / fallback / "photic";
  return fs::temp_directory_path() / "photic";
}

void ensureParent(const fs::path& file) {
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
}

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::string text, line;
  while (std::getline(in, line)) text += line + "\n";
  return text;
}

}  // namespace

std::string recentFilePath() { return (xdgFolder("XDG_CONFIG_HOME", ".config") / "recent.txt").string(); }

std::vector<std::string> recentFiles() {
  std::vector<std::string> out;
  std::ifstream in(recentFilePath());
  std::string line;
  std::error_code ec;
  while (std::getline(in, line))
    if (!line.empty() && fs::exists(line, ec)) out.push_back(line);
  return out;
}

void addRecentFile(const std::string& path) {
  std::error_code ec;
  const std::string absolute = fs::absolute(path, ec).lexically_normal().string();
  if (ec) return;
  std::vector<std::string> list{absolute};
  for (const auto& p : recentFiles())
    if (p != absolute && list.size() < kRecentLimit) list.push_back(p);
  std::string text;
  for (const auto& p : list) text += p + "\n";
  try {
    ensureParent(recentFilePath());
    writeFileAtomically(recentFilePath(), text);
  } catch (...) {
    // A read-only config folder must not stop the artist from working.
  }
}

std::string recoveryPath() { return (xdgFolder("XDG_STATE_HOME", ".local/state") / "recovery.json").string(); }

namespace {
fs::path recoverySourcePath() { return fs::path(recoveryPath()).parent_path() / "recovery-source.txt"; }
}  // namespace

bool hasRecovery() {
  std::error_code ec;
  return fs::is_regular_file(recoveryPath(), ec);
}

void removeRecovery() {
  std::error_code ec;
  fs::remove(recoveryPath(), ec);
  fs::remove(recoverySourcePath(), ec);
}

std::string recoverySource() {
  std::string text = readText(recoverySourcePath());
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

bool autosave(Document& document, const ViewState& view, Feedback& feedback, double intervalSeconds, bool force) {
  using Clock = std::chrono::steady_clock;
  const auto now = Clock::now();
  if (!dirty(document, view) || (!force && document.autosavedRevision == view.revision)) return false;
  if (!document.lastAutosave) document.lastAutosave = now;  // the interval counts from the first unsaved change
  if (!force && std::chrono::duration<double>(now - *document.lastAutosave).count() < intervalSeconds) return false;
  try {
    ensureParent(recoveryPath());
    saveScene(currentScene(document, view), recoveryPath());
    const std::string source = document.scenePath.empty() ? document.openedPath : document.scenePath;
    std::error_code ec;
    writeFileAtomically(recoverySourcePath().string(), fs::absolute(source, ec).string() + "\n");
  } catch (const std::exception& e) {
    reportError(feedback, std::string("autosave failed: ") + e.what());
  }
  document.lastAutosave = now;
  document.autosavedRevision = view.revision;
  return true;
}

void restoreRecovery(AppState& state) {
  const Scene recovered = loadScene(recoveryPath());
  const std::string source = recoverySource();
  std::error_code ec;
  std::string lower = fs::path(source).extension().string();
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  // Open what the work was based on, then make the recovered scene an edit
  // of it: the document is dirty and "Undo" goes back to the file on disk.
  if (!source.empty() && fs::is_regular_file(source, ec) && lower == ".json")
    openDocument(state, source);
  else
    openDocument(state, recovered.volume.enabled() ? recovered.volume.path : recovered.mesh.path);
  commit(state, "Restore unsaved work", recovered);
  setView(state.view, recovered.camera);
}

}  // namespace photic::gui

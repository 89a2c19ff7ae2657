// What the GUI keeps between runs: the "Open recent" list and the autosaved
// recovery scene. Both follow the XDG base directories and are written
// atomically (photic/core/atomic_file.h), so a crash never leaves half a file.
#pragma once
#include <string>
#include <vector>

namespace photic::gui {

struct AppState;
struct Document;
struct ViewState;
struct Feedback;

// $XDG_CONFIG_HOME/photic/recent.txt, or ~/.config/photic/recent.txt.
std::string recentFilePath();
// Most recent first; files that no longer exist are left out.
std::vector<std::string> recentFiles();
// Moves `path` (made absolute) to the top of the list (at most 10 kept).
// Failures to write the list are ignored: it is a convenience.
void addRecentFile(const std::string& path);

// $XDG_STATE_HOME/photic/recovery.json, or ~/.local/state/photic/recovery.json;
// a sibling recovery-source.txt names the document it was autosaved from.
std::string recoveryPath();
bool hasRecovery();
void removeRecovery();
// The document the recovery was made from ("" if unknown).
std::string recoverySource();

// Writes the recovery file when the document is dirty, has changed since the
// last autosave and `intervalSeconds` have passed (force: now, if dirty).
// Returns whether it wrote. Errors become a banner.
bool autosave(Document& document, const ViewState& view, Feedback& feedback, double intervalSeconds,
              bool force = false);
// Restores the recovery file as an unsaved edit of the document it came from
// (or of its mesh), so saving, undo and the close prompt work as usual.
// Throws like openDocument, which it calls: it takes the whole state.
void restoreRecovery(AppState& state);

}  // namespace photic::gui

// Document actions as the window offers them: behind the unsaved-changes
// prompt, with the file dialog, and with a "busy" frame before blocking work.
#include <imgui.h>

#include <filesystem>

#include "persistence.h"
#include "ui.h"

namespace photic::gui {

namespace fs = std::filesystem;

bool guard(AppState& state, const std::function<void()>& f) {
  try {
    f();
    return true;
  } catch (const std::exception& e) {
    reportError(state, e.what());
  } catch (...) {
    reportError(state, "unexpected internal error");
  }
  return false;
}

void runBusy(Ui& ui, AppState& state, const std::string& label, std::function<void()> f) {
  if (ui.scripted) {
    guard(state, f);
    return;
  }
  ui.busy = Ui::Busy{label, std::move(f), 0};
}

std::string gestureKey(Ui& ui, const std::string& what) {
  if (ImGui::IsItemActivated()) ++ui.gesture;
  return what + "#" + std::to_string(ui.gesture);
}

namespace {
void openNow(Ui& ui, AppState& state, const std::string& path) {
  runBusy(ui, state, "Loading " + fs::path(path).filename().string() + " ...",
          [&state, path] { openDocument(state, path); });
}
}  // namespace

void requestOpen(Ui& ui, AppState& state, const std::string& path) {
  if (!ui.scripted && dirty(state)) {
    ui.pending = {Ui::Pending::Kind::Open, path};
    ui.askUnsaved = true;
    return;
  }
  openNow(ui, state, path);
}

void requestQuit(Ui& ui, AppState& state) {
  if (!ui.scripted && dirty(state)) {
    ui.pending = {Ui::Pending::Kind::Quit, ""};
    ui.askUnsaved = true;
    return;
  }
  ui.quit = true;
}

void showOpenDialog(Ui& ui, AppState& state) {
  ui.dialog.show(FileDialog::Mode::Open, state.openedPath.empty() ? "" : fs::path(state.openedPath).parent_path().string(),
                 [&ui, &state](const std::string& path) { requestOpen(ui, state, path); });
}

void saveOrAsk(Ui& ui, AppState& state, bool saveAs, std::function<void()> then) {
  if (!state.hasDocument) return;
  if (!saveAs && !state.documentPath.empty()) {
    if (guard(state, [&] { saveDocument(state, state.documentPath); }) && then) then();
    return;
  }
  // A new scene from a mesh is offered next to the mesh, named after it.
  std::string start = state.documentPath;
  if (start.empty() && !state.openedPath.empty()) start = fs::path(state.openedPath).replace_extension(".json").string();
  ui.dialog.show(FileDialog::Mode::SaveScene, start, [&state, then](const std::string& path) {
    if (guard(state, [&] { saveDocument(state, path); }) && then) then();
  });
}

void showExportDialog(Ui& ui, AppState& state) {
  if (!state.hasDocument) return;
  std::string start = state.documentPath.empty() ? state.openedPath : state.documentPath;
  start = fs::path(start).replace_extension(".png").string();
  ui.dialog.show(
      FileDialog::Mode::Export, start,
      [&state](const std::string& path) {
        if (guard(state, [&] { exportDrawing(state, path); })) reportInfo(state, "exported " + path);
      },
      [&state] {
        exportSettingsWidgets(state, 200);
        ImGui::TextDisabled("The files are what photic-render writes for the saved scene.");
      });
}

}  // namespace photic::gui

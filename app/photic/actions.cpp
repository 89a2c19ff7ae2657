// Document actions as the window offers them: behind the unsaved-changes
// prompt, with the file dialog, and with a "busy" frame before blocking work.
#include <imgui.h>

#include <cstdio>
#include <filesystem>

#include "persistence.h"
#include "ui.h"

namespace photic::gui {

namespace fs = std::filesystem;

bool guard(Feedback& feedback, const std::function<void()>& f) {
  try {
    f();
    return true;
  } catch (const std::exception& e) {
    reportError(feedback, e.what());
  } catch (...) {
    reportError(feedback, "unexpected internal error");
  }
  return false;
}

void runBusy(Ui& ui, Feedback& feedback, const std::string& label, std::function<void()> f) {
  if (ui.scripted) {
    guard(feedback, f);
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
  runBusy(ui, state.feedback, "Loading " + fs::path(path).filename().string() + " ...",
          [&state, path] { openDocument(state, path); });
}
}  // namespace

void requestOpen(Ui& ui, AppState& state, const std::string& path) {
  if (!ui.scripted && dirty(state.document, state.view)) {
    ui.pending = {Ui::Pending::Kind::Open, path};
    ui.askUnsaved = true;
    return;
  }
  openNow(ui, state, path);
}

void requestQuit(Ui& ui, const Document& document, const ViewState& view) {
  if (!ui.scripted && dirty(document, view)) {
    ui.pending = {Ui::Pending::Kind::Quit, ""};
    ui.askUnsaved = true;
    return;
  }
  ui.quit = true;
}

void showOpenDialog(Ui& ui, AppState& state) {
  const std::string& opened = state.document.openedPath;
  ui.dialog.show(FileDialog::Mode::Open, opened.empty() ? "" : fs::path(opened).parent_path().string(),
                 [&ui, &state](const std::string& path) { requestOpen(ui, state, path); });
}

void saveOrAsk(Ui& ui, Document& document, const ViewState& view, Feedback& feedback, bool saveAs,
               std::function<void()> then) {
  if (!document.open) return;
  if (!saveAs && !document.scenePath.empty()) {
    if (guard(feedback, [&] { saveDocument(document, view, document.scenePath); }) && then) then();
    return;
  }
  // A new scene from a mesh is offered next to the mesh, named after it.
  std::string start = document.scenePath;
  if (start.empty() && !document.openedPath.empty())
    start = fs::path(document.openedPath).replace_extension(".json").string();
  ui.dialog.show(FileDialog::Mode::SaveScene, start, [&document, &view, &feedback, then](const std::string& path) {
    if (guard(feedback, [&] { saveDocument(document, view, path); }) && then) then();
  });
}

void startExport(AppState& state, const std::string& path) {
  state.tools.exporter.start(exportScene(state.document, state.view, path), path);
}

bool pollExport(AppState& state) {
  auto out = state.tools.exporter.poll();
  if (!out) return false;
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.1f s", out->seconds);
  ++state.feedback.exportsFinished;
  state.feedback.lastExport = out->cancelled ? "cancelled" : out->error.empty() ? "written" : out->error;
  if (out->cancelled) reportInfo(state.feedback, "export of " + out->path + " cancelled: nothing written");
  else if (!out->error.empty()) reportError(state.feedback, "export: " + out->error);
  else reportInfo(state.feedback, "exported " + out->path + " (" + seconds + ")");
  return true;
}

void showExportDialog(Ui& ui, AppState& state) {
  const Document& document = state.document;
  if (!document.open) return;
  std::string start = document.scenePath.empty() ? document.openedPath : document.scenePath;
  start = fs::path(start).replace_extension(".png").string();
  ui.dialog.show(
      FileDialog::Mode::Export, start,
      [&state](const std::string& path) { guard(state.feedback, [&] { startExport(state, path); }); },
      [&state] {
        exportSettingsWidgets(state, 200);
        ImGui::TextDisabled("The files are what photic-render writes for the saved scene.");
      });
}

}  // namespace photic::gui

// The window's frame: menu bar, status bar, message banners and the modal
// prompts (unsaved changes, recovery, busy, help).
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "persistence.h"
#include "ui.h"

namespace photic::gui {

namespace fs = std::filesystem;

namespace {

// Every shortcut, as the help overlay lists it (and docs/gui.md).
const char* kShortcuts[][2] = {
    {"Ctrl+O", "open a mesh or scene"},
    {"Ctrl+S", "save the scene"},
    {"Ctrl+Shift+S", "save the scene as"},
    {"Ctrl+E", "export PNG / SVG"},
    {"Ctrl+Z", "undo"},
    {"Ctrl+Shift+Z, Ctrl+Y", "redo"},
    {"Ctrl+Q", "quit"},
    {"R", "reset the view"},
    {"P", "perspective / orthographic"},
    {"O", "orbit tool"},
    {"B", "brush tool (paint a region)"},
    {"E", "erase tool"},
    {"L", "light tool (click the model: add an optimised light)"},
    {"G / H", "grow / shrink the selection by a ring"},
    {"Delete", "delete the selected light"},
    {"Escape", "cancel the optimisation / clear the selection"},
    {"F1, ?", "this help"},
    {"left drag", "the tool; on a light marker: move the light"},
    {"right drag", "orbit (any tool)"},
    {"middle or Shift+left drag", "pan"},
    {"wheel", "zoom"},
};

void runPending(Ui& ui, AppState& state) {
  const Ui::Pending p = ui.pending;
  ui.pending = {};
  if (p.kind == Ui::Pending::Kind::Quit) ui.quit = true;
  if (p.kind == Ui::Pending::Kind::Open)
    runBusy(ui, state, "Loading " + fs::path(p.path).filename().string() + " ...",
            [&state, path = p.path] { openDocument(state, path); });
}

void centreNext() {
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(d.x / 2, d.y / 2), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
}

}  // namespace

double drawMenuBar(Ui& ui, AppState& state) {
  if (!ImGui::BeginMainMenuBar()) return 0;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open ...", "Ctrl+O")) showOpenDialog(ui, state);
    if (ImGui::BeginMenu("Open recent")) {
      const auto recent = recentFiles();
      if (recent.empty()) ImGui::MenuItem("(none)", nullptr, false, false);
      for (const auto& path : recent)
        if (ImGui::MenuItem(path.c_str())) requestOpen(ui, state, path);
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save", "Ctrl+S", false, state.hasDocument)) saveOrAsk(ui, state, false);
    if (ImGui::MenuItem("Save as ...", "Ctrl+Shift+S", false, state.hasDocument)) saveOrAsk(ui, state, true);
    if (ImGui::MenuItem("Export ...", "Ctrl+E", false, state.hasDocument)) showExportDialog(ui, state);
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit(ui, state);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const std::string u = "Undo " + state.history.undoName(), r = "Redo " + state.history.redoName();
    if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, state.history.canUndo())) guard(state, [&] { undo(state); });
    if (ImGui::MenuItem(r.c_str(), "Ctrl+Shift+Z", false, state.history.canRedo())) guard(state, [&] { redo(state); });
    ImGui::Separator();
    if (ImGui::MenuItem("Clear selection", "Esc", false, !state.selection.empty())) clearSelection(state);
    if (ImGui::MenuItem("Delete light", "Del", false, state.selectedLight >= 0))
      guard(state, [&] { deleteLight(state, state.selectedLight); });
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Reset view", "R")) resetView(state);
    const bool ortho = state.view.projection == Camera::Projection::Orthographic;
    if (ImGui::MenuItem("Orthographic", "P", ortho))
      setProjection(state, ortho ? Camera::Projection::Perspective : Camera::Projection::Orthographic);
    ImGui::MenuItem("Pale shading when unshaded", nullptr, &state.ghostShading);
    if (ImGui::MenuItem("Light markers and regions", nullptr, &state.showGizmos)) ++state.regionRevision;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Shortcuts", "F1")) ui.showHelp = true;
    ImGui::EndMenu();
  }
  const double height = ImGui::GetWindowSize().y;
  ImGui::EndMainMenuBar();
  return height;
}

void drawStatusBar(Ui& ui, AppState& state, double y, double width, double height) {
  ImGui::SetNextWindowPos(ImVec2(0, float(y)));
  ImGui::SetNextWindowSize(ImVec2(float(width), float(height)));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 4));
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::Text("frame %.1f ms", ui.lastFrameMs);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("work of the last frame; %.0f frames per second drawn (an idle window draws few)", ui.fps);
  if (state.hasDocument && state.render.result) {
    const RenderResult& r = *state.render.result;
    ImGui::SameLine();
    ImGui::Text("| core %.1f ms  lines %.1f ms", state.render.renderMs, state.render.overlay.ms);
    if (ImGui::IsItemHovered()) {
      std::string stages;
      for (const auto& [name, ms] : r.timingsMs) {
        char line[96];
        std::snprintf(line, sizeof line, "%-12s %8.2f ms\n", name.c_str(), ms);
        stages += line;
      }
      ImGui::SetTooltip("last view render, per stage:\n%s", stages.c_str());
    }
    std::string counts;
    for (const auto& s : r.lines) {
      counts += ' ';
      counts += toString(s.type);
      counts += ' ';
      counts += std::to_string(s.visiblePieces);
    }
    ImGui::SameLine();
    ImGui::Text("| %zu faces |%s", r.mesh.faces, counts.c_str());
  }
  ImGui::SameLine();
  ImGui::Text("| %s%s", toolName(state.tool), dirty(state) ? " | unsaved" : "");
  if (state.lightTool.running()) {
    ImGui::SameLine();
    ImGui::ProgressBar(float(state.lightTool.progress()), ImVec2(120, 0), "light ...");
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

void drawBanners(Ui& ui, AppState& state) {
  if (state.banners.empty()) return;
  ImGui::SetNextWindowPos(ImVec2(float(ui.view.x + 8), float(ui.view.y + 8)));
  ImGui::SetNextWindowSizeConstraints(ImVec2(200, 0), ImVec2(float(std::max(220.0, ui.view.width - 16)), 400));
  ImGui::Begin("messages", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
  int remove = -1;
  const std::size_t first = state.banners.size() > 4 ? state.banners.size() - 4 : 0;  // the newest four
  for (std::size_t i = first; i < state.banners.size(); ++i) {
    ImGui::PushID(int(i));
    if (ImGui::SmallButton("x")) remove = int(i);
    ImGui::SameLine();
    const Banner& b = state.banners[i];
    ImGui::PushTextWrapPos(float(std::max(220.0, ui.view.width - 40)));
    if (b.error) ImGui::TextColored(ImVec4(0.85f, 0.15f, 0.1f, 1), "%s", b.text.c_str());
    else ImGui::TextUnformatted(b.text.c_str());
    ImGui::PopTextWrapPos();
    ImGui::PopID();
  }
  if (state.banners.size() > 1 && ImGui::SmallButton("dismiss all")) state.banners.clear();
  ImGui::End();
  if (remove >= 0) state.banners.erase(state.banners.begin() + remove);
}

void drawModals(Ui& ui, AppState& state) {
  ui.dialog.draw();

  if (ui.askUnsaved) {
    ImGui::OpenPopup("Unsaved changes");
    ui.askUnsaved = false;
  }
  centreNext();
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const std::string name = state.documentPath.empty() ? "the new scene" : fs::path(state.documentPath).filename().string();
    ImGui::Text("Save the changes to %s first?", name.c_str());
    if (ImGui::Button("Save", ImVec2(90, 0))) {
      ImGui::CloseCurrentPopup();
      saveOrAsk(ui, state, false, [&ui, &state] { runPending(ui, state); });
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2(90, 0))) {
      ImGui::CloseCurrentPopup();
      removeRecovery();
      runPending(ui, state);
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(90, 0))) {
      ImGui::CloseCurrentPopup();
      ui.pending = {};
    }
    ImGui::EndPopup();
  }

  if (ui.askRecovery) {
    ImGui::OpenPopup("Recover unsaved work");
    ui.askRecovery = false;
  }
  centreNext();
  if (ImGui::BeginPopupModal("Recover unsaved work", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const std::string source = recoverySource();
    ImGui::Text("photic did not close cleanly last time.");
    ImGui::Text("Restore the autosaved scene%s%s?", source.empty() ? "" : " of ", source.c_str());
    if (ImGui::Button("Restore", ImVec2(90, 0))) {
      ImGui::CloseCurrentPopup();
      runBusy(ui, state, "Restoring ...", [&state] { restoreRecovery(state); });
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2(90, 0))) {
      ImGui::CloseCurrentPopup();
      removeRecovery();
    }
    ImGui::EndPopup();
  }

  if (ui.busy) {
    centreNext();
    ImGui::Begin("busy", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::TextUnformatted(ui.busy->label.c_str());
    ImGui::End();
  }

  if (ui.showHelp) {
    centreNext();
    ImGui::Begin("Shortcuts (F1)", &ui.showHelp, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
      for (const auto& row : kShortcuts) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(row[0]);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(row[1]);
      }
      ImGui::EndTable();
    }
    ImGui::End();
  }
}

}  // namespace photic::gui

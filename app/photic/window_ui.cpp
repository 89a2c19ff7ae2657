// The window's frame: menu bar, status bar, message banners and the modal
// prompts (unsaved changes, recovery, busy, help).
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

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
    runBusy(ui, state.feedback, "Loading " + fs::path(p.path).filename().string() + " ...",
            [&state, path = p.path] { openDocument(state, path); });
}

void centreNext() {
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(d.x / 2, d.y / 2), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
}

}  // namespace

double drawMenuBar(Ui& ui, AppState& state) {
  if (!ImGui::BeginMainMenuBar()) return 0;
  Document& document = state.document;
  ViewState& view = state.view;
  Tools& tools = state.tools;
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
    if (ImGui::MenuItem("Save", "Ctrl+S", false, document.open)) saveOrAsk(ui, document, view, state.feedback, false);
    if (ImGui::MenuItem("Save as ...", "Ctrl+Shift+S", false, document.open))
      saveOrAsk(ui, document, view, state.feedback, true);
    if (ImGui::MenuItem("Export ...", "Ctrl+E", false, document.open)) showExportDialog(ui, state);
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit(ui, document, view);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const SceneHistory& history = document.history;
    const std::string u = "Undo " + history.undoName(), r = "Redo " + history.redoName();
    if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, history.canUndo())) guard(state.feedback, [&] { undo(state); });
    if (ImGui::MenuItem(r.c_str(), "Ctrl+Shift+Z", false, history.canRedo()))
      guard(state.feedback, [&] { redo(state); });
    ImGui::Separator();
    if (ImGui::MenuItem("Clear selection", "Esc", false, !tools.selection.empty())) clearSelection(tools);
    if (ImGui::MenuItem("Delete light", "Del", false, tools.selectedLight >= 0))
      guard(state.feedback, [&] { deleteLight(state, tools.selectedLight); });
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Reset view", "R")) resetView(view);
    const bool ortho = view.camera.projection == Camera::Projection::Orthographic;
    if (ImGui::MenuItem("Orthographic", "P", ortho))
      setProjection(document, view, ortho ? Camera::Projection::Perspective : Camera::Projection::Orthographic);
    ImGui::MenuItem("Pale shading when unshaded", nullptr, &view.ghostShading);
    if (ImGui::MenuItem("Light markers and regions", nullptr, &view.showGizmos)) ++view.regionRevision;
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

void drawStatusBar(Ui& ui, const Document& document, const ViewState& view, Tools& tools, double y, double width,
                   double height) {
  ImGui::SetNextWindowPos(ImVec2(0, float(y)));
  ImGui::SetNextWindowSize(ImVec2(float(width), float(height)));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 4));
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  // The fields, most wanted first; the per-type counts fold into one total,
  // then the timings and the face count go, until the bar fits the window.
  char frame[64], timing[96], faces[48], total[64];
  std::snprintf(frame, sizeof frame, "frame %.1f ms", ui.lastFrameMs);
  std::string counts, stages;
  std::size_t pieces = 0, types = 0;
  timing[0] = faces[0] = total[0] = 0;
  const RenderResult* r = document.open && view.render.result ? &*view.render.result : nullptr;
  if (r) {
    std::snprintf(timing, sizeof timing, "core %.1f ms  lines %.1f ms", view.render.renderMs, view.render.overlay.ms);
    std::snprintf(faces, sizeof faces, "%zu faces", r->mesh.faces);
    for (const auto& [name, ms] : r->timingsMs) {
      char line[96];
      std::snprintf(line, sizeof line, "%-12s %8.2f ms\n", name.c_str(), ms);
      stages += line;
    }
    for (const auto& t : r->lines) {
      counts += (counts.empty() ? "" : "  ") + toString(t.type) + " " + std::to_string(t.visiblePieces);
      pieces += t.visiblePieces;
      ++types;
    }
    std::snprintf(total, sizeof total, "%zu pieces in %zu types", pieces, types);
  }
  const std::string tool = std::string(toolName(tools.tool)) + (dirty(document, view) ? " | unsaved" : "");
  const float progress = tools.lightTool.running() ? 120 + ImGui::GetStyle().ItemSpacing.x : 0;
  const float room = float(width) - 12 - progress;
  auto widthOf = [](const std::vector<const char*>& parts) {
    float w = 0;
    for (const char* p : parts)
      if (*p) w += ImGui::CalcTextSize(p).x + ImGui::CalcTextSize(" | ").x;
    return w;
  };
  std::vector<const char*> parts{frame, timing, faces, counts.c_str(), tool.c_str()};
  if (widthOf(parts) > room) parts[3] = total;  // the per-type counts stay in the tooltip
  if (widthOf(parts) > room) parts[1] = "";
  if (widthOf(parts) > room) parts[2] = "";
  bool first = true;
  for (const char* part : parts) {
    if (!*part) continue;
    if (!first) ImGui::SameLine(0, 0);
    ImGui::Text("%s%s", first ? "" : " | ", part);
    first = false;
    if (!ImGui::IsItemHovered()) continue;
    if (part == frame)
      ImGui::SetTooltip("work of the last frame; %.0f frames per second drawn (an idle window draws few)", ui.fps);
    else if (part == timing)
      ImGui::SetTooltip("last view render, per stage:\n%s", stages.c_str());
    else if (part == total || part == counts.c_str())
      ImGui::SetTooltip("visible pieces per line type:\n%s", counts.c_str());
  }
  if (tools.lightTool.running()) {
    ImGui::SameLine();
    ImGui::ProgressBar(float(tools.lightTool.progress()), ImVec2(120, 0), "light ...");
  }
  if (tools.exporter.running()) {
    ImGui::SameLine();
    const char* what = tools.exporter.stage() == ExportJob::Stage::Writing ? "writing ..." : "exporting ...";
    ImGui::ProgressBar(float(tools.exporter.progress()), ImVec2(120, 0), what);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tools.exporter.path().c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("cancel export")) tools.exporter.cancel();
  }
  ui.layout.statusTop = y;
  ui.layout.statusWidth = width;
  ui.layout.statusContentWidth = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x + 6;
  ImGui::End();
  ImGui::PopStyleVar();
}

std::vector<std::string> layoutProblems(const Ui& ui, Viewport viewport) {
  const Ui::Layout& l = ui.layout;
  std::vector<std::string> out;
  char line[200];
  if (l.panelTop + l.panelHeight > l.statusTop + 0.5) {
    std::snprintf(line, sizeof line, "the side panel reaches y %.0f, under the status bar at %.0f",
                  l.panelTop + l.panelHeight, l.statusTop);
    out.push_back(line);
  }
  for (const auto& s : l.sections)
    if (s.top - l.panelScrollMax + s.height > l.panelHeight + 0.5) {
      std::snprintf(line, sizeof line, "section '%s' cannot be scrolled into the panel", s.name.c_str());
      out.push_back(line);
    }
  if (l.statusContentWidth > l.statusWidth + 0.5) {
    std::snprintf(line, sizeof line, "the status bar needs %.0f px, the window is %.0f wide", l.statusContentWidth,
                  l.statusWidth);
    out.push_back(line);
  }
  const double W = viewport.width, H = viewport.height;
  for (const auto& m : l.markers) {
    if (m.pixel.x < 0 || m.pixel.y < 0 || m.pixel.x > W || m.pixel.y > H) {
      std::snprintf(line, sizeof line, "light %d's marker at (%.0f, %.0f) is outside the %.0fx%.0f view", m.index + 1,
                    m.pixel.x, m.pixel.y, W, H);
      out.push_back(line);
    }
    if (m.label && m.labelCoversModel && !m.labelForced) {
      std::snprintf(line, sizeof line, "light %d's label covers the model", m.index + 1);
      out.push_back(line);
    }
  }
  return out;
}

void drawBanners(const Ui& ui, Feedback& feedback) {
  std::vector<Banner>& banners = feedback.banners;
  if (banners.empty()) return;
  ImGui::SetNextWindowPos(ImVec2(float(ui.view.x + 8), float(ui.view.y + 8)));
  ImGui::SetNextWindowSizeConstraints(ImVec2(200, 0), ImVec2(float(std::max(220.0, ui.view.width - 16)), 400));
  // A pale red box behind an error, so the message stands out from the drawing.
  const bool anyError = std::any_of(banners.begin(), banners.end(), [](const Banner& b) { return b.error; });
  ImGui::PushStyleColor(ImGuiCol_WindowBg, anyError ? ImVec4(1, 0.93f, 0.91f, 1) : ImVec4(0.97f, 0.97f, 0.97f, 1));
  ImGui::Begin("messages", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
  int remove = -1;
  const std::size_t first = banners.size() > 4 ? banners.size() - 4 : 0;  // the newest four
  for (std::size_t i = first; i < banners.size(); ++i) {
    ImGui::PushID(int(i));
    if (ImGui::SmallButton("x")) remove = int(i);
    ImGui::SameLine();
    const Banner& b = banners[i];
    ImGui::PushTextWrapPos(float(std::max(220.0, ui.view.width - 40)));
    if (b.error) ImGui::TextColored(ImVec4(0.65f, 0.05f, 0.02f, 1), "%s", b.text.c_str());
    else ImGui::TextUnformatted(b.text.c_str());
    ImGui::PopTextWrapPos();
    ImGui::PopID();
  }
  if (banners.size() > 1 && ImGui::SmallButton("dismiss all")) banners.clear();
  ImGui::End();
  ImGui::PopStyleColor();
  if (remove >= 0) banners.erase(banners.begin() + remove);
}

void drawModals(Ui& ui, AppState& state) {
  ui.dialog.draw();

  if (ui.askUnsaved) {
    ImGui::OpenPopup("Unsaved changes");
    ui.askUnsaved = false;
  }
  centreNext();
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const std::string& path = state.document.scenePath;
    const std::string name = path.empty() ? "the new scene" : fs::path(path).filename().string();
    ImGui::Text("Save the changes to %s first?", name.c_str());
    if (ImGui::Button("Save", ImVec2(90, 0))) {
      ImGui::CloseCurrentPopup();
      saveOrAsk(ui, state.document, state.view, state.feedback, false, [&ui, &state] { runPending(ui, state); });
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
      runBusy(ui, state.feedback, "Restoring ...", [&state] { restoreRecovery(state); });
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

// Pointer gestures in the 3D view and the keyboard shortcuts.
//   left drag: the tool (orbit, brush, erase; the light tool acts on click)
//   right drag: orbit in every tool; middle or shift+left drag: pan; wheel: zoom
//   left press on a light marker: drag the light (any tool)
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "gizmos.h"
#include "persistence.h"
#include "ui.h"

namespace photic::gui {

namespace {
constexpr double kClickSlopPixels = 4;  // a press and release closer than this is a click
}  // namespace

void pointerPress(Ui& ui, AppState& state, Button button, Vec2 pixel, bool shift) {
  const Document& document = state.document;
  const ViewState& view = state.view;
  Tools& tools = state.tools;
  if (!document.open) return;
  ui.pressPixel = pixel;
  if (button == Button::Middle || (button == Button::Left && shift)) {
    ui.camera.begin(document, view, CameraDrag::Mode::Pan, pixel);
    return;
  }
  if (button == Button::Right) {
    ui.camera.begin(document, view, CameraDrag::Mode::Orbit, pixel);
    return;
  }
  if (view.showGizmos) {
    const int light = markerAt(document, view, lightMarkers(document), pixel, kMarkerPickPixels);
    if (light >= 0) {
      ui.draggedLight = light;
      ++ui.gesture;
      selectLight(tools, light);
      return;
    }
  }
  switch (tools.tool) {
    case Tool::Orbit: ui.camera.begin(document, view, CameraDrag::Mode::Orbit, pixel); break;
    case Tool::Brush:
    case Tool::Erase:
      ui.painting = true;
      guard(state.feedback, [&] { brushAt(document, view, tools, pixel, tools.tool == Tool::Erase); });
      break;
    case Tool::Light: ui.lightClick = true; break;
  }
}

void pointerMove(Ui& ui, AppState& state, Vec2 pixel) {
  if (ui.camera.active()) {
    setView(state.view, ui.camera.at(pixel));
  } else if (ui.draggedLight >= 0) {
    if (!guard(state.feedback,
               [&] { dragLightTo(state, ui.draggedLight, pixel, "light-drag#" + std::to_string(ui.gesture)); }))
      ui.draggedLight = -1;
  } else if (ui.painting) {
    guard(state.feedback,
          [&] { brushAt(state.document, state.view, state.tools, pixel, state.tools.tool == Tool::Erase); });
  }
}

void pointerRelease(Ui& ui, AppState& state, Button button, Vec2 pixel) {
  const bool click = norm(pixel - ui.pressPixel) <= kClickSlopPixels;
  if (ui.camera.active()) {
    ui.camera.end();
    // A click on empty space in the orbit tool deselects the light.
    if (button == Button::Left && click && state.tools.tool == Tool::Orbit) selectLight(state.tools, -1);
  }
  ui.draggedLight = -1;
  ui.painting = false;
  if (ui.lightClick && button == Button::Left) {
    ui.lightClick = false;
    if (click)
      guard(state.feedback, [&] {
        if (!addLightAtPixel(state.document, state.view, state.tools, pixel))
          reportInfo(state.feedback, "light tool: no surface under the pointer");
      });
  }
}

void pointerWheel(const Document& document, ViewState& view, double ticks) {
  if (document.open && ticks != 0) setView(view, zoomedView(document, view, ticks));
}

void handleViewportInput(Ui& ui, AppState& state) {
  const ImGuiIO& io = ImGui::GetIO();
  const Vec2 pixel{(io.MousePos.x - ui.view.x) * ui.view.scale, (io.MousePos.y - ui.view.y) * ui.view.scale};
  const bool inside = io.MousePos.x >= ui.view.x && io.MousePos.y >= ui.view.y &&
                      io.MousePos.x < ui.view.x + ui.view.width && io.MousePos.y < ui.view.y + ui.view.height;
  const bool free = inside && !io.WantCaptureMouse && !ui.busy;
  ui.hoverPixel = free ? pixel : Vec2{-1, -1};
  const Button buttons[] = {Button::Left, Button::Right, Button::Middle};
  for (int b = 0; b < 3; ++b)
    if (io.MouseClicked[b] && free) pointerPress(ui, state, buttons[b], pixel, io.KeyShift);
  const bool gesture = ui.camera.active() || ui.draggedLight >= 0 || ui.painting;
  if (gesture && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) pointerMove(ui, state, pixel);
  for (int b = 0; b < 3; ++b)
    if (io.MouseReleased[b]) pointerRelease(ui, state, buttons[b], pixel);
  if (free && io.MouseWheel != 0) pointerWheel(state.document, state.view, io.MouseWheel);
}

void handleShortcuts(Ui& ui, AppState& state) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || ui.dialog.visible() || ui.busy) return;
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
  if (ctrl) {
    if (pressed(GLFW_KEY_O)) showOpenDialog(ui, state);
    if (pressed(GLFW_KEY_S)) saveOrAsk(ui, state.document, state.view, state.feedback, shift);
    if (pressed(GLFW_KEY_E)) showExportDialog(ui, state);
    if (pressed(GLFW_KEY_Q)) requestQuit(ui, state.document, state.view);
    const SceneHistory& history = state.document.history;
    if (pressed(GLFW_KEY_Z) && !shift && history.canUndo()) guard(state.feedback, [&] { undo(state); });
    if (((pressed(GLFW_KEY_Z) && shift) || pressed(GLFW_KEY_Y)) && history.canRedo())
      guard(state.feedback, [&] { redo(state); });
    return;
  }
  if (pressed(GLFW_KEY_F1)) ui.showHelp = !ui.showHelp;
  for (int i = 0; i < io.InputQueueCharacters.Size; ++i)
    if (io.InputQueueCharacters[i] == '?') ui.showHelp = !ui.showHelp;
  if (io.WantCaptureKeyboard) return;  // a widget has the keyboard focus
  const Document& document = state.document;
  ViewState& view = state.view;
  Tools& tools = state.tools;
  Feedback& feedback = state.feedback;
  if (pressed(GLFW_KEY_R)) resetView(view);
  if (pressed(GLFW_KEY_P))
    setProjection(document, view,
                  view.camera.projection == Camera::Projection::Perspective ? Camera::Projection::Orthographic
                                                                            : Camera::Projection::Perspective);
  if (pressed(GLFW_KEY_O)) tools.tool = Tool::Orbit;
  if (pressed(GLFW_KEY_B)) tools.tool = Tool::Brush;
  if (pressed(GLFW_KEY_E)) tools.tool = Tool::Erase;
  if (pressed(GLFW_KEY_L)) tools.tool = Tool::Light;
  if (pressed(GLFW_KEY_G)) guard(feedback, [&] { growSelection(document, tools, feedback, 1); });
  if (pressed(GLFW_KEY_H)) guard(feedback, [&] { growSelection(document, tools, feedback, -1); });
  if (pressed(GLFW_KEY_ESCAPE)) {
    if (tools.lightTool.running()) tools.lightTool.cancel();
    else if (ui.showHelp) ui.showHelp = false;
    else clearSelection(tools);
  }
  if ((pressed(GLFW_KEY_DELETE) || pressed(GLFW_KEY_BACKSPACE)) && tools.selectedLight >= 0)
    guard(feedback, [&] { deleteLight(state, tools.selectedLight); });
}

}  // namespace photic::gui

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
  if (!state.hasDocument) return;
  ui.pressPixel = pixel;
  if (button == Button::Middle || (button == Button::Left && shift)) {
    ui.camera.begin(state, CameraDrag::Mode::Pan, pixel);
    return;
  }
  if (button == Button::Right) {
    ui.camera.begin(state, CameraDrag::Mode::Orbit, pixel);
    return;
  }
  if (state.showGizmos) {
    const int light = markerAt(state, lightMarkers(state), pixel, kMarkerPickPixels);
    if (light >= 0) {
      ui.draggedLight = light;
      ++ui.gesture;
      if (state.selectedLight != light) {
        state.selectedLight = light;
        ++state.regionRevision;
      }
      return;
    }
  }
  switch (state.tool) {
    case Tool::Orbit: ui.camera.begin(state, CameraDrag::Mode::Orbit, pixel); break;
    case Tool::Brush:
    case Tool::Erase:
      ui.painting = true;
      guard(state, [&] { brushAt(state, pixel, state.tool == Tool::Erase); });
      break;
    case Tool::Light: ui.lightClick = true; break;
  }
}

void pointerMove(Ui& ui, AppState& state, Vec2 pixel) {
  if (ui.camera.active()) {
    setView(state, ui.camera.at(pixel));
  } else if (ui.draggedLight >= 0) {
    if (!guard(state, [&] { dragLightTo(state, ui.draggedLight, pixel, "light-drag#" + std::to_string(ui.gesture)); }))
      ui.draggedLight = -1;
  } else if (ui.painting) {
    guard(state, [&] { brushAt(state, pixel, state.tool == Tool::Erase); });
  }
}

void pointerRelease(Ui& ui, AppState& state, Button button, Vec2 pixel) {
  const bool click = norm(pixel - ui.pressPixel) <= kClickSlopPixels;
  if (ui.camera.active()) {
    ui.camera.end();
    // A click on empty space in the orbit tool deselects the light.
    if (button == Button::Left && click && state.tool == Tool::Orbit && state.selectedLight >= 0) {
      state.selectedLight = -1;
      ++state.regionRevision;
    }
  }
  ui.draggedLight = -1;
  ui.painting = false;
  if (ui.lightClick && button == Button::Left) {
    ui.lightClick = false;
    if (click)
      guard(state, [&] {
        if (!addLightAtPixel(state, pixel)) reportInfo(state, "light tool: no surface under the pointer");
      });
  }
}

void pointerWheel(Ui& /*ui*/, AppState& state, double ticks) {
  if (state.hasDocument && ticks != 0) setView(state, zoomedView(state, ticks));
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
  if (free && io.MouseWheel != 0) pointerWheel(ui, state, io.MouseWheel);
}

void handleShortcuts(Ui& ui, AppState& state) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || ui.dialog.visible() || ui.busy) return;
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
  if (ctrl) {
    if (pressed(GLFW_KEY_O)) showOpenDialog(ui, state);
    if (pressed(GLFW_KEY_S)) saveOrAsk(ui, state, shift);
    if (pressed(GLFW_KEY_E)) showExportDialog(ui, state);
    if (pressed(GLFW_KEY_Q)) requestQuit(ui, state);
    if (pressed(GLFW_KEY_Z) && !shift && state.history.canUndo()) guard(state, [&] { undo(state); });
    if (((pressed(GLFW_KEY_Z) && shift) || pressed(GLFW_KEY_Y)) && state.history.canRedo())
      guard(state, [&] { redo(state); });
    return;
  }
  if (pressed(GLFW_KEY_F1)) ui.showHelp = !ui.showHelp;
  for (int i = 0; i < io.InputQueueCharacters.Size; ++i)
    if (io.InputQueueCharacters[i] == '?') ui.showHelp = !ui.showHelp;
  if (io.WantCaptureKeyboard) return;  // a widget has the keyboard focus
  if (pressed(GLFW_KEY_R)) resetView(state);
  if (pressed(GLFW_KEY_P))
    setProjection(state, state.view.projection == Camera::Projection::Perspective ? Camera::Projection::Orthographic
                                                                                  : Camera::Projection::Perspective);
  if (pressed(GLFW_KEY_O)) state.tool = Tool::Orbit;
  if (pressed(GLFW_KEY_B)) state.tool = Tool::Brush;
  if (pressed(GLFW_KEY_E)) state.tool = Tool::Erase;
  if (pressed(GLFW_KEY_L)) state.tool = Tool::Light;
  if (pressed(GLFW_KEY_G)) guard(state, [&] { growSelection(state, 1); });
  if (pressed(GLFW_KEY_H)) guard(state, [&] { growSelection(state, -1); });
  if (pressed(GLFW_KEY_ESCAPE)) {
    if (state.lightTool.running()) state.lightTool.cancel();
    else if (ui.showHelp) ui.showHelp = false;
    else clearSelection(state);
  }
  if ((pressed(GLFW_KEY_DELETE) || pressed(GLFW_KEY_BACKSPACE)) && state.selectedLight >= 0)
    guard(state, [&] { deleteLight(state, state.selectedLight); });
}

}  // namespace photic::gui

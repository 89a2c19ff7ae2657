// The interactive layer over AppState: what only the window needs (dialogs,
// prompts, pointer gestures, text being typed). Panels and input handlers
// call the AppState commands; the script runner calls the same handlers with
// synthetic events. Each function takes the parts of the state it reads or
// writes; those that edit the scene take the whole AppState, since a commit
// re-renders the view and may stop the light tool (app_state.h).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app_state.h"
#include "camera_control.h"
#include "file_dialog.h"
#include "viewport.h"

namespace photic::gui {

struct Ui {
  bool scripted = false;  // --script: no prompts, no autosave, no recovery offer
  FileDialog dialog;

  // An action waiting for the unsaved-changes prompt (open another file, quit).
  struct Pending {
    enum class Kind { None, Open, Quit } kind = Kind::None;
    std::string path;
  } pending;
  bool askUnsaved = false;   // opens the prompt on the next frame
  bool askRecovery = false;  // the recovery offer at start
  bool showHelp = false;
  bool quit = false;

  // Work that blocks the thread (loading, normal smoothing): one frame that
  // says so is drawn first, then it runs.
  struct Busy {
    std::string label;
    std::function<void()> run;
    int framesShown = 0;
  };
  std::optional<Busy> busy;

  // Pointer gestures in the viewport.
  CameraDrag camera;
  int draggedLight = -1;
  bool painting = false, lightClick = false;
  Vec2 pressPixel;
  int gesture = 0;  // numbers gestures, for one undo step per drag (merge keys)

  // Text fields while they are being typed in (committed on Enter / leaving).
  std::array<std::string, kLineTypeCount> thresholdText, levelsText;
  int editingThreshold = -1, editingLevels = -1;

  ViewRect view;        // the 3D view's rectangle in the window
  // What the last frame laid out (window coordinates; markers in viewport
  // pixels), for the script's `expect-layout` and --stats: whether every
  // part of the window can be reached and nothing runs off it.
  struct Layout {
    double panelTop = 0, panelHeight = 0, panelScrollMax = 0;
    struct Section {
      std::string name;
      double top = 0, height = 0;  // its header, in the panel's scrolled content
    };
    std::vector<Section> sections;
    double statusTop = 0, statusWidth = 0, statusContentWidth = 0;
    std::vector<MarkerPlacement> markers;
  } layout;
  std::string scrollTo;
  int openLineSettings = -1;  // a line type whose settings popup opens next frame (script `show`)
  // The angle the selected spot's automatic cut-off resolves to, for the revision it was computed at.
  struct ResolvedCutoff {
    std::uint64_t revision = ~0ull;
    int light = -1;
    double degrees = 0;
  } resolvedCutoff;  // a section (or "top", "bottom") the panel scrolls to next frame
  Vec2 hoverPixel{-1, -1};
  double fps = 0;          // smoothed, of the frames drawn (an idle window draws few)
  double lastFrameMs = 0;  // the last frame's work, without the wait for events
};

// Runs `f`, turning an exception into an error banner; returns whether it succeeded.
bool guard(Feedback& feedback, const std::function<void()>& f);
// Runs `f` after a frame that shows `label` (immediately when scripted);
// its exception becomes a banner.
void runBusy(Ui& ui, Feedback& feedback, const std::string& label, std::function<void()> f);
// The merge key of the widget just drawn: a new key each time it is activated,
// so one slider drag (or one text edit) is one undo step.
std::string gestureKey(Ui& ui, const std::string& what);

// Document actions with the unsaved-changes prompt in front of them.
void requestOpen(Ui& ui, AppState& state, const std::string& path);
void requestQuit(Ui& ui, const Document& document, const ViewState& view);
void showOpenDialog(Ui& ui, AppState& state);
// Saves to the document's path, or asks for one; `then` runs after a save.
void saveOrAsk(Ui& ui, Document& document, const ViewState& view, Feedback& feedback, bool saveAs,
               std::function<void()> then = {});
// The dialog shows the export settings, which are edits of the scene.
void showExportDialog(Ui& ui, AppState& state);
// The Style panel's paper picker: a .png/.jpg tile as the paper (one
// undoable edit; a file that is not an image is an error, nothing changed).
void showPaperDialog(Ui& ui, AppState& state);
// Shading from an example (panels_example.cpp): the bundled pairs
// (assets/styles: X-…-style.png with the X-…-source.png of the same first
// word), the section's widgets, and the edits as the panel and the script
// make them (each one undoable; a file that is no image changes nothing).
struct BundledExample {
  std::string name, style, source;
};
std::string bundledAssetFolder(const std::string& name);  // assets/<name> under the current folder or the source tree
std::vector<BundledExample> bundledExamples();
void drawExampleWidgets(Ui& ui, AppState& state);
void setExample(AppState& state, const SceneShadingExample& example, const std::string& name,
                const std::string& mergeKey = {});
void setExampleFile(AppState& state, const std::string& style, const std::string& source);
void setPaperImage(AppState& state, const std::string& path);

// Pointer events in viewport pixels (the script sends the same).
enum class Button { Left, Right, Middle };
void pointerPress(Ui& ui, AppState& state, Button button, Vec2 pixel, bool shift);
void pointerMove(Ui& ui, AppState& state, Vec2 pixel);
void pointerRelease(Ui& ui, AppState& state, Button button, Vec2 pixel);
void pointerWheel(const Document& document, ViewState& view, double ticks);
// Reads Dear ImGui's input for the viewport and the keyboard shortcuts.
void handleViewportInput(Ui& ui, AppState& state);
void handleShortcuts(Ui& ui, AppState& state);

// Panels (panels.cpp, panels_lights.cpp) and the window frame (window_ui.cpp).
void drawSidePanel(Ui& ui, AppState& state, double x, double y, double width, double height);
// The tools and the view settings: they change no scene.
void drawToolsSection(const Document& document, ViewState& view, Tools& tools, Feedback& feedback);
void drawLinesSection(Ui& ui, AppState& state);
void drawStrokesSection(Ui& ui, AppState& state);
void drawStyleSection(Ui& ui, AppState& state);
void drawSceneSection(Ui& ui, AppState& state);
void drawVolumeSection(Ui& ui, AppState& state);  // volume scenes only
// The export size and PNG background (scene.output: saved, undoable), shown
// in the scene section and in the export dialog.
void exportSettingsWidgets(AppState& state, float width);
void drawLightsSection(Ui& ui, AppState& state);
double drawMenuBar(Ui& ui, AppState& state);  // returns its height
void drawStatusBar(Ui& ui, const Document& document, const ViewState& view, Tools& tools, double y, double width,
                   double height);
void drawBanners(const Ui& ui, Feedback& feedback);  // the close buttons remove banners
// What is wrong with the last frame's layout (ui.layout), one line each:
// a panel section that cannot be scrolled into view, a panel or status bar
// that runs off the window, a marker outside the view, a label that covers
// the model where it had a free place. Empty when all is well.
// `viewport`: the size of the view the markers lie in.
std::vector<std::string> layoutProblems(const Ui& ui, Viewport viewport);
void drawModals(Ui& ui, AppState& state);

}  // namespace photic::gui

// The state of the photic GUI, by concern, and every command that changes it.
//
// The UI is a function of this state: panels, the viewport and the script
// runner read it and call the functions below, never touching the scene
// directly. Every edit of the drawing goes through SceneHistory as one named
// command, after the edited scene has been rendered once (the render is the
// validation: a ParameterError from a bad value or a light region that fits
// no vertex is thrown before anything is committed, so the previous scene
// stays intact). Commands throw on failure; the UI turns the exception into
// a banner, the script runner into `photic: error: SCRIPT:LINE: ...`.
//
// The state is split by what reads it, so a panel or helper takes only the
// parts it uses (const where it only reads): the Document (the scene's
// history, its session, its file), the ViewState (the live camera and what
// the 3D view last drew), the Tools (the tool, its settings, the brush
// selection and the light optimiser) and the Feedback (messages and what the
// script runner checks). AppState holds the four; the commands that
// coordinate them (opening, committing, undo) take it whole.
//
// The view (SceneCamera) is kept beside the history, not in it: orbiting is
// not an edit an artist wants to undo step by step. It is still part of the
// scene that is saved, exported and autosaved, and a changed view makes the
// document dirty. See docs/gui.md ("Decisions").
#pragma once
#include <chrono>
#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "example_job.h"
#include "export_job.h"
#include "light_tool.h"
#include "strokes_job.h"
#include "style_job.h"
#include "line_overlay.h"
#include "photic/scene/history.h"
#include "photic/scene/picking.h"
#include "photic/scene/pipeline.h"

namespace photic::gui {

enum class Tool { Orbit, Brush, Erase, Light };
const char* toolName(Tool tool);

struct Banner {
  std::string text;
  bool error = true;
};

// What the last viewport render produced, and for which state.
struct ViewRender {
  std::optional<RenderResult> result;
  std::uint64_t revision = ~0ull;  // ViewState::revision it was made for
  Viewport viewport;
  LineOverlay overlay;  // the lines as the view shows them
  double renderMs = 0;  // session.render() wall time
  std::optional<std::string> emptyHint;  // why the drawing is empty (scene/empty_drawing.h), once per render
  std::uint64_t serial = 0;  // counts the renders kept, so the viewport knows a new one came
  bool composedWithStrokes = false;  // the drawing holds the strokes and style the scene asks for (updateStrokes)
};

// The open model: its scene's history, the session that renders it, its file.
struct Document {
  SceneHistory history;
  // Shared with a running light optimisation, which reads its geometry: a
  // newly opened file gets a fresh session, so the old one stays alive until
  // the worker has let go of it.
  std::shared_ptr<RenderSession> session;
  bool open = false;        // a model is open (history and session hold it)
  std::string scenePath;    // the scene file saved to / loaded from ("" = not saved yet)
  std::string openedPath;   // what was opened (mesh or scene), for the title
  SceneCamera savedCamera;  // the view of the file on disk, for dirty()
  // Autosave: when the interval started, and the ViewState::revision the
  // recovery file holds (so an unchanged document is not written again).
  std::optional<std::chrono::steady_clock::time_point> lastAutosave;
  std::uint64_t autosavedRevision = ~0ull;

  const Scene& scene() const { return history.current(); }  // without the live view (currentScene)
};

// The 3D view: the live camera, the size it is drawn at, its display
// choices, and what the last view render produced.
struct ViewState {
  SceneCamera camera;           // the live view (outside undo, see above)
  SceneCamera lastGoodCamera;   // the last view that rendered, restored when one fails
  Viewport viewport{640, 480};  // the size lines are rendered at (the 3D view)
  // Display choices, not part of the scene.
  bool ghostShading = true;  // shade the model lightly when the scene has no shading
  bool showGizmos = true;    // light markers and region tints
  // Cache keys of what the view draws.
  std::uint64_t revision = 0;        // bumped by every change of the scene or the camera (the view render)
  std::uint64_t regionRevision = 0;  // bumped when the lights' regions or their display may change (markers, tints)
  std::uint64_t meshRevision = 0;    // bumped when the session holds another mesh (the GL buffers)
  ViewRender render;
  // The strokes the view shows (updateStrokes): for which key, and the render
  // serial they were last composed into; a cancelled key is not run again.
  struct Strokes {
    std::shared_ptr<const StrokeSet> set;
    std::optional<StrokesJob::Key> key, cancelled;
    StrokeStats stats;
  } strokes;
  // The bodies and media the view shows: for which key; a key whose run
  // failed is not run again.
  struct Style {
    StyleResult result;
    std::optional<StyleJob::Key> key, failed;
  } style;
  // The shading from an example the view shows (example_job.h): B′ as made
  // (preview or full size) for which key, and the full size asked for this
  // view (the key of a full-size run; another view drops it).
  struct Example {
    std::shared_ptr<const RasterImage> image;
    std::shared_ptr<const RasterImage> viewSized;  // image at the view's size, made once per image and size
    std::optional<ExampleJob::Key> key, failed, fullWanted;
    ExampleStats stats;
  } example;
  // What the drawing was last composed from (the render serial it made, and
  // the workers' results in it), so each new result is composed once.
  struct Composed {
    std::uint64_t serial = 0;
    std::shared_ptr<const StrokeSet> strokes;
    std::shared_ptr<const StyledFrame> styled;
    std::shared_ptr<const MediaLayers> media;
    std::shared_ptr<const RasterImage> example;
    bool operator==(const Composed&) const = default;
  } composed;
};

// The tools and what they work on: the brush selection and the selected
// light are tool states, not part of the scene (and not undone).
struct Tools {
  Tool tool = Tool::Orbit;
  double brushRadiusPixels = 24;
  double lightRadiusModel = 0;  // light tool disc radius; 0 = 5 % of the bounding radius
  std::vector<int> selection;   // brush region, sorted vertex ids
  int selectedLight = -1;       // index into lights.auxiliary, -1 = none
  // Bumped when the selection or the selected light changes: the view's
  // tints are keyed on it (with ViewState::regionRevision).
  std::uint64_t selectionRevision = 0;
  AuxiliaryLight::Type newLightType = AuxiliaryLight::Type::Spot;
  LightGoal newLightGoal = LightGoal::AddDetail;
  LightTool lightTool;  // the optimiser behind "Add light", on its worker thread
  StrokesJob strokes;   // the view's strokes stage, on its worker thread
  StyleJob style;       // the view's style stage, on its worker thread
  ExampleJob example;   // the view's shading from an example, on its worker thread
  ExportJob exporter;   // full-size exports from the dialog, on their worker thread
  // A volume scene's surface whose line types the Lines panel edits (index
  // into volume.surfaces; out of range: the last, the focus).
  int surface = -1;
};

// What the commands report: banners for the window, and the counts the
// script runner turns into failures.
struct Feedback {
  std::vector<Banner> banners;
  std::uint64_t errorCount = 0;  // error banners ever shown (the script runner fails on new ones)
  int lightRunsFinished = 0;     // optimisations that ended, whichever way
  std::string lastLightError;    // why the last one did not add a light ("" = it did)
  int exportsFinished = 0;       // background exports that ended, whichever way
  std::string lastExport;        // "written", "cancelled" or the error of the last one
};

struct AppState {
  Document document;
  ViewState view;
  Tools tools;
  Feedback feedback;
};

// The document's scene with the live view: the scene that is drawn, saved and exported.
Scene currentScene(const Document& document, const ViewState& view);
bool dirty(const Document& document, const ViewState& view);
// The model units of one working-space unit (the bounding radius), 1 before a mesh is loaded.
double boundingRadius(const Document& document);
double lightDiscRadius(const Document& document, const Tools& tools);  // the effective light tool radius (model units)

// The scene the viewport renders: `scene` at the viewport's size, without the
// software shading underlay (the viewport shades with OpenGL).
Scene viewportScene(const Scene& scene, Viewport viewport);
// The line settings the Lines panel shows and edits: the scene's, or in a
// volume scene those of the surface Tools::surface picks.
int editedSurface(const Scene& scene, const Tools& tools);  // -1 for a mesh scene
LineTypeSettings& editedLineType(Scene& scene, const Tools& tools, LineType type);
const LineTypeSettings& editedLineType(const Scene& scene, const Tools& tools, LineType type);

// ---- documents -------------------------------------------------------------
// Opens a mesh (.obj .off .ply .stl .om: a new default scene) or a scene
// (.json). Throws InputError/ParameterError and leaves the state as it was.
// A new document resets the view, the tools and (with its cleaning report)
// adds banners: it takes the whole state.
void openDocument(AppState& state, const std::string& path);
// Atomic write of the current scene; marks it saved and remembers the path.
void saveDocument(Document& document, const ViewState& view, const std::string& path);
// The exported drawing is the pipeline's on the scene as saved (a JSON round
// trip of the current scene, its own output size): byte-identical to
// `photic-render SAVED.json -o PATH`. The extension picks SVG, PNG or PDF
// (at 96 dpi, photic-render's default).
void exportDrawing(const Document& document, const ViewState& view, const std::string& path);
// exportDrawing's parts, for the export that runs on a worker (export_job.h):
// the extension check, the saved scene, and the writer the extension picks.
void checkExportPath(const std::string& path);
Scene exportScene(const Document& document, const ViewState& view, const std::string& path);
void writeDrawing(const RenderResult& result, const Scene& scene, const std::string& path);

// ---- edits (each one undoable command) ---------------------------------------
// Renders `next` to validate it, then applies it to the history. The camera
// of `next` is ignored (see setView). Throws without changing anything.
// Besides the document and the view render, an edit may stop the light
// optimiser (when it rebuilds the geometry the worker reads) and clear the
// selection (when it reloads the mesh, renumbering the vertices).
void commit(AppState& state, const std::string& name, Scene next, const std::string& mergeKey = {});
void undo(AppState& state);
void redo(AppState& state);

void setLineEnabled(AppState& state, LineType type, bool on);
void setThreshold(AppState& state, LineType type, const std::string& text, const std::string& mergeKey = {});
void setTrim(AppState& state, LineType type, double trim, const std::string& mergeKey = {});
// "none" switches the shaded underlay off; otherwise a style name.
void setShading(AppState& state, const std::string& style);
void setHiddenLines(AppState& state, bool on);
// Reloads the mesh with coincident vertices merged or kept apart (refused
// while a light's region is a painted vertex set).
void setWeldVertices(AppState& state, bool on);
// Contours also along the creases seen edge-on (LineTypeSettings::onCreases).
void setContoursOnCreases(AppState& state, bool on);
// A geometry-image type's grid resolution N (0 automatic).
void setGridResolution(AppState& state, LineType type, int resolution);
void setExportSize(AppState& state, int width, int height);
// A volume scene's edits (edits_volume.cpp); surfaces numbered from 0.
void setIsovalue(AppState& state, int surface, double value, const std::string& mergeKey = {});
void setSurfaceSmoothing(AppState& state, int surface, int passes, const std::string& mergeKey = {});
void addSurface(AppState& state, double isovalue);
void removeSurface(AppState& state, int surface);
void setVoxelStep(AppState& state, int step, const std::string& mergeKey = {});
void editSurface(AppState& state, int surface);  // the surface the Lines section edits
void deleteLight(AppState& state, int index);

// ---- view (outside undo) ---------------------------------------------------
void setView(ViewState& view, const SceneCamera& camera);
void setOrbitView(ViewState& view, double azimuthDegrees, double elevationDegrees);
void resetView(ViewState& view);
// Switching to orthographic keeps the framing, which needs the mesh's scale.
void setProjection(const Document& document, ViewState& view, Camera::Projection projection);

// ---- selection and lights --------------------------------------------------
// The brush at a viewport pixel: paints (or erases) the vertices under it.
void brushAt(const Document& document, const ViewState& view, Tools& tools, Vec2 pixel, bool erase);
void growSelection(const Document& document, Tools& tools, Feedback& feedback, int rings);  // rings < 0 shrinks
void clearSelection(Tools& tools);
void selectLight(Tools& tools, int index);  // -1 = none
// Starts the optimiser for the selection / for the disc around a clicked
// surface point. Returns false when nothing is under the pixel.
void addLightForSelection(const Document& document, Tools& tools);
bool addLightAtPixel(const Document& document, const ViewState& view, Tools& tools, Vec2 pixel);
// Called every frame: commits a finished optimisation, reports a failed one.
// Returns true when a light was added.
bool pollLightTool(AppState& state);

// ---- export ------------------------------------------------------------------
// Starts the export of the saved scene to `path` on its worker (export_job.h);
// throws (nothing started) for a bad extension or while one runs.
void startExport(AppState& state, const std::string& path);
// Called every frame: reports a finished export (written, failed or
// cancelled) in a banner. Returns true when one finished.
bool pollExport(AppState& state);

// ---- strokes and style ---------------------------------------------------------
// Once a frame, after the view render: collects finished strokes and style
// runs, starts one when the scene asks for strokes or a style the view does
// not have yet (cancelling one that is out of date; the style waits for the
// strokes it reads), and composes the view's drawing with them.
void updateStrokes(AppState& state);
// Asks for the example shading at the view's full size (the preview is made
// at a reduced size while the view moves); a no-op without an example.
void requestFullExample(AppState& state);
// Edits of the strokes section (one undoable command each).
void setStrokes(AppState& state, const SceneStrokes& strokes, const std::string& name, const std::string& mergeKey = {});
// The style section replaced, one undoable command (the Style panel).
void setStyle(AppState& state, const SceneStyle& style, const std::string& name, const std::string& mergeKey = {});

// ---- messages and housekeeping ----------------------------------------------
void reportError(Feedback& feedback, const std::string& text);
void reportInfo(Feedback& feedback, const std::string& text);

// Renders the viewport scene when it is out of date, in two halves, so the
// frame loop can draw the mesh with OpenGL while the pipeline computes the
// lines on other threads. Between begin and end nothing may use the session
// but const reads of its mesh and geometry (no commit, no render): the frame
// loop runs the panels before begin. Errors go to a banner and the last good
// view is kept.
struct PendingViewRender {
  std::future<ViewRender> result;
  SceneCamera view;  // the view it was started for
};
std::optional<PendingViewRender> beginViewRender(const Document& document, const ViewState& view);
void endViewRender(const Document& document, ViewState& view, Feedback& feedback,
                   std::optional<PendingViewRender> pending);

}  // namespace photic::gui

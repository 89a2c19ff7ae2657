// Documents, the validated commit, undo/redo and the view. The edits of
// single settings live in edits.cpp; both go through commit().
#include "app_state.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "persistence.h"
#include "photic/core/error.h"
#include "photic/output/writers.h"
#include "photic/scene/empty_drawing.h"
#include "photic/volume/isovalue.h"
#include "photic/scene/scene_io.h"

namespace photic::gui {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Whether going from `a` to `b` rebuilds the session's mesh or geometry, which
// a running optimisation reads: it is stopped first.
// (The scene structs' operator==, so no option is missed.)
bool changesMesh(const Scene& a, const Scene& b) {
  // A volume's surfaces are meshes too: all but their line types and names.
  auto meshPart = [](SceneVolume v) {
    for (SceneSurface& s : v.surfaces) s.lines = {}, s.name.clear();
    return v;
  };
  return !(a.mesh == b.mesh) || !(meshPart(a.volume) == meshPart(b.volume));
}

bool changesGeometry(const Scene& a, const Scene& b) { return changesMesh(a, b) || !(a.geometry == b.geometry); }

// The session now holds another cleaned mesh (vertex numbering included):
// the viewport uploads it again and a painted selection no longer applies.
void meshReplaced(ViewState& view, Tools& tools) {
  ++view.meshRevision;
  tools.selection.clear();
  ++tools.selectionRevision;
}

void requireDocument(const Document& document) {
  if (!document.open || !document.session) throw ParameterError("no model is open (open a mesh or scene first)");
}

// Renders the viewport version of `scene` with `session`; the result becomes
// the current view render only when the caller keeps it (store()).
ViewRender renderView(RenderSession& session, const Scene& scene, Viewport viewport) {
  ViewRender out;
  out.viewport = viewport;
  const auto start = Clock::now();
  const Scene shown = viewportScene(scene, viewport);
  out.result = session.render(shown);
  out.renderMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  out.emptyHint = emptyDrawingHint(shown, *out.result, session.mesh());
  out.overlay = rasterizeLines(out.result->drawing);
  return out;
}

void store(ViewState& view, ViewRender render) {
  render.revision = view.revision;
  render.serial = view.render.serial + 1;
  view.render = std::move(render);
}

}  // namespace

const char* toolName(Tool tool) {
  switch (tool) {
    case Tool::Orbit: return "orbit";
    case Tool::Brush: return "brush";
    case Tool::Erase: return "erase";
    case Tool::Light: return "light";
  }
  return "orbit";
}

Scene currentScene(const Document& document, const ViewState& view) {
  Scene scene = document.scene();
  scene.camera = view.camera;
  return scene;
}

bool dirty(const Document& document, const ViewState& view) {
  return document.open && (document.history.dirty() || !(view.camera == document.savedCamera));
}

double boundingRadius(const Document& document) {
  if (!document.open || !document.session) return 1.0;
  return document.session->mesh().transform.lengthToModel(1.0);
}

double lightDiscRadius(const Document& document, const Tools& tools) {
  return tools.lightRadiusModel > 0 ? tools.lightRadiusModel : 0.05 * boundingRadius(document);
}

Scene viewportScene(const Scene& scene, Viewport viewport) {
  Scene s = scene;
  s.output.width = std::max(1, viewport.width);
  s.output.height = std::max(1, viewport.height);
  s.shading.enabled = false;  // the viewport shades with OpenGL (viewport.cpp)
  // Strokes and style come from workers after the lines are shown
  // (strokes_job.h, style_job.h).
  s.strokes.parameters.enabled = false;
  s.style.enabled = false;
  return s;
}

int editedSurface(const Scene& scene, const Tools& tools) {
  if (!scene.volume.enabled() || scene.volume.surfaces.empty()) return -1;
  const int n = int(scene.volume.surfaces.size());
  return tools.surface >= 0 && tools.surface < n ? tools.surface : n - 1;
}

LineTypeSettings& editedLineType(Scene& scene, const Tools& tools, LineType type) {
  const int surface = editedSurface(scene, tools);
  return surface < 0 ? scene.lineType(type) : scene.volume.surfaces[std::size_t(surface)].lineType(type);
}

const LineTypeSettings& editedLineType(const Scene& scene, const Tools& tools, LineType type) {
  return editedLineType(const_cast<Scene&>(scene), tools, type);
}

void openDocument(AppState& state, const std::string& path) {
  const std::string ext = lowerExtension(path);
  const bool isScene = ext == ".json";
  const bool isVolume = volumeFormatOf(path).has_value();
  static const char* meshes[] = {".obj", ".off", ".ply", ".stl", ".om"};
  if (!isScene && !isVolume && std::find(std::begin(meshes), std::end(meshes), ext) == std::end(meshes))
    throw InputError(path + ": unknown file type '" + ext +
                     "' (expected .obj .off .ply .stl .om, a volume .nii .nii.gz .mhd .mha .vti .vtk .inr or a .json "
                     "scene)");
  Scene scene;
  if (isScene) {
    scene = loadScene(path);
  } else if (isVolume) {
    if (*volumeFormatOf(path) == VolumeFormat::Raw)
      throw InputError(path + ": a .raw volume has no header: open it from a scene file that gives volume.raw");
    // One surface to start with, at Otsu's threshold: usually the outer skin.
    scene.volume.path = path;
    SceneSurface& surface = scene.volume.surfaces.emplace_back();
    surface.isovalue = otsuIsovalue(readVolume(path));
  } else {
    scene.mesh.path = path;
  }

  // A fresh session: if anything below fails, the open document (and a light
  // optimisation reading its geometry) keeps its own.
  auto session = std::make_shared<RenderSession>();
  session->setInteractive(true);  // a large volume's view from a coarser grid (pipeline.h)
  session->prepare(scene);
  ViewRender render = renderView(*session, scene, state.view.viewport);

  Document& document = state.document;
  ViewState& view = state.view;
  Tools& tools = state.tools;
  tools.lightTool.stop();
  document.session = std::move(session);
  document.history.reset(scene);
  view.camera = document.savedCamera = view.lastGoodCamera = scene.camera;
  document.open = true;
  document.scenePath = isScene ? path : "";
  document.openedPath = path;
  tools.selection.clear();
  tools.selectedLight = -1;
  tools.lightRadiusModel = 0;
  ++tools.selectionRevision;
  ++view.revision;
  ++view.regionRevision;
  ++view.meshRevision;
  store(view, std::move(render));
  const LoadedMesh& mesh = document.session->mesh();
  for (const auto& w : mesh.report.warnings(mesh.path)) reportInfo(state.feedback, w);
  addRecentFile(path);
}

void saveDocument(Document& document, const ViewState& view, const std::string& path) {
  requireDocument(document);
  if (lowerExtension(path) != ".json") throw ParameterError(path + ": a scene is saved as .json");
  saveScene(currentScene(document, view), path);
  document.history.markSaved();
  document.savedCamera = view.camera;
  document.scenePath = path;
  removeRecovery();
  document.autosavedRevision = ~0ull;
  addRecentFile(path);
}

void checkExportPath(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext != ".svg" && ext != ".png" && ext != ".pdf")
    throw ParameterError(path + ": unknown export format '" + ext + "' (expected .svg, .png or .pdf)");
}

Scene exportScene(const Document& document, const ViewState& view, const std::string& path) {
  requireDocument(document);
  // Exactly what a saved file gives photic-render: the JSON round trip.
  return fromJson(toJson(currentScene(document, view)), path);
}

void writeDrawing(const RenderResult& result, const Scene& scene, const std::string& path) {
  checkExportPath(path);
  const std::string ext = lowerExtension(path);
  if (ext == ".svg") writeSvg(result.drawing, path);
  else if (ext == ".pdf") writePdf(result.drawing, path, kDefaultPdfDpi, scene.output.background);
  else writePng(result.drawing, path, scene.output.background);
}

void exportDrawing(const Document& document, const ViewState& view, const std::string& path) {
  checkExportPath(path);
  const Scene scene = exportScene(document, view, path);
  if (scene.volume.enabled()) {
    // The view's session draws the surfaces from a coarser grid; the export
    // extracts them at the scene's step.
    RenderSession full;
    writeDrawing(full.render(scene), scene, path);
    return;
  }
  writeDrawing(document.session->render(scene), scene, path);
}

void commit(AppState& state, const std::string& name, Scene next, const std::string& mergeKey) {
  Document& document = state.document;
  ViewState& view = state.view;
  requireDocument(document);
  next.camera = document.scene().camera;  // the view lives outside the history
  validateScene(next);
  if (changesGeometry(document.scene(), next)) state.tools.lightTool.stop();
  Scene shown = next;
  shown.camera = view.camera;
  ViewRender render = renderView(*document.session, shown, view.viewport);  // throws: nothing committed
  const bool newMesh = changesMesh(document.scene(), next);
  if (!document.history.apply(name, next, mergeKey)) return;
  ++view.revision;
  ++view.regionRevision;
  if (newMesh) meshReplaced(view, state.tools);
  store(view, std::move(render));
}

namespace {
// Undo and redo are exact (the history stores whole scenes); the render only
// guards against a mesh that has changed on disk meanwhile.
void step(AppState& state, bool forward) {
  Document& document = state.document;
  ViewState& view = state.view;
  Tools& tools = state.tools;
  requireDocument(document);
  const Scene before = document.scene();
  if (forward ? !document.history.redo() : !document.history.undo())
    throw ParameterError(forward ? "nothing to redo" : "nothing to undo");
  if (changesGeometry(before, document.scene())) tools.lightTool.stop();
  try {
    ViewRender render = renderView(*document.session, currentScene(document, view), view.viewport);
    ++view.revision;
    ++view.regionRevision;
    if (changesMesh(before, document.scene())) meshReplaced(view, tools);
    store(view, std::move(render));
  } catch (...) {
    forward ? document.history.undo() : document.history.redo();
    throw;
  }
  const int count = static_cast<int>(document.scene().lights.auxiliary.size());
  if (tools.selectedLight >= count) tools.selectedLight = count - 1;
}
}  // namespace

void undo(AppState& state) { step(state, false); }
void redo(AppState& state) { step(state, true); }

void setView(ViewState& view, const SceneCamera& camera) {
  view.camera = camera;
  ++view.revision;
}

void setOrbitView(ViewState& view, double azimuthDegrees, double elevationDegrees) {
  SceneCamera c = view.camera;
  OrbitView o;
  if (const auto* old = std::get_if<OrbitView>(&c.view)) o = *old;
  o.azimuthDegrees = azimuthDegrees;
  o.elevationDegrees = elevationDegrees;
  c.view = o;
  setView(view, c);
}

void resetView(ViewState& view) {
  SceneCamera c = view.camera;
  c.view = OrbitView{};
  c.orthoHeight = 0;
  setView(view, c);
}

void setProjection(const Document& document, ViewState& view, Camera::Projection projection) {
  if (view.camera.projection == projection) return;
  SceneCamera c = view.camera;
  if (projection == Camera::Projection::Orthographic && document.open) {
    // Keep the framing: the orthographic height that shows the target plane
    // as the perspective view did.
    const MeshTransform& transform = document.session->mesh().transform;
    const Camera cam = resolveCamera(view.camera, transform);
    const double distance = norm(cam.target - cam.eye);
    c.orthoHeight =
        transform.lengthToModel(2 * distance * std::tan(0.5 * cam.fovYDegrees * 3.14159265358979323846 / 180));
  }
  c.projection = projection;
  setView(view, c);
}

void reportError(Feedback& feedback, const std::string& text) {
  feedback.banners.push_back({text, true});
  ++feedback.errorCount;
}

void reportInfo(Feedback& feedback, const std::string& text) { feedback.banners.push_back({text, false}); }

std::optional<PendingViewRender> beginViewRender(const Document& document, const ViewState& view) {
  if (!document.open) return std::nullopt;
  const ViewRender& last = view.render;
  const bool sameSize = last.viewport.width == view.viewport.width && last.viewport.height == view.viewport.height;
  if (last.revision == view.revision && sameSize && last.result) return std::nullopt;
  PendingViewRender pending;
  pending.view = view.camera;
  pending.result =
      std::async(std::launch::async, [session = document.session, scene = currentScene(document, view),
                                      viewport = view.viewport] { return renderView(*session, scene, viewport); });
  return pending;
}

void endViewRender(const Document& document, ViewState& view, Feedback& feedback,
                   std::optional<PendingViewRender> pending) {
  if (!pending) return;
  try {
    store(view, pending->result.get());
    view.lastGoodCamera = pending->view;
  } catch (const std::exception& e) {
    reportError(feedback, e.what());
    // A view that cannot be drawn (say, zoomed into the target) is taken
    // back; anything else keeps the last drawing until the next change.
    view.camera = view.lastGoodCamera;
    ++view.revision;
    view.render.revision = view.revision;
    try {
      store(view, renderView(*document.session, currentScene(document, view), view.viewport));
    } catch (...) {
    }
  }
}

}  // namespace photic::gui

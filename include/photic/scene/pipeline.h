// Running every stage of the pipeline for a Scene: load → geometry → lights →
// line types → visibility → projection → Drawing. A RenderSession keeps the
// expensive per-mesh state (the cleaned mesh, Geometry and its precomputed
// operators, the ray-casting BVH) between calls, so an interactive shell can
// call render() every frame and pay only for the view-dependent stages.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "photic/geometry/Geometry.h"
#include "photic/lighting/illumination.h"
#include "photic/mesh/load.h"
#include "photic/output/Drawing.h"
#include "photic/scene/Scene.h"
#include "photic/scene/example_shading.h"
#include "photic/scene/frame.h"
#include "photic/scene/styled.h"
#include "photic/visibility/visibility.h"
#include "photic/volume/volume.h"

namespace photic {

struct MeshSummary {
  std::string path;
  std::size_t vertices = 0, faces = 0;
  std::vector<std::string> warnings;  // what cleaning changed, one line each
};

// One isosurface of a volume scene, as rendered.
struct SurfaceResult {
  std::string label;                 // SceneSurface::label()
  MeshSummary mesh;                  // the extracted, cleaned surface
  std::vector<LineTypeStats> lines;  // its enabled types
  int step = 1;                      // the voxel step it was extracted at
};

struct RenderResult {
  Drawing drawing;
  // What the drawing was composed from (frame.h); kept so that later stages
  // and a restyle start from it.
  std::shared_ptr<const Frame> frame;
  MeshSummary mesh;
  std::vector<LineTypeStats> lines;  // enabled types, in sceneLineTypes() order
  // Stage name → milliseconds, in the order the stages ran. Cached stages
  // report 0 and are also named in cachedStages. Callers append their own
  // (e.g. "svg", "png").
  std::vector<std::pair<std::string, double>> timingsMs;
  std::vector<std::string> cachedStages;
  // The strokes stage's counts, timings and warnings, when the scene enables it.
  std::optional<StrokeStats> strokes;
  // The style stage's counts and timings, when the scene enables it (styled.h).
  std::optional<StyleStats> style;
  // The example shading's counts and timings, when the scene has an example
  // (example_shading.h).
  std::optional<ExampleStats> example;
  // A volume scene's surfaces, in order (the last is the focus, whose mesh,
  // lines, frame and later stages are also the fields above).
  std::vector<SurfaceResult> surfaces;

  void addTiming(const std::string& stage, double ms) { timingsMs.emplace_back(stage, ms); }
};

// {"mesh": {...}, "lines": {"pel": {...}, ...}, "timings_ms": {...}}.
std::string statsJson(const RenderResult& result);
// Writes statsJson atomically; throws InputError naming the path.
void writeStats(const RenderResult& result, const std::string& path);

// The scene's camera in working space (the mesh's transform applied). The
// orbit centre is the bounding-box centre, i.e. the working-space origin.
Camera resolveCamera(const SceneCamera& camera, const MeshTransform& transform);

// The scene's lights in working space, sphere regions resolved to the
// vertices of `mesh` (working space) inside them. Throws ParameterError for a
// region that holds no vertex.
LightRig resolveLights(const SceneLights& lights, const TriMesh& mesh, const MeshTransform& transform);

class RenderSession {
 public:
  RenderSession();
  ~RenderSession();
  RenderSession(const RenderSession&) = delete;
  RenderSession& operator=(const RenderSession&) = delete;

  // Loads the mesh and builds the geometry if the scene asks for a different
  // mesh (path, file time, cleaning options) or different geometry options
  // than the cached ones. render() calls it; shells call it early to learn the
  // mesh's transform. Throws InputError from the loader.
  void prepare(const Scene& scene);

  // Runs the stages for the scene, each only when a scene field it reads
  // changed since the last render (its key is that part of the scene,
  // compared with the scene structs' operator==): mesh and cleaning → mesh;
  // geometry options → Geometry; lights → prepared lights; per line type its
  // parameters, plus the camera if the type reads it (readsCamera) and the
  // lights if it reads them → LineSet; the LineSet, camera and visibility
  // parameters → visible pieces; shading, camera, main light and size →
  // underlay. Styles are composed into the Drawing every time
  // (composeDrawing). The strokes stage (when enabled) reads the visible
  // pieces of its types, the view, the size and its parameters but for
  // opacity and colour by stroke; `progress` reaches it (strokes.h: a
  // fraction, false to cancel; a cancelled stage draws no strokes and is run
  // again by the next render). Throws InputError (mesh) or ParameterError
  // (scene values that do not fit the mesh).
  RenderResult render(const Scene& scene, const std::function<bool(double)>* progress = nullptr);

  // Valid after prepare()/render(). render() and prepare() rebuild the mesh
  // and geometry only when the scene's mesh (path, file time, cleaning) or
  // geometry options change; otherwise these references stay valid and their
  // const methods may be called from other threads while render() runs
  // (Geometry's caches are thread-safe). A worker that must outlive a reload
  // holds sharedGeometry().
  const LoadedMesh& mesh() const;
  const Geometry& geometry() const;
  std::shared_ptr<const Geometry> sharedGeometry() const;
  // The ray-casting structure of the mesh, built on first use.
  const OcclusionTester& occlusion();
  // For a volume scene (Scene::volume), mesh(), geometry() and occlusion()
  // are those of its focus surface, the last one.
  // A volume scene's volume after prepare(); nullptr for a mesh scene.
  std::shared_ptr<const Volume> volume() const;

  // An interactive session (the GUI's view) draws a large volume's surfaces
  // from every n-th voxel, n chosen so that a surface has about 60,000
  // faces (SurfaceResult::step says which n), so a new isovalue shows in a
  // fraction of a second; other sessions (exports, photic-render) use the
  // scene's volume.step. Off by default.
  void setInteractive(bool interactive);

  // A mesh made in memory (a volume's isosurface) drawn in place of the
  // scene's mesh file by the following prepare()/render() calls; a new
  // pointer counts as a new mesh. nullptr goes back to the file.
  void useMesh(std::shared_ptr<const LoadedMesh> mesh);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace photic

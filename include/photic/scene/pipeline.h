// Running every stage of the pipeline for a Scene: load → geometry → lights →
// line types → visibility → projection → Drawing. A RenderSession keeps the
// expensive per-mesh state (the cleaned mesh, Geometry and its precomputed
// operators, the ray-casting BVH) between calls, so an interactive shell can
// call render() every frame and pay only for the view-dependent stages.
#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "photic/geometry/Geometry.h"
#include "photic/lighting/illumination.h"
#include "photic/mesh/load.h"
#include "photic/output/Drawing.h"
#include "photic/scene/Scene.h"
#include "photic/visibility/visibility.h"

namespace photic {

struct LineTypeStats {
  LineType type = LineType::Pel;
  std::size_t candidates = 0;      // polylines found before the strength threshold
  std::size_t polylines = 0;       // kept after the threshold
  std::size_t visiblePieces = 0;   // after splitting by visibility
  std::size_t hiddenPieces = 0;
  std::size_t vertices = 0;        // line vertices of the kept polylines
  double threshold = 0;            // the resolved absolute strength threshold
  double visibleLengthModel = 0, hiddenLengthModel = 0;  // model units
  double visibleLengthPixels = 0, hiddenLengthPixels = 0;
};

struct MeshSummary {
  std::string path;
  std::size_t vertices = 0, faces = 0;
  std::vector<std::string> warnings;  // what cleaning changed, one line each
};

struct RenderResult {
  Drawing drawing;
  MeshSummary mesh;
  std::vector<LineTypeStats> lines;  // enabled types, in sceneLineTypes() order
  // Stage name → milliseconds, in the order the stages ran. Cached stages
  // report 0. Callers append their own (e.g. "svg", "png").
  std::vector<std::pair<std::string, double>> timingsMs;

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

// The opacity a line gets when its type fades by strength: the strength S
// relative to a reference T, the applied absolute threshold (or, with no
// threshold, the median strength of the frame's lines):
//   opacity = clamp(0.25 + 0.75 · (S − T) / (3T), 0.25, 1),
// so a line at the threshold is drawn at a quarter, one of 4T or more solid.
double strengthOpacity(double strength, double reference);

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

  // Runs every stage for the scene. Throws InputError (mesh) or
  // ParameterError (scene values that do not fit the mesh).
  RenderResult render(const Scene& scene);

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

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace photic

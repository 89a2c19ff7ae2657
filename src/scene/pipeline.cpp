#include "photic/scene/pipeline.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "photic/core/error.h"
#include "photic/lines/extract.h"
#include "photic/render/shading.h"
#include "example_stage.h"
#include "file_key.h"
#include "style_stage.h"
#include "volume_stage.h"

namespace photic {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

template <class F>
double timed(F&& f) {
  const auto start = Clock::now();
  f();
  return msSince(start);
}

// Identifies a mesh on disk: a changed file (same path, new mtime) reloads too,
// so an artist can re-export from a modeller while the GUI is open.
struct MeshKey {
  detail::FileKey file;
  bool rejectNonManifold = false;
  bool weldVertices = true;
  bool operator==(const MeshKey&) const = default;
};

MeshKey meshKey(const SceneMesh& m) {
  MeshKey k;
  k.file = detail::fileKey(m.path);
  k.rejectNonManifold = m.rejectNonManifold;
  k.weldVertices = m.weldVertices;
  return k;
}

// The part of the scene each cached stage reads (RenderSession::render).
// Generations stand for upstream results: a new geometry or a new light rig
// invalidates everything computed from the old one.
struct ExtractionKey {
  std::uint64_t geometry = 0, lights = 0;  // lights: 0 for types that do not read them
  SceneCamera camera;                      // default for types that do not read it
  StrengthThreshold threshold;
  double trim = 0;
  std::vector<double> levels;
  bool onCreases = true;
  int resolution = 0;
  bool operator==(const ExtractionKey&) const = default;
};

struct VisibilityKey {
  std::uint64_t lines = 0;  // the extraction generation of the type's LineSet
  SceneCamera camera;
  VisibilityParameters parameters;
  bool operator==(const VisibilityKey&) const = default;
};

struct ShadingKey {
  std::uint64_t geometry = 0;
  SceneShading shading;
  SceneCamera camera;
  MainLight main = MainLight::Headlight;
  int width = 0, height = 0;
  bool operator==(const ShadingKey&) const = default;
};

struct LightsKey {
  std::uint64_t geometry = 0;
  SceneLights lights;
  bool operator==(const LightsKey&) const = default;
};

// One line type's cached stages.
struct TypeCache {
  std::optional<ExtractionKey> extraction;
  std::uint64_t generation = 0;  // bumped by every extraction
  std::shared_ptr<const LineSet> lines;
  std::optional<VisibilityKey> visibility;
  std::shared_ptr<const VisibleLines> split;
};

std::string describe(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string describe(Vec3 v) { return describe(v.x) + "," + describe(v.y) + "," + describe(v.z); }

}  // namespace

struct RenderSession::State {
  std::optional<MeshKey> key;
  std::shared_ptr<const LoadedMesh> mesh;
  std::shared_ptr<const LoadedMesh> given;  // useMesh()'s, drawn instead of the file
  std::optional<SceneGeometry> geometryKey;
  // Shared so that a worker (the GUI's optimiser) can keep the geometry it
  // reads alive across a reload.
  std::shared_ptr<const Geometry> geometry;
  std::uint64_t geometryGeneration = 0;  // bumped by every new Geometry
  std::unique_ptr<OcclusionTester> tester;
  std::optional<LightsKey> lightsKey;
  std::optional<LightRig> rig;
  std::uint64_t lightsGeneration = 0;  // bumped by every new rig
  PreparedLights prepared;
  LineWorkspace workspace;
  std::array<TypeCache, kLineTypeCount> types;
  std::optional<ShadingKey> shadingKey;
  std::shared_ptr<const RasterImage> shading;
  std::optional<StrokesKey> strokesCacheKey;
  std::shared_ptr<const StrokeSet> strokes;
  StrokeStats strokeStats;
  detail::StyleStage style;
  detail::ExampleStage example;
  detail::VolumeStage volume;
  // Time spent by prepare() since the last render, reported by that render.
  double loadMs = 0, geometryMs = 0;
};

RenderSession::RenderSession() : state_(std::make_unique<State>()) {}
RenderSession::~RenderSession() = default;

const LoadedMesh& RenderSession::mesh() const {
  if (RenderSession* focus = state_->volume.focus()) return focus->mesh();
  if (!state_->mesh) throw std::logic_error("RenderSession::mesh() before prepare()");
  return *state_->mesh;
}

const Geometry& RenderSession::geometry() const {
  if (RenderSession* focus = state_->volume.focus()) return focus->geometry();
  if (!state_->geometry) throw std::logic_error("RenderSession::geometry() before prepare()");
  return *state_->geometry;
}

std::shared_ptr<const Geometry> RenderSession::sharedGeometry() const {
  if (RenderSession* focus = state_->volume.focus()) return focus->sharedGeometry();
  if (!state_->geometry) throw std::logic_error("RenderSession::sharedGeometry() before prepare()");
  return state_->geometry;
}

const OcclusionTester& RenderSession::occlusion() {
  if (RenderSession* focus = state_->volume.focus()) return focus->occlusion();
  State& s = *state_;
  if (!s.mesh) throw std::logic_error("RenderSession::occlusion() before prepare()");
  if (!s.tester) s.tester = std::make_unique<OcclusionTester>(s.mesh->mesh);
  return *s.tester;
}

std::shared_ptr<const Volume> RenderSession::volume() const { return state_->volume.volume(); }

void RenderSession::setInteractive(bool interactive) { state_->volume.setInteractive(interactive); }

void RenderSession::useMesh(std::shared_ptr<const LoadedMesh> mesh) { state_->given = std::move(mesh); }

void RenderSession::prepare(const Scene& scene) {
  State& s = *state_;
  if (scene.volume.enabled()) {
    s.volume.prepare(scene);
    return;
  }
  s.volume.clear();
  auto forgetDerived = [&] {
    s.tester.reset();
    s.geometry.reset();
    s.geometryKey.reset();
    s.lightsKey.reset();
    s.rig.reset();
    s.workspace = LineWorkspace{};
  };
  if (s.given) {
    if (s.mesh != s.given) {
      forgetDerived();
      s.mesh = s.given;
      s.key.reset();
    }
  } else if (const MeshKey key = meshKey(scene.mesh); !s.key || !(*s.key == key)) {
    MeshLoadOptions options;
    options.clean.rejectNonManifold = scene.mesh.rejectNonManifold;
    options.clean.weldCoincidentVertices = scene.mesh.weldVertices;
    std::unique_ptr<LoadedMesh> loaded;
    try {
      s.loadMs += timed([&] { loaded = std::make_unique<LoadedMesh>(loadMesh(scene.mesh.path, options)); });
    } catch (const InputError& e) {
      // The loader names the mesh file; from a scene, the user must also
      // learn which scene file points at it.
      if (scene.mesh.sceneFile.empty()) throw;
      throw InputError(scene.mesh.sceneFile + ": its mesh cannot be read: " + e.what());
    }
    // Everything derived from the old mesh goes with it.
    forgetDerived();
    s.mesh = std::move(loaded);
    s.key = key;
  }

  if (!s.geometry || !(s.geometryKey == scene.geometry)) {
    GeometryOptions options;
    options.smoothNormals = scene.geometry.smoothNormals;
    options.smoothingRadius = s.mesh->transform.lengthToNormalized(scene.geometry.smoothingRadius);
    options.curvatureSmoothing = scene.geometry.curvatureSmoothing;
    s.geometryMs += timed([&] {
      auto geometry = std::make_unique<Geometry>(s.mesh->mesh, options);
      // Touch every lazily computed quantity the frame stages use, so their
      // one-off precomputation is timed here and not inside the first frame.
      geometry->topology();
      geometry->vertexNormals();
      geometry->tangentFrames();
      geometry->vertexAreas();
      geometry->vertexGradient();
      geometry->meanEdgeLength();
      s.geometry = std::move(geometry);
    });
    // Prepared lights hold ring domains of the old geometry; every cached
    // stage keys on the generation.
    ++s.geometryGeneration;
    s.lightsKey.reset();
    s.rig.reset();
    s.geometryKey = scene.geometry;
  }
}

Camera resolveCamera(const SceneCamera& sc, const MeshTransform& t) {
  Camera c;
  if (const auto* o = std::get_if<OrbitView>(&sc.view)) {
    // Working space puts the bounding sphere at the origin with radius 1.
    const double distance = o->distance > 0 ? o->distance : framingDistance(1.0, sc.fovYDegrees);
    c = orbitCamera(Vec3{0, 0, 0}, o->azimuthDegrees, o->elevationDegrees, distance, sc.fovYDegrees);
  } else {
    const auto& v = std::get<LookAtView>(sc.view);
    c.eye = t.toNormalized(v.eye);
    c.target = t.toNormalized(v.target);
    c.up = normalized(v.up);
    c.fovYDegrees = sc.fovYDegrees;
  }
  c.projection = sc.projection;
  // Automatic orthographic framing: the unit sphere with the same 10 % margin
  // framingDistance leaves in perspective.
  c.orthoHeight = sc.orthoHeight > 0 ? t.lengthToNormalized(sc.orthoHeight) : 2.2;
  return c;
}

LightRig resolveLights(const SceneLights& sl, const TriMesh& mesh, const MeshTransform& t) {
  LightRig rig;
  rig.main = sl.main;
  rig.mainIntensity = sl.mainIntensity;
  for (std::size_t i = 0; i < sl.auxiliary.size(); ++i) {
    const SceneLight& in = sl.auxiliary[i];
    if (!in.enabled) continue;
    const std::string name = in.name.empty() ? "light " + std::to_string(i + 1) : "light '" + in.name + "'";
    AuxiliaryLight a;
    a.type = in.type;
    a.position = t.toNormalized(in.position);
    a.direction = normalized(in.direction);
    a.intensity = in.intensity;
    a.kc = in.kc;
    a.kl = in.kl;
    a.kq = in.kq;
    a.cutoffDegrees = in.cutoffDegrees;
    if (const auto* sphere = std::get_if<SphereRegion>(&in.region)) {
      const Vec3 c = t.toNormalized(sphere->center);
      const double r = t.lengthToNormalized(sphere->radius);
      for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        if (squaredNorm(mesh.positions[v] - c) <= r * r) a.region.push_back(static_cast<int>(v));
      if (a.region.empty())
        throw ParameterError(name + ": the region sphere (centre " + describe(sphere->center) + ", radius " +
                             describe(sphere->radius) + ") contains no vertex of the mesh");
    } else {
      a.region = std::get<VertexRegion>(in.region);
      for (int v : a.region)
        if (v < 0 || static_cast<std::size_t>(v) >= mesh.positions.size())
          throw ParameterError(name + ": region vertex " + std::to_string(v) + " out of range (the cleaned mesh has " +
                               std::to_string(mesh.positions.size()) + " vertices)");
    }
    rig.auxiliary.push_back(std::move(a));
  }
  return rig;
}

RenderResult RenderSession::render(const Scene& scene, const std::function<bool(double)>* progress) {
  validateScene(scene);
  prepare(scene);
  State& s = *state_;
  if (scene.volume.enabled()) return s.volume.render(scene, progress);
  const Geometry& geometry = *s.geometry;
  const MeshTransform& transform = s.mesh->transform;

  RenderResult result;
  result.mesh.path = s.mesh->path;
  result.mesh.vertices = s.mesh->mesh.vertexCount();
  result.mesh.faces = s.mesh->mesh.faceCount();
  result.mesh.warnings = s.mesh->report.warnings(s.mesh->path);
  result.addTiming("load", s.loadMs);
  result.addTiming("geometry", s.geometryMs);
  s.loadMs = s.geometryMs = 0;
  // A stage that was skipped: 0 ms, and named as cached.
  auto cached = [&](const std::string& stage) {
    result.addTiming(stage, 0.0);
    result.cachedStages.push_back(stage);
  };

  if (s.tester)
    cached("bvh");
  else
    result.addTiming("bvh", timed([&] { s.tester = std::make_unique<OcclusionTester>(s.mesh->mesh); }));

  const Camera camera = resolveCamera(scene.camera, transform);
  const LightsKey lightsKey{s.geometryGeneration, scene.lights};
  if (s.lightsKey == lightsKey) {
    cached("lights");
  } else {
    result.addTiming("lights", timed([&] {
      LightRig rig = resolveLights(scene.lights, s.mesh->mesh, transform);
      // A scene edit that resolves to the same rig (a light renamed) keeps it.
      if (!(s.rig == rig)) {
        s.prepared = prepareLights(geometry, rig);
        s.rig = std::move(rig);
        ++s.lightsGeneration;
      }
    }));
    s.lightsKey = lightsKey;
  }

  auto frame = std::make_shared<Frame>(Frame{camera, Projector(camera, scene.output.width, scene.output.height),
                                             transform, {}, nullptr, nullptr});
  for (LineType type : sceneLineTypes()) {
    const LineTypeSettings& settings = scene.lineType(type);
    if (!settings.enabled) continue;
    TypeCache& cache = s.types[std::size_t(type)];
    ExtractionKey key{s.geometryGeneration, readsLights(type) ? s.lightsGeneration : 0,
                      readsCamera(type) ? scene.camera : SceneCamera{}, settings.threshold, settings.trim,
                      settings.levels, settings.onCreases, settings.resolution};
    if (cache.extraction == key) {
      cached(toString(type));
    } else {
      result.addTiming(toString(type), timed([&] {
        LineParameters params;
        params.threshold = settings.threshold;
        params.trim = settings.trim;
        params.levels = settings.levels;
        params.contours.onCreases = settings.onCreases;
        params.resolution = settings.resolution;
        cache.lines =
            std::make_shared<const LineSet>(extractLines(type, geometry, s.prepared, camera, params, &s.workspace));
      }));
      cache.extraction = std::move(key);
      ++cache.generation;
    }
    frame->lines.push_back({type, cache.lines, nullptr});
  }

  bool allVisibilityCached = true;
  const double visibilityMs = timed([&] {
    for (FrameLines& fl : frame->lines) {
      TypeCache& cache = s.types[std::size_t(fl.type)];
      const VisibilityKey key{cache.generation, scene.camera, scene.visibility};
      if (!(cache.visibility == key)) {
        allVisibilityCached = false;
        cache.split = std::make_shared<const VisibleLines>(splitByVisibility(
            *cache.lines, *s.tester, camera, geometry.meanEdgeLength(), scene.visibility, &geometry.vertexNormals()));
        cache.visibility = key;
      }
      fl.split = cache.split;
    }
  });
  if (allVisibilityCached && !frame->lines.empty())
    cached("visibility");
  else
    result.addTiming("visibility", visibilityMs);

  if (scene.shading.enabled) {
    SceneShading shading = scene.shading;
    shading.example = {};  // B does not depend on the example
    const ShadingKey key{s.geometryGeneration, shading, scene.camera, scene.lights.main, scene.output.width,
                         scene.output.height};
    if (s.shadingKey == key) {
      cached("shading");
    } else {
      result.addTiming("shading", timed([&] {
        ShadingParameters p;
        p.style = scene.shading.style;
        p.light = scene.lights.main;
        p.toonBands = scene.shading.toonBands;
        p.ambient = scene.shading.ambient;
        // Transparent where the model is not: the output background shows there.
        p.background = Background::Transparent;
        s.shading = std::make_shared<const RasterImage>(
            renderShaded(geometry, camera, scene.output.width, scene.output.height, p));
      }));
      s.shadingKey = key;
    }
    frame->shading = s.shading;
  }

  if (scene.strokes.parameters.enabled) {
    const StrokesKey key = strokesKey(*frame, scene.strokes.parameters);
    if (s.strokesCacheKey == key) {
      cached("strokes");
    } else {
      result.addTiming("strokes", timed([&] {
        s.strokes = std::make_shared<const StrokeSet>(sketchStrokes(
            strokeInputs(*frame, scene.strokes.parameters), scene.strokes.parameters, scene.output.width,
            &s.strokeStats, progress));
      }));
      // A cancelled run is not kept: the next render computes it again.
      const bool cancelled = !s.strokeStats.warnings.empty() && s.strokeStats.warnings.back() == kStrokesCancelled;
      if (cancelled) s.strokesCacheKey.reset();
      else s.strokesCacheKey = key;
    }
    frame->strokes = s.strokes;
    result.strokes = s.strokeStats;
  }

  if (scene.style.enabled) s.style.run(*frame, scene, geometry, camera, s.geometryGeneration, result, cached);
  // After the strokes: the feature field may read them (example_shading.h).
  if (scene.shading.enabled) s.example.run(*frame, scene, result, cached, progress);

  result.addTiming("projection", timed([&] { result.drawing = composeDrawing(*frame, scene, &result.lines); }));
  result.frame = std::move(frame);
  return result;
}

}  // namespace photic

#include "volume_stage.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "photic/core/error.h"
#include "photic/mesh/load.h"
#include "photic/mesh/reorder.h"
#include "photic/volume/isosurface.h"
#include "timing.h"

namespace photic::detail {

namespace {

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

VolumeStage::VolumeStage() = default;
VolumeStage::~VolumeStage() = default;

RenderSession* VolumeStage::focus() const { return surfaces_.empty() ? nullptr : surfaces_.back().session.get(); }

void VolumeStage::clear() {
  key_.reset();
  volume_.reset();
  surfaces_.clear();
  readMs_ = 0;
}

MeshTransform VolumeStage::workingSpace(const Volume& v) {
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  bool first = true;
  for (int c = 0; c < 8; ++c) {
    const Vec3 p = v.worldPosition(c & 1 ? v.dims[0] - 1 : 0, c & 2 ? v.dims[1] - 1 : 0, c & 4 ? v.dims[2] - 1 : 0);
    lo = first ? p : Vec3{std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = first ? p : Vec3{std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    first = false;
  }
  MeshTransform t;
  t.center = (lo + hi) * 0.5;
  const double r = norm(hi - lo) * 0.5;
  t.scale = r > 0 ? 1.0 / r : 1.0;
  return t;
}

int VolumeStage::interactiveStep(const Volume& v) {
  // Marching cubes crosses about c V^(2/3) cells of a V-voxel volume (c ≈
  // 12.8 on the bundled brain's outer surface), so a step s leaves about
  // c V^(2/3) / s² faces: the step that leaves 60,000.
  constexpr double kFacesPerVoxelArea = 12.8, kFaces = 60000;
  const double faces = kFacesPerVoxelArea * std::pow(double(v.voxelCount()), 2.0 / 3.0);
  return std::max(1, int(std::lround(std::sqrt(faces / kFaces))));
}

Scene VolumeStage::surfaceScene(const Scene& scene, std::size_t index) {
  const SceneSurface& surface = scene.volume.surfaces[index];
  Scene s = scene;
  s.volume = {};
  s.mesh = {};
  s.mesh.path = scene.volume.path;
  s.mesh.sceneFile = scene.mesh.sceneFile;
  s.lines = surface.lines;
  if (index + 1 != scene.volume.surfaces.size()) {
    s.lights.auxiliary.clear();
    s.shading.enabled = false;
    s.strokes.parameters.enabled = false;
    s.style.enabled = false;
  }
  return s;
}

void VolumeStage::prepare(const Scene& scene) {
  const SceneVolume& sv = scene.volume;
  const VolumeKey key{fileKey(sv.path), sv.raw};
  if (!key_ || !(*key_ == key)) {
    readMs_ += timedMs([&] {
      try {
        volume_ = std::make_shared<const Volume>(readVolume(sv.path, sv.raw));
      } catch (const InputError& e) {
        if (scene.mesh.sceneFile.empty()) throw;
        throw InputError(scene.mesh.sceneFile + ": its volume cannot be read: " + e.what());
      }
      range_ = valueRange(*volume_);
      transform_ = workingSpace(*volume_);
    });
    key_ = key;
    for (Surface& s : surfaces_) s.key.reset();
  }
  surfaces_.resize(sv.surfaces.size());
  for (std::size_t i = 0; i < sv.surfaces.size(); ++i) {
    const SceneSurface& ss = sv.surfaces[i];
    Surface& surface = surfaces_[i];
    if (!surface.session) surface.session = std::make_unique<RenderSession>();
    const int step = std::max(sv.step, interactive_ ? interactiveStep(*volume_) : 1);
    const SurfaceKey sk{ss.isovalue, ss.smoothing, step};
    if (surface.key == sk) continue;
    if (!(ss.isovalue > range_.min && ss.isovalue < range_.max))
      throw ParameterError("volume.surfaces[" + std::to_string(i) + "].isovalue " + number(ss.isovalue) +
                           " is outside the values of " + sv.path + " (" + number(range_.min) + " to " +
                           number(range_.max) + ")");
    surface.extractMs += timedMs([&] { extract(surface, sv, i, step); });
    surface.key = sk;
    surface.step = step;
  }
  for (std::size_t i = 0; i < surfaces_.size(); ++i) surfaces_[i].session->prepare(surfaceScene(scene, i));
}

// Surface i at `step`: marching cubes, the mesh stage's cleaning, locality,
// the volume's working space; handed to the surface's session.
void VolumeStage::extract(Surface& surface, const SceneVolume& sv, std::size_t i, int step) {
  const SceneSurface& ss = sv.surfaces[i];
  TriMesh world = isosurface(*volume_, ss.isovalue, {step, ss.smoothing});
  if (world.faces.empty())
    throw ParameterError("volume.surfaces[" + std::to_string(i) + "]: the isosurface at " + number(ss.isovalue) +
                         " of " + sv.path + " has no faces (the level crosses no cell)");
  auto loaded = std::make_shared<LoadedMesh>();
  loaded->path = sv.path + " (" + ss.label() + ")";
  PolygonSoup soup;
  soup.positions = std::move(world.positions);
  soup.triangles = std::move(world.faces);
  // Marching cubes makes one vertex per crossed grid edge: nothing to weld.
  MeshCleanOptions clean;
  clean.weldCoincidentVertices = false;
  loaded->mesh = cleanPolygonSoup(soup, loaded->path, clean, &loaded->report);
  reorderForLocality(loaded->mesh);
  loaded->transform = transform_;
  applyTransform(loaded->mesh, transform_);
  surface.session->useMesh(std::move(loaded));
}

RenderResult VolumeStage::render(const Scene& scene, const std::function<bool(double)>* progress) {
  RenderResult out;
  out.addTiming("volume", readMs_);
  readMs_ = 0;
  const std::size_t focusIndex = surfaces_.size() - 1;
  for (std::size_t i = 0; i < surfaces_.size(); ++i) {
    const std::string label = scene.volume.surfaces[i].label();
    Surface& surface = surfaces_[i];
    const bool isFocus = i == focusIndex;
    RenderResult r = surface.session->render(surfaceScene(scene, i), isFocus ? progress : nullptr);
    out.addTiming(label + ": isosurface", surface.extractMs);
    surface.extractMs = 0;
    for (const auto& [stage, ms] : r.timingsMs) out.addTiming(label + ": " + stage, ms);
    for (const std::string& stage : r.cachedStages) out.cachedStages.push_back(label + ": " + stage);
    out.surfaces.push_back({label, r.mesh, r.lines, surface.step});
    out.drawing.width = r.drawing.width;
    out.drawing.height = r.drawing.height;
    for (DrawingLayer& layer : r.drawing.layers) {
      layer.name = label + " " + layer.name;
      out.drawing.layers.push_back(std::move(layer));
    }
    out.mesh.warnings.insert(out.mesh.warnings.end(), r.mesh.warnings.begin(), r.mesh.warnings.end());
    if (!isFocus) continue;
    out.drawing.underlay = std::move(r.drawing.underlay);
    out.drawing.paper = std::move(r.drawing.paper);
    out.frame = std::move(r.frame);
    out.lines = std::move(r.lines);
    out.strokes = std::move(r.strokes);
    out.style = std::move(r.style);
    out.example = std::move(r.example);
    out.mesh.path = r.mesh.path;
    out.mesh.vertices = r.mesh.vertices;
    out.mesh.faces = r.mesh.faces;
  }
  return out;
}

}  // namespace photic::detail

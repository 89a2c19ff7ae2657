#include "gizmos.h"

#include <cmath>
#include <limits>

#include "camera_control.h"
#include "marker_layout.h"
#include "photic/core/error.h"

namespace photic::gui {

namespace {

// A directional light has no position; its marker sits this far (working
// units) up-light of the region, where the artist can grab it.
constexpr double kDirectionalMarkerDistance = 0.8;

Vec3 centroidOf(const Geometry& g, const std::vector<int>& region) {
  const auto& P = g.mesh().positions;
  const auto& A = g.vertexAreas();
  Vec3 c{0, 0, 0};
  double total = 0;
  for (int v : region) {
    c += A[v] * P[v];
    total += A[v];
  }
  return total > 0 ? c / total : c;
}

}  // namespace

Vec3 lightColor(int index) {
  static const Vec3 palette[] = {{0.10, 0.55, 0.95}, {0.95, 0.25, 0.55}, {0.20, 0.75, 0.35},
                                 {0.65, 0.35, 0.95}, {0.95, 0.75, 0.10}, {0.10, 0.80, 0.80}};
  return palette[index % 6];
}

std::vector<LightMarker> lightMarkers(const Document& document) {
  std::vector<LightMarker> out;
  if (!document.open) return out;
  const Scene& scene = document.scene();
  const LoadedMesh& mesh = document.session->mesh();
  const Geometry& geometry = document.session->geometry();
  for (std::size_t i = 0; i < scene.lights.auxiliary.size(); ++i) {
    // Resolved one at a time, enabled, so a disabled light still shows where it would act.
    SceneLights one;
    one.auxiliary.push_back(scene.lights.auxiliary[i]);
    one.auxiliary[0].enabled = true;
    LightRig rig;
    try {
      rig = resolveLights(one, mesh.mesh, mesh.transform);
    } catch (const std::exception&) {
      continue;  // a region that fits no vertex: the render reports it
    }
    const AuxiliaryLight& a = rig.auxiliary[0];
    LightMarker m;
    m.index = static_cast<int>(i);
    m.enabled = scene.lights.auxiliary[i].enabled;
    m.type = a.type;
    m.region = a.region;
    m.centroid = centroidOf(geometry, a.region);
    if (a.type == AuxiliaryLight::Type::Directional)
      m.position = m.centroid - normalized(a.direction) * kDirectionalMarkerDistance;
    else
      m.position = a.position;
    out.push_back(std::move(m));
  }
  return out;
}

int markerAt(const Document& document, const ViewState& view, const std::vector<LightMarker>& markers, Vec2 pixel,
             double radiusPixels) {
  if (!document.open) return -1;
  const Camera camera = workingCamera(document, view);
  const Projector projector(camera, view.viewport.width, view.viewport.height);
  int best = -1;
  double bestDistance = radiusPixels;
  for (const LightMarker& m : markers) {
    Vec2 at;
    bool edge = false;
    if (!markerPixel(projector, m, at, edge)) continue;  // grabbed where it is drawn, edge indicators too
    const double d = norm(at - pixel);
    if (d <= bestDistance) {
      bestDistance = d;
      best = m.index;
    }
  }
  return best;
}

void dragLightTo(AppState& state, int index, Vec2 pixel, const std::string& mergeKey) {
  const Document& document = state.document;
  const auto markers = lightMarkers(document);
  const LightMarker* marker = nullptr;
  for (const auto& m : markers)
    if (m.index == index) marker = &m;
  if (!marker) throw ParameterError("light " + std::to_string(index + 1) + " cannot be moved (its region is empty)");
  const Camera camera = workingCamera(document, state.view);
  const Projector projector(camera, state.view.viewport.width, state.view.viewport.height);
  const Projector::Ray ray = projector.rayThrough(pixel);
  // The plane through the light, facing the viewer.
  const Vec3 f = camera.forward();
  const double along = dot(ray.direction, f);
  if (std::abs(along) < 1e-9) return;
  const double t = dot(marker->position - ray.origin, f) / along;
  if (!(t > 0)) return;
  const Vec3 p = ray.origin + ray.direction * t;

  Scene next = document.scene();
  SceneLight& light = next.lights.auxiliary[index];
  const MeshTransform& transform = document.session->mesh().transform;
  if (light.type == AuxiliaryLight::Type::Directional) {
    const Vec3 d = normalized(marker->centroid - p);
    if (squaredNorm(d) == 0) return;
    light.direction = d;
  } else {
    light.position = transform.toModel(p);
    // A spot aimed by hand keeps aiming at its region while it moves.
    if (light.type == AuxiliaryLight::Type::Spot && squaredNorm(light.direction) > 0)
      light.direction = normalized(marker->centroid - p);
  }
  const std::string name = light.name.empty() ? "light " + std::to_string(index + 1) : light.name;
  commit(state, "Move " + name, next, mergeKey);
}

}  // namespace photic::gui

#include "photic/scene/picking.h"

#include <cmath>
#include <string>

#include "photic/core/Camera.h"
#include "photic/core/error.h"
#include "photic/visibility/visibility.h"

namespace photic {

namespace {
void checkViewport(Viewport v) {
  if (v.width < 1 || v.height < 1)
    throw ParameterError("viewport must be at least 1x1 pixels (got " + std::to_string(v.width) + "x" +
                         std::to_string(v.height) + ")");
}

Camera viewCamera(RenderSession& session, const Scene& scene) {
  session.prepare(scene);
  return resolveCamera(scene.camera, session.mesh().transform);
}
}  // namespace

std::optional<SurfacePoint> pickSurface(RenderSession& session, const Scene& scene, Viewport viewport, Vec2 pixel) {
  checkViewport(viewport);
  const Camera camera = viewCamera(session, scene);
  const Projector::Ray ray = Projector(camera, viewport.width, viewport.height).rayThrough(pixel);
  const auto hit = session.occlusion().intersect(ray.origin, ray.direction);
  if (!hit) return std::nullopt;
  return SurfacePoint{hit->face, hit->barycentric};
}

std::vector<int> brushVertices(RenderSession& session, const Scene& scene, Viewport viewport, Vec2 pixel,
                               double radiusPixels) {
  checkViewport(viewport);
  if (!(radiusPixels >= 0) || !std::isfinite(radiusPixels))
    throw ParameterError("brush radius must be a finite number of pixels >= 0");
  const Camera camera = viewCamera(session, scene);
  const Projector projector(camera, viewport.width, viewport.height);
  const Geometry& geometry = session.geometry();
  const auto& P = geometry.mesh().positions;
  const auto& N = geometry.vertexNormals();
  const auto& topo = geometry.topology();
  std::vector<int> candidates;
  std::vector<LineVertex> points;
  const double r2 = radiusPixels * radiusPixels;
  for (std::size_t v = 0; v < P.size(); ++v) {
    if (projector.depth(P[v]) <= 0 || dot(N[v], camera.toViewer(P[v])) <= 0) continue;
    const Vec2 q = projector.toPixel(P[v]);
    const double dx = q.x - pixel.x, dy = q.y - pixel.y;
    if (dx * dx + dy * dy > r2) continue;
    candidates.push_back(int(v));
    const int start = topo.vertexFaceStart[v];
    const int face = start < topo.vertexFaceStart[v + 1] ? topo.vertexFaces[start] : -1;
    points.push_back({P[v], N[v], 0.0, face});
  }
  // The lines' own visibility test (visibility.h), so the brush paints what
  // the drawing shows.
  SurfaceTest test;
  test.lift = scene.visibility.offset;
  test.fallbackEdgeLength = geometry.meanEdgeLength();
  std::vector<std::uint8_t> visible(points.size());
  session.occlusion().visible(points, camera, test, visible);
  std::vector<int> out;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (visible[i]) out.push_back(candidates[i]);
  return out;
}

Vec2 regionCentroidPixel(RenderSession& session, const Scene& scene, Viewport viewport, const std::vector<int>& region) {
  checkViewport(viewport);
  if (region.empty()) throw ParameterError("region is empty");
  const Camera camera = viewCamera(session, scene);
  const Geometry& geometry = session.geometry();
  const auto& P = geometry.mesh().positions;
  const auto& A = geometry.vertexAreas();
  Vec3 c{0, 0, 0};
  double total = 0;
  for (int v : region) {
    if (v < 0 || std::size_t(v) >= P.size()) throw ParameterError("region vertex " + std::to_string(v) + " out of range");
    c = c + A[v] * P[v];
    total += A[v];
  }
  return Projector(camera, viewport.width, viewport.height).toPixel((1.0 / total) * c);
}

}  // namespace photic

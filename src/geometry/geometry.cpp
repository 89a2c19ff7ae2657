// Geometry: lazily computed, cached per-mesh quantities (SPEC 1.4).
#include "photic/geometry/Geometry.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "../core/parallel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <list>
#include <mutex>

#include "geometry_internal.h"

namespace photic {

// A cache slot computed at most once. The atomic flag is the fast path: every
// per-frame accessor call costs one acquire load, not a call_once.
struct Once {
  std::once_flag flag;
  std::atomic<bool> done{false};
  template <class F>
  void operator()(F&& compute) {
    if (done.load(std::memory_order_acquire)) return;
    std::call_once(flag, [&] {
      compute();
      done.store(true, std::memory_order_release);
    });
  }
};

struct Geometry::Cache {
  Once topologyOnce, faceOnce, rawNormalOnce, normalOnce, frameOnce, areaOnce, curvatureAreaOnce, gradientOnce, boundsOnce,
      curvatureOnce, curvatureDerivativeOnce, featureOnce;
  MeshTopology topology;
  std::vector<Vec3> faceNormals;
  std::vector<double> faceAreas;
  std::vector<Vec3> rawNormals, normals;
  TangentFrames frames;
  std::vector<std::array<double, 3>> cornerAreas, curvatureCornerAreas;
  std::vector<double> vertexAreas, curvatureVertexAreas;
  VertexGradientOperator gradient;
  Curvatures curvatures;
  CurvatureDerivatives curvatureDerivatives;
  double meanEdge = 0, radius = 0, featureSize = 0;
  Vec3 center;
  // Crease edges per angle asked for (creaseEdges); a list so references stay.
  std::mutex creaseMutex;
  std::list<std::pair<double, std::vector<int>>> creaseEdges;
  // Geometry images per resolution (geometryImage), likewise.
  std::mutex imageMutex;
  std::list<GeometryImage> images;
};

Geometry::Geometry(TriMesh mesh, GeometryOptions options)
    : mesh_(std::move(mesh)), options_(options), cache_(std::make_unique<Cache>()) {}
Geometry::~Geometry() = default;

const MeshTopology& Geometry::topology() const {
  cache_->topologyOnce([&] { cache_->topology = detail::buildTopology(mesh_); });
  return cache_->topology;
}

using detail::parallelFor;

const std::vector<Vec3>& Geometry::faceNormals() const {
  cache_->faceOnce([&] {
    const auto& P = mesh_.positions;
    cache_->faceNormals.resize(mesh_.faces.size());
    cache_->faceAreas.resize(mesh_.faces.size());
    parallelFor(mesh_.faces.size(), 2048, [&](std::size_t f) {
      const auto& t = mesh_.faces[f];
      const Vec3 c = cross(P[t[1]] - P[t[0]], P[t[2]] - P[t[0]]);
      const double n = norm(c);
      cache_->faceNormals[f] = n > 0 ? c / n : Vec3{};
      cache_->faceAreas[f] = 0.5 * n;
    });
  });
  return cache_->faceNormals;
}

const std::vector<double>& Geometry::faceAreas() const {
  faceNormals();
  return cache_->faceAreas;
}

const std::vector<Vec3>& Geometry::rawVertexNormals() const {
  cache_->rawNormalOnce([&] {
    const auto& topo = topology();
    const auto& P = mesh_.positions;
    auto& N = cache_->rawNormals;
    N.assign(P.size(), Vec3{});
    // Max (1999): each face contributes its normal scaled by sin(angle)/(|e1||e2|),
    // i.e. cross(e1, e2)/(|e1|²|e2|²); the result is exact on a sphere.
    parallelFor(P.size(), 2048, [&](std::size_t v) {
      Vec3 sum;
      for (int k = topo.vertexFaceStart[v]; k < topo.vertexFaceStart[v + 1]; ++k) {
        const auto& t = mesh_.faces[topo.vertexFaces[k]];
        const int i = t[0] == int(v) ? 0 : (t[1] == int(v) ? 1 : 2);
        const Vec3 e1 = P[t[(i + 1) % 3]] - P[v], e2 = P[t[(i + 2) % 3]] - P[v];
        const double l = squaredNorm(e1) * squaredNorm(e2);
        if (l > 0) sum += cross(e1, e2) / l;
      }
      N[v] = normalized(sum);
    });
  });
  return cache_->rawNormals;
}

const std::vector<Vec3>& Geometry::vertexNormals() const {
  if (!options_.smoothNormals) return rawVertexNormals();
  cache_->normalOnce([&] {
    const double r = options_.smoothingRadius > 0 ? options_.smoothingRadius : defaultSmoothingRadius();
    cache_->normals = detail::bilateralSmoothNormals(mesh_, topology(), rawVertexNormals(), r);
  });
  return cache_->normals;
}

const TangentFrames& Geometry::tangentFrames() const {
  cache_->frameOnce([&] {
    const auto& N = vertexNormals();
    const auto& topo = topology();
    const auto& P = mesh_.positions;
    auto& F = cache_->frames;
    F.u.resize(P.size());
    F.w.resize(P.size());
    parallelFor(P.size(), 2048, [&](std::size_t v) {
      // u: the first neighbour's direction projected into the tangent plane
      // (any choice works; this one is deterministic and well conditioned).
      Vec3 u;
      const int k0 = topo.vertexNeighborStart[v];
      if (k0 < topo.vertexNeighborStart[v + 1]) {
        const Vec3 e = P[topo.vertexNeighbors[k0]] - P[v];
        u = normalized(e - dot(e, N[v]) * N[v]);
      }
      if (squaredNorm(u) == 0) {
        const Vec3 a = std::abs(N[v].x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
        u = normalized(a - dot(a, N[v]) * N[v]);
      }
      F.u[v] = u;
      F.w[v] = cross(N[v], u);
    });
  });
  return cache_->frames;
}

namespace {
// Per-corner areas from `split` and their sums per vertex.
template <class Split>
void cornerAndVertexAreas(const TriMesh& mesh, const MeshTopology& topo, Split split,
                          std::vector<std::array<double, 3>>& corner, std::vector<double>& vertex) {
  const auto& P = mesh.positions;
  corner.resize(mesh.faces.size());
  parallelFor(mesh.faces.size(), 2048, [&](std::size_t f) {
    corner[f] = split(P[mesh.faces[f][0]], P[mesh.faces[f][1]], P[mesh.faces[f][2]]);
  });
  vertex.assign(P.size(), 0.0);
  parallelFor(P.size(), 2048, [&](std::size_t v) {
    double a = 0;
    for (int k = topo.vertexFaceStart[v]; k < topo.vertexFaceStart[v + 1]; ++k) {
      const int f = topo.vertexFaces[k];
      const auto& t = mesh.faces[f];
      a += corner[f][t[0] == int(v) ? 0 : (t[1] == int(v) ? 1 : 2)];
    }
    vertex[v] = a;
  });
}
}  // namespace

const std::vector<std::array<double, 3>>& Geometry::cornerAreas() const {
  cache_->areaOnce([&] {
    cornerAndVertexAreas(mesh_, topology(), detail::mixedVoronoiCornerAreas, cache_->cornerAreas,
                         cache_->vertexAreas);
  });
  return cache_->cornerAreas;
}

const std::vector<double>& Geometry::vertexAreas() const {
  cornerAreas();
  return cache_->vertexAreas;
}

const std::vector<std::array<double, 3>>& Geometry::curvatureCornerAreas() const {
  cache_->curvatureAreaOnce([&] {
    cornerAndVertexAreas(mesh_, topology(), detail::nearestCornerAreas, cache_->curvatureCornerAreas,
                         cache_->curvatureVertexAreas);
  });
  return cache_->curvatureCornerAreas;
}

const std::vector<double>& Geometry::curvatureVertexAreas() const {
  curvatureCornerAreas();
  return cache_->curvatureVertexAreas;
}

const VertexGradientOperator& Geometry::vertexGradient() const {
  cache_->gradientOnce([&] {
    cache_->gradient = detail::buildVertexGradientOperator(mesh_, topology(), faceNormals(), faceAreas(),
                                                           vertexNormals(), tangentFrames(), cornerAreas(),
                                                           vertexAreas());
  });
  return cache_->gradient;
}

const Curvatures& Geometry::curvatures() const {
  cache_->curvatureOnce([&] {
    cache_->curvatures = detail::estimateCurvatures(mesh_, topology(), faceNormals(), vertexNormals(),
                                                    tangentFrames(), curvatureCornerAreas(),
                                                    curvatureVertexAreas());
    if (options_.curvatureSmoothing > 0)
      cache_->curvatures = smoothCurvatures(*this, cache_->curvatures, options_.curvatureSmoothing);
  });
  return cache_->curvatures;
}

const CurvatureDerivatives& Geometry::curvatureDerivatives() const {
  cache_->curvatureDerivativeOnce([&] {
    cache_->curvatureDerivatives = detail::estimateCurvatureDerivatives(
        mesh_, topology(), faceNormals(), vertexNormals(), tangentFrames(), curvatureCornerAreas(),
        curvatureVertexAreas(), curvatures());
  });
  return cache_->curvatureDerivatives;
}

namespace {
void computeBounds(const TriMesh& mesh, const MeshTopology& topo, double& meanEdge, double& radius, Vec3& center) {
  const auto& P = mesh.positions;
  if (P.empty()) return;
  Vec3 lo = P[0], hi = P[0];
  for (const Vec3& p : P)
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  center = 0.5 * (lo + hi);
  double r2 = 0;
  for (const Vec3& p : P) r2 = std::max(r2, squaredNorm(p - center));
  radius = std::sqrt(r2);
  double sum = 0;
  for (const auto& e : topo.edgeVertices) sum += norm(P[e[1]] - P[e[0]]);
  meanEdge = topo.edgeVertices.empty() ? 0 : sum / double(topo.edgeVertices.size());
}
}  // namespace

double Geometry::meanEdgeLength() const {
  cache_->boundsOnce([&] { computeBounds(mesh_, topology(), cache_->meanEdge, cache_->radius, cache_->center); });
  return cache_->meanEdge;
}
double Geometry::boundingRadius() const {
  meanEdgeLength();
  return cache_->radius;
}
Vec3 Geometry::boundingCenter() const {
  meanEdgeLength();
  return cache_->center;
}
double Geometry::defaultSmoothingRadius() const { return 2.0 * meanEdgeLength(); }
const std::vector<int>& Geometry::creaseEdges(double dihedralDegrees) const {
  std::lock_guard<std::mutex> lock(cache_->creaseMutex);
  for (const auto& [degrees, edges] : cache_->creaseEdges)
    if (degrees == dihedralDegrees) return edges;
  const auto& topo = topology();
  const auto& FN = faceNormals();
  const double cosine = std::cos(dihedralDegrees * M_PI / 180);
  std::vector<std::uint8_t> marked(topo.edgeCount());
  parallelFor(topo.edgeCount(), 8192, [&](std::size_t e) {
    const auto& f = topo.edgeFaces[e];
    marked[e] = f[1] >= 0 && squaredNorm(FN[f[0]]) > 0 && squaredNorm(FN[f[1]]) > 0 &&
                dot(FN[f[0]], FN[f[1]]) < cosine;
  });
  std::vector<int> edges;
  for (std::size_t e = 0; e < marked.size(); ++e)
    if (marked[e]) edges.push_back(int(e));
  return cache_->creaseEdges.emplace_back(dihedralDegrees, std::move(edges)).second;
}

const GeometryImage& Geometry::geometryImage(int resolution) const {
  GeometryImageOptions options;
  options.resolution = resolution > 0 ? resolution : automaticGeometryImageResolution(vertexCount());
  std::lock_guard<std::mutex> lock(cache_->imageMutex);
  for (const GeometryImage& image : cache_->images)
    if (image.resolution == options.resolution) return image;
  // Isolated, so a thread waiting in the build's parallel loop takes no
  // outside task that could ask for an image and find the mutex held by itself.
  GeometryImage image = tbb::this_task_arena::isolate(
      [&] { return photic::geometryImage(mesh_, topology(), faceNormals(), vertexNormals(), options); });
  return cache_->images.emplace_back(std::move(image));
}

double Geometry::featureSize() const {
  cache_->featureOnce([&] { cache_->featureSize = rtscFeatureSize(curvatures(), boundingRadius()); });
  return cache_->featureSize;
}

}  // namespace photic

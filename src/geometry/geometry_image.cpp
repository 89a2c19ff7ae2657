// The geometry image (SPEC §1.6, docs/geometry-images.md): disk charts, each
// grown by a margin, flattened by LSCM, scaled to a common texel size and
// rasterised onto its own grid of texels.
#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "../core/parallel.h"
#include "geometry_image_internal.h"
#include "photic/geometry/geometry_image.h"

namespace photic {

int automaticGeometryImageResolution(std::size_t vertexCount) {
  const double n = 3 * std::sqrt(double(vertexCount));
  return int(std::clamp(std::lround(n), 128L, 2048L));
}

namespace {

double cross2(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// The chart's own faces, then `rings` rings of faces around them: each ring
// the faces that share a vertex with the set so far, taken in ascending
// order, in passes until none more may join (a face the disk rule turns away
// may join once a neighbour has, sharing two edges then).
std::vector<int> grownChart(detail::DiskGrower& grower, const std::vector<int>& own, int rings) {
  grower.clear();
  for (int f : own) grower.add(f);
  for (int ring = 0; ring < rings; ++ring) {
    const std::vector<int> candidates = grower.touchingFaces();
    for (bool joined = true; joined;) {
      joined = false;
      for (int f : candidates)
        if (!grower.contains(f) && grower.canJoin(f)) {
          grower.add(f);
          joined = true;
        }
    }
  }
  return grower.faces();
}

// Fills the texels whose centres lie in triangle `tri` (texel coordinates
// `t`) that no earlier triangle took. Barycentrics are clamped to [0, 1] and
// renormalised, so a centre on an edge lies on the face exactly.
template <class Write>
void rasterise(GeometryImageChart& chart, const Vec2 (&t)[3], Write&& write) {
  const double area = cross2(t[1] - t[0], t[2] - t[0]);
  if (!(std::abs(area) > 0)) return;
  const double lo[2] = {std::min({t[0].x, t[1].x, t[2].x}), std::min({t[0].y, t[1].y, t[2].y})};
  const double hi[2] = {std::max({t[0].x, t[1].x, t[2].x}), std::max({t[0].y, t[1].y, t[2].y})};
  const int x0 = std::max(0, int(std::ceil(lo[0] - 0.5))), x1 = std::min(chart.width - 1, int(std::floor(hi[0] - 0.5)));
  const int y0 = std::max(0, int(std::ceil(lo[1] - 0.5))), y1 = std::min(chart.height - 1, int(std::floor(hi[1] - 0.5)));
  constexpr double kEdge = 1e-12;  // centres on a shared edge go to the first face
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const std::size_t texel = std::size_t(y) * chart.width + x;
      if (chart.face[texel] >= 0) continue;
      const Vec2 c{x + 0.5, y + 0.5};
      double b[3] = {cross2(t[1] - c, t[2] - c) / area, cross2(t[2] - c, t[0] - c) / area, 0};
      b[2] = 1 - b[0] - b[1];
      if (b[0] < -kEdge || b[1] < -kEdge || b[2] < -kEdge) continue;
      for (double& w : b) w = std::clamp(w, 0.0, 1.0);
      const double sum = b[0] + b[1] + b[2];
      write(texel, Vec3{b[0] / sum, b[1] / sum, b[2] / sum});
    }
}

struct ChartInput {
  const TriMesh& mesh;
  const std::vector<Vec3>& faceNormals;
  const std::vector<Vec3>& vertexNormals;
  double texelSize;
  int marginRings;
};

// A chart with its margin, flattened: the grown faces (own first), their
// local mesh, the map and per face the 3D and uv areas.
struct FlatChart {
  std::vector<int> faces;
  std::size_t ownCount = 0;
  detail::LocalMesh local;
  std::vector<Vec2> uv;
  std::vector<double> area3, areaUv;
  double ownArea3 = 0, ownAreaUv = 0;
};

// The margin's weight in the conformal energy. At full weight a margin that
// reaches a sharp feature (a cone point's curvature spreads into the map
// around it) bent the chart's own faces: one bunny chart whose own map
// stretched area at most 2.4 times went to 22 with its margin. At 0.1 the
// own faces keep their own map and the margin follows it; with the split
// bound below, bunny charts 97 → 75 and no face of ≥ 4 texels goes unsampled.
constexpr double kMarginWeight = 0.1;

// Empty uv: the solver gave no map (the system of a disk chart is positive
// definite, so only rounding could cause it).
FlatChart flatten(const ChartInput& in, detail::DiskGrower& grower, const std::vector<int>& own) {
  const auto& P = in.mesh.positions;
  FlatChart flat;
  flat.faces = grownChart(grower, own, in.marginRings);
  flat.ownCount = own.size();
  flat.local = detail::localMesh(in.mesh, flat.faces);
  flat.uv = detail::conformalMap(P, flat.local, flat.ownCount, kMarginWeight);
  if (!std::all_of(flat.uv.begin(), flat.uv.end(), [](Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); })) {
    flat.uv.clear();
    return flat;
  }
  for (std::size_t k = 0; k < flat.faces.size(); ++k) {
    const auto& c = in.mesh.faces[flat.faces[k]];
    const auto& t = flat.local.triangles[k];
    flat.area3.push_back(0.5 * norm(cross(P[c[1]] - P[c[0]], P[c[2]] - P[c[0]])));
    flat.areaUv.push_back(0.5 * cross2(flat.uv[t[1]] - flat.uv[t[0]], flat.uv[t[2]] - flat.uv[t[0]]));
    if (k < flat.ownCount) {
      flat.ownArea3 += flat.area3.back();
      flat.ownAreaUv += flat.areaUv.back();
    }
  }
  return flat;
}

// Whether some own face's 3D-to-uv area ratio exceeds kMaxAreaStretch times
// the own faces' together (a folded face always does): at the common texel
// size that face would get under a third of the texels its area asks for
// (σ over 1.7 texel sizes), and a face of 4 texels could miss every centre.
constexpr double kMaxAreaStretch = 3;
bool overstretched(const FlatChart& flat) {
  for (std::size_t k = 0; k < flat.ownCount; ++k)
    if (!(flat.areaUv[k] > 0) || flat.area3[k] * flat.ownAreaUv > kMaxAreaStretch * flat.ownArea3 * flat.areaUv[k])
      return true;
  return false;
}

// The grid of a flattened chart: uv scaled so the own faces' uv area, in
// texels, equals their 3D area over texelSize², then rasterised.
GeometryImageChart resample(const ChartInput& in, FlatChart& flat, std::vector<int> own) {
  const auto& P = in.mesh.positions;
  GeometryImageChart chart;
  chart.faces = std::move(own);
  if (flat.uv.empty()) return chart;
  const auto& local = flat.local;
  std::vector<Vec2>& uv = flat.uv;
  const double scale =
      flat.ownAreaUv > 0 ? std::sqrt(flat.ownArea3 / flat.ownAreaUv) / in.texelSize : 1 / in.texelSize;
  Vec2 lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
  for (const Vec2& p : uv) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  for (Vec2& p : uv) p = scale * (p - lo);

  // σ per vertex: sqrt(3D area / texel area) over the grown chart's faces at
  // it, so the texels' σ varies smoothly (a per-face σ would jump at every edge).
  std::vector<double> vertexArea3(uv.size(), 0), vertexAreaUv(uv.size(), 0);
  for (std::size_t k = 0; k < flat.faces.size(); ++k)
    for (int v : local.triangles[k]) {
      vertexArea3[v] += flat.area3[k];
      vertexAreaUv[v] += std::abs(flat.areaUv[k]) * scale * scale;
    }
  std::vector<double> sigma(uv.size());
  for (std::size_t v = 0; v < uv.size(); ++v)
    sigma[v] = vertexAreaUv[v] > 0 ? std::sqrt(vertexArea3[v] / vertexAreaUv[v]) : in.texelSize;

  chart.width = std::max(1, int(std::ceil(scale * (hi.x - lo.x))));
  chart.height = std::max(1, int(std::ceil(scale * (hi.y - lo.y))));
  const std::size_t texels = std::size_t(chart.width) * chart.height;
  chart.position.assign(texels, Vec3{});
  chart.normal.assign(texels, Vec3{});
  chart.scale.assign(texels, 0.0f);
  chart.face.assign(texels, -1);
  chart.barycentric.assign(texels, Vec3{});
  chart.own.assign(texels, 0);
  // Own faces first, so a centre on the chart's boundary belongs to the chart.
  for (std::size_t k = 0; k < flat.faces.size(); ++k) {
    const auto& t = local.triangles[k];
    const int f = flat.faces[k];
    const auto& c = in.mesh.faces[f];
    const Vec2 corners[3] = {uv[t[0]], uv[t[1]], uv[t[2]]};
    const bool owned = k < flat.ownCount;
    rasterise(chart, corners, [&](std::size_t texel, Vec3 b) {
      chart.face[texel] = f;
      chart.barycentric[texel] = b;
      chart.own[texel] = owned;
      chart.position[texel] = b.x * P[c[0]] + b.y * P[c[1]] + b.z * P[c[2]];
      const Vec3 n = b.x * in.vertexNormals[c[0]] + b.y * in.vertexNormals[c[1]] + b.z * in.vertexNormals[c[2]];
      chart.normal[texel] = squaredNorm(n) > 0 ? normalized(n) : in.faceNormals[f];
      chart.scale[texel] = float(b.x * sigma[t[0]] + b.y * sigma[t[1]] + b.z * sigma[t[2]]);
    });
  }
  return chart;
}

// The grids of one chart of diskCharts. The normal cone bounds a chart's
// curvature only on average, so a chart whose flattened map, margin
// included, is overstretched is halved across u (the direction of the pinned diameter,
// its long axis) and each piece flattened again, down to kMinSplitFaces.
constexpr std::size_t kMinSplitFaces = 32;
std::vector<GeometryImageChart> chartGrids(const ChartInput& in, detail::DiskGrower& grower, std::vector<int> cone) {
  std::vector<GeometryImageChart> grids;
  std::vector<std::vector<int>> work;
  work.push_back(std::move(cone));
  while (!work.empty()) {
    std::vector<int> part = std::move(work.back());
    work.pop_back();
    FlatChart flat = flatten(in, grower, part);
    if (part.size() >= kMinSplitFaces && !flat.uv.empty() && overstretched(flat)) {
      std::vector<double> u(part.size());
      for (std::size_t k = 0; k < part.size(); ++k)
        for (int v : flat.local.triangles[k]) u[k] += flat.uv[v].x;
      std::vector<std::vector<int>> pieces = detail::halveChart(grower, part, u);
      // Last in, first out: the first piece is flattened next.
      for (auto it = pieces.rbegin(); it != pieces.rend(); ++it) work.push_back(std::move(*it));
      continue;
    }
    grids.push_back(resample(in, flat, std::move(part)));
  }
  return grids;
}

}  // namespace

GeometryImage geometryImage(const TriMesh& mesh, const MeshTopology& topology, const std::vector<Vec3>& faceNormals,
                            const std::vector<Vec3>& vertexNormals, const GeometryImageOptions& options) {
  GeometryImage image;
  image.resolution =
      options.resolution > 0 ? options.resolution : automaticGeometryImageResolution(mesh.positions.size());
  if (mesh.faces.empty()) return image;
  // One grower per thread (clear() resets only what a set touched); every
  // parallel iteration below writes its own slot and works alone, so the
  // image is the same for any thread count.
  tbb::enumerable_thread_specific<detail::DiskGrower> growers(mesh, topology);
  const std::vector<int> cut = diskCharts(mesh, topology, faceNormals, options.maxNormalDeviationDegrees);
  std::vector<std::vector<int>> cones(1 + *std::max_element(cut.begin(), cut.end()));
  for (int f = 0; f < int(mesh.faces.size()); ++f) cones[cut[f]].push_back(f);

  double total = 0;
  for (const auto& c : mesh.faces)
    total += 0.5 * norm(cross(mesh.positions[c[1]] - mesh.positions[c[0]], mesh.positions[c[2]] - mesh.positions[c[0]]));
  image.texelSize = std::sqrt(total / (double(image.resolution) * image.resolution));
  // A zero-area mesh still gets a unit texel, so the grids stay finite.
  if (!(image.texelSize > 0)) image.texelSize = 1;

  const ChartInput input{mesh, faceNormals, vertexNormals, image.texelSize, options.marginRings};
  std::vector<std::vector<GeometryImageChart>> grids(cones.size());
  detail::parallelFor(cones.size(), 1, [&](std::size_t c) {
    grids[c] = chartGrids(input, growers.local(), std::move(cones[c]));
  });
  image.faceChart.assign(mesh.faces.size(), -1);
  for (auto& list : grids)
    for (GeometryImageChart& chart : list) {
      for (int f : chart.faces) image.faceChart[f] = int(image.charts.size());
      image.charts.push_back(std::move(chart));
    }
  return image;
}

}  // namespace photic

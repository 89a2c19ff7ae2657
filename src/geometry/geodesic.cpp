#include "photic/geometry/geodesic.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>

#include "photic/core/error.h"
#include "photic/geometry/Geometry.h"

namespace photic {

std::vector<double> geodesicDistances(const Geometry& geometry, const SurfacePoint& source, double maxDistance) {
  const auto& mesh = geometry.mesh();
  if (source.face < 0 || std::size_t(source.face) >= mesh.faces.size())
    throw ParameterError("surface point: face " + std::to_string(source.face) + " out of range (the mesh has " +
                         std::to_string(mesh.faces.size()) + " faces)");
  const auto& P = mesh.positions;
  const auto& topo = geometry.topology();
  const auto& f = mesh.faces[std::size_t(source.face)];
  const Vec3 b = source.barycentric;
  const Vec3 p = b.x * P[f[0]] + b.y * P[f[1]] + b.z * P[f[2]];

  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(P.size(), kInf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  // The source lies inside its face: its corners are reached straight across it.
  for (int k = 0; k < 3; ++k) {
    const double d = norm(P[f[k]] - p);
    if (d < dist[f[k]]) {
      dist[f[k]] = d;
      queue.push({d, f[k]});
    }
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v] || d > maxDistance) continue;
    for (int i = topo.vertexNeighborStart[v]; i < topo.vertexNeighborStart[v + 1]; ++i) {
      const int w = topo.vertexNeighbors[i];
      const double dw = d + norm(P[w] - P[v]);
      if (dw < dist[w]) {
        dist[w] = dw;
        queue.push({dw, w});
      }
    }
  }
  for (double& d : dist)
    if (d > maxDistance) d = kInf;
  return dist;
}

std::vector<int> geodesicDisc(const Geometry& geometry, const SurfacePoint& center, double radius) {
  if (!(radius >= 0) || !std::isfinite(radius))
    throw ParameterError("geodesic disc: radius must be a finite number >= 0");
  const std::vector<double> dist = geodesicDistances(geometry, center, radius);
  std::vector<int> region;
  for (std::size_t v = 0; v < dist.size(); ++v)
    if (std::isfinite(dist[v])) region.push_back(int(v));
  if (region.empty()) {
    // A radius smaller than the distance to every corner: the nearest one.
    const auto& f = geometry.mesh().faces[std::size_t(center.face)];
    const Vec3 b = center.barycentric;
    const int k = b.x >= b.y && b.x >= b.z ? 0 : (b.y >= b.z ? 1 : 2);
    region.push_back(f[k]);
  }
  return region;
}

std::vector<int> growRegion(const Geometry& geometry, const std::vector<int>& region, int rings) {
  const std::size_t V = geometry.vertexCount();
  std::vector<std::uint8_t> in(V, 0);
  for (int v : region) {
    if (v < 0 || std::size_t(v) >= V)
      throw ParameterError("region vertex " + std::to_string(v) + " out of range (the mesh has " + std::to_string(V) +
                           " vertices)");
    in[v] = 1;
  }
  const auto& topo = geometry.topology();
  // One ring at a time: growing adds every neighbour of the region, shrinking
  // removes every region vertex that has a neighbour outside it.
  const bool grow = rings > 0;
  for (int r = 0; r < std::abs(rings); ++r) {
    std::vector<std::uint8_t> next = in;
    for (std::size_t v = 0; v < V; ++v) {
      if (bool(in[v]) == grow) continue;
      for (int i = topo.vertexNeighborStart[v]; i < topo.vertexNeighborStart[v + 1]; ++i)
        if (bool(in[topo.vertexNeighbors[i]]) == grow) {
          next[v] = grow;
          break;
        }
    }
    in.swap(next);
  }
  std::vector<int> out;
  for (std::size_t v = 0; v < V; ++v)
    if (in[v]) out.push_back(int(v));
  return out;
}

}  // namespace photic

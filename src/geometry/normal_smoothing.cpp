// Bilateral filtering of the normal field (SPEC 1.5), done once per mesh.
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "geometry_internal.h"

namespace photic::detail {

namespace {
// Vertices within `radius` of v, grown through mesh edges (a geodesic-like
// ball: it does not jump across thin gaps the way a Euclidean search would).
void ballNeighbourhood(const TriMesh& mesh, const MeshTopology& topo, int v, double radius, std::vector<int>& out,
                       std::vector<int>& stamp, int mark) {
  out.clear();
  out.push_back(v);
  stamp[v] = mark;
  const Vec3 c = mesh.positions[v];
  const double r2 = radius * radius;
  for (std::size_t head = 0; head < out.size(); ++head) {
    const int a = out[head];
    for (int k = topo.vertexNeighborStart[a]; k < topo.vertexNeighborStart[a + 1]; ++k) {
      const int b = topo.vertexNeighbors[k];
      if (stamp[b] == mark) continue;
      stamp[b] = mark;
      if (squaredNorm(mesh.positions[b] - c) <= r2) out.push_back(b);
    }
  }
}

double rho(Vec3 nv, Vec3 np, double dist) {
  if (!(dist > 0)) return 0;
  return std::acos(std::min(1.0, std::abs(dot(nv, np)))) / dist;
}
}  // namespace

std::vector<Vec3> bilateralSmoothNormals(const TriMesh& mesh, const MeshTopology& topo,
                                         const std::vector<Vec3>& normals, double radius) {
  const int V = int(mesh.positions.size());
  const double sigmaC = radius / 2;
  // σ_s: SPEC 1.5 takes the spread of ρ around a smooth point the user picks.
  // W_s is centred at ρ = 0, so the spread is measured about 0 (root mean
  // square): on a smooth patch of curvature κ every ρ is ≈ κ, and a spread
  // about the mean would be ≈ 0 and reject the whole neighbourhood. Without a
  // pick we take the median over all vertices of the per-neighbourhood RMS:
  // most of a surface is smooth, so the median is a smooth point's value and
  // features (large ρ) stay out of it.
  std::vector<double> spread(V, 0.0);
  // One visit-stamp array per thread; marks v (first pass) and V + v (second) never repeat.
  tbb::enumerable_thread_specific<std::vector<int>> stamps([V] { return std::vector<int>(V, -1); });
  tbb::parallel_for(tbb::blocked_range<int>(0, V, 256), [&](const tbb::blocked_range<int>& r) {
    std::vector<int> ball;
    auto& stamp = stamps.local();
    for (int v = r.begin(); v < r.end(); ++v) {
      ballNeighbourhood(mesh, topo, v, radius, ball, stamp, v);
      double s2 = 0;
      int n = 0;
      for (int p : ball) {
        if (p == v) continue;
        const double x = rho(normals[v], normals[p], norm(mesh.positions[p] - mesh.positions[v]));
        s2 += x * x;
        ++n;
      }
      spread[v] = n > 0 ? std::sqrt(s2 / n) : 0;
    }
  });
  std::vector<double> sorted = spread;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  double sigmaS = sorted.empty() ? 0 : sorted[sorted.size() / 2];
  if (!(sigmaS > 0)) sigmaS = 1.0 / radius;  // perfectly flat or regular: any positive scale

  std::vector<Vec3> out(V);
  tbb::parallel_for(tbb::blocked_range<int>(0, V, 256), [&](const tbb::blocked_range<int>& r) {
    std::vector<int> ball;
    auto& stamp = stamps.local();
    for (int v = r.begin(); v < r.end(); ++v) {
      ballNeighbourhood(mesh, topo, v, radius, ball, stamp, V + v);
      Vec3 sum;
      for (int p : ball) {
        const double d = norm(mesh.positions[p] - mesh.positions[v]);
        const double x = rho(normals[v], normals[p], d);
        const double wc = std::exp(-d * d / (2 * sigmaC * sigmaC));
        const double ws = std::exp(-x * x / (2 * sigmaS * sigmaS));
        sum += wc * ws * normals[p];
      }
      const Vec3 n = normalized(sum);
      out[v] = squaredNorm(n) > 0 ? n : normals[v];
    }
  });
  return out;
}

}  // namespace photic::detail

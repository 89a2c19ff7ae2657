// Gaussian smoothing of the per-vertex shape operator (see curvature.h).
//
// Curvature is a second-order quantity and ridges a third-order one (SPEC 1.4
// note, SPEC 2): a little noise in the positions becomes a lot of noise in
// C. rtsc therefore offers to blur the shape operator before differentiating
// it again; this is that blur, over a mesh-connected neighbourhood so that
// sheets that merely pass close by in space do not mix.
#include <tbb/enumerable_thread_specific.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "../core/parallel.h"
#include "geometry_internal.h"

namespace photic {

namespace {
// Principal curvatures k1 >= k2 and directions of [[e, f], [f, g]] in (u, w);
// the same conventions as estimateCurvatures.
void principal(double e, double f, double g, const Vec3& n, const Vec3& u, const Vec3& w, double& k1, double& k2,
               Vec3& d1, Vec3& d2) {
  const double mean = 0.5 * (e + g), half = 0.5 * (e - g), root = std::sqrt(half * half + f * f);
  k1 = mean + root;
  k2 = mean - root;
  double x = f, y = k1 - e;
  if (x * x + y * y < 1e-30) {
    x = k1 - g;
    y = f;
  }
  if (x * x + y * y < 1e-30) {  // umbilic: any direction is principal
    x = 1;
    y = 0;
  }
  d1 = normalized(x * u + y * w);
  d2 = cross(n, d1);
}

// Reused per thread: a visit stamp per vertex (no clearing between vertices)
// and the breadth-first queue.
struct Scratch {
  std::vector<std::uint32_t> stamp;
  std::vector<int> queue;
};
}  // namespace

Curvatures smoothCurvatures(const Geometry& geometry, double sigma) {
  return smoothCurvatures(geometry, geometry.curvatures(), sigma);
}

Curvatures smoothCurvatures(const Geometry& geometry, const Curvatures& K, double sigma) {
  if (!(sigma > 0)) return K;
  const auto& P = geometry.mesh().positions;
  const auto& N = geometry.vertexNormals();
  const auto& frames = geometry.tangentFrames();
  const auto& topo = geometry.topology();
  const auto& area = geometry.vertexAreas();
  const std::size_t V = P.size();
  const double s = sigma * geometry.meanEdgeLength(), reach2 = 9 * s * s, inv2s2 = 1 / (2 * s * s);

  Curvatures out;
  out.e.resize(V);
  out.f.resize(V);
  out.g.resize(V);
  out.k1.resize(V);
  out.k2.resize(V);
  out.d1.resize(V);
  out.d2.resize(V);
  tbb::enumerable_thread_specific<Scratch> scratch;
  detail::parallelFor(V, 256, [&](std::size_t v) {
    Scratch& S = scratch.local();
    if (S.stamp.size() != V) S.stamp.assign(V, std::uint32_t(-1));
    const std::uint32_t mark = std::uint32_t(v);
    const Vec3 n = N[v], uv = frames.u[v], wv = frames.w[v];
    double e = 0, f = 0, g = 0, total = 0;
    S.queue.assign(1, int(v));
    S.stamp[v] = mark;
    // Breadth first through mesh neighbours inside the ball; the visiting
    // order depends only on the mesh, so the sum does too.
    for (std::size_t head = 0; head < S.queue.size(); ++head) {
      const int q = S.queue[head];
      const double d2 = squaredNorm(P[q] - P[v]), facing = dot(n, N[q]);
      if (facing > 0) {
        const double weight = area[q] * std::exp(-d2 * inv2s2) * facing;
        // q's shape operator evaluated on v's axes rotated into q's plane.
        const Vec3 ru = detail::rotateIntoPlane(uv, n, N[q]), rw = detail::rotateIntoPlane(wv, n, N[q]);
        const double x0 = dot(ru, frames.u[q]), x1 = dot(ru, frames.w[q]);
        const double y0 = dot(rw, frames.u[q]), y1 = dot(rw, frames.w[q]);
        auto form = [&](double p0, double p1, double r0, double r1) {
          return p0 * (K.e[q] * r0 + K.f[q] * r1) + p1 * (K.f[q] * r0 + K.g[q] * r1);
        };
        e += weight * form(x0, x1, x0, x1);
        f += weight * form(x0, x1, y0, y1);
        g += weight * form(y0, y1, y0, y1);
        total += weight;
      }
      for (int k = topo.vertexNeighborStart[q]; k < topo.vertexNeighborStart[q + 1]; ++k) {
        const int w = topo.vertexNeighbors[k];
        if (S.stamp[w] == mark || squaredNorm(P[w] - P[v]) > reach2) continue;
        S.stamp[w] = mark;
        S.queue.push_back(w);
      }
    }
    if (total > 0) {
      e /= total;
      f /= total;
      g /= total;
    } else {
      e = K.e[v];
      f = K.f[v];
      g = K.g[v];
    }
    out.e[v] = e;
    out.f[v] = f;
    out.g[v] = g;
    principal(e, f, g, n, uv, wv, out.k1[v], out.k2[v], out.d1[v], out.d2[v]);
  });
  return out;
}

}  // namespace photic

// Taubin's λ|μ smoothing (G. Taubin, "A Signal Processing Approach to Fair
// Surface Design", 1995) for isosurfaces (SPEC §1.7, docs/volumes.md): the
// staircase of thresholded (segmented, uint8) volumes gives curvature noise
// at the voxel scale that the derivative stencils of PELs would amplify. A
// λ > 0 step of the umbrella Laplacian smooths and shrinks; the μ < −λ step
// that follows inflates back, so low frequencies pass and the surface keeps
// its size. Vertices on an open boundary (where the volume's border cuts the
// surface) stay where they are, so the cut does not creep inward.
#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "../core/parallel.h"
#include "photic/volume/isosurface.h"

namespace photic {

namespace {

// Each vertex's distinct neighbours (CSR), and whether it lies on an edge of
// one face.
struct Umbrella {
  std::vector<int> start, neighbours;
  std::vector<char> fixed;
};

Umbrella umbrella(const TriMesh& mesh) {
  std::vector<std::pair<int, int>> halfEdges;  // (from, to), both directions of every face edge
  halfEdges.reserve(6 * mesh.faces.size());
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      halfEdges.emplace_back(f[k], f[(k + 1) % 3]);
      halfEdges.emplace_back(f[(k + 1) % 3], f[k]);
    }
  std::sort(halfEdges.begin(), halfEdges.end());
  Umbrella u;
  const std::size_t nv = mesh.positions.size();
  u.start.assign(nv + 1, 0);
  u.fixed.assign(nv, 0);
  for (std::size_t h = 0; h < halfEdges.size();) {
    // An edge met by one face appears once per direction: a boundary edge.
    std::size_t e = h;
    while (e < halfEdges.size() && halfEdges[e] == halfEdges[h]) ++e;
    const auto [from, to] = halfEdges[h];
    if (e - h == 1) u.fixed[from] = u.fixed[to] = 1;
    u.neighbours.push_back(to);
    ++u.start[from + 1];
    h = e;
  }
  for (std::size_t v = 0; v < nv; ++v) u.start[v + 1] += u.start[v];
  return u;
}

void laplacianStep(const Umbrella& u, const std::vector<Vec3>& from, std::vector<Vec3>& to, double factor) {
  detail::parallelFor(from.size(), 4096, [&](std::size_t v) {
    const int b = u.start[v], e = u.start[v + 1];
    if (u.fixed[v] || b == e) {
      to[v] = from[v];
      return;
    }
    Vec3 mean;
    for (int n = b; n < e; ++n) mean += from[u.neighbours[n]];
    mean = mean / double(e - b);
    to[v] = from[v] + (mean - from[v]) * factor;
  });
}

}  // namespace

void taubinSmooth(TriMesh& mesh, int iterations, double lambda, double mu) {
  if (iterations <= 0 || mesh.faces.empty()) return;
  const Umbrella u = umbrella(mesh);
  std::vector<Vec3> scratch(mesh.positions.size());
  for (int it = 0; it < iterations; ++it) {
    laplacianStep(u, mesh.positions, scratch, lambda);
    laplacianStep(u, scratch, mesh.positions, mu);
  }
}

}  // namespace photic

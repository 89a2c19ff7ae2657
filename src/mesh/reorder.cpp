#include "photic/mesh/reorder.h"

#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace photic {

namespace {
// Spreads the low 21 bits of x so that two zero bits follow each one.
std::uint64_t spreadBits(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}
}  // namespace

void reorderForLocality(TriMesh& mesh) {
  const std::size_t V = mesh.positions.size();
  if (V == 0) return;
  Vec3 lo = mesh.positions[0], hi = lo;
  for (const Vec3& p : mesh.positions)
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  // (Morton code, old index) pairs: the index breaks ties, so the order is total.
  std::vector<std::pair<std::uint64_t, int>> key(V);
  for (std::size_t v = 0; v < V; ++v) {
    std::uint64_t code = 0;
    for (int i = 0; i < 3; ++i) {
      const double extent = hi[i] - lo[i];
      const double unit = extent > 0 ? (mesh.positions[v][i] - lo[i]) / extent : 0.0;
      code |= spreadBits(std::uint64_t(unit * 2097151.0)) << i;
    }
    key[v] = {code, int(v)};
  }
  tbb::parallel_sort(key.begin(), key.end());
  std::vector<int> newIndex(V);
  std::vector<Vec3> positions(V);
  for (std::size_t i = 0; i < V; ++i) {
    newIndex[key[i].second] = int(i);
    positions[i] = mesh.positions[key[i].second];
  }
  mesh.positions.swap(positions);

  const std::size_t F = mesh.faces.size();
  std::vector<std::pair<std::int64_t, int>> faceKey(F);
  for (std::size_t f = 0; f < F; ++f) {
    auto& c = mesh.faces[f];
    for (int& x : c) x = newIndex[x];
    faceKey[f] = {std::min({c[0], c[1], c[2]}), int(f)};
  }
  tbb::parallel_sort(faceKey.begin(), faceKey.end());
  std::vector<std::array<int, 3>> faces(F);
  for (std::size_t i = 0; i < F; ++i) faces[i] = mesh.faces[faceKey[i].second];
  mesh.faces.swap(faces);
}

}  // namespace photic

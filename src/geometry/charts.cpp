// Disk-topology charts for the geometry image (SPEC §1.6,
// docs/geometry-images.md): region growing under a normal cone, each step
// checked by the disk rule of DiskGrower.
#include <algorithm>
#include <cmath>
#include <deque>

#include "geometry_image_internal.h"
#include "photic/geometry/geometry_image.h"

namespace photic {
namespace {
// Charts below this fraction of the mesh's area are dissolved into their
// neighbours: at N = 512 such a chart would get under 260 texels (a 16 × 16
// grid), too few for the grid's finite differences to be worth a chart of
// its own. On scanned meshes the normal cone leaves hundreds of them (single
// faces with noisy normals): bunny 165 charts → 31, nefertiti 736 → 47
// (docs/geometry-images.md).
constexpr double kMinChartArea = 1e-3;
}  // namespace
namespace detail {

DiskGrower::DiskGrower(const TriMesh& mesh, const MeshTopology& topology)
    : mesh_(mesh), topology_(topology), inSet_(mesh.faces.size(), 0), vertexUse_(mesh.positions.size(), 0) {}

void DiskGrower::clear() {
  for (int f : faces_) inSet_[f] = 0;
  for (int v : vertices_) vertexUse_[v] = 0;
  faces_.clear();
  vertices_.clear();
}

int DiskGrower::neighbour(int face, int corner) const {
  const auto& ef = topology_.edgeFaces[topology_.faceEdges[face][corner]];
  // A third face on a non-manifold edge is in neither slot (topology.cpp):
  // it reads as a boundary, so the set never crosses such an edge.
  if (ef[0] == face) return ef[1];
  return ef[1] == face ? ef[0] : -1;
}

bool DiskGrower::canJoin(int face) const {
  if (faces_.empty()) return true;
  int shared = 0, unsharedCorner = -1;
  for (int i = 0; i < 3; ++i) {
    const int g = neighbour(face, i);
    if (g >= 0 && inSet_[g]) ++shared;
    else unsharedCorner = i;
  }
  const auto& c = mesh_.faces[face];
  if (shared == 1) {
    // The shared edge is the one whose face is in the set; its opposite
    // corner must be new, or the set would pinch there.
    for (int i = 0; i < 3; ++i) {
      const int g = neighbour(face, i);
      if (g >= 0 && inSet_[g]) return vertexUse_[c[(i + 2) % 3]] == 0;
    }
  }
  if (shared == 2) {
    // The two shared edges meet at the corner off the unshared edge; the face
    // must be the last one missing around it, which then becomes interior.
    const int w = c[(unsharedCorner + 2) % 3];
    return vertexUse_[w] + 1 == topology_.vertexFaceStart[w + 1] - topology_.vertexFaceStart[w];
  }
  return false;  // 0: not adjacent; 3: would close the surface
}

void DiskGrower::add(int face) {
  inSet_[face] = 1;
  faces_.push_back(face);
  for (int v : mesh_.faces[face])
    if (vertexUse_[v]++ == 0) vertices_.push_back(v);
}

std::vector<int> DiskGrower::touchingFaces() const {
  std::vector<int> out;
  for (int v : vertices_) {
    const int begin = topology_.vertexFaceStart[v], end = topology_.vertexFaceStart[v + 1];
    if (vertexUse_[v] == end - begin) continue;  // interior: every face is in the set
    for (int k = begin; k < end; ++k)
      if (!inSet_[topology_.vertexFaces[k]]) out.push_back(topology_.vertexFaces[k]);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

// Queues the faces across `face`'s edges that `open` accepts.
template <class Open>
void queueNeighbours(const DiskGrower& grower, int face, std::deque<int>& queue, Open&& open) {
  for (int i = 0; i < 3; ++i) {
    const int g = grower.neighbour(face, i);
    if (g >= 0 && open(g)) queue.push_back(g);
  }
}

// `faces` (ascending) cut into disks by the disk rule alone: seeds in face
// order, growth breadth first within the set.
std::vector<std::vector<int>> diskPieces(DiskGrower& grower, const std::vector<int>& faces) {
  std::vector<std::uint8_t> taken(faces.size(), 0);
  const auto slot = [&](int f) {
    const auto it = std::lower_bound(faces.begin(), faces.end(), f);
    return it != faces.end() && *it == f ? int(it - faces.begin()) : -1;
  };
  const auto open = [&](int f) {
    const int k = slot(f);
    return k >= 0 && !taken[k];
  };
  std::vector<std::vector<int>> pieces;
  std::deque<int> queue;
  for (std::size_t s = 0; s < faces.size(); ++s) {
    if (taken[s]) continue;
    grower.clear();
    grower.add(faces[s]);
    taken[s] = 1;
    queueNeighbours(grower, faces[s], queue, open);
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      if (!open(f) || !grower.canJoin(f)) continue;
      grower.add(f);
      taken[slot(f)] = 1;
      queueNeighbours(grower, f, queue, open);
    }
    pieces.push_back(grower.faces());
    std::sort(pieces.back().begin(), pieces.back().end());
  }
  return pieces;
}

}  // namespace

std::vector<std::vector<int>> halveChart(DiskGrower& grower, const std::vector<int>& faces,
                                         const std::vector<double>& key) {
  std::vector<std::pair<double, int>> order(faces.size());
  for (std::size_t k = 0; k < faces.size(); ++k) order[k] = {key[k], faces[k]};
  std::sort(order.begin(), order.end());
  const std::size_t half = order.size() / 2;
  std::vector<std::vector<int>> pieces;
  for (const auto& [begin, end] : {std::pair{std::size_t(0), half}, std::pair{half, order.size()}}) {
    std::vector<int> side;
    for (std::size_t k = begin; k < end; ++k) side.push_back(order[k].second);
    std::sort(side.begin(), side.end());
    for (auto& piece : diskPieces(grower, side)) pieces.push_back(std::move(piece));
  }
  return pieces;
}

ChartGrowth growCharts(const TriMesh& mesh, const MeshTopology& topology, const std::vector<Vec3>& faceNormals,
                       double cosine) {
  const int F = int(mesh.faces.size());
  ChartGrowth out;
  std::vector<int>& chart = out.chart;
  chart.assign(F, -1);
  DiskGrower grower(mesh, topology);
  std::deque<int> queue;
  // Grows chart `id` from the faces already in `grower` into unassigned
  // faces, breadth first (ring by ring, so charts come out round, which
  // keeps the conformal map's area distortion low), while a face's normal
  // is within the cone around `axis`. A face the disk rule turns away is
  // offered again when another neighbour joins (it may then share two edges).
  // A face with a zero normal (degenerate) has no direction to deviate.
  const auto grow = [&](int id, Vec3 axis, double cone) {
    const auto push = [&](int f) { queueNeighbours(grower, f, queue, [&](int g) { return chart[g] < 0; }); };
    for (int f : grower.faces()) push(f);
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      if (chart[f] >= 0) continue;
      const Vec3 n = faceNormals[f];
      if (squaredNorm(n) > 0 && squaredNorm(axis) > 0 && dot(n, axis) < cone) continue;
      if (!grower.canJoin(f)) continue;
      grower.add(f);
      chart[f] = id;
      if (squaredNorm(axis) == 0) axis = n;
      push(f);
    }
  };
  // Seeds in face order (deterministic).
  const auto seedCharts = [&] {
    for (int seed = 0; seed < F; ++seed) {
      if (chart[seed] >= 0) continue;
      const int id = int(out.seed.size());
      out.seed.push_back(seed);
      grower.clear();
      grower.add(seed);
      chart[seed] = id;
      grow(id, faceNormals[seed], cosine);
    }
  };
  seedCharts();
  // Small charts are dissolved and their faces offered to the remaining
  // charts, in chart order, by the disk rule alone: they are mostly faces
  // whose normals left every cone around them, so no cone would take them.
  std::vector<std::vector<int>> members(out.seed.size());
  std::vector<double> area(out.seed.size(), 0.0);
  double total = 0;
  for (int f = 0; f < F; ++f) {
    const auto& c = mesh.faces[f];
    const double a = norm(cross(mesh.positions[c[1]] - mesh.positions[c[0]], mesh.positions[c[2]] - mesh.positions[c[0]]));
    members[chart[f]].push_back(f);
    area[chart[f]] += a;
    total += a;
  }
  std::vector<int> renumber(out.seed.size(), -1), kept;
  for (std::size_t c = 0; c < members.size(); ++c)
    if (area[c] >= kMinChartArea * total) {
      renumber[c] = int(kept.size());
      kept.push_back(out.seed[c]);
    }
  if (kept.size() == out.seed.size() || kept.empty()) return out;
  for (int f = 0; f < F; ++f) chart[f] = renumber[chart[f]];
  out.seed = kept;
  for (std::size_t c = 0; c < members.size(); ++c) {
    if (renumber[c] < 0) continue;
    grower.clear();
    for (int f : members[c]) grower.add(f);
    grow(renumber[c], faceNormals[out.seed[renumber[c]]], -INFINITY);
  }
  // What no chart could take starts charts of its own.
  seedCharts();
  return out;
}

}  // namespace detail

std::vector<int> diskCharts(const TriMesh& mesh, const MeshTopology& topology, const std::vector<Vec3>& faceNormals,
                            double maxNormalDeviationDegrees) {
  const double cosine = std::cos(maxNormalDeviationDegrees * M_PI / 180);
  return detail::growCharts(mesh, topology, faceNormals, cosine).chart;
}

}  // namespace photic

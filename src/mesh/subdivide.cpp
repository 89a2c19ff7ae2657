// Loop subdivision (C. Loop, "Smooth Subdivision Surfaces Based on Triangles",
// 1987) on the indexed mesh. Each round splits every triangle into four; new
// edge points and moved old vertices use Loop's masks in the interior and the
// cubic B-spline masks along boundaries, so open meshes (the bunny has holes)
// keep a smooth boundary curve instead of shrinking into it.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>
#include <vector>

#include "photic/mesh/subdivide.h"

namespace photic {

namespace {

struct Edges {
  std::vector<int> ofHalfEdge;           // half-edge 3f+k (corner k → k+1) → edge id
  std::vector<std::array<int, 2>> ends;  // edge id → its two vertices
  std::vector<int> faceCount;            // faces using the edge
  std::vector<std::array<int, 2>> opposite;  // the corners facing it, when two faces share it
};

// Edge ids in order of (smaller vertex, larger vertex): a sorted key list makes
// the numbering independent of face order details and fully deterministic.
Edges buildEdges(const TriMesh& m) {
  const std::size_t nh = 3 * m.faces.size();
  std::vector<std::pair<std::uint64_t, int>> keys(nh);
  for (std::size_t h = 0; h < nh; ++h) {
    const auto& f = m.faces[h / 3];
    const std::uint32_t a = f[h % 3], b = f[(h % 3 + 1) % 3];
    keys[h] = {(std::uint64_t(std::min(a, b)) << 32) | std::max(a, b), int(h)};
  }
  std::sort(keys.begin(), keys.end());
  Edges e;
  e.ofHalfEdge.resize(nh);
  for (std::size_t i = 0; i < nh; ++i) {
    if (i == 0 || keys[i].first != keys[i - 1].first) {
      e.ends.push_back({int(keys[i].first >> 32), int(keys[i].first & 0xffffffffu)});
      e.faceCount.push_back(0);
      e.opposite.push_back({-1, -1});
    }
    const int id = static_cast<int>(e.ends.size() - 1);
    const int h = keys[i].second;
    e.ofHalfEdge[h] = id;
    const int slot = e.faceCount[id]++;
    if (slot < 2) e.opposite[id][slot] = m.faces[h / 3][(h % 3 + 2) % 3];
  }
  return e;
}

TriMesh subdivideOnce(const TriMesh& m) {
  const Edges e = buildEdges(m);
  const std::size_t nv = m.positions.size(), ne = e.ends.size();
  const auto& p = m.positions;

  // Neighbour sums for the vertex masks: all neighbours, and boundary ones.
  // An edge that is not shared by exactly two faces (a boundary, or a
  // non-manifold edge in uncleaned input) is treated as a boundary crease.
  std::vector<Vec3> ring(nv), boundaryRing(nv);
  std::vector<int> valence(nv, 0), boundaryValence(nv, 0);
  for (std::size_t i = 0; i < ne; ++i) {
    const auto [a, b] = e.ends[i];
    ring[a] += p[b];
    ring[b] += p[a];
    ++valence[a];
    ++valence[b];
    if (e.faceCount[i] != 2) {
      boundaryRing[a] += p[b];
      boundaryRing[b] += p[a];
      ++boundaryValence[a];
      ++boundaryValence[b];
    }
  }

  TriMesh out;
  out.positions.resize(nv + ne);
  for (std::size_t v = 0; v < nv; ++v) {
    if (boundaryValence[v] == 0 && valence[v] > 0) {
      // Loop's interior mask: (1 - nβ) v + β Σ neighbours.
      const double n = valence[v];
      const double c = 3.0 / 8.0 + 0.25 * std::cos(2.0 * std::numbers::pi / n);
      const double beta = (5.0 / 8.0 - c * c) / n;
      out.positions[v] = p[v] * (1.0 - n * beta) + ring[v] * beta;
    } else if (boundaryValence[v] == 2) {
      out.positions[v] = p[v] * 0.75 + boundaryRing[v] * 0.125;
    } else {
      out.positions[v] = p[v];  // a corner where boundaries meet: kept fixed
    }
  }
  for (std::size_t i = 0; i < ne; ++i) {
    const auto [a, b] = e.ends[i];
    Vec3 q = (p[a] + p[b]) * 0.5;
    if (e.faceCount[i] == 2)
      q = (p[a] + p[b]) * 0.375 + (p[e.opposite[i][0]] + p[e.opposite[i][1]]) * 0.125;
    out.positions[nv + i] = q;
  }

  // Face f becomes faces 4f..4f+3: three corner triangles, then the middle one,
  // all with the parent's orientation.
  out.faces.reserve(4 * m.faces.size());
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto& t = m.faces[f];
    const int ab = int(nv) + e.ofHalfEdge[3 * f + 0];
    const int bc = int(nv) + e.ofHalfEdge[3 * f + 1];
    const int ca = int(nv) + e.ofHalfEdge[3 * f + 2];
    out.faces.push_back({t[0], ab, ca});
    out.faces.push_back({t[1], bc, ab});
    out.faces.push_back({t[2], ca, bc});
    out.faces.push_back({ab, bc, ca});
  }
  return out;
}

}  // namespace

TriMesh loopSubdivide(const TriMesh& mesh, int rounds) {
  TriMesh m = mesh;
  for (int r = 0; r < rounds; ++r) m = subdivideOnce(m);
  return m;
}

}  // namespace photic

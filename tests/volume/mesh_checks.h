// Test helpers for the isosurface tests: volumes sampled from analytic fields
// and the topological facts of a triangle mesh, counted directly from the
// faces so the tests depend on nothing but TriMesh.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

#include "photic/mesh/TriMesh.h"
#include "photic/volume/volume.h"

namespace photic::test {

// dims samples of f at the grid's world positions.
inline Volume sampleField(std::array<int, 3> dims, Vec3 spacing, Vec3 origin, std::array<Vec3, 3> axes,
                          const std::function<double(Vec3)>& f) {
  Volume v;
  v.dims = dims;
  v.spacing = spacing;
  v.origin = origin;
  v.axes = axes;
  v.values.resize(v.voxelCount());
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) v.values[v.index(i, j, k)] = float(f(v.worldPosition(i, j, k)));
  return v;
}

// A cube of side 2·halfSide about the world origin, voxel size h, axis-aligned.
inline Volume sampleCube(double halfSide, double h, const std::function<double(Vec3)>& f) {
  const int n = int(std::ceil(2 * halfSide / h)) + 1;
  return sampleField({n, n, n}, {h, h, h}, {-halfSide, -halfSide, -halfSide},
                     {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}, f);
}

inline Volume valuesVolume(std::array<int, 3> dims, std::vector<float> values) {
  Volume v;
  v.dims = dims;
  v.values = std::move(values);
  return v;
}

struct MeshFacts {
  int faces = 0;
  int vertices = 0;         // referenced by a face
  int unreferenced = 0;     // not referenced
  int edges = 0;
  int boundaryEdges = 0;    // one face
  int overfullEdges = 0;    // three faces or more
  int misorientedEdges = 0; // two faces walking it the same way
  int nonManifoldVertices = 0;  // faces round the vertex not one fan
  int repeatedCornerFaces = 0;  // a face using one vertex twice
  int components = 0;
  double minArea = 0;
  double signedVolume = 0;  // divergence theorem: > 0 when normals point out
  int euler() const { return vertices - edges + faces; }
  bool closed() const { return boundaryEdges == 0 && overfullEdges == 0; }
  bool manifold() const { return overfullEdges == 0 && misorientedEdges == 0 && nonManifoldVertices == 0; }
};

inline double faceArea(const TriMesh& m, const std::array<int, 3>& f) {
  return 0.5 * norm(cross(m.positions[f[1]] - m.positions[f[0]], m.positions[f[2]] - m.positions[f[0]]));
}

inline MeshFacts meshFacts(const TriMesh& m) {
  MeshFacts r;
  r.faces = int(m.faces.size());
  const int nv = int(m.positions.size());
  std::vector<char> used(nv, 0);
  std::map<std::pair<int, int>, std::array<int, 2>> edges;  // (lo, hi) → faces walking lo→hi, hi→lo
  std::vector<std::vector<std::pair<int, int>>> link(nv);   // per vertex, the opposite edges b→c
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  const std::function<int(int)> root = [&](int x) { return parent[x] == x ? x : parent[x] = root(parent[x]); };
  r.minArea = m.faces.empty() ? 0 : 1e300;
  for (const auto& f : m.faces) {
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) ++r.repeatedCornerFaces;
    r.minArea = std::min(r.minArea, faceArea(m, f));
    r.signedVolume += dot(m.positions[f[0]], cross(m.positions[f[1]], m.positions[f[2]])) / 6;
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      used[a] = 1;
      auto& e = edges[{std::min(a, b), std::max(a, b)}];
      ++e[a < b ? 0 : 1];
      link[a].push_back({b, f[(k + 2) % 3]});
      parent[root(a)] = root(b);
    }
  }
  for (const auto& [key, count] : edges) {
    const int n = count[0] + count[1];
    ++r.edges;
    if (n == 1) ++r.boundaryEdges;
    if (n > 2) ++r.overfullEdges;
    if (n == 2 && count[0] != 1) ++r.misorientedEdges;
  }
  for (int v = 0; v < nv; ++v) {
    if (!used[v]) {
      ++r.unreferenced;
      continue;
    }
    ++r.vertices;
    if (root(v) == v) ++r.components;
    // One fan: the link edges chain into one cycle or one path.
    std::map<int, int> next;
    std::map<int, int> ends;
    bool ok = true;
    for (const auto& [b, c] : link[v]) {
      ok = ok && next.emplace(b, c).second;
      ok = ok && ends.emplace(c, b).second;
    }
    if (ok) {
      int startVertex = link[v][0].first;
      for (const auto& [b, c] : next)
        if (!ends.count(b)) startVertex = b;  // a path starts where no edge ends
      int steps = 0;
      for (int x = startVertex; steps < int(next.size());) {
        const auto it = next.find(x);
        if (it == next.end()) break;
        ++steps;
        x = it->second;
        if (x == startVertex) break;
      }
      ok = steps == int(next.size());
    }
    if (!ok) ++r.nonManifoldVertices;
  }
  return r;
}

// Largest and root-mean-square of err over the mesh's vertices.
struct VertexErrors {
  double max = 0, rms = 0;
};
inline VertexErrors vertexErrors(const TriMesh& m, const std::function<double(Vec3)>& err) {
  VertexErrors e;
  for (const Vec3& p : m.positions) {
    const double d = std::abs(err(p));
    e.max = std::max(e.max, d);
    e.rms += d * d;
  }
  if (!m.positions.empty()) e.rms = std::sqrt(e.rms / double(m.positions.size()));
  return e;
}

}  // namespace photic::test

// Edge and incidence tables, built with per-vertex passes (no global sort) so
// that the 1.1M-face meshes stay inside the precompute budget.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "../core/parallel.h"

#include <algorithm>

#include "geometry_internal.h"

namespace photic::detail {

namespace {
void exclusiveScan(std::vector<int>& counts) {
  int sum = 0;
  for (int& c : counts) {
    const int n = c;
    c = sum;
    sum += n;
  }
}
}  // namespace

MeshTopology buildTopology(const TriMesh& mesh) {
  MeshTopology t;
  const int V = int(mesh.positions.size()), F = int(mesh.faces.size());

  // Vertex → faces (CSR), filled in face order so it is deterministic.
  t.vertexFaceStart.assign(V + 1, 0);
  for (const auto& f : mesh.faces)
    for (int c : f) ++t.vertexFaceStart[c];
  exclusiveScan(t.vertexFaceStart);
  t.vertexFaces.resize(3 * std::size_t(F));
  {
    std::vector<int> fill(t.vertexFaceStart.begin(), t.vertexFaceStart.end() - 1);
    for (int f = 0; f < F; ++f)
      for (int c : mesh.faces[f]) t.vertexFaces[fill[c]++] = f;
  }

  // One-ring neighbours, sorted, per vertex.
  std::vector<int> degree(V + 1, 0);
  auto gather = [&](int v, std::vector<int>& out) {
    out.clear();
    for (int k = t.vertexFaceStart[v]; k < t.vertexFaceStart[v + 1]; ++k)
      for (int c : mesh.faces[t.vertexFaces[k]])
        if (c != v) out.push_back(c);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  };
  tbb::parallel_for(tbb::blocked_range<int>(0, V, 1024), [&](const tbb::blocked_range<int>& r) {
    std::vector<int> buf;
    for (int v = r.begin(); v < r.end(); ++v) {
      gather(v, buf);
      degree[v] = int(buf.size());
    }
  });
  t.vertexNeighborStart = degree;
  exclusiveScan(t.vertexNeighborStart);
  t.vertexNeighbors.resize(t.vertexNeighborStart[V]);
  tbb::parallel_for(tbb::blocked_range<int>(0, V, 1024), [&](const tbb::blocked_range<int>& r) {
    std::vector<int> buf;
    for (int v = r.begin(); v < r.end(); ++v) {
      gather(v, buf);
      std::copy(buf.begin(), buf.end(), t.vertexNeighbors.begin() + t.vertexNeighborStart[v]);
    }
  });

  // Edge (a,b), a < b, is owned by a: numbered by a, then by b.
  std::vector<int> edgeStart(V + 1, 0);
  std::vector<int> firstHigher(V, 0);  // index in a's neighbour list of the first b > a
  parallelFor(V, 1024, [&](std::size_t v) {
    const int* begin = t.vertexNeighbors.data() + t.vertexNeighborStart[v];
    const int* end = t.vertexNeighbors.data() + t.vertexNeighborStart[v + 1];
    const int* hi = std::upper_bound(begin, end, int(v));
    firstHigher[v] = int(hi - begin);
    edgeStart[v] = int(end - hi);
  });
  exclusiveScan(edgeStart);
  const int E = edgeStart[V];
  t.edgeVertices.resize(E);
  parallelFor(V, 1024, [&](std::size_t v) {
    const int s = t.vertexNeighborStart[v] + firstHigher[v], n = t.vertexNeighborStart[v + 1] - s;
    for (int i = 0; i < n; ++i) t.edgeVertices[edgeStart[v] + i] = {int(v), t.vertexNeighbors[s + i]};
  });
  auto edgeId = [&](int a, int b) {
    if (a > b) std::swap(a, b);
    const int* begin = t.vertexNeighbors.data() + t.vertexNeighborStart[a] + firstHigher[a];
    const int* end = t.vertexNeighbors.data() + t.vertexNeighborStart[a + 1];
    return edgeStart[a] + int(std::lower_bound(begin, end, b) - begin);
  };
  t.faceEdges.resize(F);
  parallelFor(F, 1024, [&](std::size_t f) {
    const auto& c = mesh.faces[f];
    for (int i = 0; i < 3; ++i) t.faceEdges[f][i] = edgeId(c[i], c[(i + 1) % 3]);
  });
  // Faces per edge; a third face on an edge (non-manifold input that was not
  // cleaned) is not recorded, so such an edge reads as an ordinary interior edge.
  t.edgeFaces.assign(E, {-1, -1});
  for (int f = 0; f < F; ++f)
    for (int i = 0; i < 3; ++i) {
      auto& ef = t.edgeFaces[t.faceEdges[f][i]];
      if (ef[0] < 0) ef[0] = f;
      else if (ef[1] < 0) ef[1] = f;
    }
  t.edgeWings.resize(E);
  parallelFor(std::size_t(E), 4096, [&](std::size_t e) {
    for (int s = 0; s < 2; ++s) {
      const int f = t.edgeFaces[e][s];
      int* w = &t.edgeWings[e][2 * s];
      w[0] = w[1] = -1;
      if (f < 0) continue;
      // Skip e's first occurrence only, so a face that lists e twice
      // (degenerate input) still reads as it does through faceEdges.
      int n = 0;
      bool skipped = false;
      for (int j = 0; j < 3; ++j) {
        const int o = t.faceEdges[f][j];
        if (o == int(e) && !skipped) skipped = true;
        else if (n < 2) w[n++] = o;
      }
    }
  });
  t.boundaryVertex.assign(V, 0);
  for (int e = 0; e < E; ++e)
    if (t.edgeFaces[e][1] < 0) t.boundaryVertex[t.edgeVertices[e][0]] = t.boundaryVertex[t.edgeVertices[e][1]] = 1;
  return t;
}

}  // namespace photic::detail

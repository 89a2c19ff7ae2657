// Chaining of marked mesh edges (see edge_chains.h).
#include "edge_chains.h"

#include <algorithm>
#include <array>

#include "photic/geometry/Geometry.h"
#include "photic/lines/strength.h"

namespace photic::detail {

std::vector<int> markedEdges(const std::vector<std::uint8_t>& marked) {
  std::vector<int> edges;
  for (std::size_t e = 0; e < marked.size(); ++e)
    if (marked[e]) edges.push_back(int(e));
  return edges;
}

std::vector<Polyline> chainMarkedEdges(const Geometry& geometry, const std::vector<int>& edges) {
  const auto& topo = geometry.topology();
  const auto& P = geometry.mesh().positions;
  const auto& N = geometry.vertexNormals();
  // Marked edges around each of their vertices: (vertex, edge) sorted, so
  // each vertex's edges ascend as a scan of the edges would list them.
  std::vector<std::array<int, 2>> ends;
  ends.reserve(2 * edges.size());
  for (int e : edges) {
    ends.push_back({topo.edgeVertices[e][0], e});
    ends.push_back({topo.edgeVertices[e][1], e});
  }
  std::sort(ends.begin(), ends.end());
  std::vector<int> vertexOf, start;  // the distinct vertices and where their run begins
  for (std::size_t k = 0; k < ends.size(); ++k)
    if (k == 0 || ends[k][0] != ends[k - 1][0]) vertexOf.push_back(ends[k][0]), start.push_back(int(k));
  start.push_back(int(ends.size()));
  auto group = [&](int v) { return int(std::lower_bound(vertexOf.begin(), vertexOf.end(), v) - vertexOf.begin()); };
  auto degree = [&](int g) { return start[g + 1] - start[g]; };
  std::vector<std::uint8_t> used(edges.size(), 0);
  auto isUsed = [&](int e) -> std::uint8_t& {
    return used[std::lower_bound(edges.begin(), edges.end(), e) - edges.begin()];
  };
  auto vertex = [&](int v, int e) {
    LineVertex lv;
    lv.position = P[v];
    lv.normal = N[v];
    lv.gradientMagnitude = 1;
    lv.face = topo.edgeFaces[e][0];
    lv.alongEdge = true;
    return lv;
  };
  auto walk = [&](int v, int e) {
    Polyline line;
    const int first = v;
    for (;;) {
      isUsed(e) = 1;
      line.vertices.push_back(vertex(v, e));
      const int w = topo.edgeVertices[e][0] == v ? topo.edgeVertices[e][1] : topo.edgeVertices[e][0];
      if (w == first) {
        line.closed = true;
        break;
      }
      int next = -1;
      const int g = group(w);
      if (degree(g) == 2)
        for (int k = start[g]; k < start[g + 1]; ++k)
          if (!isUsed(ends[k][1])) next = ends[k][1];
      if (next < 0) {
        line.vertices.push_back(vertex(w, e));
        break;
      }
      v = w;
      e = next;
    }
    return line;
  };
  std::vector<Polyline> lines;
  for (std::size_t g = 0; g < vertexOf.size(); ++g)
    if (degree(int(g)) != 2)
      for (int k = start[g]; k < start[g + 1]; ++k)
        if (!isUsed(ends[k][1])) lines.push_back(walk(vertexOf[g], ends[k][1]));
  for (int e : edges)
    if (!isUsed(e)) lines.push_back(walk(topo.edgeVertices[e][0], e));
  return lines;
}

LineSet markedEdgeLines(const Geometry& geometry, const std::vector<int>& edges, LineType type) {
  LineSet out;
  out.type = type;
  out.lines = chainMarkedEdges(geometry, edges);
  out.candidates = out.lines.size();
  computeStrengths(out.lines);
  return out;
}

}  // namespace photic::detail

// Chaining kept edge crossings into polylines (SPEC 1.4 step 6).
#include "photic/lines/trace.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstdint>

#include "photic/geometry/Geometry.h"

namespace photic {

namespace {
struct Tracer {
  const Geometry& geometry;
  const MeshTopology& topo;
  const EdgeCrossings& x;
  std::vector<std::uint8_t> faceKept;  // number of kept crossings on the face's edges
  std::vector<std::uint8_t> visited;   // per edge

  bool isSegment(int f) const { return f >= 0 && faceKept[f] == 2; }
  // The other kept edge of segment face f.
  int otherEdge(int f, int e) const {
    for (int i = 0; i < 3; ++i) {
      const int o = topo.faceEdges[f][i];
      if (o != e && x.t[o] >= 0) return o;
    }
    return -1;
  }
  int degree(int e) const { return int(isSegment(topo.edgeFaces[e][0])) + int(isSegment(topo.edgeFaces[e][1])); }

  LineVertex vertexAt(int e, int face) const {
    const auto& ev = topo.edgeVertices[e];
    const double t = x.t[e];
    const auto& P = geometry.mesh().positions;
    const auto& N = geometry.vertexNormals();
    LineVertex v;
    v.position = (1 - t) * P[ev[0]] + t * P[ev[1]];
    v.normal = normalized((1 - t) * N[ev[0]] + t * N[ev[1]]);
    v.gradientMagnitude = x.gradientMagnitude[e];
    v.face = face;
    return v;
  }

  // Walks from edge `start` away from face `cameFrom` until the chain ends or closes.
  Polyline walk(int start, int cameFrom) {
    Polyline line;
    int e = start, prev = cameFrom;
    for (;;) {
      visited[e] = 1;
      const auto& ef = topo.edgeFaces[e];
      const int next = (isSegment(ef[0]) && ef[0] != prev) ? ef[0] : ((isSegment(ef[1]) && ef[1] != prev) ? ef[1] : -1);
      const LineVertex lv = vertexAt(e, next >= 0 ? next : (prev >= 0 ? prev : ef[0]));
      // Crossings at t = 0 on several edges of one vertex coincide: keep one.
      if (line.vertices.empty() || lv.position != line.vertices.back().position) line.vertices.push_back(lv);
      if (next < 0) break;
      const int o = otherEdge(next, e);
      if (o < 0) break;
      if (o == start) {
        line.closed = true;
        break;
      }
      if (visited[o]) break;  // cannot happen on a manifold mesh; guards bad input
      prev = next;
      e = o;
    }
    return line;
  }
};
}  // namespace

std::vector<Polyline> traceEdgeCrossings(const Geometry& geometry, const EdgeCrossings& crossings) {
  const auto& topo = geometry.topology();
  const std::size_t F = geometry.faceCount(), E = topo.edgeCount();
  Tracer tr{geometry, topo, crossings, std::vector<std::uint8_t>(F, 0), std::vector<std::uint8_t>(E, 0)};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, F, 8192), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t f = r.begin(); f < r.end(); ++f) {
      int n = 0;
      for (int i = 0; i < 3; ++i) n += crossings.t[topo.faceEdges[f][i]] >= 0;
      tr.faceKept[f] = std::uint8_t(n);
    }
  });

  std::vector<Polyline> lines;
  // Open chains first, each started at an end (degree 1) so it is walked whole.
  for (std::size_t e = 0; e < E; ++e) {
    if (crossings.t[e] < 0 || tr.visited[e] || tr.degree(int(e)) != 1) continue;
    Polyline l = tr.walk(int(e), -1);
    if (l.vertices.size() >= 2) lines.push_back(std::move(l));
  }
  // What is left unvisited with degree 2 lies on closed loops.
  for (std::size_t e = 0; e < E; ++e) {
    if (crossings.t[e] < 0 || tr.visited[e] || tr.degree(int(e)) != 2) continue;
    Polyline l = tr.walk(int(e), topo.edgeFaces[e][1]);
    if (l.vertices.size() > 1 && l.vertices.front().position == l.vertices.back().position) l.vertices.pop_back();
    if (l.vertices.size() >= 2) lines.push_back(std::move(l));
  }
  return lines;
}

}  // namespace photic

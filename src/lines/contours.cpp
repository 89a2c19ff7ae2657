// Occluding contours (SPEC 2, first rows of the table).
#include "photic/lines/contours.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstdint>

#include "photic/geometry/Geometry.h"
#include "photic/lines/strength.h"
#include "photic/lines/trace.h"

namespace photic {

LineSet smoothContours(const Geometry& geometry, const Camera& camera) {
  const auto& P = geometry.mesh().positions;
  const auto& N = geometry.vertexNormals();
  const auto& topo = geometry.topology();
  std::vector<double> ndotv(P.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, P.size(), 4096), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v < r.end(); ++v) ndotv[v] = dot(N[v], camera.toViewer(P[v]));
  });
  EdgeCrossings x;
  x.t.resize(topo.edgeCount());
  x.gradientMagnitude.assign(topo.edgeCount(), 1.f);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, topo.edgeCount(), 8192),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t e = r.begin(); e < r.end(); ++e)
                        x.t[e] = zeroCrossing(ndotv[topo.edgeVertices[e][0]], ndotv[topo.edgeVertices[e][1]]);
                    });
  LineSet out;
  out.type = LineType::Contour;
  out.lines = traceEdgeCrossings(geometry, x);
  return out;
}

namespace {
// Chains marked mesh edges into polylines through vertices of degree 2;
// chains end at vertices of any other degree (junctions, ends).
std::vector<Polyline> chainMarkedEdges(const Geometry& geometry, const std::vector<std::uint8_t>& marked) {
  const auto& topo = geometry.topology();
  const auto& P = geometry.mesh().positions;
  const auto& N = geometry.vertexNormals();
  const std::size_t V = P.size(), E = topo.edgeCount();
  // Marked edges around each vertex, via the sorted neighbour lists.
  std::vector<int> degree(V, 0);
  for (std::size_t e = 0; e < E; ++e)
    if (marked[e]) ++degree[topo.edgeVertices[e][0]], ++degree[topo.edgeVertices[e][1]];
  std::vector<int> start(V + 1, 0);
  for (std::size_t v = 0; v < V; ++v) start[v + 1] = start[v] + degree[v];
  std::vector<int> incident(start[V]), fill(start.begin(), start.end() - 1);
  for (std::size_t e = 0; e < E; ++e)
    if (marked[e]) {
      incident[fill[topo.edgeVertices[e][0]]++] = int(e);
      incident[fill[topo.edgeVertices[e][1]]++] = int(e);
    }
  std::vector<std::uint8_t> used(E, 0);
  auto vertex = [&](int v, int e) {
    LineVertex lv;
    lv.position = P[v];
    lv.normal = N[v];
    lv.gradientMagnitude = 1;
    lv.face = topo.edgeFaces[e][0];
    return lv;
  };
  auto walk = [&](int v, int e) {
    Polyline line;
    const int first = v;
    for (;;) {
      used[e] = 1;
      line.vertices.push_back(vertex(v, e));
      const int w = topo.edgeVertices[e][0] == v ? topo.edgeVertices[e][1] : topo.edgeVertices[e][0];
      if (w == first) {
        line.closed = true;
        break;
      }
      int next = -1;
      if (degree[w] == 2)
        for (int k = start[w]; k < start[w + 1]; ++k)
          if (!used[incident[k]]) next = incident[k];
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
  for (std::size_t v = 0; v < V; ++v)
    if (degree[v] != 2)
      for (int k = start[v]; k < start[v + 1]; ++k)
        if (!used[incident[k]]) lines.push_back(walk(int(v), incident[k]));
  for (std::size_t e = 0; e < E; ++e)
    if (marked[e] && !used[e]) lines.push_back(walk(topo.edgeVertices[e][0], int(e)));
  return lines;
}
}  // namespace

LineSet meshContours(const Geometry& geometry, const Camera& camera) {
  const auto& topo = geometry.topology();
  const auto& FN = geometry.faceNormals();
  const auto& P = geometry.mesh().positions;
  const auto& faces = geometry.mesh().faces;
  std::vector<std::int8_t> front(faces.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, faces.size(), 8192), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t f = r.begin(); f < r.end(); ++f) {
      const Vec3 c = (P[faces[f][0]] + P[faces[f][1]] + P[faces[f][2]]) / 3.0;
      front[f] = dot(FN[f], camera.toViewer(c)) > 0 ? 1 : -1;
    }
  });
  std::vector<std::uint8_t> marked(topo.edgeCount(), 0);
  for (std::size_t e = 0; e < topo.edgeCount(); ++e) {
    const auto& ef = topo.edgeFaces[e];
    marked[e] = ef[1] >= 0 && front[ef[0]] != front[ef[1]];
  }
  LineSet out;
  out.type = LineType::MeshContour;
  out.lines = chainMarkedEdges(geometry, marked);
  computeStrengths(out.lines);
  return out;
}

}  // namespace photic

// Chaining kept edge crossings into polylines (SPEC 1.4 step 6).
//
// The per-frame cost is dominated by this walk, so the parallel passes do the
// arithmetic first (which faces hold a segment, every crossing's attributes)
// and the sequential walk only follows indices and copies.
#include "photic/lines/trace.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <array>
#include <cstdint>

#include "photic/geometry/Geometry.h"
#include "photic/lines/strength.h"

namespace photic {

namespace {
struct Tracer {
  const MeshTopology& topo;
  const EdgeCrossings& x;
  std::vector<std::uint8_t> faceKept;  // kept crossings on the face's edges (0..3)
  std::vector<int> slot;               // edge → index into `kept`, or -1
  std::vector<int> kept;               // kept edges in index order
  std::vector<LineVertex> vertex;      // attributes of kept[i] (face filled in by the walk)
  std::vector<std::uint8_t> visited;   // per kept index

  bool isSegment(int f) const { return f >= 0 && faceKept[f] == 2; }
  int otherEdge(int f, int e) const {
    for (int i = 0; i < 3; ++i) {
      const int o = topo.faceEdges[f][i];
      if (o != e && slot[o] >= 0) return o;
    }
    return -1;
  }
  int degree(int e) const { return int(isSegment(topo.edgeFaces[e][0])) + int(isSegment(topo.edgeFaces[e][1])); }

  // Chains found so far, flat: chain c covers entries chainStart[c] ..
  // chainStart[c+1] of (kept index, face of the following segment).
  std::vector<int> chainSlot, chainFace, chainStart{0};
  std::vector<std::uint8_t> chainClosed;

  // Walks from edge `start` away from face `cameFrom` until the chain ends or closes.
  void walk(int start, int cameFrom) {
    bool closed = false;
    int e = start, prev = cameFrom;
    for (;;) {
      visited[slot[e]] = 1;
      const auto& ef = topo.edgeFaces[e];
      const int next = (isSegment(ef[0]) && ef[0] != prev) ? ef[0] : ((isSegment(ef[1]) && ef[1] != prev) ? ef[1] : -1);
      chainSlot.push_back(slot[e]);
      chainFace.push_back(next >= 0 ? next : (prev >= 0 ? prev : ef[0]));
      if (next < 0) break;
      const int o = otherEdge(next, e);
      if (o < 0) break;
      if (o == start) {
        closed = true;
        break;
      }
      if (visited[slot[o]]) break;  // cannot happen on a manifold mesh; guards bad input
      prev = next;
      e = o;
    }
    chainStart.push_back(int(chainSlot.size()));
    chainClosed.push_back(closed);
  }

  // ∫ g ds along chain c (SPEC 1.4 step 7), the same sum as lineStrength.
  double strength(std::size_t c) const {
    const int b = chainStart[c], n = chainStart[c + 1] - b;
    auto piece = [&](int i, int j) {
      const LineVertex &p = vertex[chainSlot[b + i]], &q = vertex[chainSlot[b + j]];
      return 0.5 * (p.gradientMagnitude + q.gradientMagnitude) * norm(p.position - q.position);
    };
    double s = 0;
    for (int i = 1; i < n; ++i) s += piece(i - 1, i);
    if (chainClosed[c] && n > 2) s += piece(n - 1, 0);
    return s;
  }

  Polyline polyline(std::size_t c, double strengthValue) const {
    Polyline line;
    line.closed = chainClosed[c];
    line.strength = strengthValue;
    line.vertices.reserve(chainStart[c + 1] - chainStart[c]);
    for (int i = chainStart[c]; i < chainStart[c + 1]; ++i) {
      const LineVertex& v = vertex[chainSlot[i]];
      // Crossings at t = 0 on several edges of one vertex coincide: keep one.
      if (!line.vertices.empty() && v.position == line.vertices.back().position) continue;
      line.vertices.push_back(v);
      line.vertices.back().face = chainFace[i];
    }
    if (line.closed && line.vertices.size() > 1 && line.vertices.front().position == line.vertices.back().position)
      line.vertices.pop_back();
    return line;
  }
};
}  // namespace

std::vector<Polyline> traceEdgeCrossings(const Geometry& geometry, const EdgeCrossings& crossings,
                                         const StrengthThreshold* threshold, double* appliedThreshold) {
  const auto& topo = geometry.topology();
  const auto& P = geometry.mesh().positions;
  const auto& N = geometry.vertexNormals();
  const std::size_t F = geometry.faceCount(), E = topo.edgeCount();
  Tracer tr{topo, crossings, std::vector<std::uint8_t>(F), std::vector<int>(E), {}, {}, {}, {}, {}, {0}, {}};

  for (std::size_t e = 0; e < E; ++e) {
    tr.slot[e] = crossings.t[e] >= 0 ? int(tr.kept.size()) : -1;
    if (crossings.t[e] >= 0) tr.kept.push_back(int(e));
  }
  tr.vertex.resize(tr.kept.size());
  tr.visited.assign(tr.kept.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tr.kept.size(), 2048), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const int e = tr.kept[i];
      const auto& ev = topo.edgeVertices[e];
      const double t = crossings.t[e];
      LineVertex& v = tr.vertex[i];
      v.position = (1 - t) * P[ev[0]] + t * P[ev[1]];
      v.normal = normalized((1 - t) * N[ev[0]] + t * N[ev[1]]);
      v.gradientMagnitude = crossings.gradientMagnitude[e];
    }
  });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, F, 8192), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t f = r.begin(); f < r.end(); ++f) {
      int n = 0;
      for (int i = 0; i < 3; ++i) n += tr.slot[topo.faceEdges[f][i]] >= 0;
      tr.faceKept[f] = std::uint8_t(n);
    }
  });

  // Open chains first, each started at an end (degree 1) so it is walked whole.
  for (std::size_t i = 0; i < tr.kept.size(); ++i)
    if (!tr.visited[i] && tr.degree(tr.kept[i]) == 1) tr.walk(tr.kept[i], -1);
  // What is left unvisited with degree 2 lies on closed loops.
  for (std::size_t i = 0; i < tr.kept.size(); ++i)
    if (!tr.visited[i] && tr.degree(tr.kept[i]) == 2) tr.walk(tr.kept[i], topo.edgeFaces[tr.kept[i]][1]);

  // Strength before any polyline is built, so lines below the threshold cost
  // no allocation.
  const std::size_t C = tr.chainClosed.size();
  std::vector<Polyline> strengthOnly(C);
  for (std::size_t c = 0; c < C; ++c) strengthOnly[c].strength = tr.strength(c);
  const double cut = threshold ? resolveThreshold(*threshold, strengthOnly) : 0.0;
  if (appliedThreshold) *appliedThreshold = threshold ? cut : 0.0;
  std::vector<Polyline> lines;
  for (std::size_t c = 0; c < C; ++c) {
    if (threshold && strengthOnly[c].strength < cut) continue;
    Polyline l = tr.polyline(c, strengthOnly[c].strength);
    if (l.vertices.size() >= 2) lines.push_back(std::move(l));
  }
  return lines;
}

}  // namespace photic

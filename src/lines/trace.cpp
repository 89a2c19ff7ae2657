// Chaining kept edge crossings into polylines (SPEC 1.4 step 6).
//
// Tracing is the one inherently sequential step of a frame, so everything
// that touches the big mesh arrays runs in parallel first: compacting the
// kept edges, their attributes, and each kept edge's two neighbours along the
// curve. The sequential walk then only follows a compact neighbour table, and
// strengths and polylines are built in parallel again, one slot per chain.
#include "photic/lines/trace.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "../core/parallel.h"

#include <algorithm>
#include <array>
#include <cstdint>

#include "photic/geometry/Geometry.h"
#include "photic/lines/strength.h"

namespace photic {

using detail::parallelFor;

struct TraceWorkspace::Buffers {
  std::vector<int> kept, slot, chainNode, chainFace, chainStart;
  std::vector<std::uint8_t> chainClosed, visited;
  std::vector<LineVertex> vertex;
  // Per kept crossing: the neighbouring kept crossing through each of its
  // edge's faces (-1: none) and that face; one record so a walk step is one load.
  struct Link {
    int next[2];
    int face[2];
    int ownFace;
  };
  std::vector<Link> link;
  std::vector<double> strength;
};

LineSet lineSetOf(LineType type, TracedLines&& traced) {
  LineSet out;
  out.type = type;
  out.lines = std::move(traced.lines);
  out.threshold = traced.appliedThreshold;
  out.candidates = traced.candidates;
  return out;
}

namespace {
// Indices e with t[e] >= 0, in increasing order, and the inverse map
// slot[e] (-1 when not kept). Blocked count / prefix / fill, so it is
// parallel and still deterministic.
void compactKept(const std::vector<float>& t, std::vector<int>& kept, std::vector<int>& slot) {
  const std::size_t E = t.size(), blocks = std::max<std::size_t>(1, std::min<std::size_t>(256, E / 4096));
  const std::size_t size = (E + blocks - 1) / blocks;
  std::vector<int> offset(blocks + 1, 0);
  slot.resize(E);
  parallelFor(blocks, 1, [&](std::size_t b) {
    int n = 0;
    for (std::size_t e = b * size, end = std::min(E, e + size); e < end; ++e) n += t[e] >= 0;
    offset[b + 1] = n;
  });
  for (std::size_t b = 0; b < blocks; ++b) offset[b + 1] += offset[b];
  kept.resize(offset[blocks]);
  parallelFor(blocks, 1, [&](std::size_t b) {
    int k = offset[b];
    for (std::size_t e = b * size, end = std::min(E, e + size); e < end; ++e) {
      if (t[e] >= 0) {
        slot[e] = k;
        kept[k++] = int(e);
      } else {
        slot[e] = -1;
      }
    }
  });
}
}  // namespace

TracedLines traceEdgeCrossings(const Geometry& geometry, const EdgeCrossings& crossings,
                               const std::optional<StrengthThreshold>& threshold, TraceWorkspace* workspace) {
  TraceWorkspace local;
  TraceWorkspace::Buffers& ws = (workspace ? *workspace : local).buffers.get();
  const auto& topo = geometry.topology();
  const auto& P = geometry.mesh().positions;
  const auto& N = geometry.vertexNormals();

  auto& kept = ws.kept;
  auto& slot = ws.slot;
  compactKept(crossings.t, kept, slot);
  const std::size_t K = kept.size();

  // Per kept crossing: its attributes, and through each of the edge's two
  // faces the neighbouring kept crossing when that face holds exactly two.
  auto& vertex = ws.vertex;
  auto& link = ws.link;
  vertex.resize(K);
  link.resize(K);
  parallelFor(K, 2048, [&](std::size_t i) {
    const int e = kept[i];
    const auto& ev = topo.edgeVertices[e];
    const double t = crossings.t[e];
    LineVertex& v = vertex[i];
    v.position = (1 - t) * P[ev[0]] + t * P[ev[1]];
    v.normal = normalized((1 - t) * N[ev[0]] + t * N[ev[1]]);
    v.gradientMagnitude = crossings.gradientMagnitude[e];
    TraceWorkspace::Buffers::Link& L = link[i];
    L.ownFace = topo.edgeFaces[e][0];
    for (int s = 0; s < 2; ++s) {
      const int f = topo.edgeFaces[e][s];
      L.next[s] = L.face[s] = -1;
      if (f < 0) continue;
      int other = -1, count = 0;
      for (int j = 0; j < 3; ++j) {
        const int o = topo.faceEdges[f][j];
        if (slot[o] >= 0) {
          ++count;
          if (o != e) other = slot[o];
        }
      }
      if (count == 2) {
        L.next[s] = other;
        L.face[s] = f;
      }
    }
  });
  auto degree = [&](std::size_t i) { return int(link[i].next[0] >= 0) + int(link[i].next[1] >= 0); };

  // Chains, flat: chain c covers entries chainStart[c] .. chainStart[c+1] of
  // (kept index, face of the following segment).
  auto& chainNode = ws.chainNode;
  auto& chainFace = ws.chainFace;
  auto& chainStart = ws.chainStart;
  auto& chainClosed = ws.chainClosed;
  auto& visited = ws.visited;
  chainNode.clear();
  chainFace.clear();
  chainClosed.clear();
  chainStart.assign(1, 0);
  visited.assign(K, 0);
  auto walk = [&](int start, int cameFromFace) {
    bool closed = false;
    int i = start, prevFace = cameFromFace;
    for (;;) {
      visited[i] = 1;
      const TraceWorkspace::Buffers::Link& L = link[i];
      const int s = (L.next[0] >= 0 && L.face[0] != prevFace) ? 0 : (L.next[1] >= 0 && L.face[1] != prevFace) ? 1 : -1;
      chainNode.push_back(i);
      chainFace.push_back(s >= 0 ? L.face[s] : (prevFace >= 0 ? prevFace : L.ownFace));
      if (s < 0) break;
      const int o = L.next[s];
      if (o == start) {
        closed = true;
        break;
      }
      if (visited[o]) break;  // cannot happen on a manifold mesh; guards bad input
      prevFace = L.face[s];
      i = o;
    }
    chainStart.push_back(int(chainNode.size()));
    chainClosed.push_back(closed);
  };
  // Open chains first, each started at an end (degree 1) so it is walked whole;
  // what is left with degree 2 lies on closed loops.
  for (std::size_t i = 0; i < K; ++i)
    if (!visited[i] && degree(i) == 1) walk(int(i), -1);
  for (std::size_t i = 0; i < K; ++i)
    if (!visited[i] && degree(i) == 2) walk(int(i), link[i].face[1]);

  // Strength of every chain (the sum of lineStrength) before any polyline is
  // built, so lines below the threshold cost no allocation.
  const std::size_t C = chainClosed.size();
  auto& strength = ws.strength;
  strength.resize(C);
  parallelFor(C, 64, [&](std::size_t c) {
    const int b = chainStart[c], n = chainStart[c + 1] - b;
    auto piece = [&](int x, int y) {
      const LineVertex &p = vertex[chainNode[b + x]], &q = vertex[chainNode[b + y]];
      return 0.5 * (p.gradientMagnitude + q.gradientMagnitude) * norm(p.position - q.position);
    };
    double s = 0;
    for (int k = 1; k < n; ++k) s += piece(k - 1, k);
    if (chainClosed[c] && n > 2) s += piece(n - 1, 0);
    strength[c] = s;
  });
  TracedLines out;
  const double cut = threshold ? resolveThreshold(*threshold, strength) : 0.0;
  out.appliedThreshold = cut;
  out.candidates = C;

  // Kept chains get consecutive output slots (a prefix count keeps the order).
  std::vector<int> outSlot(C + 1, 0);
  for (std::size_t c = 0; c < C; ++c) outSlot[c + 1] = outSlot[c] + int(!threshold || strength[c] >= cut);
  std::vector<Polyline>& lines = out.lines;
  lines.resize(outSlot[C]);
  parallelFor(C, 64, [&](std::size_t c) {
    if (outSlot[c + 1] == outSlot[c]) return;
    Polyline& line = lines[outSlot[c]];
    line.strength = strength[c];
    line.closed = chainClosed[c];
    line.vertices.reserve(chainStart[c + 1] - chainStart[c]);
    for (int k = chainStart[c]; k < chainStart[c + 1]; ++k) {
      const LineVertex& v = vertex[chainNode[k]];
      // Crossings at t = 0 on several edges of one vertex coincide: keep one.
      if (!line.vertices.empty() && v.position == line.vertices.back().position) continue;
      line.vertices.push_back(v);
      line.vertices.back().face = chainFace[k];
    }
    if (line.closed && line.vertices.size() > 1 && line.vertices.front().position == line.vertices.back().position)
      line.vertices.pop_back();
  });
  // A chain can shrink below two vertices only when all its crossings coincide.
  lines.erase(std::remove_if(lines.begin(), lines.end(), [](const Polyline& l) { return l.vertices.size() < 2; }),
              lines.end());
  return out;
}

}  // namespace photic

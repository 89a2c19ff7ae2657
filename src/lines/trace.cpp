// Chaining kept edge crossings into polylines (SPEC 1.4 step 6).
//
// Tracing is the one inherently sequential step of a frame, so everything
// that touches the big mesh arrays runs in parallel first: finding the kept
// edges, their points, and each kept edge's two neighbours along the curve.
// The sequential walk then only follows a compact neighbour table, and
// strengths and polylines are built in parallel again, one slot per chain.
//
// Which edges are kept is a bit per edge (E/8 bytes, in cache); a crossing's
// neighbours are found through its edge's wings (MeshTopology::edgeWings, read
// in edge order) without a branch on whether they are kept, which is as good
// as random; the neighbour's index is its rank among the kept bits, so no
// per-edge table is read (docs/performance.md, issue 8).
#include "photic/lines/trace.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>

#include "../core/parallel.h"
#include "photic/geometry/Geometry.h"
#include "photic/lines/strength.h"
#include "trace_chains.h"

namespace photic {

using detail::parallelFor;

struct TraceWorkspace::Buffers {
  std::vector<std::uint64_t> keptBits;  // bit e % 64 of word e / 64: edge e is kept
  std::vector<int> keptBefore;          // kept edges in the words before this one
  std::vector<int> kept;                // kept crossing i lies on edge kept[i]
  std::vector<int> chainNode, chainFace, chainStart;
  // Per chain entry: the point, its normal and the stored density.
  std::vector<Vec3> position, normal;
  std::vector<float> density;
  std::vector<int> entry;  // per kept crossing: its chain entry (-1: in no chain)
  std::vector<std::uint8_t> chainClosed, visited;
  // Per kept crossing: the neighbouring kept crossing through each of its
  // edge's faces (-1: none) and that face; one record so a walk step is one load.
  struct Link {
    int next[2];
    int face[2];
    int ownFace;
  };
  std::vector<Link> link;
  std::vector<double> strength;

  // Bits set in x, without the POPCNT instruction the baseline x86-64
  // target lacks (std::popcount would call libgcc's table walk).
  static int bitCount(std::uint64_t x) {
    x = x - ((x >> 1) & 0x5555555555555555ull);
    x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
    x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0full;
    return int((x * 0x0101010101010101ull) >> 56);
  }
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
using Buffers = TraceWorkspace::Buffers;

// The kept edges (t[e] >= 0) as bits, their running counts and, in
// increasing order, their indices. Parallel by blocks of words, deterministic.
void findKept(const std::vector<float>& t, Buffers& ws) {
  const std::size_t E = t.size(), W = (E + 63) / 64;
  ws.keptBits.resize(W);
  ws.keptBefore.resize(W + 1);
  parallelFor(W, 256, [&](std::size_t w) {
    std::uint64_t bits = 0;
    const std::size_t begin = w * 64, n = std::min<std::size_t>(64, E - begin);
    for (std::size_t j = 0; j < n; ++j) bits |= std::uint64_t(t[begin + j] >= 0) << j;
    ws.keptBits[w] = bits;
  });
  ws.keptBefore[0] = 0;
  for (std::size_t w = 0; w < W; ++w) ws.keptBefore[w + 1] = ws.keptBefore[w] + Buffers::bitCount(ws.keptBits[w]);
  ws.kept.resize(ws.keptBefore[W]);
  parallelFor(W, 256, [&](std::size_t w) {
    int k = ws.keptBefore[w];
    for (std::uint64_t bits = ws.keptBits[w]; bits; bits &= bits - 1)
      ws.kept[k++] = int(w * 64 + std::countr_zero(bits));
  });
}

constexpr std::size_t kLinkAhead = 16;

// The links of kept crossings begin .. end. Plain arrays and a plain loop:
// written as a parallel loop's body over the workspace's vectors, the
// compiler reloaded their data pointers after every store (10 % of a
// one-thread frame).
void linkRange(std::size_t begin, std::size_t end, const int* kept, const std::uint64_t* keptBits,
               const int* keptBefore, const std::array<int, 2>* edgeFaces, const std::array<int, 4>* edgeWings,
               Buffers::Link* link) {
  auto keptBit = [&](int e) { return int((keptBits[std::size_t(e) >> 6] >> (e & 63)) & 1); };
  // The kept index of a kept edge: its rank among the kept bits. The bits and
  // their running counts are E/8 and E/16 bytes, in L1; a per-edge table of
  // indices (E·4 bytes) was evicted by the edge rows streaming past and
  // missed on nearly every read.
  auto rank = [&](int e) {
    const std::size_t w = std::size_t(e) >> 6;
    return keptBefore[w] + Buffers::bitCount(keptBits[w] & ((std::uint64_t(1) << (e & 63)) - 1));
  };
  for (std::size_t i = begin; i < end; ++i) {
    // Kept edges are a sparse subset (a quarter on PEL frames) of rows that
    // the edge passes have pushed out of cache, too sparse for the hardware
    // prefetcher: ask for them ahead.
    if (i + kLinkAhead < end) {
      __builtin_prefetch(&edgeWings[kept[i + kLinkAhead]]);
      __builtin_prefetch(&edgeFaces[kept[i + kLinkAhead]]);
    }
    const int e = kept[i];
    Buffers::Link& L = link[i];
    L.ownFace = edgeFaces[e][0];
    for (int s = 0; s < 2; ++s) {
      const int f = edgeFaces[e][s];
      L.next[s] = L.face[s] = -1;
      if (f < 0) continue;
      // e itself is kept; the face holds two when exactly one wing is (or e
      // twice, on a degenerate face). Whether a wing is kept is as good as
      // random, so this is written without branches on it.
      const int w0 = edgeWings[e][2 * s], w1 = edgeWings[e][2 * s + 1];
      const int k0 = keptBit(w0), k1 = keptBit(w1);
      // With m ∈ {0, 1}, m ? x : y is m x + (1 − m) y: no jump to mispredict.
      const int m1 = k1 & int(w1 != e);
      const int m0 = k0 & int(w0 != e);
      const int other = rank(m1 * w1 + (1 - m1) * w0);  // meaningful when m1 | m0
      const int otherOrNone = (m1 | m0) * (other + 1) - 1;
      const int two = int(k0 + k1 == 1);
      L.next[s] = two * (otherOrNone + 1) - 1;
      L.face[s] = two * (f + 1) - 1;
    }
  }
}

// Through each of a kept crossing's edge's faces, the neighbouring kept
// crossing when that face holds exactly two.
void linkKept(const Geometry& geometry, Buffers& ws) {
  const auto& topo = geometry.topology();
  const std::size_t K = ws.kept.size(), block = 4096;
  ws.link.resize(K);
  parallelFor((K + block - 1) / block, 1, [&](std::size_t b) {
    linkRange(b * block, std::min(K, (b + 1) * block), ws.kept.data(), ws.keptBits.data(), ws.keptBefore.data(),
              topo.edgeFaces.data(), topo.edgeWings.data(), ws.link.data());
  });
}

// Chains, flat: chain c covers entries chainStart[c] .. chainStart[c+1] of
// (kept index, face of the following segment).
void walkChains(Buffers& ws) {
  const std::size_t K = ws.kept.size();
  const auto& link = ws.link;
  auto degree = [&](std::size_t i) { return int(link[i].next[0] >= 0) + int(link[i].next[1] >= 0); };
  ws.chainNode.clear();
  ws.chainFace.clear();
  ws.chainClosed.clear();
  ws.chainStart.assign(1, 0);
  ws.visited.assign(K, 0);
  auto walk = [&](int start, int cameFromFace) {
    bool closed = false;
    int i = start, prevFace = cameFromFace;
    for (;;) {
      ws.visited[i] = 1;
      const Buffers::Link& L = link[i];
      const int s = (L.next[0] >= 0 && L.face[0] != prevFace) ? 0 : (L.next[1] >= 0 && L.face[1] != prevFace) ? 1 : -1;
      ws.chainNode.push_back(i);
      ws.chainFace.push_back(s >= 0 ? L.face[s] : (prevFace >= 0 ? prevFace : L.ownFace));
      if (s < 0) break;
      const int o = L.next[s];
      if (o == start) {
        closed = true;
        break;
      }
      if (ws.visited[o]) break;  // cannot happen on a manifold mesh; guards bad input
      prevFace = L.face[s];
      i = o;
    }
    ws.chainStart.push_back(int(ws.chainNode.size()));
    ws.chainClosed.push_back(closed);
  };
  // Open chains first, each started at an end (degree 1) so it is walked whole;
  // what is left with degree 2 lies on closed loops.
  for (std::size_t i = 0; i < K; ++i)
    if (!ws.visited[i] && degree(i) == 1) walk(int(i), -1);
  for (std::size_t i = 0; i < K; ++i)
    if (!ws.visited[i] && degree(i) == 2) walk(int(i), link[i].face[1]);
}
// Point, normal and density of every chain entry, in chain order, so that
// strengths and polylines read them in sequence.
// How far ahead placeChainEntries prefetches.
constexpr std::size_t kAhead = 12;

void placeChainEntries(const Geometry& geometry, const EdgeCrossings& crossings, Buffers& ws) {
  const auto& ev = geometry.topology().edgeVertices;
  const auto& P = geometry.mesh().positions;
  const auto& N = geometry.vertexNormals();
  const std::size_t n = ws.chainNode.size(), K = ws.kept.size();
  ws.position.resize(n);
  ws.normal.resize(n);
  ws.density.resize(n);
  // In edge order (the lower end vertices ascend), writing each to its entry.
  ws.entry.assign(K, -1);
  for (std::size_t k = 0; k < n; ++k) ws.entry[ws.chainNode[k]] = int(k);
  const std::size_t block = 4096;
  parallelFor((K + block - 1) / block, 1, [&](std::size_t b) {
    const std::size_t end = std::min(K, (b + 1) * block);
    for (std::size_t i = b * block; i < end; ++i) {
      // The far ends' points and normals are scattered over the mesh and,
      // after the derivative passes, out of cache: ask for them early.
      if (i + kAhead < end) {
        const int ahead = ev[ws.kept[i + kAhead]][1];
        __builtin_prefetch(&P[ahead]);
        __builtin_prefetch(&N[ahead]);
      }
      const int k = ws.entry[i];
      if (k < 0) continue;
      const int e = ws.kept[i];
      const double t = crossings.t[e];
      ws.position[k] = (1 - t) * P[ev[e][0]] + t * P[ev[e][1]];
      ws.normal[k] = normalized((1 - t) * N[ev[e][0]] + t * N[ev[e][1]]);
      ws.density[k] = crossings.gradientMagnitude[e];
    }
  });
}
}  // namespace

namespace detail {

CrossingChains traceChains(const Geometry& geometry, const EdgeCrossings& crossings, TraceWorkspace& workspace) {
  Buffers& ws = workspace.buffers.get();
  findKept(crossings.t, ws);
  linkKept(geometry, ws);
  walkChains(ws);
  placeChainEntries(geometry, crossings, ws);
  return {ws.kept, ws.chainNode, ws.chainFace, ws.chainStart, ws.position, ws.normal, ws.density, ws.chainClosed};
}

void chainVertices(const CrossingChains& chains, std::size_t c, std::vector<LineVertex>& out,
                   std::vector<int>* entry) {
  const std::size_t first = out.size();
  for (int k = chains.start[c]; k < chains.start[c + 1]; ++k) {
    // Crossings at t = 0 on several edges of one vertex coincide: keep one.
    if (out.size() > first && chains.position[k] == out.back().position) continue;
    LineVertex& v = out.emplace_back();
    v.position = chains.position[k];
    v.normal = chains.normal[k];
    v.gradientMagnitude = chains.density[k];
    v.face = chains.face[k];
    if (entry) entry->push_back(k);
  }
  if (chains.closed[c] && out.size() > first + 1 && out[first].position == out.back().position) {
    out.pop_back();
    if (entry) entry->pop_back();
  }
}

}  // namespace detail

TracedLines traceEdgeCrossings(const Geometry& geometry, const EdgeCrossings& crossings,
                               const std::optional<StrengthThreshold>& threshold, TraceWorkspace* workspace) {
  TraceWorkspace local;
  TraceWorkspace& frame = workspace ? *workspace : local;
  const detail::CrossingChains chains = detail::traceChains(geometry, crossings, frame);
  Buffers& ws = frame.buffers.get();
  // Strength of every chain (the sum of lineStrength) before any polyline is
  // built, so lines below the threshold cost no allocation.
  const std::size_t C = chains.size();
  auto& strength = ws.strength;
  strength.resize(C);
  parallelFor(C, 64, [&](std::size_t c) {
    const int b = chains.start[c], n = chains.start[c + 1] - b;
    auto piece = [&](int x, int y) {
      const double gp = chains.density[b + x], gq = chains.density[b + y];
      return 0.5 * (gp + gq) * norm(chains.position[b + x] - chains.position[b + y]);
    };
    double s = 0;
    for (int k = 1; k < n; ++k) s += piece(k - 1, k);
    if (chains.closed[c] && n > 2) s += piece(n - 1, 0);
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
    line.closed = chains.closed[c];
    line.vertices.reserve(chains.start[c + 1] - chains.start[c]);
    detail::chainVertices(chains, c, line.vertices);
  });
  lines.erase(std::remove_if(lines.begin(), lines.end(), [](const Polyline& l) { return l.vertices.size() < 2; }),
              lines.end());
  return out;
}

}  // namespace photic

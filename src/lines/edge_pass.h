// The per-edge pass every zero-set line type shares (SPEC 1.4 step 5): one
// parallel loop over the mesh edges that fills EdgeCrossings for the tracer.
#pragma once
#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

#include "../core/parallel.h"
#include "photic/geometry/Geometry.h"
#include "photic/lines/trace.h"

namespace photic::detail {

// A vertex's side for a zero-crossing pass: 0 where it takes part in no
// crossing, else 1 where its value is ≥ 0 and 2 where it is < 0 (NaN included),
// the sides zeroCrossing tells apart. A byte per vertex is a table that stays
// in cache, so an edge pass rejects the edges whose ends lie on one side
// (nearly all of them) without reading the values themselves.
inline std::uint8_t signCode(double value, bool valid) { return valid ? (value >= 0 ? 1 : 2) : 0; }

// Both ends valid and on opposite sides: zeroCrossing of their values is ≥ 0.
inline bool mayCross(const std::vector<std::uint8_t>& code, int a, int b) { return (code[a] | code[b]) == 3; }

// cross(a, b, density) returns the crossing parameter t on edge (a, b) (< 0:
// none kept) and sets the strength density there. `x` keeps its capacity, so
// a caller that loops (isophote levels) reuses the buffers.
template <class Cross>
void crossEdges(const Geometry& geometry, EdgeCrossings& x, Cross&& cross) {
  const auto& topo = geometry.topology();
  const std::size_t E = topo.edgeCount();
  x.t.resize(E);
  x.gradientMagnitude.resize(E);
  parallelFor(E, 8192, [&](std::size_t e) {
    double density = 0;
    const float t = cross(topo.edgeVertices[e][0], topo.edgeVertices[e][1], density);
    x.t[e] = t;
    x.gradientMagnitude[e] = t >= 0 ? float(density) : 0.f;
  });
}

// crossEdges in two passes, for fields whose zero set crosses a good part of
// the edges (PELs: h changes sign on a quarter of them): first `candidate(a,
// b)`, a cheap test that must hold wherever cross keeps a crossing, for every
// edge without a branch on its answer (a branch would be mispredicted on
// every few edges), then cross only on the candidates. Same result as
// crossEdges(geometry, x, cross).
template <class Candidate, class Cross>
void crossCandidateEdges(const Geometry& geometry, EdgeCrossings& x, Candidate&& candidate, Cross&& cross) {
  const auto& topo = geometry.topology();
  const std::size_t E = topo.edgeCount(), W = (E + 63) / 64;
  x.t.resize(E);
  x.gradientMagnitude.resize(E);
  // 64 edges at a time: their candidate bits, then cross on the set bits.
  parallelFor(W, 64, [&](std::size_t w) {
    std::uint64_t word = 0;
    const std::size_t begin = w * 64, n = std::min<std::size_t>(64, E - begin);
    for (std::size_t j = 0; j < n; ++j) {
      const auto& ev = topo.edgeVertices[begin + j];
      word |= std::uint64_t(candidate(ev[0], ev[1])) << j;
      x.t[begin + j] = -1.f;
      x.gradientMagnitude[begin + j] = 0.f;
    }
    for (; word; word &= word - 1) {
      const std::size_t e = begin + std::countr_zero(word);
      double density = 0;
      const float t = cross(topo.edgeVertices[e][0], topo.edgeVertices[e][1], density);
      x.t[e] = t;
      x.gradientMagnitude[e] = t >= 0 ? float(density) : 0.f;
    }
  });
}

// crossEdges for line types whose trim applies per segment, as rtsc applies
// its thresholds: cross(a, b, density, strong) also says whether the crossing
// passes the trim. A face's segment is drawn when either of its two ends
// passes, so a crossing that does not is kept only where a face holding
// exactly two crossings joins it to one that does. Lines thus end one segment
// beyond the last strong crossing instead of one short of it, which on
// coarse meshes is most of a face.
template <class Cross>
void crossEdgesTrimmedPerSegment(const Geometry& geometry, EdgeCrossings& x, Cross&& cross) {
  const auto& topo = geometry.topology();
  const std::size_t E = topo.edgeCount();
  std::vector<std::uint8_t> strong(E), drop(E);
  x.t.resize(E);
  x.gradientMagnitude.resize(E);
  parallelFor(E, 8192, [&](std::size_t e) {
    double density = 0;
    bool s = false;
    const float t = cross(topo.edgeVertices[e][0], topo.edgeVertices[e][1], density, s);
    x.t[e] = t;
    x.gradientMagnitude[e] = t >= 0 ? float(density) : 0.f;
    strong[e] = t >= 0 && s;
  });
  parallelFor(E, 8192, [&](std::size_t e) {
    drop[e] = 0;
    if (x.t[e] < 0 || strong[e]) return;
    bool joined = false;
    for (int side = 0; side < 2 && !joined; ++side) {
      const int f = topo.edgeFaces[e][side];
      if (f < 0) continue;
      int count = 0;
      bool strongOther = false;
      for (int j = 0; j < 3; ++j) {
        const int o = topo.faceEdges[f][j];
        if (x.t[o] < 0) continue;
        ++count;
        strongOther = strongOther || (o != int(e) && strong[o]);
      }
      joined = count == 2 && strongOther;
    }
    drop[e] = !joined;
  });
  parallelFor(E, 8192, [&](std::size_t e) {
    if (drop[e]) x.t[e] = -1.f, x.gradientMagnitude[e] = 0.f;
  });
}

}  // namespace photic::detail

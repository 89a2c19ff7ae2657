// Zero-crossing tracing shared by every line type that is the zero set of a
// per-vertex scalar (PELs, smooth contours, ...). SPEC 1.4 steps 5–6.
#pragma once
#include <cstddef>
#include <optional>
#include <vector>

#include "photic/core/scratch.h"
#include "photic/lines/LineSet.h"
#include "photic/lines/strength.h"

namespace photic {

class Geometry;

// One entry per mesh edge. t in (0,1) places the kept crossing at
// (1-t)·p_a + t·p_b on edge (a,b) = topology().edgeVertices[e]; t < 0 means
// the edge has no kept crossing. gradientMagnitude is the value stored on the
// line vertex (interpolated by the caller with the same t).
struct EdgeCrossings {
  std::vector<float> t;
  std::vector<float> gradientMagnitude;
};

// Linear zero crossing of a (value at a) and b (value at b): t = a/(a-b) when
// the signs differ, else -1. Zero counts as positive, so a vertex value of
// exactly 0 (common on symmetric meshes) neither breaks a curve nor doubles it.
inline float zeroCrossing(double a, double b) {
  if ((a >= 0) == (b >= 0)) return -1.f;
  return static_cast<float>(a / (a - b));
}

// Buffers the tracer reuses from frame to frame, so that a steady stream of
// frames allocates nothing large (fresh memory is costly: every page must be
// faulted in). Opaque: what it holds is the tracer's own business
// (src/lines/trace.cpp); it is made on first use and moves, never copies.
struct TraceWorkspace {
  struct Buffers;  // defined in src/lines/trace.cpp
  Scratch<Buffers> buffers;
};

// What one trace found: the polylines that passed the threshold, the
// absolute strength that was applied (0 without a threshold) and how many
// chains there were before it.
struct TracedLines {
  std::vector<Polyline> lines;
  double appliedThreshold = 0;
  std::size_t candidates = 0;
};

// Joins the two kept crossings of every face that has exactly two into a
// segment and chains segments through shared edges into polylines: open
// curves end where a face has a single kept crossing or at the boundary;
// everything else becomes closed loops. Deterministic: the result depends only
// on the inputs, never on thread count. Every polyline's strength is set
// (strength.h); with a threshold, lines below it are dropped before they are
// built (SPEC 1.4 step 7). `workspace` may be null.
TracedLines traceEdgeCrossings(const Geometry& geometry, const EdgeCrossings& crossings,
                               const std::optional<StrengthThreshold>& threshold = std::nullopt,
                               TraceWorkspace* workspace = nullptr);

// The line set of one type made of a trace (lines, applied threshold, candidates).
LineSet lineSetOf(LineType type, TracedLines&& traced);

}  // namespace photic

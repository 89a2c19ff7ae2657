// Internal: the chain level of the tracer (trace.cpp), for line types that
// build their own polylines from the chains (suggestive contours cut them to
// their test as they build them, so the untrimmed zero set is never made
// into polylines).
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "photic/lines/trace.h"

namespace photic::detail {

// The chains of one trace, viewing the workspace they were traced into
// (valid until it is traced into again). Kept crossing i lies on mesh edge
// edge[i]; chain c is the kept crossings node[start[c]] .. node[start[c+1]-1]
// in order, face[k] the face of the segment that follows entry k (the
// vertex's `face`), closed[c] whether the last joins the first. Chains come in
// the order traceEdgeCrossings makes its polylines. Per entry k: position[k],
// normal[k] and density[k] are the crossing's point, interpolated unit normal
// and stored density (EdgeCrossings::gradientMagnitude).
struct CrossingChains {
  std::span<const int> edge, node, face, start;
  std::span<const Vec3> position, normal;
  std::span<const float> density;
  std::span<const std::uint8_t> closed;
  std::size_t size() const { return closed.size(); }
};

// Finds the chains of the kept crossings (traceEdgeCrossings without the
// strengths, the threshold and the polylines).
CrossingChains traceChains(const Geometry& geometry, const EdgeCrossings& crossings, TraceWorkspace& workspace);

// Chain c's vertices as traceEdgeCrossings' polyline holds them: crossings
// that coincide (t = 0 on several edges of one vertex) kept once, and a loop's
// last vertex dropped when it equals its first. Appends to `out`, and with
// `entry` each vertex's chain entry k to it.
void chainVertices(const CrossingChains& chains, std::size_t c, std::vector<LineVertex>& out,
                   std::vector<int>* entry = nullptr);

}  // namespace photic::detail

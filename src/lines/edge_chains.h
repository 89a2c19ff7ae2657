// Internal to src/lines: chaining of marked mesh edges into polylines, shared
// by every line type that runs along mesh edges (mesh contours, boundaries,
// creases; SPEC 2).
#pragma once
#include <cstdint>
#include <vector>

#include "photic/lines/LineSet.h"

namespace photic {
class Geometry;
}

namespace photic::detail {

// Chains the edges e with marked[e] != 0 into polylines through vertices where
// exactly two marked edges meet; chains end at vertices of any other degree
// (junctions, ends), and what remains are closed loops. Line vertices are mesh
// vertices with their vertex normals and gradientMagnitude 1 (strength =
// length unless the caller rescales it). Deterministic: the order follows the
// vertex and edge numbering only. `edges` lists the marked edges in
// ascending order; the work is in their number, not the mesh's size.
std::vector<Polyline> chainMarkedEdges(const Geometry& geometry, const std::vector<int>& edges);

// The edges e with marked[e] != 0, ascending.
std::vector<int> markedEdges(const std::vector<std::uint8_t>& marked);

// The line set of one edge-following type: the chains with their strengths
// (length), every chain a candidate.
LineSet markedEdgeLines(const Geometry& geometry, const std::vector<int>& edges, LineType type);

}  // namespace photic::detail

// The per-edge pass every zero-set line type shares (SPEC 1.4 step 5): one
// parallel loop over the mesh edges that fills EdgeCrossings for the tracer.
#pragma once
#include "../core/parallel.h"
#include "photic/geometry/Geometry.h"
#include "photic/lines/trace.h"

namespace photic::detail {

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

}  // namespace photic::detail

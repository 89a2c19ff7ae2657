// Boundaries and creases (SPEC 2): marked mesh edges, chained.
#include "photic/lines/mesh_features.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "../core/parallel.h"
#include "edge_chains.h"
#include "photic/core/error.h"
#include "photic/geometry/Geometry.h"

namespace photic {

LineSet boundaries(const Geometry& geometry) {
  const auto& topo = geometry.topology();
  std::vector<std::uint8_t> marked(topo.edgeCount());
  detail::parallelFor(topo.edgeCount(), 8192, [&](std::size_t e) { marked[e] = topo.edgeFaces[e][1] < 0; });
  return detail::markedEdgeLines(geometry, detail::markedEdges(marked), LineType::Boundary);
}

LineSet creases(const Geometry& geometry, double dihedralDegrees) {
  if (!(dihedralDegrees > 0 && dihedralDegrees < 180))
    throw ParameterError("crease angle " + std::to_string(dihedralDegrees) + " is outside (0, 180) degrees");
  // Geometry::creaseEdges compares cosines: N0 · N1 < cos θ  ⟺  angle(N0, N1)
  // > θ. Degenerate faces (zero normal) give 0 and so would count as a 90°
  // fold only when θ < 90°; they are left out instead, since their normal
  // says nothing.
  return detail::markedEdgeLines(geometry, geometry.creaseEdges(dihedralDegrees), LineType::Crease);
}

}  // namespace photic

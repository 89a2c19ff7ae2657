// Isophotes (SPEC 2 table; docs/feature-lines.md).
#include "edge_pass.h"
#include "photic/lines/isophotes.h"

#include <cmath>
#include <vector>

#include "../core/parallel.h"
#include "photic/geometry/Geometry.h"
#include "photic/lighting/illumination.h"
#include "photic/lines/trace.h"

namespace photic {

LineSet isophotes(const Geometry& geometry, const Camera& camera, MainLight light, const std::vector<double>& levels) {
  const std::size_t V = geometry.vertexCount();
  // The same f the PEL stage differentiates, so the two line types agree on
  // what "the illumination" is.
  std::vector<double> f;
  mainIllumination(camera, light, 1.0, geometry.mesh().positions, geometry.vertexNormals(), f);
  const auto& op = geometry.vertexGradient();
  std::vector<double> gradient(V);
  detail::parallelFor(V, 2048, [&](std::size_t v) {
    double gu, gw;
    op.applyAt(f.data(), int(v), gu, gw);
    gradient[v] = std::sqrt(gu * gu + gw * gw);
  });

  LineSet out;
  out.type = LineType::Isophote;
  EdgeCrossings x;
  TraceWorkspace workspace;
  for (const double c : levels) {
    detail::crossEdges(geometry, x, [&](int a, int b, double& density) {
      const float t = zeroCrossing(f[a] - c, f[b] - c);
      density = (1 - t) * gradient[a] + t * gradient[b];
      return t;
    });
    for (auto& line : traceEdgeCrossings(geometry, x, std::nullopt, &workspace).lines)
      out.lines.push_back(std::move(line));
  }
  out.candidates = out.lines.size();
  return out;
}

}  // namespace photic

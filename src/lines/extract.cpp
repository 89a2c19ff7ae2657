#include "photic/lines/extract.h"

#include <algorithm>
#include <string>

#include "photic/core/error.h"
#include "photic/lines/contours.h"

namespace photic {

namespace {
constexpr LineType kAvailable[] = {LineType::Pel, LineType::Contour, LineType::MeshContour};
}  // namespace

std::span<const LineType> availableLineTypes() { return kAvailable; }

bool isAvailable(LineType type) { return std::find(std::begin(kAvailable), std::end(kAvailable), type) != std::end(kAvailable); }

bool liesOnVisibilityBoundary(LineType type) { return type == LineType::Contour || type == LineType::MeshContour; }

LineSet extractLines(LineType type, const Geometry& geometry, const PreparedLights& lights, const Camera& camera,
                     const LineParameters& params, PelWorkspace* pel) {
  LineSet out;
  switch (type) {
    case LineType::Pel: {
      // The PEL stage thresholds while tracing: weak lines are never built.
      PelParameters p;
      p.threshold = params.threshold;
      return photicExtremumLines(geometry, lights, camera, p, pel);
    }
    case LineType::Contour: out = smoothContours(geometry, camera); break;
    case LineType::MeshContour: out = meshContours(geometry, camera); break;
    default: throw ParameterError("line type '" + toString(type) + "' cannot be drawn yet");
  }
  out.candidates = out.lines.size();
  out.threshold = applyThreshold(out.lines, params.threshold);
  return out;
}

}  // namespace photic

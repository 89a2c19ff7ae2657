#include <string>
#include <vector>

#include "photic/core/error.h"
#include "photic/output/Drawing.h"

namespace photic {

namespace {
// Depth (working-space units) below which a point counts as behind the eye.
// Points just in front of it project far outside the image; it is kept small
// so that nothing a camera actually frames is cut.
constexpr double kNearDepth = 1e-3;

std::vector<Polyline2D> projectAll(const Polyline& line, const Projector& projector) {
  Polyline2D out;
  out.closed = line.closed;
  out.points.reserve(line.vertices.size());
  for (const LineVertex& v : line.vertices) out.points.push_back(projector.toPixel(v.position));
  return {std::move(out)};
}

// Splits the polyline where it crosses the near plane and keeps the parts in
// front; each crossing gets an interpolated end point exactly on the plane.
std::vector<Polyline2D> projectClipped(const Polyline& line, const Projector& projector,
                                       const std::vector<double>& depth) {
  const std::size_t n = line.vertices.size();
  // A closed loop is walked as an open one that returns to its first vertex.
  const std::size_t steps = line.closed ? n + 1 : n;
  std::vector<Polyline2D> pieces;
  Polyline2D current;
  const auto flush = [&] {
    if (!current.points.empty()) pieces.push_back(std::move(current));
    current = Polyline2D{};
  };
  for (std::size_t k = 0; k < steps; ++k) {
    const std::size_t i = k % n;
    const bool inside = depth[i] >= kNearDepth;
    if (k > 0) {
      const std::size_t j = (k - 1) % n;
      const bool prevInside = depth[j] >= kNearDepth;
      if (inside != prevInside) {
        const double t = (kNearDepth - depth[j]) / (depth[i] - depth[j]);
        const Vec3 a = line.vertices[j].position, b = line.vertices[i].position;
        current.points.push_back(projector.toPixel(a + (b - a) * t));
        if (prevInside) flush();
      }
    }
    if (inside) current.points.push_back(projector.toPixel(line.vertices[i].position));
  }
  flush();
  // The walk of a loop starts and ends at vertex 0; if it is visible the first
  // and last pieces meet there and are one piece.
  if (line.closed && depth[0] >= kNearDepth && pieces.size() >= 2) {
    Polyline2D& last = pieces.back();
    const Polyline2D& first = pieces.front();
    last.points.insert(last.points.end(), first.points.begin() + 1, first.points.end());
    pieces.erase(pieces.begin());
  }
  return pieces;
}
}  // namespace

std::vector<Polyline2D> projectPolylines(const std::vector<Polyline>& lines, const Projector& projector) {
  return projectPolylines(lines, projector, std::vector<double>(lines.size(), 1.0));
}

std::vector<Polyline2D> projectPolylines(const std::vector<Polyline>& lines, const Projector& projector,
                                         const std::vector<double>& opacity) {
  if (opacity.size() != lines.size())
    throw ParameterError("projectPolylines: " + std::to_string(opacity.size()) + " opacities for " +
                         std::to_string(lines.size()) + " lines");
  const bool perspective = projector.camera().isPerspective();
  std::vector<Polyline2D> result;
  result.reserve(lines.size());
  std::vector<double> depth;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Polyline& line = lines[i];
    if (line.vertices.empty()) continue;
    bool cut = false;
    if (perspective) {
      depth.clear();
      for (const LineVertex& v : line.vertices) {
        depth.push_back(projector.depth(v.position));
        cut = cut || depth.back() < kNearDepth;
      }
    }
    auto pieces = cut ? projectClipped(line, projector, depth) : projectAll(line, projector);
    for (auto& p : pieces) {
      p.opacity = opacity[i];
      result.push_back(std::move(p));
    }
  }
  return result;
}

}  // namespace photic

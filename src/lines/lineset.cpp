#include "photic/core/error.h"
#include "photic/lines/LineSet.h"
#include "photic/lines/extract.h"

namespace photic {

double polylineLength(const Polyline& line) {
  const auto& v = line.vertices;
  double length = 0;
  for (std::size_t i = 1; i < v.size(); ++i) length += norm(v[i].position - v[i - 1].position);
  if (line.closed && v.size() > 2) length += norm(v.front().position - v.back().position);
  return length;
}

std::size_t LineSet::vertexCount() const {
  std::size_t n = 0;
  for (const auto& l : lines) n += l.vertices.size();
  return n;
}

double LineSet::totalLength() const {
  double total = 0;
  for (const auto& l : lines) total += polylineLength(l);
  return total;
}

std::string toString(LineType type) {
  switch (type) {
    case LineType::Pel: return "pel";
    case LineType::Contour: return "contours";
    case LineType::MeshContour: return "mesh-contours";
    case LineType::Boundary: return "boundaries";
    case LineType::Crease: return "creases";
    case LineType::SuggestiveContour: return "suggestive-contours";
    case LineType::SuggestiveHighlight: return "suggestive-highlights";
    case LineType::PrincipalHighlight: return "principal-highlights";
    case LineType::Ridge: return "ridges";
    case LineType::Valley: return "valleys";
    case LineType::ApparentRidge: return "apparent-ridges";
    case LineType::Isophote: return "isophotes";
    case LineType::MeanCurvatureZero: return "mean-curvature-zeros";
    case LineType::GaussianCurvatureZero: return "gaussian-curvature-zeros";
  }
  return "unknown";
}

LineType lineTypeFromString(const std::string& s) {
  std::string known;
  for (LineType t : availableLineTypes()) {
    const std::string name = toString(t);
    if (s == name || s + "s" == name) return t;  // the singular is accepted too
    known += (known.empty() ? "" : ", ") + name;
  }
  if (s == "pels") return LineType::Pel;
  throw ParameterError("unknown line type '" + s + "' (expected " + known + ")");
}

}  // namespace photic

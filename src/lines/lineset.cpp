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

double totalLength(const std::vector<Polyline>& lines) {
  double total = 0;
  for (const auto& l : lines) total += polylineLength(l);
  return total;
}

double LineSet::totalLength() const { return photic::totalLength(lines); }

std::string toString(LineType type) { return isAvailable(type) ? lineTypeInfo(type).name : "unknown"; }

LineType lineTypeFromString(const std::string& s) {
  std::string known;
  for (const LineTypeInfo& info : lineTypeTable()) {
    const std::string name = info.name;
    if (s == name || s + "s" == name) return info.type;  // the singular is accepted too
    known += (known.empty() ? "" : ", ") + name;
  }
  if (s == "pels") return LineType::Pel;
  throw ParameterError("unknown line type '" + s + "' (expected " + known + ")");
}

}  // namespace photic

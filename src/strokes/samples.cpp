// Samples of the visible projected lines (SPEC 4.1): fixed arc-length spacing,
// each with an undirected unit tangent from a least-squares line fit to the
// line around it.
#include "photic/strokes/samples.h"

#include <algorithm>
#include <cmath>

#include "checks.h"

namespace photic {

namespace {

// One input line made ready for arc-length queries. Non-finite points are left
// out (the pipeline's input, not the user's: skipping them beats failing a
// frame) and so are repeats of the previous point, so every segment has a
// positive length. A closed line carries its first point again at the end, so
// the closing segment is a segment like the others.
struct ArcPolyline {
  std::vector<Vec2> points;
  std::vector<double> depth, gradient;
  std::vector<double> arc;  // arc[k]: arc length from points[0] to points[k]
  bool closed = false;
  double length() const { return arc.empty() ? 0 : arc.back(); }
};

bool isFinite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// A per-point attribute, 0 where the line carries fewer values than points.
double attribute(const std::vector<double>& values, std::size_t k) { return k < values.size() ? values[k] : 0.0; }

void append(ArcPolyline& poly, Vec2 p, double depth, double gradient) {
  poly.arc.push_back(poly.points.empty() ? 0.0 : poly.arc.back() + norm(p - poly.points.back()));
  poly.points.push_back(p);
  poly.depth.push_back(depth);
  poly.gradient.push_back(gradient);
}

ArcPolyline prepare(const StrokeInputLine& line) {
  ArcPolyline poly;
  for (std::size_t k = 0; k < line.points.size(); ++k) {
    const Vec2 p = line.points[k];
    if (!isFinite(p) || (!poly.points.empty() && p == poly.points.back())) continue;
    append(poly, p, attribute(line.depth, k), attribute(line.gradientMagnitude, k));
  }
  if (!line.closed) return poly;
  // A loop given with its first point repeated at the end closes the same way.
  if (poly.points.size() > 1 && poly.points.back() == poly.points.front()) {
    poly.points.pop_back();
    poly.depth.pop_back();
    poly.gradient.pop_back();
    poly.arc.pop_back();
  }
  // As for Polyline (LineSet.h): only three or more points make a loop.
  if (poly.points.size() > 2) {
    poly.closed = true;
    append(poly, poly.points.front(), poly.depth.front(), poly.gradient.front());
  }
  return poly;
}

// The segment k (points k, k + 1) holding arc length s, and where on it.
struct ArcPosition {
  std::size_t segment = 0;
  double t = 0;
};

ArcPosition onSegment(const ArcPolyline& poly, std::size_t k, double s) {
  const double t = (s - poly.arc[k]) / (poly.arc[k + 1] - poly.arc[k]);
  return {k, std::clamp(t, 0.0, 1.0)};
}

ArcPosition locate(const ArcPolyline& poly, double s) {
  const auto it = std::upper_bound(poly.arc.begin(), poly.arc.end(), s);
  const std::size_t last = poly.points.size() - 2;
  return onSegment(poly, std::min(last, std::size_t(std::max<std::ptrdiff_t>(0, it - poly.arc.begin() - 1))), s);
}

double lerp(double a, double b, double t) { return a + (b - a) * t; }
Vec2 lerp(Vec2 a, Vec2 b, double t) { return a + (b - a) * t; }

Vec2 pointAt(const ArcPolyline& poly, ArcPosition at) {
  return lerp(poly.points[at.segment], poly.points[at.segment + 1], at.t);
}

// Zeroth, first and second moments of a set of segments, each point weighted
// by arc length (the line as a curve, not its vertices, so the fit does not
// depend on how densely the input was sampled). Coordinates are taken
// relative to the sample, which keeps the second moments well conditioned.
struct Moments {
  double w = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;

  // ∫ over the segment a → b of 1, x, x xᵀ by arc length, in closed form:
  // with x(t) = a + t (b − a), ∫₀¹ x xᵀ dt = (a aᵀ + b bᵀ)/3 + (a bᵀ + b aᵀ)/6.
  void addSegment(Vec2 a, Vec2 b) {
    const double l = norm(b - a);
    w += l;
    sx += l * (a.x + b.x) / 2;
    sy += l * (a.y + b.y) / 2;
    sxx += l * (a.x * a.x + b.x * b.x + a.x * b.x) / 3;
    syy += l * (a.y * a.y + b.y * b.y + a.y * b.y) / 3;
    sxy += l * (2 * a.x * a.y + 2 * b.x * b.y + a.x * b.y + b.x * a.y) / 6;
  }
};

// Adds the part of the line between arc lengths s0 ≤ s1 (both in [0, length]).
void addInterval(const ArcPolyline& poly, double s0, double s1, Vec2 centre, Moments& m) {
  if (s1 <= s0) return;
  for (std::size_t k = locate(poly, s0).segment; k + 1 < poly.points.size() && poly.arc[k] < s1; ++k) {
    const double a = std::max(s0, poly.arc[k]), b = std::min(s1, poly.arc[k + 1]);
    if (b <= a) continue;
    m.addSegment(pointAt(poly, onSegment(poly, k, a)) - centre, pointAt(poly, onSegment(poly, k, b)) - centre);
  }
}

// The arc-length window [s − radius, s + radius]: clipped at an open line's
// ends (the fit never reaches past them), wrapped round a closed one, and the
// whole loop once the window would cover it.
Moments windowMoments(const ArcPolyline& poly, double s, double radius, Vec2 centre) {
  Moments m;
  const double length = poly.length();
  if (!poly.closed) {
    addInterval(poly, std::max(0.0, s - radius), std::min(length, s + radius), centre, m);
  } else if (2 * radius >= length) {
    addInterval(poly, 0, length, centre, m);
  } else if (s - radius < 0) {
    addInterval(poly, s - radius + length, length, centre, m);
    addInterval(poly, 0, s + radius, centre, m);
  } else if (s + radius > length) {
    addInterval(poly, s - radius, length, centre, m);
    addInterval(poly, 0, s + radius - length, centre, m);
  } else {
    addInterval(poly, s - radius, s + radius, centre, m);
  }
  return m;
}

// The covariance's principal eigenvector: the direction of the total
// least-squares line. A window whose spread is the same in every direction
// (a whole circle, say) has none; the caller then takes the segment's own.
bool principalDirection(const Moments& m, Vec2& direction) {
  if (!(m.w > 0)) return false;
  const double mx = m.sx / m.w, my = m.sy / m.w;
  const double cxx = m.sxx / m.w - mx * mx, cyy = m.syy / m.w - my * my, cxy = m.sxy / m.w - mx * my;
  const double gap = std::hypot(cxx - cyy, 2 * cxy);  // λ₁ − λ₂
  if (!(gap > 1e-12 * std::abs(cxx + cyy))) return false;
  const double angle = 0.5 * std::atan2(2 * cxy, cxx - cyy);
  direction = {std::cos(angle), std::sin(angle)};
  return true;
}

// The tangent at arc length s: the fitted direction, its sign chosen along the
// line's direction of travel. The sign carries no meaning (SPEC 4.1), but a
// consistent one costs nothing and reads better in debugging output.
Vec2 tangentAt(const ArcPolyline& poly, double s, ArcPosition at, Vec2 position, double radius) {
  const Vec2 segment = poly.points[at.segment + 1] - poly.points[at.segment];
  Vec2 tangent;
  if (!principalDirection(windowMoments(poly, s, radius, position), tangent)) tangent = segment * (1 / norm(segment));
  return dot(tangent, segment) < 0 ? tangent * -1.0 : tangent;
}

// How many samples s = 0, spacing, … the line holds: none below one spacing;
// an open line's end counts when it lies on the grid, a closed line's does
// not (it is the first sample again). The 1e-9 absorbs rounding in L / spacing.
std::size_t sampleCount(const ArcPolyline& poly, double spacing) {
  const double q = poly.length() / spacing;
  if (poly.points.size() < 2 || q + 1e-9 < 1) return 0;
  if (poly.closed) return std::max<std::size_t>(1, std::size_t(std::ceil(q - 1e-9)));
  return std::size_t(std::floor(q + 1e-9)) + 1;
}

void appendSamples(const ArcPolyline& poly, int lineIndex, double spacing, double tangentRadius, SampleSet& out) {
  const std::size_t count = sampleCount(poly, spacing);
  for (std::size_t m = 0; m < count; ++m) {
    // m · spacing, not a running sum: no drift along long lines.
    const double s = std::min(double(m) * spacing, poly.length());
    const ArcPosition at = locate(poly, s);
    StrokeSample sample;
    sample.position = pointAt(poly, at);
    sample.tangent = tangentAt(poly, s, at, sample.position, tangentRadius);
    sample.depth = lerp(poly.depth[at.segment], poly.depth[at.segment + 1], at.t);
    sample.gradientMagnitude = lerp(poly.gradient[at.segment], poly.gradient[at.segment + 1], at.t);
    sample.arcLength = s;
    out.samples.push_back(sample);
    out.line.push_back(lineIndex);
  }
}

}  // namespace

SampleSet resampleLines(const std::vector<StrokeInputLine>& lines, double spacing, double tangentRadius) {
  detail::requirePositive(spacing, "spacing");
  detail::requirePositive(tangentRadius, "tangent radius");
  SampleSet set;
  set.start.reserve(lines.size() + 1);
  for (std::size_t r = 0; r < lines.size(); ++r) {
    appendSamples(prepare(lines[r]), int(r), spacing, tangentRadius, set);
    set.start.push_back(int(set.samples.size()));
  }
  return set;
}

}  // namespace photic

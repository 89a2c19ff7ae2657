// Envelope, interior parameterisation and outline of a disk B-spline curve
// (SPEC §5.2, §5.3). The outline is what a renderer fills; its vertices lie on
// the region's boundary (envelope pieces and cap arcs), spaced adaptively.
#include "photic/dbsc/envelope.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <string>

#include "../core/number_text.h"
#include "control_points.h"
#include "envelope_samples.h"
#include "pieces.h"

namespace photic {

namespace dbsc_detail {

Sample sampleAt(const Pieces& pieces, int piece, double t) {
  Sample s;
  s.t = t;
  s.disk = pieces.at(piece, t);
  s.envelope = envelopeAt(s.disk);
  return s;
}

}  // namespace dbsc_detail

namespace {

using dbsc_detail::kPi;
using dbsc_detail::Sample;
using dbsc_detail::sampleAt;

constexpr int kGridPerSpan = 8;  // first samples per knot span, before refinement
constexpr int kMaxDepth = 14;    // halvings below the first grid

double distanceToSegment(Vec2 x, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  const double f = len2 > 0 ? std::clamp(dot(x - a, ab) / len2, 0.0, 1.0) : 0.0;
  return norm(x - (a + f * ab));
}

// Halve [s0, s1] while the midpoint's envelope points stray from the chords
// by more than the tolerance, or validity changes inside (to find where the
// envelope starts or stops); appends the samples after s0 up to s1.
void refine(const dbsc_detail::Pieces& pieces, int piece, const Sample& s0, const Sample& s1, int depth,
            double tolerance, std::vector<Sample>& out) {
  if (depth < kMaxDepth) {
    const Sample mid = sampleAt(pieces, piece, 0.5 * (s0.t + s1.t));
    const EnvelopePoint &e0 = s0.envelope, &e1 = s1.envelope, &em = mid.envelope;
    bool split;
    if (e0.valid && e1.valid && em.valid)
      split = distanceToSegment(em.left, e0.left, e1.left) > tolerance ||
              distanceToSegment(em.right, e0.right, e1.right) > tolerance;
    else
      split = e0.valid || e1.valid || em.valid;
    if (split) {
      refine(pieces, piece, s0, mid, depth + 1, tolerance, out);
      refine(pieces, piece, mid, s1, depth + 1, tolerance, out);
      return;
    }
  }
  out.push_back(s1);
}

}  // namespace

namespace dbsc_detail {

double angleOf(Vec2 v) { return std::atan2(v.y, v.x); }

ArcSweep arcSweep(Vec2 c, Vec2 from, Vec2 to, Vec2 through) {
  const Vec2 v = from - c, w = to - c;
  auto cross = [](Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; };
  // φ: the angle from v to w counter-clockwise, in [0, 2π). `through` lies on
  // that arc when it is in the wedge from v to w (φ <= π), or not strictly
  // inside the wedge from w back to v (φ > π).
  double ccw = std::atan2(cross(v, w), dot(v, w));
  if (ccw < 0) ccw += 2 * kPi;
  bool onArc;
  if (ccw == 0) onArc = cross(v, through) == 0 && dot(v, through) > 0;
  else if (ccw <= kPi) onArc = cross(v, through) >= 0 && cross(through, w) >= 0;
  else onArc = !(cross(w, through) > 0 && cross(through, v) > 0);
  const double length = norm(v);
  return {length > 0 ? (1.0 / length) * v : Vec2{1, 0}, onArc ? ccw : ccw - 2 * kPi};
}

void appendArc(Vec2 c, double r, Vec2 from, Vec2 to, Vec2 through, double tolerance, std::vector<Vec2>& out) {
  if (!(r > 0)) return;
  const auto [direction, sweep] = arcSweep(c, from, to, through);
  const double a0 = angleOf(direction);
  const double step = std::min(2 * std::acos(std::max(-1.0, 1 - tolerance / r)), kPi / 2);
  const int steps = std::max(1, int(std::ceil(std::abs(sweep) / step)));
  for (int i = 1; i < steps; ++i) {
    const double a = a0 + sweep * i / steps;
    out.push_back(c + r * Vec2{std::cos(a), std::sin(a)});
  }
}

std::vector<Sample> sampleEnvelope(const Pieces& pieces, double tolerance) {
  std::vector<Sample> samples{sampleAt(pieces, 0, pieces.start.front())};
  for (int i = 0; i < pieces.count(); ++i) {
    const double t0 = pieces.start[std::size_t(i)], t1 = pieces.start[std::size_t(i) + 1];
    // The piece's own polynomial at its start (the previous piece's end
    // agrees to rounding; at a knot of multiplicity p only in position).
    samples.back() = sampleAt(pieces, i, samples.back().t);
    for (int g = 1; g <= kGridPerSpan; ++g) {
      const double t = g == kGridPerSpan ? t1 : t0 + (t1 - t0) * g / kGridPerSpan;
      const Sample next = sampleAt(pieces, i, t);
      const Sample prev = samples.back();
      refine(pieces, i, prev, next, 0, tolerance, samples);
    }
  }
  return samples;
}

SquareCorners squareCorners(const Sample& end, Vec2 from, Vec2 to, Vec2 outward) {
  const Vec2 push = (end.disk.radius / norm(outward)) * outward;
  return {from + push, to + push};
}

}  // namespace dbsc_detail

namespace {

using dbsc_detail::appendArc;

// Drops vertices strictly inside a sampled disk (not on the union's
// boundary) and repeated vertices. Only disks whose centre lies within the
// largest radius of the vertex in x can hold it: the disks sorted by centre
// x, each vertex tests that window (linear in the samples for a stroke much
// longer than it is wide, instead of every vertex against every disk).
std::vector<Vec2> keepBoundary(const std::vector<Vec2>& polygon, const std::vector<Sample>& samples) {
  double largest = 0;
  for (const Sample& s : samples) largest = std::max(largest, s.disk.radius);
  const double eps = 1e-9 * std::max(1.0, largest);
  std::vector<const DiskPoint*> byX;
  byX.reserve(samples.size());
  for (const Sample& s : samples) byX.push_back(&s.disk);
  std::sort(byX.begin(), byX.end(), [](const DiskPoint* a, const DiskPoint* b) { return a->centre.x < b->centre.x; });
  auto strictlyInsideOne = [&](Vec2 x) {
    auto it = std::lower_bound(byX.begin(), byX.end(), x.x - largest,
                               [](const DiskPoint* d, double v) { return d->centre.x < v; });
    for (; it != byX.end() && (*it)->centre.x <= x.x + largest; ++it)
      if (norm(x - (*it)->centre) < (*it)->radius - eps) return true;
    return false;
  };
  std::vector<Vec2> out;
  for (Vec2 x : polygon) {
    if (strictlyInsideOne(x)) continue;
    if (!out.empty() && norm(x - out.back()) <= eps) continue;
    out.push_back(x);
  }
  while (out.size() > 1 && norm(out.front() - out.back()) <= eps) out.pop_back();
  return out;
}

}  // namespace

EnvelopePoint envelopeAt(const DiskPoint& p) {
  const double C = p.radius, D = p.dcentre.x, E = p.dcentre.y, F = p.dradius;
  const double s = D * D + E * E, disc = s - F * F;
  if (!(s > 0) || !(disc > 0)) return {p.centre, p.centre, false};
  const double q = std::sqrt(disc);
  const Vec2 left{(-C * D * F + C * E * q) / s, (-C * E * F - C * D * q) / s};
  const Vec2 right{(-C * D * F - C * E * q) / s, (-C * E * F + C * D * q) / s};
  return {p.centre + left, p.centre + right, true};
}

EnvelopePoint envelopeAt(const DiskBSpline& curve, double t) { return envelopeAt(evaluate(curve, t)); }

Vec2 dbsc_detail::interiorPoint(const DiskPoint& p, const EnvelopePoint& e, double u) {
  if (!e.valid) return p.centre;
  u = std::clamp(u, -1.0, 1.0);
  const Vec2 side = u >= 0 ? e.left : e.right;
  return p.centre + std::abs(u) * (side - p.centre);
}

Vec2 interiorPoint(const DiskBSpline& curve, double t, double u) {
  const DiskPoint p = evaluate(curve, t);
  return dbsc_detail::interiorPoint(p, envelopeAt(p), u);
}

namespace dbsc_detail {

void checkTolerance(const char* what, const DiskBSpline& curve, double tolerance) {
  validate(curve);
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw ParameterError(std::string("disk B-spline ") + what + ": tolerance must be positive and finite, got " +
                         detail::numberText(tolerance));
}

const Sample& largestDisk(const std::vector<Sample>& samples) {
  const Sample* big = &samples.front();
  for (const Sample& s : samples)
    if (s.disk.radius > big->disk.radius) big = &s;
  return *big;
}

}  // namespace dbsc_detail

namespace {

// One envelope side's vertices of a closed curve, valid samples in order,
// the seam sample at b left out where the one at a is there (the same point).
std::vector<Vec2> loopVertices(const std::vector<const Sample*>& valid, const std::vector<Sample>& samples, bool left) {
  std::vector<Vec2> out;
  for (const Sample* s : valid) out.push_back(left ? s->envelope.left : s->envelope.right);
  if (out.size() > 1 && valid.front() == &samples.front() && valid.back() == &samples.back()) out.pop_back();
  return out;
}

// Polygons moved into the result (a braced list would copy them).
std::vector<std::vector<Vec2>> loops(std::vector<Vec2>&& a) {
  std::vector<std::vector<Vec2>> out;
  out.push_back(std::move(a));
  return out;
}
std::vector<std::vector<Vec2>> loops(std::vector<Vec2>&& a, std::vector<Vec2>&& b) {
  std::vector<std::vector<Vec2>> out = loops(std::move(a));
  out.push_back(std::move(b));
  return out;
}

void appendCap(const Sample& s, Vec2 from, Vec2 to, Vec2 outward, CapStyle cap, double tolerance,
               std::vector<Vec2>& polygon) {
  if (cap == CapStyle::Round) {
    appendArc(s.disk.centre, s.disk.radius, from, to, outward, tolerance, polygon);
  } else if (cap == CapStyle::Square && s.disk.radius > 0) {
    const dbsc_detail::SquareCorners q = dbsc_detail::squareCorners(s, from, to, outward);
    polygon.push_back(q.first);
    polygon.push_back(q.second);
  }
}

}  // namespace

std::vector<std::vector<Vec2>> outlinePolygons(const DiskBSpline& curve, double tolerance, CapStyle cap) {
  dbsc_detail::checkTolerance("outline", curve, tolerance);
  const dbsc_detail::Pieces pieces = dbsc_detail::decompose(curve);
  const std::vector<Sample> samples = dbsc_detail::sampleEnvelope(pieces, tolerance);
  std::vector<const Sample*> valid;
  for (const Sample& s : samples)
    if (s.envelope.valid) valid.push_back(&s);

  std::vector<Vec2> polygon;
  if (valid.empty()) {
    // The centre never moves faster than the radius changes: every disk lies
    // in the largest one, which is the region.
    const Sample* big = &dbsc_detail::largestDisk(samples);
    const Vec2 c = big->disk.centre, start = c + Vec2{big->disk.radius, 0};
    polygon.push_back(start);
    appendArc(c, big->disk.radius, start, start, {0, 1}, tolerance, polygon);
    if (polygon.size() < 3) polygon.clear();
    return loops(std::move(polygon));
  }
  if (curve.closed) {
    std::vector<Vec2> left = loopVertices(valid, samples, true), right = loopVertices(valid, samples, false);
    std::reverse(right.begin(), right.end());
    return loops(keepBoundary(left, samples), keepBoundary(right, samples));
  }
  for (const Sample* s : valid) polygon.push_back(s->envelope.left);
  const Sample& last = *valid.back();
  appendCap(last, last.envelope.left, last.envelope.right, last.disk.dcentre, cap, tolerance, polygon);
  for (auto it = valid.rbegin(); it != valid.rend(); ++it) polygon.push_back((*it)->envelope.right);
  const Sample& first = *valid.front();
  appendCap(first, first.envelope.right, first.envelope.left, -1.0 * first.disk.dcentre, cap, tolerance, polygon);
  return loops(keepBoundary(polygon, samples));
}

std::vector<Vec2> outline(const DiskBSpline& curve, double tolerance, CapStyle cap) {
  std::vector<std::vector<Vec2>> loops = outlinePolygons(curve, tolerance, cap);
  if (loops.size() == 1) return std::move(loops.front());
  // Keyhole: left loop and back to its first vertex, the right loop, and the
  // implicit closing edge from the right loop's last vertex back.
  std::vector<Vec2> out = loops[0];
  if (!out.empty()) out.push_back(out.front());
  if (!loops[1].empty()) {
    out.insert(out.end(), loops[1].begin(), loops[1].end());
    out.push_back(loops[1].front());
  }
  return out;
}

}  // namespace photic

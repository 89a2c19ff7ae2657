// The region's boundary as cubic Béziers (SPEC §5.2): Hermite segments of the
// envelope with its exact tangents, Bézier arcs for the caps.
#include <algorithm>
#include <cmath>

#include "control_points.h"
#include "envelope_samples.h"
#include "photic/dbsc/envelope.h"
#include "photic/dbsc/outline.h"

namespace photic {

namespace {

using dbsc_detail::kPi;
using dbsc_detail::Sample;

constexpr int kMaxDepth = 16;  // halvings of a knot span's piece

// A point of one envelope side with its derivative in t.
struct SidePoint {
  double t = 0;
  Vec2 x, dx;
  bool valid = false;
};

// d/dt of c + (C/s)(-F c' ± q n), n = (E, -D), q = sqrt(s - F²), s = |c'|²:
// the §5.2 formula differentiated with C' = F, s' = 2 c'·c'', F' = r''.
SidePoint sidePoint(const DiskBSpline& curve, double t, bool left) {
  const DiskPoint p = dbsc_detail::evaluateValid(curve, t);
  const EnvelopePoint e = envelopeAt(p);
  SidePoint out;
  out.t = t;
  out.x = left ? e.left : e.right;
  out.valid = e.valid;
  if (!e.valid) return out;
  const double C = p.radius, F = p.dradius, dF = p.ddradius;
  const Vec2 d = p.dcentre, dd = p.ddcentre;
  const double s = dot(d, d), ds = 2 * dot(d, dd);
  const double q = std::sqrt(s - F * F), dq = (ds - 2 * F * dF) / (2 * q);
  const double k = C / s, dk = (F * s - C * ds) / (s * s);
  const double sign = left ? 1.0 : -1.0;
  const Vec2 n{d.y, -d.x}, dn{dd.y, -dd.x};
  const Vec2 v = (-F) * d + (sign * q) * n;
  const Vec2 dv = (-dF) * d + (-F) * dd + sign * (dq * n + q * dn);
  out.dx = d + dk * v + k * dv;
  return out;
}

Vec2 bezierAt(const CubicBezier& b, double f) {
  const double g = 1 - f;
  return (g * g * g) * b.p0 + (3 * g * g * f) * b.p1 + (3 * g * f * f) * b.p2 + (f * f * f) * b.p3;
}

CubicBezier straightSegment(Vec2 a, Vec2 b) { return {a, a + (1.0 / 3) * (b - a), a + (2.0 / 3) * (b - a), b}; }

// Hermite segment on [a.t, b.t], halved until within the tolerance at k/8;
// at the depth limit, or where an envelope point is missing, a straight one.
void hermite(const DiskBSpline& curve, const SidePoint& a, const SidePoint& b, bool left, double tolerance,
             int depth, std::vector<CubicBezier>& out) {
  const double h = b.t - a.t;
  const CubicBezier z{a.x, a.x + (h / 3) * a.dx, b.x - (h / 3) * b.dx, b.x};
  bool fits = true;
  SidePoint mid;  // k = 4, kept for the halving
  bool haveMid = false;
  for (int k = 1; k < 8 && fits; ++k) {
    const SidePoint m = sidePoint(curve, a.t + h * k / 8, left);
    if (k == 4) mid = m, haveMid = true;
    fits = m.valid && norm(bezierAt(z, k / 8.0) - m.x) <= tolerance;
  }
  if (fits) {
    out.push_back(z);
    return;
  }
  if (!haveMid) mid = sidePoint(curve, a.t + 0.5 * h, left);
  if (depth >= kMaxDepth || !mid.valid) {
    out.push_back(straightSegment(a.x, b.x));
    return;
  }
  hermite(curve, a, mid, left, tolerance, depth + 1, out);
  hermite(curve, mid, b, left, tolerance, depth + 1, out);
}

// One side from start to end: Hermite pieces over each run of valid samples
// (split at knots), straight segments across the gaps between runs.
std::vector<CubicBezier> side(const DiskBSpline& curve, const std::vector<Sample>& samples, bool left,
                              double tolerance) {
  std::vector<CubicBezier> out;
  const std::vector<double>& U = curve.knots;
  std::size_t i = 0;
  bool haveRun = false;
  Vec2 previousEnd;
  while (i < samples.size()) {
    if (!samples[i].envelope.valid) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < samples.size() && samples[j + 1].envelope.valid) ++j;
    std::vector<double> cuts{samples[i].t};
    for (double u : U)
      if (u > cuts.back() && u < samples[j].t) cuts.push_back(u);
    cuts.push_back(samples[j].t);
    const Vec2 start = left ? samples[i].envelope.left : samples[i].envelope.right;
    if (haveRun) out.push_back(straightSegment(previousEnd, start));
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
      if (cuts[k] < cuts[k + 1])
        hermite(curve, sidePoint(curve, cuts[k], left), sidePoint(curve, cuts[k + 1], left), left, tolerance, 0,
                out);
    previousEnd = left ? samples[j].envelope.left : samples[j].envelope.right;
    haveRun = true;
    i = j + 1;
  }
  return out;
}

// Arc of <c; r> as outline() takes it, in pieces of at most 90° whose radial
// error r (2/27) sin⁶(θ/4) / cos²(θ/4) (Goldapp 1991) is within the tolerance.
void appendArcBeziers(Vec2 c, double r, Vec2 from, Vec2 to, Vec2 through, double tolerance,
                      std::vector<CubicBezier>& out) {
  if (!(r > 0)) return;
  const auto [a0, sweep] = dbsc_detail::arcSweep(c, from, to, through);
  auto error = [r](double theta) {
    const double s = std::sin(theta / 4), co = std::cos(theta / 4);
    return r * (2.0 / 27) * std::pow(s, 6) / (co * co);
  };
  int n = std::max(1, int(std::ceil(std::abs(sweep) / (kPi / 2))));
  while (error(std::abs(sweep) / n) > tolerance) ++n;
  const double theta = sweep / n, k = (4.0 / 3) * std::tan(theta / 4);
  auto pointAt = [&](int i) { return c + r * Vec2{std::cos(a0 + i * theta), std::sin(a0 + i * theta)}; };
  auto tangentAt = [&](int i) { return Vec2{-std::sin(a0 + i * theta), std::cos(a0 + i * theta)}; };
  for (int i = 0; i < n; ++i) {
    const Vec2 p0 = i == 0 ? from : pointAt(i), p3 = i == n - 1 ? to : pointAt(i + 1);
    out.push_back({p0, p0 + (k * r) * tangentAt(i), p3 - (k * r) * tangentAt(i + 1), p3});
  }
}

void appendReversed(const std::vector<CubicBezier>& pieces, std::vector<CubicBezier>& out) {
  for (auto it = pieces.rbegin(); it != pieces.rend(); ++it) out.push_back({it->p3, it->p2, it->p1, it->p0});
}

}  // namespace

std::vector<CubicBezier> outlineBeziers(const DiskBSpline& curve, double tolerance) {
  dbsc_detail::checkTolerance("Bézier outline", curve, tolerance);
  const std::vector<Sample> samples = dbsc_detail::sampleEnvelope(curve, tolerance);
  const Sample* first = nullptr;
  const Sample* last = nullptr;
  for (const Sample& s : samples)
    if (s.envelope.valid) {
      if (!first) first = &s;
      last = &s;
    }
  std::vector<CubicBezier> path;
  if (!first) {
    const Sample& big = dbsc_detail::largestDisk(samples);
    const Vec2 c = big.disk.centre, start = c + Vec2{big.disk.radius, 0}, opposite = c - Vec2{big.disk.radius, 0};
    appendArcBeziers(c, big.disk.radius, start, opposite, {0, 1}, tolerance, path);
    appendArcBeziers(c, big.disk.radius, opposite, start, {0, -1}, tolerance, path);
    return path;
  }
  path = side(curve, samples, true, tolerance);
  appendArcBeziers(last->disk.centre, last->disk.radius, last->envelope.left, last->envelope.right,
                   last->disk.dcentre, tolerance, path);
  appendReversed(side(curve, samples, false, tolerance), path);
  appendArcBeziers(first->disk.centre, first->disk.radius, first->envelope.right, first->envelope.left,
                   -1.0 * first->disk.dcentre, tolerance, path);
  // Shared endpoints exactly (they agree to rounding already).
  for (std::size_t i = 1; i < path.size(); ++i) path[i].p0 = path[i - 1].p3;
  if (!path.empty()) path.back().p3 = path.front().p0;
  return path;
}

}  // namespace photic

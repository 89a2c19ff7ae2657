// fitDiskBSpline (include/photic/dbsc/fit.h, SPEC §5.4): a search over the
// control disk count for the smallest DBSC within a pixel tolerance of the
// data, on the shared construction pieces (fitting.h).
#include "photic/dbsc/fit.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "../core/number_text.h"
#include "control_points.h"
#include "fitting.h"
#include "pieces.h"

namespace photic {

using detail::numberText;

namespace {

[[noreturn]] void fail(const std::string& what) { throw ParameterError("disk B-spline fit to tolerance: " + what); }

// The data after merging consecutive centres closer than a quarter of the
// tolerance (the larger radius kept): such near-duplicates (a tip, a
// subdivided corner) make the knot spans of their parameters tiny and the
// interpolation system nearly singular, so its control disks fly far off
// while the curve still passes through every datum. Merged, a datum moves
// by less than tolerance / 4.
std::vector<Vec3> mergedData(const std::vector<Vec2>& points, const std::vector<double>& radii, bool closed,
                             double tolerance) {
  double extent = 1.0;
  for (Vec2 q : points) extent = std::max({extent, std::abs(q.x), std::abs(q.y)});
  const double eps = std::max(1e-12 * extent, 0.25 * tolerance);
  std::vector<Vec3> out;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vec3 q{points[k].x, points[k].y, radii[k]};
    const bool last = k + 1 == points.size() && !closed;
    if (!out.empty() && norm(Vec2{q.x - out.back().x, q.y - out.back().y}) <= eps) {
      // An open curve keeps its true end point: the last datum replaces the one before.
      if (last && out.size() > 1) out.back() = Vec3{q.x, q.y, std::max(out.back().z, q.z)};
      else out.back().z = std::max(out.back().z, q.z);
    } else {
      out.push_back(q);
    }
  }
  if (closed && out.size() > 1 && norm(Vec2{out.back().x - out[0].x, out.back().y - out[0].y}) <= eps) {
    out[0].z = std::max(out[0].z, out.back().z);
    out.pop_back();
  }
  return out;
}

// Distance from x to the segment [a, b].
double segmentDistance(Vec2 x, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double l2 = dot(d, d);
  const double t = l2 > 0 ? std::clamp(dot(x - a, d) / l2, 0.0, 1.0) : 0.0;
  return norm(x - (a + d * t));
}

struct Candidate {
  DiskBSpline curve;
  bool holds = false;
};

// The curve with n control disks at degree p (interpolation when n = m),
// negative control radii set to 0, and whether every datum is within the
// tolerance at its parameter.
Candidate tryCount(const std::vector<Vec3>& data, const std::vector<double>& u, int p, int n, bool closed,
                   double tolerance) {
  const int m = int(data.size());
  std::vector<double> knots = n == m ? dbsc_detail::interpolationKnots(u, p, closed)
                                     : dbsc_detail::approximationKnots(u, p, n, closed);
  const std::vector<Vec3> controls = n == m ? dbsc_detail::interpolationControls(knots, p, closed, u, data)
                                            : dbsc_detail::leastSquaresControls(knots, p, n, closed, u, data);
  Candidate out;
  if (controls.empty()) return out;
  out.curve = dbsc_detail::assemble(p, std::move(knots), controls, closed);
  for (Disk& d : out.curve.disks) d.radius = std::max(d.radius, 0.0);
  const dbsc_detail::Pieces pieces = dbsc_detail::decompose(out.curve);
  out.holds = true;
  for (int k = 0; k < m && out.holds; ++k) {
    const DiskPoint at = pieces.evaluate(u[std::size_t(k)]);
    const Vec3 q = data[std::size_t(k)];
    out.holds = norm(at.centre - Vec2{q.x, q.y}) <= tolerance && std::abs(at.radius - q.z) <= tolerance;
  }
  // Between data too: at each interval's middle parameter the centre stays
  // within the tolerance plus a quarter of the interval's chord of that
  // chord (a bend may bulge off it), and the radius within the tolerance of
  // the two data radii's range, so no wiggle between data passes.
  const int intervals = closed ? m : m - 1;
  for (int k = 0; k < intervals && out.holds; ++k) {
    const int j = (k + 1) % m;
    const double uj = j == 0 ? u[std::size_t(k)] + (1 - u[std::size_t(k)]) : u[std::size_t(j)];
    const DiskPoint at = pieces.evaluate(0.5 * (u[std::size_t(k)] + uj));
    const Vec3 a = data[std::size_t(k)], b = data[std::size_t(j)];
    const Vec2 pa{a.x, a.y}, pb{b.x, b.y};
    out.holds = segmentDistance(at.centre, pa, pb) <= tolerance + 0.25 * norm(pb - pa) &&
                at.radius <= std::max(a.z, b.z) + tolerance && at.radius >= std::min(a.z, b.z) - tolerance;
  }
  return out;
}

// Doubling from p + 1, then bisection; false when no count up to m holds.
bool search(const std::vector<Vec3>& data, const std::vector<double>& u, int p, bool closed, double tolerance,
            DiskBSpline& best) {
  const int m = int(data.size());
  int failing = p, n = p + 1;
  Candidate c = tryCount(data, u, p, n, closed, tolerance);
  while (!c.holds) {
    if (n == m) {
      if (p == 1 && !c.curve.disks.empty()) best = c.curve;  // exact but for rounding: the best there is
      return false;
    }
    failing = n;
    n = std::min(2 * n, m);
    c = tryCount(data, u, p, n, closed, tolerance);
  }
  best = c.curve;
  int holding = n;
  while (holding - failing > 1) {
    const int mid = failing + (holding - failing) / 2;
    c = tryCount(data, u, p, mid, closed, tolerance);
    if (c.holds) holding = mid, best = c.curve;
    else failing = mid;
  }
  return true;
}

}  // namespace

DiskBSpline fitDiskBSpline(const std::vector<Vec2>& points, const std::vector<double>& radii, bool closed,
                           double tolerance, int degree) {
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    fail("tolerance must be positive and finite, got " + numberText(tolerance));
  if (degree < 1) fail("degree must be at least 1, got " + std::to_string(degree));
  if (points.size() != radii.size())
    fail(std::to_string(points.size()) + " points but " + std::to_string(radii.size()) + " radii");
  if (points.empty()) fail("no data points");
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!std::isfinite(points[k].x) || !std::isfinite(points[k].y) || !std::isfinite(radii[k]))
      fail("non-finite value at data point " + std::to_string(k));
    if (radii[k] < 0) fail("negative radius " + numberText(radii[k]) + " at data point " + std::to_string(k));
  }
  std::vector<Vec3> data = mergedData(points, radii, closed, tolerance);
  const int m = int(data.size());
  if (m == 1) {
    const Disk d = dbsc_detail::drop(data[0]);
    return {1, {0, 0, 1, 1}, {d, d}, false};
  }
  if (closed && m < 3) closed = false;
  std::vector<Vec2> centres;
  for (Vec3 q : data) centres.push_back({q.x, q.y});
  const std::vector<double> u = dbsc_detail::dataParameters(centres, Parameterization::ChordLength, closed,
                                                            "disk B-spline fit to tolerance: ");
  DiskBSpline best;
  for (int p = std::min(degree, m - 1); p >= 1; --p)
    if (search(data, u, p, closed, tolerance, best)) break;
  validate(best);
  return best;
}

}  // namespace photic

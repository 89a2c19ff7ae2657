// Knot insertion (Piegl & Tiller A5.1, and Boehm's insertion on a periodic
// knot sequence for closed curves) and sub-curves by insertion to full
// multiplicity (SPEC §5.1, §5.4).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "../core/number_text.h"
#include "control_points.h"
#include "periodic.h"
#include "photic/dbsc/bspline.h"

namespace photic {

using detail::numberText;

namespace {

[[noreturn]] void fail(const std::string& what) { throw ParameterError("disk B-spline: " + what); }

int countOf(const std::vector<double>& knots, std::size_t count, double t) {
  return int(std::count(knots.begin(), knots.begin() + std::ptrdiff_t(count), t));
}

// A B-spline as A5.1 sees it: degree, knots, control points (x, y, r); the
// knot vector need not be clamped (a closed curve's window is not).
struct Spline {
  int p = 0;
  std::vector<double> U;
  std::vector<Vec3> P;
};

// A5.1 CurveKnotIns: t inserted r times, for U[p] <= t < U[n] and the
// current multiplicity s of t; no validation (callers check).
Spline insertRaw(const Spline& in, double t, int r, int s) {
  const int p = in.p, n = int(in.P.size()) - 1;  // n: last index, as the book
  const std::vector<double>& UP = in.U;
  const std::vector<Vec3>& P = in.P;
  const int k = findSpan(UP, p, t), mp = n + p + 1;
  Spline out{p, std::vector<double>(std::size_t(mp + r + 1)), std::vector<Vec3>(std::size_t(n + r + 1))};
  std::vector<double>& UQ = out.U;
  std::vector<Vec3>& Q = out.P;
  std::vector<Vec3> R(std::size_t(p + 1));
  for (int i = 0; i <= k; ++i) UQ[i] = UP[i];
  for (int i = 1; i <= r; ++i) UQ[k + i] = t;
  for (int i = k + 1; i <= mp; ++i) UQ[i + r] = UP[i];
  for (int i = 0; i <= k - p; ++i) Q[i] = P[i];
  for (int i = k - s; i <= n; ++i) Q[i + r] = P[i];
  for (int i = 0; i <= p - s; ++i) R[i] = P[k - p + i];
  int L = 0;
  for (int j = 1; j <= r; ++j) {
    L = k - p + j;
    for (int i = 0; i <= p - j - s; ++i) {
      const double alpha = (t - UP[L + i]) / (UP[i + k + 1] - UP[L + i]);
      R[i] = alpha * R[i + 1] + (1.0 - alpha) * R[i];
    }
    Q[L] = R[0];
    Q[k + r - j - s] = R[p - j - s];
  }
  for (int i = L + 1; i < k - s; ++i) Q[i] = R[i - L];
  return out;
}

// Boehm's insertion of t (u_k <= t < u_{k+1}, multiplicity s) into a closed
// curve, once: new control point i (periodic index, taken in the window
// k-p+1 .. k-p+n+1 that meets the insertion at t and no copy t ± T) is
// α_i P_i + (1 - α_i) P_{i-1}, α_i = (t - u_i)/(u_{i+p} - u_i), for
// i <= k - s, else P_{i-1}; indices modulo n, knots from the periodic sequence.
DiskBSpline insertClosedOnce(const DiskBSpline& curve, double t, int k, int s) {
  const int p = curve.degree, n = int(curve.disks.size()), n1 = n + 1;
  auto disk = [&](int i) { return dbsc_detail::lift(curve.disks[std::size_t(((i % n) + n) % n)]); };
  DiskBSpline out{p, {}, std::vector<Disk>(std::size_t(n1)), true};
  out.knots.assign(curve.knots.begin(), curve.knots.begin() + k + 1);
  out.knots.push_back(t);
  out.knots.insert(out.knots.end(), curve.knots.begin() + k + 1, curve.knots.end());
  for (int i = k - p + 1; i <= k - p + n1; ++i) {
    Vec3 q = disk(i - 1);
    if (i <= k - s) {
      const double ui = dbsc_detail::periodicKnot(curve, i), uip = dbsc_detail::periodicKnot(curve, i + p);
      const double alpha = (t - ui) / (uip - ui);
      q = alpha * disk(i) + (1.0 - alpha) * disk(i - 1);
    }
    out.disks[std::size_t(((i % n1) + n1) % n1)] = dbsc_detail::drop(q);
  }
  return out;
}

}  // namespace

DiskBSpline insertKnot(const DiskBSpline& curve, double t, int times) {
  validate(curve);
  const int p = curve.degree;
  if (times < 0) fail("knot insertion count must be non-negative, got " + std::to_string(times));
  if (curve.closed) {
    if (!std::isfinite(t)) fail("knot insertion needs a finite t, got " + numberText(t));
    t = dbsc_detail::wrapParameter(curve, t);
  } else if (!(t > startParameter(curve) && t < endParameter(curve))) {
    fail("knot insertion needs a < t < b, got t = " + numberText(t));
  }
  const std::size_t periodKnots = curve.closed ? curve.disks.size() : curve.knots.size();
  const int s = countOf(curve.knots, periodKnots, t), r = times;
  if (r + s > p)
    fail("inserting " + numberText(t) + " " + std::to_string(r) + " times would give multiplicity " +
         std::to_string(r + s) + " > degree " + std::to_string(p));
  if (r == 0) return curve;
  if (curve.closed) {
    DiskBSpline out = curve;
    for (int j = 0; j < r; ++j) {
      double used = t;
      const int k = dbsc_detail::spanOf(out, t, &used);
      out = insertClosedOnce(out, t, k, s + j);
    }
    return out;
  }
  const Spline in{p, curve.knots, dbsc_detail::lift(curve.disks)};
  const Spline q = insertRaw(in, t, r, s);
  return {p, q.U, dbsc_detail::drop(q.P)};
}

namespace {

// The piece [t0, t1] of a B-spline whose domain [U[p], U[n]] holds both,
// t0 < t1 and t1 < U[n] unless it is a clamped end: insert each to
// multiplicity p, then keep control points lastIndex(t0) - p ..
// firstIndex(t1) - 1 (the curve's end points there) and clamp the knots.
DiskBSpline cut(Spline s, double t0, double t1) {
  const int p = s.p;
  for (double t : {t0, t1}) {
    const int m = countOf(s.U, s.U.size(), t);
    if (m < p) s = insertRaw(s, t, p - m, m);
  }
  const auto first0 = std::find(s.U.begin(), s.U.end(), t0);
  const int last0 = int(first0 - s.U.begin()) + countOf(s.U, s.U.size(), t0) - 1;
  const int first1 = int(std::find(s.U.begin(), s.U.end(), t1) - s.U.begin());
  const int begin = last0 - p, end = first1 - 1;
  DiskBSpline out;
  out.degree = p;
  out.knots.assign(std::size_t(p + 1), t0);
  for (double u : s.U)
    if (u > t0 && u < t1) out.knots.push_back(u);
  out.knots.insert(out.knots.end(), std::size_t(p + 1), t1);
  for (int i = begin; i <= end; ++i) out.disks.push_back(dbsc_detail::drop(s.P[std::size_t(i)]));
  return out;
}

}  // namespace

DiskBSpline subCurve(const DiskBSpline& curve, double t0, double t1) {
  validate(curve);
  if (std::isnan(t0) || std::isnan(t1))
    fail("sub-curve needs numbers, got [" + numberText(t0) + ", " + numberText(t1) + "]");
  const int p = curve.degree;
  if (!curve.closed) {
    const double a = startParameter(curve), b = endParameter(curve);
    t0 = std::clamp(t0, a, b);
    t1 = std::clamp(t1, a, b);
    if (!(t0 < t1)) fail("sub-curve needs t0 < t1 within [a, b], got [" + numberText(t0) + ", " + numberText(t1) + "]");
    DiskBSpline out = cut({p, curve.knots, dbsc_detail::lift(curve.disks)}, t0, t1);
    validate(out);
    return out;
  }
  const double T = dbsc_detail::period(curve);
  const double length = t1 > t0 ? t1 - t0 : t1 - t0 + T;
  if (!(length > 0 && length <= T) || !std::isfinite(length))
    fail("sub-curve of a closed curve needs 0 < t1 - t0 <= period " + numberText(T) + " (t1 < t0 wraps), got [" +
         numberText(t0) + ", " + numberText(t1) + "]");
  const double start = dbsc_detail::wrapParameter(curve, t0), end = start + length;
  // The window of spans k0 .. k1 (periodic indices, k1 >= k0) with
  // u_{k0} <= start < u_{k0+1} and u_{k1} <= end < u_{k1+1}, as an open,
  // unclamped B-spline: knots u_{k0-p} .. u_{k1+p+1}, disks k0-p .. k1.
  double used = start;
  const int k0 = dbsc_detail::spanOf(curve, start, &used);
  int k1 = k0;
  while (dbsc_detail::periodicKnot(curve, k1 + 1) <= end) ++k1;
  const int n = int(curve.disks.size());
  Spline window{p, {}, {}};
  for (int j = k0 - p; j <= k1 + p + 1; ++j) window.U.push_back(dbsc_detail::periodicKnot(curve, j));
  for (int j = k0 - p; j <= k1; ++j) window.P.push_back(dbsc_detail::lift(curve.disks[std::size_t(((j % n) + n) % n)]));
  DiskBSpline out = cut(window, start, end);
  validate(out);
  return out;
}

}  // namespace photic

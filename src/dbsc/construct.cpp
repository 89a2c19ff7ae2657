// Construction of disk B-spline curves from data disks (SPEC §5.4): global
// interpolation (Piegl & Tiller A9.1) and least-squares approximation with the
// end disks interpolated (9.4.1), open or closed (periodic). Centres and radii
// are fitted together as the points (x, y, r), with parameters taken from the
// centres only, so the radius function follows the same parameterisation as
// the centre curve.
#include <algorithm>
#include <cmath>
#include <string>

#include "../core/number_text.h"
#include "control_points.h"
#include "fitting.h"
#include "photic/dbsc/bspline.h"

namespace photic {

using detail::numberText;

namespace {

const std::string kPrefix = "disk B-spline fit: ";

[[noreturn]] void fail(const std::string& what) { throw ParameterError(kPrefix + what); }

// The data as (x, y, r), after the closed-data convention (a last point equal
// to the first is dropped), checked.
std::vector<Vec3> checkedData(const std::vector<Vec2>& points, const std::vector<double>& radii, int degree,
                              bool closed) {
  if (degree < 1) fail("degree must be at least 1, got " + std::to_string(degree));
  if (points.size() != radii.size())
    fail(std::to_string(points.size()) + " points but " + std::to_string(radii.size()) + " radii");
  std::vector<Vec3> out;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!std::isfinite(points[k].x) || !std::isfinite(points[k].y) || !std::isfinite(radii[k]))
      fail("non-finite value at data point " + std::to_string(k));
    if (radii[k] < 0) fail("negative radius " + numberText(radii[k]) + " at data point " + std::to_string(k));
    out.push_back({points[k].x, points[k].y, radii[k]});
  }
  if (closed && out.size() > 1 && points.back() == points.front()) out.pop_back();
  if (int(out.size()) < degree + 1)
    fail(std::string("needs at least degree+1 = ") + std::to_string(degree + 1) + (closed ? " distinct" : "") +
         " points, got " + std::to_string(out.size()));
  return out;
}

std::vector<Vec2> centres(const std::vector<Vec3>& data) {
  std::vector<Vec2> out;
  for (Vec3 q : data) out.push_back({q.x, q.y});
  return out;
}

double largest(const std::vector<Vec3>& data) {
  double m = 0;
  for (Vec3 q : data) m = std::max(m, q.z);
  return std::max(m, 1.0);
}

// A DBSC whose radius part may dip below zero only by rounding: a negative
// control radius means r(t) is not guaranteed non-negative, so it is refused.
DiskBSpline finish(int degree, std::vector<double> knots, const std::vector<Vec3>& control, bool closed,
                   double radiusScale) {
  if (control.empty()) fail("the collocation system is singular");
  DiskBSpline out = dbsc_detail::assemble(degree, std::move(knots), control, closed);
  for (std::size_t i = 0; i < out.disks.size(); ++i) {
    double& r = out.disks[i].radius;
    if (r < 0 && r > -1e-12 * radiusScale) r = 0;
    if (r < 0)
      fail("the fitted curve needs a negative control radius " + numberText(r) + " at control disk " + std::to_string(i) +
           " (radii vary too fast for the point spacing)");
  }
  validate(out);
  return out;
}

}  // namespace

namespace dbsc_detail {

std::vector<double> dataParameters(const std::vector<Vec2>& Q, Parameterization kind, bool closed,
                                   const std::string& prefix) {
  const std::size_t m = Q.size();
  std::vector<double> steps(m + 1, 0.0);
  double total = 0;
  const std::size_t last = closed ? m : m - 1;  // the closing step m-1 -> 0 when closed
  for (std::size_t k = 1; k <= last; ++k) {
    const double d = norm(Q[k % m] - Q[k - 1]);
    if (!(d > 0))
      throw ParameterError(prefix + "data points " + std::to_string(k - 1) + " and " + std::to_string(k % m) +
                           " coincide");
    steps[k] = kind == Parameterization::Centripetal ? std::sqrt(d) : d;
    total += steps[k];
  }
  std::vector<double> u(m, 0.0);
  for (std::size_t k = 1; k < m; ++k) u[k] = u[k - 1] + steps[k] / total;
  if (!closed) u.back() = 1.0;
  return u;
}

std::vector<double> interpolationKnots(const std::vector<double>& ub, int p, bool closed) {
  const int m = int(ub.size());
  if (closed) {
    // u_j = (ū_j + ... + ū_{j+p-1}) / p with ū_{i+m} = ū_i + 1.
    std::vector<double> U(std::size_t(m + 1));
    for (int j = 0; j < m; ++j) {
      double sum = 0;
      for (int i = j; i < j + p; ++i) sum += ub[std::size_t(i % m)] + double(i / m);
      U[std::size_t(j)] = sum / p;
    }
    U[std::size_t(m)] = U[0] + 1.0;
    return U;
  }
  // Knots by averaging (9.8): clamped ends, interior knots the means of p
  // consecutive parameters, so every span holds data (Schoenberg-Whitney).
  const int n = m - 1;  // last index, as the book
  std::vector<double> U(std::size_t(n + p + 2), 0.0);
  for (int j = n + 1; j <= n + p + 1; ++j) U[std::size_t(j)] = 1.0;
  for (int j = 1; j <= n - p; ++j) {
    double sum = 0;
    for (int i = j; i <= j + p - 1; ++i) sum += ub[std::size_t(i)];
    U[std::size_t(j + p)] = sum / p;
  }
  return U;
}

std::vector<double> approximationKnots(const std::vector<double>& ub, int p, int controlDisks, bool closed) {
  const int m = int(ub.size()), n = controlDisks;
  auto at = [&](int i) { return i < m ? ub[std::size_t(i)] : 1.0; };  // ū_m = 1 closes the period
  if (m < 2 * n) {
    // Fewer than two data per control disk: n virtual parameters at evenly
    // spaced fractional indices of the data (linear between neighbours), and
    // interpolationKnots of those. As n approaches m these become the
    // interpolation knots and the Gram matrix stays well conditioned, where
    // (9.69) slides its knots across the data and nearly loses rank.
    std::vector<double> v(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) {
      const double f = closed ? double(j) * m / n : double(j) * (m - 1) / (n - 1);
      const int i = std::min(int(f), closed ? m : m - 1);
      v[std::size_t(j)] = f - i > 0 ? (1.0 - (f - i)) * at(i) + (f - i) * at(i + 1) : at(i);
    }
    if (!closed) v.back() = 1.0;
    return interpolationKnots(v, p, closed);
  }
  if (closed) {
    // Periodic (9.69): u_j = ū at the fractional index j·m/n; with m > n each
    // span [u_j, u_{j+1}) holds at least one ū.
    std::vector<double> U(std::size_t(n + 1));
    for (int j = 0; j < n; ++j) {
      const double f = double(j) * m / n;
      const int i = int(f);
      U[std::size_t(j)] = (1.0 - (f - i)) * at(i) + (f - i) * at(i + 1);
    }
    U[std::size_t(n)] = U[0] + 1.0;
    return U;
  }
  const int mm = m - 1, nn = n - 1;  // last indices, as the book
  std::vector<double> U(std::size_t(nn + p + 2), 0.0);
  for (int j = nn + 1; j <= nn + p + 1; ++j) U[std::size_t(j)] = 1.0;
  // Knots (9.69): every knot span holds at least one parameter ū_k.
  const double d = double(mm + 1) / double(nn - p + 1);
  for (int j = 1; j <= nn - p; ++j) {
    const int i = int(j * d);
    const double alpha = j * d - i;
    U[std::size_t(p + j)] = (1.0 - alpha) * ub[std::size_t(i - 1)] + alpha * ub[std::size_t(i)];
  }
  return U;
}

}  // namespace dbsc_detail

DiskBSpline interpolateDisks(const std::vector<Vec2>& points, const std::vector<double>& radii, int degree,
                             Parameterization parameterization, bool closed) {
  const std::vector<Vec3> data = checkedData(points, radii, degree, closed);
  const std::vector<double> ub = dbsc_detail::dataParameters(centres(data), parameterization, closed, kPrefix);
  std::vector<double> U = dbsc_detail::interpolationKnots(ub, degree, closed);
  const std::vector<Vec3> control = dbsc_detail::interpolationControls(U, degree, closed, ub, data);
  return finish(degree, std::move(U), control, closed, largest(data));
}

DiskBSpline approximateDisks(const std::vector<Vec2>& points, const std::vector<double>& radii, int degree,
                             int controlDisks, Parameterization parameterization, bool closed) {
  const std::vector<Vec3> data = checkedData(points, radii, degree, closed);
  const int m = int(data.size());
  if (controlDisks < degree + 1 || controlDisks > m)
    fail("control disks must be between degree+1 = " + std::to_string(degree + 1) + " and the " + std::to_string(m) +
         " points, got " + std::to_string(controlDisks));
  if (controlDisks == m) return interpolateDisks(points, radii, degree, parameterization, closed);
  const std::vector<double> ub = dbsc_detail::dataParameters(centres(data), parameterization, closed, kPrefix);
  std::vector<double> U = dbsc_detail::approximationKnots(ub, degree, controlDisks, closed);
  const std::vector<Vec3> control = dbsc_detail::leastSquaresControls(U, degree, controlDisks, closed, ub, data);
  return finish(degree, std::move(U), control, closed, largest(data));
}

}  // namespace photic

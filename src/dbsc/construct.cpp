// Construction of disk B-spline curves from data disks (SPEC §5.4): global
// interpolation (Piegl & Tiller A9.1) and least-squares approximation with the
// end disks interpolated (9.4.1). Centres and radii are fitted together as the
// points (x, y, r), with parameters taken from the centres only, so the
// radius function follows the same parameterisation as the centre curve.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <string>

#include "../core/number_text.h"
#include "control_points.h"
#include "photic/dbsc/bspline.h"

namespace photic {

using detail::numberText;

namespace {

[[noreturn]] void fail(const std::string& what) { throw ParameterError("disk B-spline fit: " + what); }

void checkData(const std::vector<Vec2>& points, const std::vector<double>& radii, int degree) {
  if (degree < 1) fail("degree must be at least 1, got " + std::to_string(degree));
  if (points.size() != radii.size())
    fail(std::to_string(points.size()) + " points but " + std::to_string(radii.size()) + " radii");
  if (int(points.size()) < degree + 1)
    fail("needs at least degree+1 = " + std::to_string(degree + 1) + " points, got " + std::to_string(points.size()));
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!std::isfinite(points[k].x) || !std::isfinite(points[k].y) || !std::isfinite(radii[k]))
      fail("non-finite value at data point " + std::to_string(k));
    if (radii[k] < 0) fail("negative radius " + numberText(radii[k]) + " at data point " + std::to_string(k));
  }
}

// ū_k in [0, 1] (NURBS Book 9.5, 9.6). Coincident consecutive centres would
// give equal parameters and a singular system, so they are refused.
std::vector<double> dataParameters(const std::vector<Vec2>& Q, Parameterization kind) {
  std::vector<double> steps(Q.size(), 0.0);
  double total = 0;
  for (std::size_t k = 1; k < Q.size(); ++k) {
    const double d = norm(Q[k] - Q[k - 1]);
    if (!(d > 0)) fail("data points " + std::to_string(k - 1) + " and " + std::to_string(k) + " coincide");
    steps[k] = kind == Parameterization::Centripetal ? std::sqrt(d) : d;
    total += steps[k];
  }
  std::vector<double> u(Q.size(), 0.0);
  for (std::size_t k = 1; k < Q.size(); ++k) u[k] = u[k - 1] + steps[k] / total;
  u.back() = 1.0;
  return u;
}

std::vector<Vec3> lifted(const std::vector<Vec2>& points, const std::vector<double>& radii) {
  std::vector<Vec3> out;
  for (std::size_t k = 0; k < points.size(); ++k) out.push_back({points[k].x, points[k].y, radii[k]});
  return out;
}

// A DBSC whose radius part may dip below zero only by rounding: a negative
// control radius means r(t) is not guaranteed non-negative, so it is refused.
DiskBSpline finish(int degree, std::vector<double> knots, const std::vector<Vec3>& control, double radiusScale) {
  DiskBSpline out{degree, std::move(knots), dbsc_detail::drop(control)};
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

// Lawson & Hanson's active-set NNLS: min |A x - b| subject to x >= 0. The
// radius column of the approximation uses it so that every control radius
// is non-negative (validate() requires it; then r(t) >= 0 everywhere).
Eigen::VectorXd nonNegativeLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  const int n = int(A.cols());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  std::vector<bool> passive(n, false);
  const double tol = 1e-12 * std::max(1.0, A.cwiseAbs().maxCoeff()) * std::max(1.0, b.cwiseAbs().maxCoeff());
  auto solvePassive = [&]() {
    std::vector<int> idx;
    for (int i = 0; i < n; ++i)
      if (passive[i]) idx.push_back(i);
    Eigen::MatrixXd Ap(A.rows(), Eigen::Index(idx.size()));
    for (std::size_t j = 0; j < idx.size(); ++j) Ap.col(Eigen::Index(j)) = A.col(idx[j]);
    const Eigen::VectorXd zp = Ap.colPivHouseholderQr().solve(b);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    for (std::size_t j = 0; j < idx.size(); ++j) z(idx[j]) = zp(Eigen::Index(j));
    return z;
  };
  for (int outer = 0; outer < 3 * n + 10; ++outer) {
    const Eigen::VectorXd w = A.transpose() * (b - A * x);
    int best = -1;
    for (int i = 0; i < n; ++i)
      if (!passive[i] && w(i) > tol && (best < 0 || w(i) > w(best))) best = i;
    if (best < 0) break;
    passive[best] = true;
    for (int inner = 0; inner <= n; ++inner) {
      const Eigen::VectorXd z = solvePassive();
      double alpha = 1.0;
      bool feasible = true;
      for (int i = 0; i < n; ++i)
        if (passive[i] && z(i) <= 0) {
          feasible = false;
          alpha = std::min(alpha, x(i) / (x(i) - z(i)));
        }
      if (feasible) {
        x = z;
        break;
      }
      x += alpha * (z - x);
      for (int i = 0; i < n; ++i)
        if (passive[i] && x(i) <= 0) passive[i] = false, x(i) = 0;
    }
  }
  return x;
}

double largest(const std::vector<double>& radii) {
  double m = 0;
  for (double r : radii) m = std::max(m, r);
  return std::max(m, 1.0);
}

}  // namespace

DiskBSpline interpolateDisks(const std::vector<Vec2>& points, const std::vector<double>& radii, int degree,
                             Parameterization parameterization) {
  checkData(points, radii, degree);
  const int p = degree, n = int(points.size()) - 1;  // n: last index, as the book
  const std::vector<double> ub = dataParameters(points, parameterization);
  // Knots by averaging (9.8): clamped ends, interior knots the means of p
  // consecutive parameters, so every span holds data (Schoenberg-Whitney).
  std::vector<double> U(n + p + 2, 0.0);
  for (int j = n + 1; j <= n + p + 1; ++j) U[j] = 1.0;
  for (int j = 1; j <= n - p; ++j) {
    double sum = 0;
    for (int i = j; i <= j + p - 1; ++i) sum += ub[i];
    U[j + p] = sum / p;
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + 1, n + 1), rhs(n + 1, 3);
  const std::vector<Vec3> data = lifted(points, radii);
  for (int k = 0; k <= n; ++k) {
    const BasisValues b = basisFunctions(U, p, ub[k]);
    for (int j = 0; j <= p; ++j) A(k, b.span - p + j) = b.values[j];
    for (int c = 0; c < 3; ++c) rhs(k, c) = data[k][c];
  }
  const Eigen::MatrixXd X = A.partialPivLu().solve(rhs);
  std::vector<Vec3> control(n + 1);
  for (int i = 0; i <= n; ++i) control[i] = {X(i, 0), X(i, 1), X(i, 2)};
  return finish(p, std::move(U), control, largest(radii));
}

DiskBSpline approximateDisks(const std::vector<Vec2>& points, const std::vector<double>& radii, int degree,
                             int controlDisks, Parameterization parameterization) {
  checkData(points, radii, degree);
  if (controlDisks < degree + 1 || controlDisks > int(points.size()))
    fail("control disks must be between degree+1 = " + std::to_string(degree + 1) + " and the " +
         std::to_string(points.size()) + " points, got " + std::to_string(controlDisks));
  if (controlDisks == int(points.size())) return interpolateDisks(points, radii, degree, parameterization);
  const int p = degree, m = int(points.size()) - 1, n = controlDisks - 1;  // last indices, as the book
  const std::vector<double> ub = dataParameters(points, parameterization);
  // Knots (9.69): every knot span holds at least one parameter ū_k.
  std::vector<double> U(n + p + 2, 0.0);
  for (int j = n + 1; j <= n + p + 1; ++j) U[j] = 1.0;
  const double d = double(m + 1) / double(n - p + 1);
  for (int j = 1; j <= n - p; ++j) {
    const int i = int(j * d);
    const double alpha = j * d - i;
    U[p + j] = (1.0 - alpha) * ub[i - 1] + alpha * ub[i];
  }
  const std::vector<Vec3> Q = lifted(points, radii);
  std::vector<Vec3> control(n + 1);
  control[0] = Q[0];
  control[n] = Q[m];
  if (n >= 2) {
    // Minimise Σ_k |Q_k - C(ū_k)|² over P_1..P_{n-1} for k = 1..m-1 (9.63),
    // solved by QR of N rather than the normal equations, for stability.
    Eigen::MatrixXd N = Eigen::MatrixXd::Zero(m - 1, n - 1), R(m - 1, 3);
    for (int k = 1; k < m; ++k) {
      const BasisValues b = basisFunctions(U, p, ub[k]);
      Vec3 rk = Q[k];
      for (int j = 0; j <= p; ++j) {
        const int i = b.span - p + j;
        if (i == 0) rk -= b.values[j] * Q[0];
        else if (i == n) rk -= b.values[j] * Q[m];
        else N(k - 1, i - 1) = b.values[j];
      }
      for (int c = 0; c < 3; ++c) R(k - 1, c) = rk[c];
    }
    // The columns are independent problems with one matrix; the radius one
    // is constrained to non-negative control radii.
    const Eigen::MatrixXd X = N.colPivHouseholderQr().solve(R);
    Eigen::VectorXd radius = X.col(2);
    if (radius.minCoeff() < 0) radius = nonNegativeLeastSquares(N, R.col(2));
    for (int i = 1; i < n; ++i) control[i] = {X(i - 1, 0), X(i - 1, 1), radius(i - 1)};
  }
  return finish(p, std::move(U), control, largest(radii));
}

}  // namespace photic

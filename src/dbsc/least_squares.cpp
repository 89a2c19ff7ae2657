// Sparse solves for control disks at fixed knots (SPEC §5.4; NURBS Book
// A9.1 and 9.4.1): the collocation matrix of a B-spline has p + 1 nonzeros
// per row (wrapping round the columns for a closed curve), so interpolation
// is a sparse LU and least squares a banded (cyclic) Gram matrix, linear in
// the data for strokes of thousands of points.
#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <vector>

#include "control_points.h"
#include "fitting.h"
#include "periodic.h"

namespace photic::dbsc_detail {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;
// The Gram matrices are banded (cyclic for closed curves, fill only in the
// last p rows then), so the natural order needs no fill-reducing ordering.
using Cholesky = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>>;

// Row k of the collocation matrix: N_{first + j}(ū_k), j = 0..p, columns
// modulo n when closed.
struct BasisRows {
  int p = 0;
  std::vector<int> first;
  std::vector<double> values;  // (p + 1) per row
};

BasisRows basisRows(const std::vector<double>& knots, int p, int n, bool closed, const std::vector<double>& params) {
  // A skeleton curve carries the knots through spanOf and spanWindow, the
  // same span logic as evaluation.
  const DiskBSpline shape{p, knots, std::vector<Disk>(std::size_t(n)), closed};
  BasisRows rows;
  rows.p = p;
  rows.first.reserve(params.size());
  rows.values.reserve(params.size() * std::size_t(p + 1));
  std::vector<double> window(std::size_t(2 * p + 2));
  std::vector<Vec3> ignored(std::size_t(p + 1));
  for (double u : params) {
    double used = u;
    const int k = spanOf(shape, u, &used);
    spanWindow(shape, k, window.data(), ignored.data());
    const BasisValues b = basisFunctions(window, p, used);
    rows.first.push_back(k - p);
    rows.values.insert(rows.values.end(), b.values.begin(), b.values.end());
  }
  return rows;
}

// Up to this many unknowns the least-squares Gram matrix is solved dense.
constexpr int kDenseUnknowns = 64;

int column(int i, int n, bool closed) { return closed ? ((i % n) + n) % n : i; }

// min ½ xᵀGx - hᵀx subject to x >= 0 (Lawson & Hanson's active set on the
// normal equations), started from the set where the plain solution is
// positive; each passive solve is a sparse LDLᵀ of G restricted to the set.
Eigen::VectorXd nonNegative(const SparseMatrix& G, const Eigen::VectorXd& h, const Eigen::VectorXd& plain) {
  const int n = int(G.rows());
  std::vector<char> passive(std::size_t(n), 0);
  for (int i = 0; i < n; ++i) passive[std::size_t(i)] = plain(i) > 0;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  const double tol = 1e-13 * std::max(1.0, h.cwiseAbs().maxCoeff());
  auto solvePassive = [&]() {
    std::vector<int> index(std::size_t(n), -1), members;
    for (int i = 0; i < n; ++i)
      if (passive[std::size_t(i)]) index[std::size_t(i)] = int(members.size()), members.push_back(i);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    if (members.empty()) return z;
    std::vector<Eigen::Triplet<double>> entries;
    for (int c = 0; c < G.outerSize(); ++c)
      for (SparseMatrix::InnerIterator it(G, c); it; ++it)
        if (index[std::size_t(it.row())] >= 0 && index[std::size_t(it.col())] >= 0)
          entries.emplace_back(index[std::size_t(it.row())], index[std::size_t(it.col())], it.value());
    SparseMatrix sub(Eigen::Index(members.size()), Eigen::Index(members.size()));
    sub.setFromTriplets(entries.begin(), entries.end());
    Eigen::VectorXd rhs(Eigen::Index(members.size()));
    for (std::size_t j = 0; j < members.size(); ++j) rhs(Eigen::Index(j)) = h(members[j]);
    Cholesky solver(sub);
    const Eigen::VectorXd zp = solver.solve(rhs);
    for (std::size_t j = 0; j < members.size(); ++j) z(members[j]) = zp(Eigen::Index(j));
    return z;
  };
  for (int outer = 0; outer < 3 * n + 10; ++outer) {
    for (int inner = 0; inner <= n; ++inner) {
      const Eigen::VectorXd z = solvePassive();
      double alpha = 1.0;
      bool feasible = true;
      for (int i = 0; i < n; ++i)
        if (passive[std::size_t(i)] && z(i) <= 0) {
          feasible = false;
          const double gap = x(i) - z(i);
          alpha = std::min(alpha, gap > 0 ? x(i) / gap : 0.0);
        }
      if (feasible) {
        x = z;
        break;
      }
      x += alpha * (z - x);
      for (int i = 0; i < n; ++i)
        if (passive[std::size_t(i)] && x(i) <= 0) passive[std::size_t(i)] = 0, x(i) = 0;
    }
    const Eigen::VectorXd w = h - G * x;
    int best = -1;
    for (int i = 0; i < n; ++i)
      if (!passive[std::size_t(i)] && w(i) > tol && (best < 0 || w(i) > w(best))) best = i;
    if (best < 0) break;
    passive[std::size_t(best)] = 1;
  }
  return x.cwiseMax(0.0);
}

}  // namespace

std::vector<Vec3> interpolationControls(const std::vector<double>& knots, int p, bool closed,
                                        const std::vector<double>& params, const std::vector<Vec3>& data) {
  const int m = int(params.size());
  const BasisRows rows = basisRows(knots, p, m, closed, params);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(std::size_t(m) * std::size_t(p + 1));
  Eigen::MatrixXd rhs(m, 3);
  for (int k = 0; k < m; ++k) {
    for (int j = 0; j <= p; ++j)
      entries.emplace_back(k, column(rows.first[std::size_t(k)] + j, m, closed), rows.values[std::size_t(k * (p + 1) + j)]);
    for (int c = 0; c < 3; ++c) rhs(k, c) = data[std::size_t(k)][c];
  }
  SparseMatrix A(m, m);
  A.setFromTriplets(entries.begin(), entries.end());  // wrapped entries of one cell add up
  Eigen::SparseLU<SparseMatrix> lu;
  lu.compute(A);
  if (lu.info() != Eigen::Success) return {};
  const Eigen::MatrixXd X = lu.solve(rhs);
  if (lu.info() != Eigen::Success || !X.allFinite()) return {};
  std::vector<Vec3> out(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) out[std::size_t(i)] = {X(i, 0), X(i, 1), X(i, 2)};
  return out;
}

std::vector<Vec3> leastSquaresControls(const std::vector<double>& knots, int p, int n, bool closed,
                                       const std::vector<double>& params, const std::vector<Vec3>& data) {
  const int m = int(params.size());
  const BasisRows rows = basisRows(knots, p, n, closed, params);
  // Open curves: P_0 = Q_0 and P_{n-1} = Q_{m-1} are fixed, the unknowns are
  // P_1..P_{n-2} fitted to Q_1..Q_{m-2} (9.63); closed: all of them, all data.
  const int offset = closed ? 0 : 1, unknowns = closed ? n : n - 2;
  const int k0 = closed ? 0 : 1, k1 = closed ? m : m - 1;
  std::vector<Vec3> out(static_cast<std::size_t>(n));
  if (!closed) {
    out.front() = data.front();
    out.back() = data.back();
  }
  if (unknowns <= 0) return out;
  // A stroke's fit tries several counts of a few dozen disks each: there a
  // dense Gram matrix (summed in place, LDLᵀ) beats sorting triplets into a
  // sparse one; long strokes keep the sparse, linear-time solve.
  const bool dense = unknowns <= kDenseUnknowns;
  std::vector<Eigen::Triplet<double>> entries;
  if (!dense) entries.reserve(std::size_t(k1 - k0) * std::size_t((p + 1) * (p + 1)));
  Eigen::MatrixXd Gd = dense ? Eigen::MatrixXd::Zero(unknowns, unknowns) : Eigen::MatrixXd();
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(unknowns, 3);
  std::vector<int> cols(std::size_t(p + 1));
  std::vector<double> vals(std::size_t(p + 1));
  for (int k = k0; k < k1; ++k) {
    Vec3 rk = data[std::size_t(k)];
    int count = 0;
    for (int j = 0; j <= p; ++j) {
      const int i = column(rows.first[std::size_t(k)] + j, n, closed);
      const double v = rows.values[std::size_t(k * (p + 1) + j)];
      if (!closed && i == 0) rk -= v * data.front();
      else if (!closed && i == n - 1) rk -= v * data.back();
      else cols[std::size_t(count)] = i - offset, vals[std::size_t(count)] = v, ++count;
    }
    for (int a = 0; a < count; ++a) {
      for (int c = 0; c < 3; ++c) h(cols[std::size_t(a)], c) += vals[std::size_t(a)] * rk[c];
      for (int b = 0; b < count; ++b) {
        const double g = vals[std::size_t(a)] * vals[std::size_t(b)];
        if (dense) Gd(cols[std::size_t(a)], cols[std::size_t(b)]) += g;
        else entries.emplace_back(cols[std::size_t(a)], cols[std::size_t(b)], g);
      }
    }
  }
  SparseMatrix G(unknowns, unknowns);
  Eigen::MatrixXd X;
  if (dense) {
    const Eigen::LDLT<Eigen::MatrixXd> solver(Gd);
    // Singular (a disk no datum weighs) reads as failure, as the sparse
    // factor's zero pivot does; the dense factor would pass it silently.
    const Eigen::VectorXd d = solver.vectorD();
    if (solver.info() != Eigen::Success || !(d.minCoeff() > 1e-14 * d.maxCoeff())) return {};
    X = solver.solve(h);
  } else {
    G.setFromTriplets(entries.begin(), entries.end());
    Cholesky solver(G);
    if (solver.info() != Eigen::Success) return {};
    X = solver.solve(h);
    if (solver.info() != Eigen::Success) return {};
  }
  if (!X.allFinite()) return {};
  Eigen::VectorXd radius = X.col(2);
  if (radius.minCoeff() < 0) {
    if (dense) G = Gd.sparseView();
    radius = nonNegative(G, h.col(2), radius);
  }
  for (int i = 0; i < unknowns; ++i) out[std::size_t(i + offset)] = {X(i, 0), X(i, 1), radius(i)};
  return out;
}

DiskBSpline assemble(int degree, std::vector<double> knots, const std::vector<Vec3>& controls, bool closed) {
  return {degree, std::move(knots), drop(controls), closed};
}

}  // namespace photic::dbsc_detail

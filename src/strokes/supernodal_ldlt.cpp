#include "supernodal_ldlt.h"

#include <Eigen/SparseCholesky>

namespace photic::detail {

bool SupernodalLdlt::compute(const SparseMatrix& A) {
  const Eigen::SimplicialLDLT<SparseMatrix> factor(A);
  if (factor.info() != Eigen::Success) return false;
  n_ = int(A.rows());
  P_ = factor.permutationP();
  Pinv_ = factor.permutationPinv();
  diagonal_ = factor.vectorD();
  // L strictly below its unit diagonal, each column's rows ascending (the
  // up-looking factorisation appends row k to its columns in turn).
  const SparseMatrix& L = factor.matrixL().nestedExpression();
  const int* outer = L.outerIndexPtr();
  const int* inner = L.innerIndexPtr();
  const double* value = L.valuePtr();
  entries_ = long(L.nonZeros());

  // Fundamental supernodes: column c joins c+1's run when its rows are c+1
  // followed by exactly the rows of column c+1.
  start_.assign(1, 0);
  for (int c = 0; c + 1 < n_; ++c) {
    const int length = outer[c + 1] - outer[c], next = outer[c + 2] - outer[c + 1];
    bool joins = length >= 1 && inner[outer[c]] == c + 1 && length - 1 == next;
    for (int e = 1; joins && e < length; ++e) joins = inner[outer[c] + e] == inner[outer[c + 1] + e - 1];
    if (!joins) start_.push_back(c + 1);
  }
  if (n_ > 0) start_.push_back(n_);

  blockStart_.assign(1, 0);
  rowStart_.assign(1, 0);
  rows_.clear();
  values_.clear();
  for (int k = 0; k + 1 < int(start_.size()); ++k) {
    const int s0 = start_[k], s1 = start_[k + 1], s = s1 - s0;
    // R: the last column's rows (all at or below s1).
    rows_.insert(rows_.end(), inner + outer[s1 - 1], inner + outer[s1]);
    const int r = outer[s1] - outer[s1 - 1];
    const std::size_t height = std::size_t(s + r);
    values_.resize(values_.size() + height * s, 0.0);
    double* block = values_.data() + blockStart_.back();
    for (int c = s0; c < s1; ++c) {
      const int j = c - s0;
      // Column c: rows c+1 .. s1−1 of the run, then R, in that order.
      int e = outer[c];
      for (int t = j + 1; t < s; ++t, ++e) block[std::size_t(j) * height + t] = value[e];
      for (int t = 0; t < r; ++t, ++e) block[std::size_t(j) * height + s + t] = value[e];
    }
    blockStart_.push_back(long(values_.size()));
    rowStart_.push_back(int(rows_.size()));
  }
  work_.resize(n_);
  gathered_.resize(n_);
  return true;
}

void SupernodalLdlt::solve(const double* b, double* x) const {
  using Block = Eigen::Map<const Eigen::MatrixXd>;
  work_ = P_ * Eigen::Map<const Eigen::VectorXd>(b, n_);
  const int count = supernodes();
  // L y = P b, supernode by supernode: the run's triangle, then its rows R.
  for (int k = 0; k < count; ++k) {
    const int s0 = start_[k], s = start_[k + 1] - s0, r = rowStart_[k + 1] - rowStart_[k];
    const int* R = rows_.data() + rowStart_[k];
    if (s == 1) {  // a lone column (most supernodes, few entries): no dense call
      const double* column = values_.data() + blockStart_[k] + 1;
      const double xc = work_[s0];
      for (int t = 0; t < r; ++t) work_[R[t]] -= column[t] * xc;
      continue;
    }
    const Block M(values_.data() + blockStart_[k], s + r, s);
    auto xs = work_.segment(s0, s);
    M.topRows(s).triangularView<Eigen::UnitLower>().solveInPlace(xs);
    if (r == 0) continue;
    gathered_.head(r).noalias() = M.bottomRows(r) * xs;
    for (int t = 0; t < r; ++t) work_[R[t]] -= gathered_[t];
  }
  work_.array() /= diagonal_.array();
  // Lᵀ w = D⁻¹ y, in reverse: the rows R gathered, then the run's triangle.
  for (int k = count - 1; k >= 0; --k) {
    const int s0 = start_[k], s = start_[k + 1] - s0, r = rowStart_[k + 1] - rowStart_[k];
    const int* R = rows_.data() + rowStart_[k];
    if (s == 1) {
      const double* column = values_.data() + blockStart_[k] + 1;
      double sum = 0;
      for (int t = 0; t < r; ++t) sum += column[t] * work_[R[t]];
      work_[s0] -= sum;
      continue;
    }
    const Block M(values_.data() + blockStart_[k], s + r, s);
    auto xs = work_.segment(s0, s);
    if (r > 0) {
      for (int t = 0; t < r; ++t) gathered_[t] = work_[R[t]];
      xs.noalias() -= M.bottomRows(r).transpose() * gathered_.head(r);
    }
    M.topRows(s).triangularView<Eigen::UnitLower>().transpose().solveInPlace(xs);
  }
  Eigen::Map<Eigen::VectorXd>(x, n_) = Pinv_ * work_;
}

}  // namespace photic::detail

// Internal: solves with a sparse LDLᵀ factor laid out in supernodes, for the
// shift-invert eigensolve of normalized cuts (SPEC 4.3), where the solves
// are half the time. Eigen's SimplicialLDLT factors σI − N (AMD ordering);
// its solve walks L entry by entry, an index load and a scattered update
// each. Here the factor's columns are grouped into supernodes — runs of
// consecutive columns whose rows below the run are the same set R (column c
// of a run [s0, s1) holds rows c+1 .. s1−1 and R) — each kept as one dense
// column-major block: a unit lower triangle over the run and an |R| × s
// rectangle below it. A triangular solve is then, per supernode, a dense
// triangular solve and a dense matrix-vector product gathered from or
// scattered to R: contiguous, vectorised, one index per row of R instead of
// one per entry. On the 5K benchmark 82 % of L's entries lie in supernodes
// of 8 columns or more.
//
// The same operations as Eigen's solve in a different order, so results
// agree to rounding (tested against SimplicialLDLT::solve); deterministic.
#pragma once
#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <vector>

namespace photic::detail {

class SupernodalLdlt {
 public:
  using SparseMatrix = Eigen::SparseMatrix<double>;

  // Factors A (symmetric positive definite; its lower triangle is read).
  // Returns false where the factorisation fails.
  bool compute(const SparseMatrix& A);

  // x = A^{-1} b; x and b may not alias. One solve at a time per object (its
  // work vectors are members).
  void solve(const double* b, double* x) const;

  int supernodes() const { return int(start_.size()) - 1; }
  long factorEntries() const { return entries_; }

 private:
  int n_ = 0;
  long entries_ = 0;
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P_, Pinv_;  // the fill-reducing order
  Eigen::VectorXd diagonal_;        // D
  std::vector<int> start_;          // supernode k owns columns start_[k] .. start_[k+1]-1
  std::vector<long> blockStart_;    // its dense block: values_[blockStart_[k] ...], (s + |R|) × s
  std::vector<int> rowStart_;       // its rows R: rows_[rowStart_[k] .. rowStart_[k+1]-1]
  std::vector<int> rows_;
  std::vector<double> values_;
  mutable Eigen::VectorXd work_, gathered_;
};

}  // namespace photic::detail

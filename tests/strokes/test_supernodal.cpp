// The supernodal solve the shift-invert eigensolve uses (SPEC 4.3): the same
// solution as Eigen's SimplicialLDLT on the matrices the strokes stage
// builds, and the residual of A x = b at rounding level.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <tuple>
#include <vector>

#include "../../src/strokes/supernodal_ldlt.h"

using photic::detail::SupernodalLdlt;
using SparseMatrix = Eigen::SparseMatrix<double>;

namespace {

// σI − N for samples on `lines` parallel lines of `length` samples, each
// linked to the samples within `reach` (in index along a line and across
// lines), weights exp(-d²/s²): the banded, then filled, pattern of a drawing.
SparseMatrix shiftedAdjacency(int lines, int length, int reach, double s, double sigma) {
  const int n = lines * length;
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> degree(n, 0.0);
  std::vector<std::tuple<int, int, double>> pairs;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const int da = a % length - b % length, dl = a / length - b / length;
      const double d2 = double(da * da + 4 * dl * dl);
      if (std::abs(da) > reach || std::abs(dl) * 2 > reach) continue;
      const double w = std::exp(-d2 / (s * s));
      pairs.emplace_back(a, b, w);
      degree[a] += w;
      degree[b] += w;
    }
  for (const auto& [a, b, w] : pairs) {
    const double v = -w / std::sqrt(degree[a] * degree[b]);
    t.emplace_back(a, b, v);
    t.emplace_back(b, a, v);
  }
  for (int a = 0; a < n; ++a) t.emplace_back(a, a, sigma);
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

}  // namespace

TEST(SupernodalLdlt, SolvesLikeEigensSimplicialLdlt) {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  for (const auto& [lines, length, reach] : {std::tuple{1, 400, 6}, std::tuple{6, 150, 10}, std::tuple{3, 300, 30}}) {
    const SparseMatrix A = shiftedAdjacency(lines, length, reach, 0.4 * reach, 1.001);
    SupernodalLdlt supernodal;
    ASSERT_TRUE(supernodal.compute(A));
    const Eigen::SimplicialLDLT<SparseMatrix> simplicial(A);
    Eigen::VectorXd b(A.rows()), x(A.rows());
    double worstDifference = 0, worstResidual = 0;
    for (int trial = 0; trial < 3; ++trial) {
      for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = normal(rng);
      supernodal.solve(b.data(), x.data());
      const Eigen::VectorXd reference = simplicial.solve(b);
      worstDifference = std::max(worstDifference, (x - reference).norm() / reference.norm());
      worstResidual = std::max(worstResidual, (A * x - b).norm() / b.norm());
    }
    std::printf("%d lines × %d, reach %d: n=%ld, %d supernodes for %ld factor entries; |x − Eigen| / |x| = %.3g, "
                "|Ax − b| / |b| = %.3g\n", lines, length, reach, long(A.rows()), supernodal.supernodes(),
                supernodal.factorEntries(), worstDifference, worstResidual);
    EXPECT_LT(worstDifference, 1e-10);
    EXPECT_LT(worstResidual, 1e-10);
    // Supernodes form where lines lie side by side (a single line's band
    // factor has none: each column's rows shift by one from the last's).
    if (lines > 1) EXPECT_LT(supernodal.supernodes(), A.rows() / 2);
  }
}

TEST(SupernodalLdlt, DiagonalAndEmptyMatrices) {
  SparseMatrix D(5, 5);
  for (int i = 0; i < 5; ++i) D.insert(i, i) = i + 1.0;
  SupernodalLdlt f;
  ASSERT_TRUE(f.compute(D));
  const double b[5] = {1, 2, 3, 4, 5};
  double x[5];
  f.solve(b, x);
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(x[i], b[i] / (i + 1.0));
  EXPECT_EQ(f.supernodes(), 5);  // no column has rows below it
  SparseMatrix empty(0, 0);
  EXPECT_TRUE(f.compute(empty));
  EXPECT_EQ(f.supernodes(), 0);
}

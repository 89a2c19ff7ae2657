// The spectral half of N-way normalized cuts (SPEC 4.3): the K leading
// eigenpairs of N = D^{-1/2} W D^{-1/2}, one connected component at a time.
#include "photic/strokes/ncut.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Spectra/SymEigsShiftSolver.h>
#include <Spectra/SymEigsSolver.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>

#include "photic/core/error.h"
#include "supernodal_ldlt.h"
#include "../core/parallel.h"

namespace photic {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Components up to this size always take the dense eigensolver.
constexpr int kDenseSize = 64;
// σ = 1 + this for shift-invert.
constexpr double kShiftAboveOne = 1e-3;
// Spectra's relative residual tolerance: eigenvalues to about 1e-8 and
// more than the labels need, at one or two restarts in shift-invert mode.
constexpr double kTolerance = 1e-8;

// W's connected components, each a list of its samples in ascending order;
// components in the order of their first sample (the tie order of SPEC 4.3's
// merged eigenvalues).
struct Components {
  std::vector<int> start{0};  // component c owns members[start[c] .. start[c+1]-1]
  std::vector<int> members;
  int count() const { return int(start.size()) - 1; }
};

Components connectedComponents(const SparseAffinity& W) {
  Components out;
  out.members.reserve(W.n);
  std::vector<char> seen(W.n, 0);
  for (int seed = 0; seed < W.n; ++seed) {
    if (seen[seed]) continue;
    const std::size_t first = out.members.size();
    seen[seed] = 1;
    out.members.push_back(seed);
    // Breadth first; the members list is its own queue.
    for (std::size_t q = first; q < out.members.size(); ++q) {
      const int i = out.members[q];
      for (int e = W.rowStart[i]; e < W.rowStart[i + 1]; ++e)
        if (!seen[W.column[e]]) {
          seen[W.column[e]] = 1;
          out.members.push_back(W.column[e]);
        }
    }
    // Ascending order keeps the local matrix's rows in the samples' order
    // (samples come line after line, so it stays nearly banded for the
    // factorisation's ordering to work on).
    std::sort(out.members.begin() + std::ptrdiff_t(first), out.members.end());
    out.start.push_back(int(out.members.size()));
  }
  return out;
}

// One component's eigenpairs of N, eigenvalues in decreasing order; the
// vectors (columns) over the component's members.
struct ComponentEigenpairs {
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  int iterations = 0;
  bool plain = false;  // plain Lanczos
};

// N restricted to a component, in compressed columns (N is symmetric, so the
// rows of W's CSR are its columns). local[i]: i's index in the component.
SparseMatrix localNormalizedAdjacency(const SparseAffinity& W, const int* members, int m,
                                      const std::vector<int>& local, const std::vector<double>& invSqrtDegree) {
  SparseMatrix N(m, m);
  std::size_t nnz = 0;
  for (int a = 0; a < m; ++a) nnz += std::size_t(W.rowStart[members[a] + 1] - W.rowStart[members[a]]);
  N.resizeNonZeros(Eigen::Index(nnz));
  int* outer = N.outerIndexPtr();
  int* inner = N.innerIndexPtr();
  double* value = N.valuePtr();
  int k = 0;
  for (int a = 0; a < m; ++a) {
    const int i = members[a];
    outer[a] = k;
    // Ascending global columns map to ascending local ones: members are sorted.
    for (int e = W.rowStart[i]; e < W.rowStart[i + 1]; ++e, ++k) {
      const int j = W.column[e];
      inner[k] = local[j];
      value[k] = W.weight[e] * invSqrtDegree[i] * invSqrtDegree[j];
    }
  }
  outer[m] = k;
  return N;
}

// Small components: all eigenpairs of the dense matrix at once are cheaper
// than a Lanczos run (and Lanczos needs nev < m).
ComponentEigenpairs denseEigenpairs(const SparseMatrix& N, int nev) {
  const Eigen::MatrixXd dense = Eigen::MatrixXd(N);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(dense);
  ComponentEigenpairs out;
  // Eigen sorts ascending: the leading nev are the last columns, reversed.
  out.values = solver.eigenvalues().tail(nev).reverse();
  out.vectors = solver.eigenvectors().rightCols(nev).rowwise().reverse();
  return out;
}

// What Spectra asks of an operator on N (its scalar type and size), for the
// two modes' operators below.
class OperatorOnN {
 public:
  using Scalar = double;
  explicit OperatorOnN(const SparseMatrix& N) : N_(N) {}
  Eigen::Index rows() const { return N_.rows(); }
  Eigen::Index cols() const { return N_.cols(); }

 protected:
  const SparseMatrix& N_;
};

// (N − σ I)^{-1} for Spectra's shift-invert mode, σ just above N's largest
// eigenvalue 1: σ I − N is then positive definite, so a sparse LDLᵀ (AMD
// ordering) factors it, and the eigenvalues nearest 1 — the clustered ones
// that plain Lanczos converges on slowly — become the well separated
// largest 1/(λ − σ). The solves, most of the time, run in supernodes
// (supernodal_ldlt.h).
class ShiftInvert : public OperatorOnN {
 public:
  using OperatorOnN::OperatorOnN;
  void set_shift(double sigma) {
    SparseMatrix identity(N_.rows(), N_.cols());
    identity.setIdentity();
    if (!factor_.compute(sigma * identity - N_)) throw std::runtime_error("normalized cuts: shifted N not factorisable");
  }
  void perform_op(const double* x, double* y) const {
    factor_.solve(x, y);
    Eigen::Map<Eigen::VectorXd>(y, N_.rows()) *= -1.0;
  }

 private:
  detail::SupernodalLdlt factor_;
};

// N x for Spectra's plain mode: each entry of y is a row of N dotted with x
// (N is symmetric, so a compressed column is a row), in fixed blocks of rows
// across threads: one sum per entry, in one order, whatever the thread count.
class NormalizedAdjacencyProduct : public OperatorOnN {
 public:
  using OperatorOnN::OperatorOnN;
  void perform_op(const double* x, double* y) const {
    const int* outer = N_.outerIndexPtr();
    const int* inner = N_.innerIndexPtr();
    const double* value = N_.valuePtr();
    const std::size_t m = std::size_t(N_.rows());
    detail::parallelFor((m + kRowBlock - 1) / kRowBlock, 1, [&](std::size_t b) {
      const std::size_t end = std::min(m, (b + 1) * kRowBlock);
      for (std::size_t a = b * kRowBlock; a < end; ++a) {
        double sum = 0;
        for (int e = outer[a]; e < outer[a + 1]; ++e) sum += value[e] * x[inner[e]];
        y[a] = sum;
      }
    });
  }

 private:
  static constexpr std::size_t kRowBlock = 256;
};

// A fixed start vector: ones (close to the leading D^{1/2}·1) plus a hashed
// perturbation, so every run starts the same Krylov space (Spectra's init()
// without an argument would draw one).
Eigen::VectorXd startVector(int m) {
  Eigen::VectorXd v(m);
  for (int a = 0; a < m; ++a) {
    std::uint64_t h = std::uint64_t(a) * 0x9E3779B97F4A7C15ull + 0xD1B54A32D192ED03ull;
    h ^= h >> 31;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 29;
    v[a] = 1.0 + 0.5 * (double(h >> 11) * 0x1.0p-53 - 0.5);
  }
  return v;
}

// Lanczos subspace size: 2·nev + 1 converges in one or two restarts in
// shift-invert mode; smaller ones (nev + 10 … 1.5·nev) took more restarts and
// no less time on the strokes_ncut benchmark.
int lanczosSize(int nev) { return std::max(2 * nev + 1, 20); }

template <class Solver>
ComponentEigenpairs runLanczos(Solver& solver, int m, Spectra::SortRule rule) {
  const Eigen::VectorXd v0 = startVector(m);
  solver.init(v0.data());
  solver.compute(rule, 1000, kTolerance, Spectra::SortRule::LargestAlge);
  ComponentEigenpairs out;
  out.values = solver.eigenvalues();
  out.vectors = solver.eigenvectors();
  out.iterations = int(solver.num_iterations());
  return out;
}

// Whether plain Lanczos on N beats shift-invert: m²/nnz is about how many
// affinity radii the component spans (m samples, nnz/m of them within a
// radius of each). Where that is small next to nev the leading eigenvalues
// spread far below 1 (λ_90 = 0.39 on the 2K benchmark, 8 radii) and plain
// Lanczos converges in three restarts on products cheaper than the solves
// of a nearly dense factor: 2.5× faster there. Where it is not (5K: 42
// radii, λ_90 = 0.90; nefertiti's 6K-sample component: 46; 20K: 395,
// λ_90 = 0.9987) the eigenvalues crowd at 1 and shift-invert wins (plain
// took 8 restarts and 1.6× the time on nefertiti, 86 restarts and 15× at
// 20K). Measured with both modes forced on strokes_ncut and strokes_stage.
bool plainLanczosPays(const SparseMatrix& N, int nev) {
  const double m = double(N.rows());
  return m * m <= 0.25 * nev * double(N.nonZeros());
}

ComponentEigenpairs lanczosEigenpairs(const SparseMatrix& N, int nev) {
  const int m = int(N.rows());
  const int ncv = std::min(m, lanczosSize(nev));
  if (plainLanczosPays(N, nev)) {
    NormalizedAdjacencyProduct op(N);
    Spectra::SymEigsSolver<NormalizedAdjacencyProduct> solver(op, nev, ncv);
    ComponentEigenpairs out = runLanczos(solver, m, Spectra::SortRule::LargestAlge);
    out.plain = true;
    return out;
  }
  ShiftInvert op(N);
  Spectra::SymEigsShiftSolver<ShiftInvert> solver(op, nev, ncv, 1.0 + kShiftAboveOne);
  return runLanczos(solver, m, Spectra::SortRule::LargestMagn);
}

// The leading eigenpairs of the component `members[0 .. m-1]`, at most nev
// of them (fewer where Lanczos does not converge).
ComponentEigenpairs componentEigenpairs(const SparseAffinity& W, const int* members, int m, int nev,
                                        const std::vector<double>& degree, const std::vector<double>& invSqrtDegree,
                                        std::vector<int>& local) {
  ComponentEigenpairs p;
  if (nev > 1) {
    for (int a = 0; a < m; ++a) local[members[a]] = a;
    const SparseMatrix N = localNormalizedAdjacency(W, members, m, local, invSqrtDegree);
    // Dense costs about m³, Lanczos m·ncv² with a constant about half again
    // as large (measured here: 40 ms dense at m = 399, 11 ms Lanczos at
    // m = 417, ncv = 175), so dense below m ≈ 1.3·ncv.
    p = m <= kDenseSize || 10 * m <= 13 * lanczosSize(nev) ? denseEigenpairs(N, nev) : lanczosEigenpairs(N, nev);
  } else {
    p.values.resize(1);
    p.vectors.resize(m, 1);
  }
  if (p.values.size() == 0) return p;
  // The leading pair is known exactly: eigenvalue 1 with D^{1/2}·1 (the
  // component's indicator for an isolated sample). Setting it exactly makes
  // the tie between components' eigenvalues 1 the component order.
  p.values[0] = 1.0;
  for (int a = 0; a < m; ++a) p.vectors(a, 0) = degree[members[a]] > 0 ? std::sqrt(degree[members[a]]) : 1.0;
  p.vectors.col(0).normalize();
  // A fixed sign per vector (its largest entry positive), so the rows do
  // not depend on the solver's arbitrary one.
  for (Eigen::Index j = 1; j < p.vectors.cols(); ++j) {
    Eigen::Index big = 0;
    p.vectors.col(j).cwiseAbs().maxCoeff(&big);
    if (p.vectors(big, j) < 0) p.vectors.col(j) *= -1.0;
  }
  return p;
}

// An eigenpair among the K leading ones overall.
struct Pick {
  double value;
  int component, index;
};

// The K largest eigenvalues over the components' computed ones, ties in
// component order, then in each component's own (decreasing) order.
std::vector<Pick> leadingPairs(const std::vector<ComponentEigenpairs>& pairs, int K) {
  std::vector<Pick> picks;
  for (int c = 0; c < int(pairs.size()); ++c)
    for (Eigen::Index j = 0; j < pairs[c].values.size(); ++j) picks.push_back({pairs[c].values[j], c, int(j)});
  std::stable_sort(picks.begin(), picks.end(), [](const Pick& a, const Pick& b) { return a.value > b.value; });
  picks.resize(std::min<std::size_t>(picks.size(), std::size_t(K)));
  return picks;
}

}  // namespace

SpectralEmbedding spectralEmbedding(const SparseAffinity& W, int K) {
  if (K < 1) throw ParameterError("normalized cuts: K must be at least 1, got " + std::to_string(K));
  const int n = W.n;
  SpectralEmbedding out;
  out.n = n;
  if (n == 0) return out;
  K = std::min(K, n);

  std::vector<double> degree(n, 0.0), invSqrtDegree(n, 1.0);
  for (int i = 0; i < n; ++i) {
    for (int e = W.rowStart[i]; e < W.rowStart[i + 1]; ++e) degree[i] += W.weight[e];
    // An isolated sample's row of D^{-1/2} Z is its indicator alone, which
    // the row normalisation makes a unit row whatever the factor.
    if (degree[i] > 0) invSqrtDegree[i] = 1.0 / std::sqrt(degree[i]);
  }

  const Components comps = connectedComponents(W);
  const int C = comps.count();
  out.components = C;
  auto size = [&](int c) { return comps.start[c + 1] - comps.start[c]; };
  // Every other component's own eigenvalue 1 ranks above a component's second
  // one, so no component has more than K − C + 1 eigenpairs among the K
  // leading ones overall.
  const int most = std::max(1, K - C + 1);
  // A first guess at each component's share of the K: about its share of the
  // samples (the number of eigenvalues near 1 grows with a graph's extent),
  // with a margin, since a component is only known to be done when its last
  // computed eigenpair is not taken.
  std::vector<int> wanted(C);
  for (int c = 0; c < C; ++c)
    wanted[c] = std::min({size(c), most, int(std::ceil(1.25 * K * double(size(c)) / n)) + 4});

  std::vector<int> local(n, -1);
  std::vector<ComponentEigenpairs> pairs(C);
  std::vector<char> done(C, 0);
  std::vector<Pick> picks;
  for (;;) {
    for (int c = 0; c < C; ++c) {
      if (done[c] || pairs[c].values.size() == wanted[c]) continue;
      const int* members = comps.members.data() + comps.start[c];
      pairs[c] = componentEigenpairs(W, members, size(c), wanted[c], degree, invSqrtDegree, local);
      out.iterations += pairs[c].iterations;
      out.plainLanczos += pairs[c].plain;
      // All it has, all it may contribute, or all Lanczos would give.
      if (wanted[c] == size(c) || wanted[c] == most || pairs[c].values.size() < wanted[c]) done[c] = 1;
    }
    picks = leadingPairs(pairs, K);
    // A component whose last computed pair is taken may have more to give:
    // ask it for twice as many.
    std::vector<int> used(C, 0);
    for (const Pick& p : picks) ++used[p.component];
    bool again = false;
    for (int c = 0; c < C; ++c)
      if (!done[c] && used[c] == pairs[c].values.size()) {
        wanted[c] = std::min({size(c), most, 2 * wanted[c]});
        again = true;
      }
    if (!again) break;
  }
  const int k = int(picks.size());
  out.k = k;
  out.rows.assign(std::size_t(n) * k, 0.0);
  out.eigenvalues.resize(k);
  for (int col = 0; col < k; ++col) {
    const Pick& p = picks[col];
    out.eigenvalues[col] = p.value;
    const int* members = comps.members.data() + comps.start[p.component];
    const int m = comps.start[p.component + 1] - comps.start[p.component];
    const auto z = pairs[p.component].vectors.col(p.index);
    for (int a = 0; a < m; ++a) out.rows[std::size_t(members[a]) * k + col] = z[a] * invSqrtDegree[members[a]];
  }
  for (int i = 0; i < n; ++i) {
    double* row = out.rows.data() + std::size_t(i) * k;
    const double length = std::sqrt(std::inner_product(row, row + k, row, 0.0));
    if (length > 0)
      for (int col = 0; col < k; ++col) row[col] /= length;
  }
  return out;
}

}  // namespace photic

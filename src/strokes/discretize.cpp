// The discrete half of N-way normalized cuts (SPEC 4.3): K-way labels from
// the spectral embedding, by Yu & Shi's iterative rotation or by k-means.
// The labels must not depend on the thread count: the products X·A run in
// fixed slices of rows, everything else on one thread.
#include <Eigen/Dense>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "photic/core/error.h"
#include "photic/strokes/ncut.h"
#include "../core/parallel.h"

namespace photic {

namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr int kMaxRotationIterations = 100;
constexpr int kMaxLloydIterations = 100;
// Rows per slice of the products X·A.
constexpr Eigen::Index kSliceRows = 512;

// X, the rows to discretise, kept as the dense blocks it is made of. A
// sample's row of the embedding is zero outside the eigenvectors of its own
// component (spectralEmbedding), so X is block diagonal up to an order of
// its rows and columns, and X·A costs Σ m_b·k_b·K instead of n·K·K (a third
// on a drawing of a few large components). Found from the zero pattern, so
// any embedding works; rows that are zero throughout belong to no block.
struct Block {
  std::vector<int> rows, columns;
  Matrix values;  // rows.size() × columns.size()
};

struct BlockRows {
  int n = 0, K = 0;
  std::vector<Block> blocks;

  // Y = X A (n × A.cols()); zero rows of X give zero rows of Y. In slices
  // of a fixed number of rows across threads: a row's products are the same
  // whatever the thread count (the slices, not the threads, set how the
  // product kernel groups rows).
  void multiply(const Matrix& A, Matrix& Y) const {
    Y.setZero(n, A.cols());
    std::vector<Matrix> gathered(blocks.size());
    std::vector<std::pair<int, int>> slices;  // (block, first row)
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      const Block& block = blocks[b];
      gathered[b].resize(Eigen::Index(block.columns.size()), A.cols());
      for (std::size_t c = 0; c < block.columns.size(); ++c) gathered[b].row(Eigen::Index(c)) = A.row(block.columns[c]);
      for (std::size_t r = 0; r < block.rows.size(); r += kSliceRows) slices.emplace_back(int(b), int(r));
    }
    detail::parallelFor(slices.size(), 1, [&](std::size_t s) {
      const Block& block = blocks[slices[s].first];
      const Eigen::Index first = slices[s].second;
      const Eigen::Index count = std::min<Eigen::Index>(kSliceRows, Eigen::Index(block.rows.size()) - first);
      const Matrix product = block.values.middleRows(first, count) * gathered[slices[s].first];
      for (Eigen::Index r = 0; r < count; ++r) Y.row(block.rows[std::size_t(first + r)]) = product.row(r);
    });
  }
  // S(label_i, ·) += x_i over the samples: the sums of each label's rows.
  void sumByLabel(const std::vector<int>& labels, Matrix& S) const {
    for (const Block& b : blocks)
      for (std::size_t r = 0; r < b.rows.size(); ++r)
        for (std::size_t c = 0; c < b.columns.size(); ++c)
          S(labels[b.rows[r]], b.columns[c]) += b.values(Eigen::Index(r), Eigen::Index(c));
  }
  // Row i of X as a dense K-vector.
  Eigen::RowVectorXd row(int i) const {
    Eigen::RowVectorXd out = Eigen::RowVectorXd::Zero(K);
    for (const Block& b : blocks) {
      const auto at = std::lower_bound(b.rows.begin(), b.rows.end(), i);
      if (at == b.rows.end() || *at != i) continue;
      for (std::size_t c = 0; c < b.columns.size(); ++c) out[b.columns[c]] = b.values(at - b.rows.begin(), Eigen::Index(c));
    }
    return out;
  }
};

int findRoot(std::vector<int>& parent, int a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

// X: the embedding's first K columns, each row rescaled to unit length again
// (a row normalised over more columns is not one over fewer; SPEC 4.3's
// successive approximation reuses one embedding at several K), in blocks:
// columns that share a nonzero row are joined (union-find).
BlockRows leadingRows(const SpectralEmbedding& e, int K, std::vector<char>& nonzero) {
  auto at = [&](int i, int j) { return e.rows[std::size_t(i) * e.k + j]; };
  std::vector<int> parent(K);
  std::iota(parent.begin(), parent.end(), 0);
  nonzero.assign(e.n, 0);
  std::vector<int> firstColumn(e.n, -1);
  for (int i = 0; i < e.n; ++i)
    for (int j = 0; j < K; ++j)
      if (at(i, j) != 0) {
        if (firstColumn[i] < 0)
          firstColumn[i] = j;
        else
          parent[findRoot(parent, j)] = findRoot(parent, firstColumn[i]);
      }
  BlockRows X;
  X.n = e.n;
  X.K = K;
  std::vector<int> blockOf(K, -1);
  for (int j = 0; j < K; ++j) {
    int& b = blockOf[findRoot(parent, j)];
    if (b < 0) {
      b = int(X.blocks.size());
      X.blocks.emplace_back();
    }
    X.blocks[b].columns.push_back(j);
  }
  for (int i = 0; i < e.n; ++i)
    if (firstColumn[i] >= 0) X.blocks[blockOf[findRoot(parent, firstColumn[i])]].rows.push_back(i);
  for (Block& b : X.blocks) {
    b.values.resize(Eigen::Index(b.rows.size()), Eigen::Index(b.columns.size()));
    for (std::size_t r = 0; r < b.rows.size(); ++r) {
      for (std::size_t c = 0; c < b.columns.size(); ++c) b.values(Eigen::Index(r), Eigen::Index(c)) = at(b.rows[r], b.columns[c]);
      // Rows of one block: the row's squared length over all K columns.
      const double length = b.values.row(Eigen::Index(r)).norm();
      if (length > 0) b.values.row(Eigen::Index(r)) /= length;
      nonzero[b.rows[r]] = length > 0;
    }
  }
  return X;
}

// Draws from mt19937_64's raw output, not from <random>'s distributions,
// whose algorithms the standard leaves to the library: the same seed gives
// the same labels with any standard library.
double drawUnit(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

// The first row from the seed; a zero row (a sample whose component has no
// eigenvector among the K) is passed over for the next nonzero one.
int seedRow(const std::vector<char>& nonzero, std::mt19937_64& rng) {
  const int n = int(nonzero.size());
  const int first = int(rng() % std::uint64_t(n));
  for (int t = 0; t < n; ++t)
    if (nonzero[(first + t) % n]) return (first + t) % n;
  return first;
}

// Labels 0 .. K'-1 in order of each label's first sample.
std::vector<int> relabelInOrder(const std::vector<int>& labels, int K) {
  std::vector<int> rename(K, -1), out(labels.size());
  int next = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    int& r = rename[labels[i]];
    if (r < 0) r = next++;
    out[i] = r;
  }
  return out;
}

// Non-maximum suppression of X R: each row's label is its largest column
// (the first of equals; a zero row's is 0).
void strongestColumns(const Matrix& XR, std::vector<int>& labels) {
  for (Eigen::Index i = 0; i < XR.rows(); ++i) XR.row(i).maxCoeff(&labels[i]);
}

// The rotation R maximising tr(M R) and that maximum, for M = X̃ᵀ X: with
// M = U Ω Ũᵀ, R = Ũ Uᵀ and tr Ω. As R = (MᵀM)^{-1/2} Mᵀ it comes from a
// symmetric eigensolve of MᵀM at under half an SVD's cost, and MᵀM is block
// diagonal where no cluster has samples of two blocks of X (the usual case
// after the first rounds), so each group of columns of M that share a row
// is solved alone. Where Ω is (nearly) singular — a cluster without samples
// — R is not determined by M that way, and an SVD of M completes it.
double bestRotation(const Matrix& M, Matrix& R) {
  const int K = int(M.rows());
  std::vector<int> parent(K);
  std::iota(parent.begin(), parent.end(), 0);
  for (int r = 0; r < K; ++r) {
    int first = -1;
    for (int j = 0; j < K; ++j)
      if (M(r, j) != 0) {
        if (first < 0)
          first = j;
        else
          parent[findRoot(parent, j)] = findRoot(parent, first);
      }
  }
  std::vector<std::vector<int>> groups;
  std::vector<int> groupOf(K, -1);
  for (int j = 0; j < K; ++j) {
    int& g = groupOf[findRoot(parent, j)];
    if (g < 0) {
      g = int(groups.size());
      groups.emplace_back();
    }
    groups[g].push_back(j);
  }
  R.setZero(K, K);
  double objective = 0;
  for (const std::vector<int>& columns : groups) {
    const Eigen::MatrixXd Mg = M(Eigen::all, columns);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(Mg.transpose() * Mg);
    const Eigen::VectorXd& omega2 = eigen.eigenvalues();  // ascending
    if (!(omega2[0] > 1e-10 * omega2[omega2.size() - 1])) {
      const Eigen::BDCSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
      R.noalias() = svd.matrixV() * svd.matrixU().transpose();
      return svd.singularValues().sum();
    }
    const Eigen::VectorXd omega = omega2.cwiseSqrt();
    const Eigen::MatrixXd& V = eigen.eigenvectors();
    R(columns, Eigen::all) = V * omega.cwiseInverse().asDiagonal() * V.transpose() * Mg.transpose();
    objective += omega.sum();
  }
  return objective;
}

// Yu & Shi 2003, section 4: alternate X̃ = NMS(X R) and the R best for that
// X̃, from an R whose columns are rows of X as nearly orthogonal as
// possible. The objective tr Ω never decreases; it stops when the labels or
// the objective no longer change.
std::vector<int> rotationLabels(const BlockRows& X, const std::vector<char>& nonzero, std::mt19937_64& rng) {
  const int n = X.n, K = X.K;
  // Each next column the row least aligned, summed over |x · r|, with the
  // columns so far.
  Matrix R(K, K), column(K, 1), aligned;
  R.col(0) = X.row(seedRow(nonzero, rng)).transpose();
  Eigen::VectorXd alignment = Eigen::VectorXd::Zero(n);
  for (int k = 1; k < K; ++k) {
    column = R.col(k - 1);
    X.multiply(column, aligned);
    alignment += aligned.col(0).cwiseAbs();
    int best = -1;
    for (int i = 0; i < n; ++i)
      if (nonzero[i] && (best < 0 || alignment[i] < alignment[best])) best = i;
    R.col(k) = X.row(best).transpose();
  }

  std::vector<int> labels(n), previous;
  Matrix XR, M(K, K);
  double objective = -1;
  for (int iteration = 0; iteration < kMaxRotationIterations; ++iteration) {
    X.multiply(R, XR);
    strongestColumns(XR, labels);
    if (labels == previous) break;
    previous = labels;
    M.setZero();
    X.sumByLabel(labels, M);
    const double value = bestRotation(M, R);
    if (value - objective <= 1e-12 * value) {
      X.multiply(R, XR);
      strongestColumns(XR, labels);
      break;
    }
    objective = value;
  }
  return labels;
}

// Lloyd's iteration from a k-means++ start (Arthur & Vassilvitskii 2007):
// each next centre a row drawn with probability ∝ its squared distance to the
// nearest centre so far. Distances |x|² − 2 x·c + |c|², with |x| = 1 or 0.
std::vector<int> kMeansLabels(const BlockRows& X, const std::vector<char>& nonzero, std::mt19937_64& rng) {
  const int n = X.n, K = X.K;
  Matrix centres(K, K), XC;
  centres.row(0) = X.row(seedRow(nonzero, rng));
  auto squaredDistances = [&](int c, Eigen::VectorXd& out) {
    X.multiply(centres.row(c).transpose(), XC);
    const double cc = centres.row(c).squaredNorm();
    out.resize(n);
    for (int i = 0; i < n; ++i) out[i] = std::max(0.0, double(nonzero[i]) - 2 * XC(i, 0) + cc);
  };
  Eigen::VectorXd nearest, distance;
  squaredDistances(0, nearest);
  int chosen = 1;
  for (; chosen < K; ++chosen) {
    const double total = nearest.sum();
    if (!(total > 0)) break;  // every row sits on a centre: fewer clusters
    const double target = drawUnit(rng) * total;
    double running = 0;
    int pick = -1;
    for (int i = 0; i < n; ++i) {
      if (nearest[i] <= 0) continue;
      pick = i;
      running += nearest[i];
      if (running > target) break;
    }
    centres.row(chosen) = X.row(pick);
    squaredDistances(chosen, distance);
    nearest = nearest.cwiseMin(distance);
  }
  centres.conservativeResize(chosen, K);

  std::vector<int> labels(n, -1), counts;
  Matrix sums(chosen, K);
  for (int iteration = 0; iteration < kMaxLloydIterations; ++iteration) {
    X.multiply(centres.transpose(), XC);
    const Eigen::RowVectorXd centreNorms = centres.rowwise().squaredNorm().transpose();
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      int best = 0;
      double bestDistance = std::numeric_limits<double>::infinity();
      for (int c = 0; c < chosen; ++c) {
        const double d = centreNorms[c] - 2 * XC(i, c);  // |x|² is the same for every c
        if (d < bestDistance) bestDistance = d, best = c;
      }
      changed |= labels[i] != best;
      labels[i] = best;
    }
    if (!changed) break;
    sums.setZero();
    X.sumByLabel(labels, sums);
    counts.assign(chosen, 0);
    for (int i = 0; i < n; ++i) ++counts[labels[i]];
    // An emptied cluster keeps its centre (and may win samples back).
    for (int c = 0; c < chosen; ++c)
      if (counts[c] > 0) centres.row(c) = sums.row(c) / counts[c];
  }
  return labels;
}

}  // namespace

std::vector<int> discretize(const SpectralEmbedding& embedding, int K, Discretization method, std::uint64_t seed) {
  if (K < 1) throw ParameterError("normalized cuts: K must be at least 1, got " + std::to_string(K));
  if (embedding.n == 0) return {};
  K = std::min(K, embedding.k);
  if (K <= 1) return std::vector<int>(embedding.n, 0);
  std::vector<char> nonzero;
  const BlockRows X = leadingRows(embedding, K, nonzero);
  std::mt19937_64 rng(seed);
  const std::vector<int> labels =
      method == Discretization::Rotation ? rotationLabels(X, nonzero, rng) : kMeansLabels(X, nonzero, rng);
  return relabelInOrder(labels, K);
}

}  // namespace photic

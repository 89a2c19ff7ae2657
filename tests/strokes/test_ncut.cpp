// N-way normalized cuts (SPEC 4.3): the spectral embedding's eigenvalues
// against analytic ones, and the discrete labels on graphs whose clusters are
// known.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "photic/core/error.h"
#include "photic/strokes/ncut.h"

using namespace photic;

namespace {

// CSR from (i, j, w) triplets, each stored in both directions.
SparseAffinity fromTriplets(int n, const std::vector<std::tuple<int, int, double>>& pairs) {
  std::vector<std::map<int, double>> rows(n);
  for (const auto& [i, j, w] : pairs) rows[i][j] = rows[j][i] = w;
  SparseAffinity W;
  W.n = n;
  for (const auto& row : rows) {
    for (const auto& [j, w] : row) {
      W.column.push_back(j);
      W.weight.push_back(w);
    }
    W.rowStart.push_back(int(W.column.size()));
  }
  return W;
}

// `blocks` blocks of `size` samples, dense random weights in [0.5, 1] inside,
// `cross` times that between samples of neighbouring blocks (a sparse ring of
// links). Samples interleaved, so a block is not a run of indices: sample i
// is in block i % blocks.
SparseAffinity blockGraph(int blocks, int size, double cross, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> weight(0.5, 1.0);
  const int n = blocks * size;
  std::vector<std::tuple<int, int, double>> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (i % blocks == j % blocks)
        pairs.emplace_back(i, j, weight(rng));
      else if (cross > 0 && (j % blocks == (i % blocks + 1) % blocks) && (i + j) % 7 == 0)
        pairs.emplace_back(i, j, cross * weight(rng));
    }
  return fromTriplets(n, pairs);
}

// Each label's samples all in one block and each block's in one label.
bool matchesBlocks(const std::vector<int>& labels, int blocks) {
  std::map<int, std::set<int>> labelsOfBlock, blocksOfLabel;
  for (int i = 0; i < int(labels.size()); ++i) {
    labelsOfBlock[i % blocks].insert(labels[i]);
    blocksOfLabel[labels[i]].insert(i % blocks);
  }
  if (int(blocksOfLabel.size()) != blocks) return false;
  for (const auto& [b, ls] : labelsOfBlock)
    if (ls.size() != 1) return false;
  return true;
}

int distinct(const std::vector<int>& labels) { return int(std::set<int>(labels.begin(), labels.end()).size()); }

// Samples 0 .. n-1 along a line, each linked to those within 3 with weight
// exp(-d² / 4).
SparseAffinity chain(int n) {
  std::vector<std::tuple<int, int, double>> pairs;
  for (int i = 0; i < n; ++i)
    for (int d = 1; d <= 3 && i + d < n; ++d) pairs.emplace_back(i, i + d, std::exp(-d * d / 4.0));
  return fromTriplets(n, pairs);
}

// A cycle of n samples, each linked to those within `reach` steps with
// weight exp(-d²/s²): circulant, so N's eigenvalues are
// Σ_d w_d cos(2πkd/n) / Σ_d w_d over d = ±1 .. ±reach, k = 0 .. n−1.
SparseAffinity bandedCycle(int n, int reach, double s, std::vector<double>& eigenvalues) {
  std::vector<std::tuple<int, int, double>> pairs;
  for (int i = 0; i < n; ++i)
    for (int d = 1; d <= reach; ++d) pairs.emplace_back(i, (i + d) % n, std::exp(-double(d * d) / (s * s)));
  eigenvalues.clear();
  for (int k = 0; k < n; ++k) {
    double num = 0, den = 0;
    for (int d = 1; d <= reach; ++d) {
      const double w = std::exp(-double(d * d) / (s * s));
      num += 2 * w * std::cos(2 * M_PI * k * d / n);
      den += 2 * w;
    }
    eigenvalues.push_back(num / den);
  }
  std::sort(eigenvalues.rbegin(), eigenvalues.rend());
  return fromTriplets(n, pairs);
}

}  // namespace

TEST(NormalizedCuts, CompactGraphTakesPlainLanczosWithAnalyticEigenvalues) {
  // Each sample sees a sixth of the cycle (as on a small drawing, where one
  // affinity radius covers much of it): the leading eigenvalues spread well
  // below 1, and the plain Lanczos path is taken.
  std::vector<double> expected;
  const SparseAffinity W = bandedCycle(1200, 100, 40.0, expected);
  const int K = 24;
  const SpectralEmbedding e = spectralEmbedding(W, K);
  ASSERT_EQ(e.k, K);
  double worst = 0;
  for (int j = 0; j < K; ++j) worst = std::max(worst, std::abs(e.eigenvalues[j] - expected[j]));
  std::printf("banded cycle n=1200, reach 100: plain-Lanczos problems %d, λ_24=%.12f (analytic %.12f), worst error %.3g, "
              "restarts %d\n", e.plainLanczos, e.eigenvalues[K - 1], expected[K - 1], worst, e.iterations);
  EXPECT_EQ(e.plainLanczos, 1);
  EXPECT_LT(worst, 1e-8);
  // And a narrow band on the same cycle crowds the eigenvalues at 1: shift-invert.
  EXPECT_EQ(spectralEmbedding(bandedCycle(1200, 3, 2.0, expected), K).plainLanczos, 0);
}

TEST(NormalizedCuts, CycleEigenvaluesAreAnalytic) {
  // A cycle of n equal weights: N's eigenvalues cos(2πk/n), each k ≠ 0,
  // n/2 twice. n = 1000 takes the Lanczos path (beyond the dense size).
  for (const int n : {12, 1000}) {
    std::vector<std::tuple<int, int, double>> pairs;
    for (int i = 0; i < n; ++i) pairs.emplace_back(i, (i + 1) % n, 2.5);
    const int K = 9;
    const SpectralEmbedding e = spectralEmbedding(fromTriplets(n, pairs), K);
    ASSERT_EQ(e.k, K);
    std::vector<double> expected;
    for (int k = 0; k < n; ++k) expected.push_back(std::cos(2 * M_PI * k / n));
    std::sort(expected.rbegin(), expected.rend());
    double worst = 0;
    for (int j = 0; j < K; ++j) worst = std::max(worst, std::abs(e.eigenvalues[j] - expected[j]));
    std::printf("cycle n=%d: λ_2=%.12f (cos 2π/n = %.12f), λ_9=%.12f, worst error %.3g, restarts %d\n", n,
                e.eigenvalues[1], expected[1], e.eigenvalues[8], worst, e.iterations);
    EXPECT_LT(worst, 1e-8);
  }
}

TEST(NormalizedCuts, PathEigenvaluesAreAnalytic) {
  // A path of n samples with equal weights: D^{-1}W's eigenvalues are
  // cos(πk/(n−1)), k = 0 .. n−1 (the free-ends random walk).
  const int n = 600, K = 20;
  std::vector<std::tuple<int, int, double>> pairs;
  for (int i = 0; i + 1 < n; ++i) pairs.emplace_back(i, i + 1, 1.0);
  const SpectralEmbedding e = spectralEmbedding(fromTriplets(n, pairs), K);
  double worst = 0;
  for (int k = 0; k < K; ++k) worst = std::max(worst, std::abs(e.eigenvalues[k] - std::cos(M_PI * k / (n - 1))));
  std::printf("path n=%d: λ_2=%.12f, λ_20=%.12f, worst error %.3g\n", n, e.eigenvalues[1], e.eigenvalues[19], worst);
  EXPECT_LT(worst, 1e-8);
}

TEST(NormalizedCuts, ComponentShareFoundWhereSampleCountMisleads) {
  // A path of 100 samples (many eigenvalues near 1: cos(πk/99)) and a
  // clique of 400 (one near 1, the rest near −1/399): by sample count the
  // path's share of K = 20 looks like 4, but it owns 19 of the leading 20.
  const int path = 100, clique = 400, K = 20;
  std::vector<std::tuple<int, int, double>> pairs;
  for (int i = 0; i + 1 < path; ++i) pairs.emplace_back(i, i + 1, 1.0);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> weight(0.9, 1.0);
  for (int i = path; i < path + clique; ++i)
    for (int j = i + 1; j < path + clique; ++j) pairs.emplace_back(i, j, weight(rng));
  const SpectralEmbedding e = spectralEmbedding(fromTriplets(path + clique, pairs), K);
  ASSERT_EQ(e.k, K);
  std::vector<double> expected{1.0};
  for (int k = 0; k + 1 < K; ++k) expected.push_back(std::cos(M_PI * k / (path - 1)));
  std::sort(expected.rbegin(), expected.rend());
  double worst = 0;
  for (int j = 0; j < K; ++j) worst = std::max(worst, std::abs(e.eigenvalues[j] - expected[j]));
  // The clique's samples are nonzero in one column only (its eigenvalue 1).
  int cliqueColumns = 0;
  for (int j = 0; j < K; ++j) cliqueColumns += e.rows[std::size_t(path) * K + j] != 0;
  std::printf("path + clique: λ_20 = %.12f (cos 18π/99 = %.12f), worst error %.3g, clique columns %d\n",
              e.eigenvalues[K - 1], expected[K - 1], worst, cliqueColumns);
  EXPECT_LT(worst, 1e-8);
  EXPECT_EQ(cliqueColumns, 1);
}

TEST(NormalizedCuts, BlockDiagonalGivesExactClusters) {
  const int blocks = 4, size = 30;
  const SpectralEmbedding e = spectralEmbedding(blockGraph(blocks, size, 0, 1), blocks);
  EXPECT_EQ(e.components, blocks);
  for (const Discretization method : {Discretization::Rotation, Discretization::KMeans}) {
    const std::vector<int> labels = discretize(e, blocks, method, 7);
    std::printf("block diagonal, %s: %d labels, first row of blocks %d %d %d %d\n",
                method == Discretization::Rotation ? "rotation" : "k-means", distinct(labels), labels[0], labels[1],
                labels[2], labels[3]);
    EXPECT_TRUE(matchesBlocks(labels, blocks));
  }
}

TEST(NormalizedCuts, WeakCrossLinksStillRecovered) {
  const int blocks = 4, size = 30;
  const SpectralEmbedding e = spectralEmbedding(blockGraph(blocks, size, 1e-3, 2), blocks);
  EXPECT_EQ(e.components, 1);
  std::printf("cross links 1e-3: λ = %.6f %.6f %.6f %.6f\n", e.eigenvalues[0], e.eigenvalues[1], e.eigenvalues[2],
              e.eigenvalues[3]);
  EXPECT_GT(e.eigenvalues[3], 0.99);
  for (const Discretization method : {Discretization::Rotation, Discretization::KMeans}) {
    const std::vector<int> labels = discretize(e, blocks, method, 3);
    std::printf("  %s: %d labels\n", method == Discretization::Rotation ? "rotation" : "k-means", distinct(labels));
    EXPECT_TRUE(matchesBlocks(labels, blocks));
  }
}

TEST(NormalizedCuts, ComponentsAndIsolatedSamples) {
  // Two 30-sample blocks (samples 0..59, interleaved) and isolated samples
  // 60, 61, 62; at K = 5 every component's eigenvalue 1 is taken and each
  // component gets its own label.
  SparseAffinity W = blockGraph(2, 30, 0, 4);
  W.n += 3;
  for (int t = 0; t < 3; ++t) W.rowStart.push_back(W.rowStart.back());
  const SpectralEmbedding e = spectralEmbedding(W, 5);
  EXPECT_EQ(e.components, 5);
  ASSERT_EQ(e.k, 5);
  int nonFinite = 0;
  for (const double v : e.rows) nonFinite += !std::isfinite(v);
  for (const double v : e.eigenvalues) EXPECT_EQ(v, 1.0);
  for (int i = 0; i < W.n; ++i) {
    double length = 0;
    for (int j = 0; j < e.k; ++j) length += e.rows[i * e.k + j] * e.rows[i * e.k + j];
    EXPECT_NEAR(length, 1.0, 1e-12) << "row " << i;
  }
  const std::vector<int> labels = discretize(e, 5, Discretization::Rotation, 1);
  std::printf("components %d, non-finite entries %d, labels %d (isolated: %d %d %d)\n", e.components, nonFinite,
              distinct(labels), labels[60], labels[61], labels[62]);
  EXPECT_EQ(nonFinite, 0);
  EXPECT_EQ(distinct(labels), 5);
  EXPECT_TRUE(matchesBlocks(std::vector<int>(labels.begin(), labels.begin() + 60), 2));

  // At K = 2 only the first two components' eigenvalues 1 are taken (ties in
  // component order): the isolated samples have zero rows.
  const SpectralEmbedding two = spectralEmbedding(W, 2);
  EXPECT_EQ(two.rows[60 * 2], 0.0);
  EXPECT_EQ(two.rows[60 * 2 + 1], 0.0);
  EXPECT_NE(two.rows[0] * two.rows[0] + two.rows[1] * two.rows[1], 0.0);
}

TEST(NormalizedCuts, KClampedToSampleCount) {
  const SparseAffinity W = chain(6);
  const SpectralEmbedding e = spectralEmbedding(W, 50);
  std::printf("K = 50 on 6 samples: k = %d, λ_min = %.6f\n", e.k, e.eigenvalues.back());
  EXPECT_EQ(e.k, 6);
  EXPECT_EQ(int(e.eigenvalues.size()), 6);
  EXPECT_EQ(int(discretize(e, 50, Discretization::KMeans, 0).size()), 6);
  EXPECT_THROW(spectralEmbedding(W, 0), ParameterError);
}

TEST(NormalizedCuts, ChainSplitsIntoContiguousRuns) {
  const int n = 300;
  const SpectralEmbedding e = spectralEmbedding(chain(n), 3);
  for (const Discretization method : {Discretization::Rotation, Discretization::KMeans}) {
    const std::vector<int> labels = discretize(e, 3, method, 11);
    std::vector<int> runLengths{1};
    for (int i = 1; i < n; ++i) {
      if (labels[i] == labels[i - 1])
        ++runLengths.back();
      else
        runLengths.push_back(1);
    }
    std::printf("chain of %d, %s: runs", n, method == Discretization::Rotation ? "rotation" : "k-means");
    for (const int r : runLengths) std::printf(" %d", r);
    std::printf("\n");
    ASSERT_EQ(runLengths.size(), 3u);
    for (const int r : runLengths) {
      EXPECT_GT(r, n / 5);
      EXPECT_LT(r, n / 2);
    }
  }
}

TEST(Discretization, SameSeedSameLabels) {
  const SpectralEmbedding e = spectralEmbedding(blockGraph(6, 40, 0.05, 5), 6);
  for (const Discretization method : {Discretization::Rotation, Discretization::KMeans}) {
    const std::vector<int> a = discretize(e, 6, method, 42), b = discretize(e, 6, method, 42);
    int differ = 0;
    for (std::size_t i = 0; i < a.size(); ++i) differ += a[i] != b[i];
    std::printf("same seed, %s: %d of %zu labels differ\n", method == Discretization::Rotation ? "rotation" : "k-means",
                differ, a.size());
    EXPECT_EQ(a, b);
  }
  // And the embedding itself is reproduced bit for bit.
  EXPECT_EQ(e.rows, spectralEmbedding(blockGraph(6, 40, 0.05, 5), 6).rows);
}

TEST(Discretization, IndependentOfThreadCount) {
  const SparseAffinity W = blockGraph(5, 120, 0.02, 6);  // 600 samples: the Lanczos path
  auto run = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const SpectralEmbedding e = spectralEmbedding(W, 5);
    return std::tuple{e.rows, discretize(e, 5, Discretization::Rotation, 9), discretize(e, 5, Discretization::KMeans, 9)};
  };
  const auto one = run(1), two = run(2);
  std::printf("1 vs 2 threads: embedding equal %d, rotation labels equal %d, k-means labels equal %d\n",
              std::get<0>(one) == std::get<0>(two), std::get<1>(one) == std::get<1>(two),
              std::get<2>(one) == std::get<2>(two));
  EXPECT_EQ(std::get<0>(one), std::get<0>(two));
  EXPECT_EQ(std::get<1>(one), std::get<1>(two));
  EXPECT_EQ(std::get<2>(one), std::get<2>(two));
  EXPECT_TRUE(matchesBlocks(std::get<1>(one), 5));
}

TEST(Discretization, PlainLanczosAndSlicedProductsIndependentOfThreadCount) {
  // The plain Lanczos path (its products in blocks of rows across threads)
  // and a rotation over more rows than one slice of X·R.
  std::vector<double> expected;
  const SparseAffinity W = bandedCycle(1500, 200, 60.0, expected);
  auto run = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const SpectralEmbedding e = spectralEmbedding(W, 20);
    EXPECT_EQ(e.plainLanczos, 1);
    return std::pair{e.rows, discretize(e, 20, Discretization::Rotation, 3)};
  };
  const auto one = run(1), two = run(2);
  std::printf("plain path, 1500 samples, 1 vs 2 threads: embedding equal %d, labels equal %d, %d labels\n",
              one.first == two.first, one.second == two.second, distinct(one.second));
  EXPECT_EQ(one.first, two.first);
  EXPECT_EQ(one.second, two.second);
  EXPECT_EQ(distinct(one.second), 20);
}

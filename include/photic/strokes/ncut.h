// N-way normalized cuts (SPEC 4.3; Yu & Shi 2003, "Multiclass spectral
// clustering"): the K leading eigenvectors of N = D^{-1/2} W D^{-1/2}, then a
// discrete K-way partition from them.
#pragma once
#include <cstdint>
#include <vector>

#include "photic/strokes/affinity.h"

namespace photic {

enum class Discretization { Rotation, KMeans };

// The embedding of n samples in K dimensions: row i of V = D^{-1/2} Z, Z the
// K eigenvectors of N with the largest eigenvalues (row-major, n × K), each
// row then scaled to unit length (a zero row stays zero). Eigenvalues in
// decreasing order.
struct SpectralEmbedding {
  int n = 0, k = 0;
  std::vector<double> rows;  // n × k, row-major
  std::vector<double> eigenvalues;
  int components = 0;        // connected components of W
  int iterations = 0;        // Lanczos restarts, summed over the components' problems
  int plainLanczos = 0;      // of those problems, how many plain (not shift-invert) Lanczos solved
};

// The leading K eigenvectors with Spectra's sparse Lanczos solver
// (shift-invert about σ just above 1, or plain Lanczos on N for a component
// that spans few affinity radii; a dense solver for small components).
// W's connected components are separate problems (a component of m samples
// has eigenvalue 1 with D^{1/2}·1 as eigenvector, and at most m
// eigenvectors): the K leading eigenpairs over all components are taken
// together, each eigenvector zero outside its component, which is the
// eigendecomposition of N itself with the degenerate eigenvalue 1 resolved
// per component; equal eigenvalues (every component's exact 1) rank in order
// of the components' first samples. A sample whose component has no
// eigenvector among the K gets a zero row. Isolated samples (no entry in W)
// form a component of one. K is clamped to n (k < K only where Lanczos fails
// to converge). Deterministic. Throws ParameterError on K < 1.
SpectralEmbedding spectralEmbedding(const SparseAffinity& W, int K);

// A discrete partition of the embedding into K clusters, labels 0 .. K'-1
// (K' ≤ K: the clusters that got samples, relabelled in order of first
// sample). X = rows of the embedding's first K columns (K clamped to
// embedding.k), each scaled to unit length again. Rotation: Yu & Shi's
// iteration — find the discrete X̃ and rotation R minimising ||X̃ − X R||,
// alternating non-maximum suppression and an SVD until the labels or the
// objective stop changing (at most 100 rounds), from an R started at K rows
// of X chosen as nearly orthogonal as possible (the first from `seed`).
// KMeans: Lloyd's iteration on those rows (at most 100 rounds), k-means++
// seeded from `seed`. Same input and seed → same labels, whatever the thread
// count. Throws ParameterError on K < 1.
std::vector<int> discretize(const SpectralEmbedding& embedding, int K, Discretization method, std::uint64_t seed);

}  // namespace photic

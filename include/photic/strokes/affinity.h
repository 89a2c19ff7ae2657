// Pairwise affinities of stroke samples (SPEC 4.2): how likely two samples
// are to belong to one stroke, from their positions and undirected tangents.
#pragma once
#include <vector>

#include "photic/core/vec.h"
#include "photic/strokes/samples.h"

namespace photic {

enum class AffinityMeasure { CircularArc, Figure8 };

// Circular arc (the default): l is the length of the arc of the circle through
// p_i tangent to o_i that reaches p_j; with chord c = |p_j − p_i| and θ the
// angle between o_i and the chord (taken in [0, π/2], the tangent being
// undirected), l = c·θ / sin θ (l = c at θ = 0), and
//   W_ij = (o_i · o_j)² · exp(−l² / σ²).
double arcAffinity(Vec2 pi, Vec2 oi, Vec2 pj, Vec2 oj, double sigma);
// The arc length l above, alone (0 when p_i = p_j).
double arcLength(Vec2 pi, Vec2 oi, Vec2 pj);

// Figure-8: p_j projected on the line through p_i along o_i; d_o = |distance
// along that line|, d_p = distance from it;
//   W_ij = |o_i · o_j| · exp(−(d_o + α·d_p / d_o)² / σ²),
// 0 where d_o = 0 and α·d_p > 0 (the term is infinite), |o_i·o_j| at p_i = p_j
// (and, with α = 0, wherever d_o = 0: there is no offset term then).
double figure8Affinity(Vec2 pi, Vec2 oi, Vec2 pj, Vec2 oj, double sigma, double alpha);

struct AffinityParameters {
  AffinityMeasure measure = AffinityMeasure::CircularArc;
  double sigma = 8;    // pixels
  double alpha = 2;    // figure-8 only: weight of the offset from the tangent line
  double radius = 24;  // pixels: pairs farther apart than this get no entry (about 3σ)

  bool operator==(const AffinityParameters&) const = default;
};

// Sparse symmetric W in compressed rows: row i's entries are column[rowStart[i]
// .. rowStart[i+1]-1] (ascending) with weight[…]. No diagonal entry; an entry
// for (i, j) exactly when one exists for (j, i), with the same weight (the
// measure is made symmetric by W_ij = sqrt(w(i→j) · w(j→i)) where it is not
// already, e.g. the arc measure's θ is taken at i); weights below 1e-12 are
// dropped.
struct SparseAffinity {
  int n = 0;
  std::vector<int> rowStart{0};
  std::vector<int> column;
  std::vector<double> weight;
  std::size_t nonZeros() const { return column.size(); }
};

// W over the samples: pairs within params.radius found with a uniform grid of
// cells of that size. Deterministic and independent of the thread count.
// Throws ParameterError on σ, α or radius not finite and positive (α ≥ 0).
SparseAffinity affinityMatrix(const SampleSet& samples, const AffinityParameters& params);

}  // namespace photic

// Image quilting for texture transfer (Efros & Freeman 2001), the patch-based
// baseline SPEC §6 compares feature-guided synthesis with: B′ is pieced from
// square blocks of the style example A′, each chosen so that it agrees with
// what is already placed in its overlaps and so that A's block (under A′'s)
// looks like B's block there (the correspondence map: luminance of A and B).
// docs/synthesis.md ("Image quilting") describes the method, the defaults and costs.
#pragma once
#include <cstdint>

#include "photic/synthesis/image.h"

namespace photic {

struct QuiltingParameters {
  // Block side in pixels (≥ 4; A and A′ must be at least this big).
  int patch = 24;
  // Overlap of neighbouring blocks in pixels, < patch / 2; 0: patch / 6, the
  // paper's choice (at least 1).
  int overlap = 0;
  // Weight of the correspondence error (A's block against B's) against the
  // texture error (overlap with B′ placed so far, and the previous pass's
  // B′), in [0, 1]: error = alpha · correspondence + (1 − alpha) · texture,
  // each a mean squared difference per sample. Used when iterations == 1;
  // with more passes the paper's schedule replaces it: its α_i = 0.8 ·
  // i / (N − 1) + 0.1 (i = 0 … N − 1) weights the texture error, so pass i
  // uses alpha = 1 − α_i, from 0.9 (follow B) down to 0.1 (keep the style).
  double alpha = 0.5;
  // Passes, 1 … 5; each pass after the first shrinks the block (and the
  // overlap) by a third and also matches the previous pass's B′ over the
  // whole block.
  int iterations = 1;
  // A block is picked at random among the candidates whose error is within
  // (1 + tolerance) of the best one (≥ 0; 0: the best, ties broken by the
  // seed).
  double tolerance = 0.1;
  // Seed of those random picks: the same seed gives the same bytes at any
  // thread count.
  std::uint64_t seed = 1;
};

// B′ for A : A′ :: B : B′ — B's size, A′'s channels. a and b (1 or 3
// channels) are compared by luminance; aPrime has 1 or 3 channels and the
// size of a. Every block position of A′ is searched (stride 1): the errors
// are summed directly, row by row, over candidates split across threads, and
// a candidate is dropped as soon as a lower bound (from summed-area tables)
// or its partial sum proves it cannot be picked, so the result is that of
// the exhaustive search. Throws ParameterError naming the field for a bad
// parameter or image.
FloatImage imageQuilting(const FloatImage& a, const FloatImage& aPrime, const FloatImage& b,
                         const QuiltingParameters& p = {});

}  // namespace photic

// Image analogies A : A′ :: B : B′ (Hertzmann et al. 2001) with the
// dissertation's two changes (SPEC §6): a per-pixel coherence weight κ(v)
// and a feature-weighted neighbourhood distance, v a feature field of B
// (feature_field.h). Usable on its own on images.
//
// Coarse to fine over Gaussian pyramids (pyramid.h), each level in
// scan-line order. A pixel's neighbourhood feature: the n × n window of the
// unfiltered image (A or B) round it, the causal part of that window in the
// filtered image (A′ or the B′ made so far: the rows above and the pixels to
// the left), and 3 × 3 windows of both at the coarser level, each term
// weighted by a Gaussian of its offset (σ = n / 4). Matching is on
// luminance (A's and A′'s remapped to B's mean and deviation, Hertzmann
// §3.4, when asked); B′ takes A′'s colour (or luminance) at the chosen
// source pixel. For each pixel q two candidates:
//   p_app  the best, under the distance d below, of the k approximate
//          nearest neighbours (nanoflann kd-tree over the PCA-reduced
//          features that do not depend on B′ at this level: the unfiltered
//          window and both coarse windows), searched at every annStride-th
//          pixel of the level at once, on all threads (a pixel between takes
//          its query point's matches shifted by its offset from it);
//   p_coh  Ashikhmin's coherence candidate: for every synthesised r in q's
//          window, s(r) + (q − r), the best under d;
// and q takes p_coh when d(p_coh) <= d(p_app) · (1 + 2^(−k) κ(q)), k the
// level counted from the finest (k = 0), i.e. 2^(l − L) with l counted from
// the coarsest and L the finest.
//   d(p, q) = Σ_o g(o) · w(q + o) · |F_A(p + o) − F_B(q + o)|²,
// w = max(v, floor) with a feature guide (change 2; the floor keeps pixels
// far from features counting), w = 1 without (plain image analogies with the
// global κ). With a guide κ(q) is the guide's map (change 1).
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "photic/synthesis/image.h"

namespace photic {

struct AnalogyParameters {
  int levels = 0;              // 0: automatic (the coarsest side >= 32 px, at most 5 levels)
  int neighbourhood = 5;       // the fine window's side n, odd, 3..11
  double kappa = 2;            // the coherence weight where no guide gives one per pixel
  double distanceFloor = 0.1;  // the least weight w of a window pixel under a guide, 0..1
  ColourMode mode = ColourMode::Colour;  // B′: A′'s colour or its luminance
  // Match A's luminance statistics to B's before matching (Hertzmann §3.4):
  // for A and B of different kinds (a photograph and a drawing). Off by
  // default: the pipeline's A and B are both renders on white paper, where
  // the global remap darkened B′ (spot in pencil hatching: mean luminance of
  // the model 0.66 in B, 0.65 in B′ without it, 0.38 with it).
  bool remapLuminance = false;
  int pcaDimensions = 8;       // the ANN's feature dimensions after PCA (0: no reduction), 0..64
  int annCandidates = 2;       // k nearest neighbours re-ranked under d, 1..32
  double annEpsilon = 3.0;     // the kd-tree search's ε (a (1 + ε)-approximate neighbour), 0..100
  int annStride = 2;           // query every stride-th pixel in x and y (1..4), the others shift its matches
};
void validate(const AnalogyParameters& p);

// Per pixel of B at the finest level (row-major): v in [0, 1] and κ >= 0.
// Empty vectors: plain image analogies.
struct FeatureGuide {
  std::vector<float> v, kappa;
};

struct AnalogyStats {
  int levels = 0;
  std::vector<double> levelMs;     // per level, coarsest first
  std::size_t coherent = 0;        // finest-level pixels that took p_coh
  std::size_t approximate = 0;     // and p_app
  bool cancelled = false;
};

struct AnalogyResult {
  FloatImage bPrime;                // B's size, A′'s channels (Colour) or 1 (Luminance)
  std::vector<std::int32_t> source;  // per pixel of B′: the index y · width + x of its A′ pixel
  AnalogyStats stats;
};

// A and A′ of one size, B any size, each 1 or 3 channels; `guide` (optional)
// sized as B. `progress` (optional) receives the fraction done and returns
// false to cancel: the result is then empty with stats.cancelled set.
// Throws ParameterError for mismatched sizes, too many levels or bad
// parameters. Deterministic, and the same for any thread count.
AnalogyResult imageAnalogy(const FloatImage& a, const FloatImage& aPrime, const FloatImage& b,
                           const AnalogyParameters& params, const FeatureGuide* guide = nullptr,
                           const std::function<bool(double)>* progress = nullptr);

}  // namespace photic

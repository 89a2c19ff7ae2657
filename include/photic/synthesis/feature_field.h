// The feature field of feature-guided texture synthesis (SPEC §6, the
// dissertation's §7.3.2): where the source image B has features (Canny edges,
// projected visible lines, lines the user paints), how far each pixel is from
// the nearest one, and the two per-pixel maps synthesis reads from that:
//
//     d(X)  distance from pixel X to the nearest feature pixel (3-4 chamfer)
//     v(X) = φ(w · d(X)),   φ(x) = exp(−x² / (2σ²))        in [0, 1]
//     κ(X) = κ_far + (κ_near − κ_far) · v(X)
//
// v weights the neighbourhood distance D(I, I') = Σ v |I − I'|² (SPEC §6,
// change 2); κ replaces image analogies' global coherence parameter (change
// 1): small near features, where the result must keep the source's shapes,
// large far from them, where it should keep the example's texture.
//
// Images: row-major from the top-left, index y · width + x; pixel (i, j)
// covers [i, i + 1) × [j, j + 1), so its centre is (i + 0.5, j + 0.5) and a
// point (x, y) lies in pixel (⌊x⌋, ⌊y⌋), as in Drawing (output/Drawing.h).
// Feature masks hold 1 at feature pixels, 0 elsewhere (any nonzero byte
// counts as a feature on input).
//
// Every function is deterministic: the same input gives the same bytes for
// any thread count. Bad arguments throw ParameterError (core/error.h) with a
// one-line message naming the parameter and the value refused.
#pragma once
#include <cstdint>
#include <vector>

#include "photic/core/vec.h"
#include "photic/synthesis/image.h"

namespace photic {

// The 3-4 chamfer distance transform (Borgefors 1986) of a feature mask:
//
//     d(p) = min over feature pixels q of C(p − q) / 3,
//     C(dx, dy) = 4 · min(|dx|, |dy|) + 3 · (max(|dx|, |dy|) − min(|dx|, |dy|))
//
// the cheapest 8-connected path from q to p with 3 per axial and 4 per
// diagonal step, in pixels (divided by 3, so an axial step is 1 and a
// diagonal one 4/3 ≈ 1.333 against √2 ≈ 1.414; C/3 lies between 0.943 and
// 1.054 times the Euclidean distance |p − q|, whatever the direction). Computed
// exactly (integer weight sums) by the two raster passes: forward (top to bottom,
// left to right) over the neighbours left, up-left, up, up-right, then
// backward (bottom to top, right to left) over right, down-right, down,
// down-left. Zero at feature pixels; +infinity at every pixel when the mask
// has no feature at all (no distance to anything: featureField maps it to
// v = 0). Throws ParameterError unless width, height >= 1, features holds
// width · height bytes and no side exceeds 2^22 px (where the sums, held in
// floats, would stop being exact).
std::vector<float> chamferDistance34(const std::vector<std::uint8_t>& features, int width, int height);

// The feature field of Eq. 7.4, per pixel:
//
//     v = φ(w · d) = exp(−(w d)² / (2σ²))
//
// so v = 1 on features, e^(−1/2) ≈ 0.61 at d = σ / w and v → 0 far away;
// v = 0 where d = +infinity. w rescales the chamfer's pixels (the
// dissertation's "distance approximation adjustment"), σ the Gaussian's
// width; only σ / w matters for v, both are kept to follow the dissertation.
// Throws ParameterError unless w is in [0.01, 10], sigma in (0, 100] and
// every distance is >= 0 (NaN refused).
std::vector<float> featureField(const std::vector<float>& distance, double w, double sigma);

// The per-pixel coherence parameter κ(v) of SPEC §6 change 1, linear in v:
//
//     κ = κ_far + (κ_near − κ_far) · v
//
// κ_near on a feature (v = 1), κ_far where no feature is near (v = 0).
// Synthesis then takes the coherence candidate when
// d(p_coh) <= d(p_app) · (1 + 2^(l − L) κ) at level l of L. Throws
// ParameterError unless 0 <= kappaNear <= kappaFar <= 1000 and every v is
// in [0, 1] (NaN refused).
std::vector<float> coherenceWeights(const std::vector<float>& v, double kappaNear, double kappaFar);

// Feature pixels of an image by Canny's detector (OpenCV), 1 at an edge pixel:
//
//     Y   luminance of the image (luminanceOf), clamped to [0, 1], NaN as 0
//     Y_σ Gaussian blur of Y, standard deviation blurSigma px (0: none),
//         borders replicated
//     I   = round(255 · Y_σ), 8 bits
//     g   = |(S_x * I, S_y * I)| / 4   (3×3 Sobel, L2 norm)
//
// g is in 8-bit grey levels: a sharp step from grey a to grey b gives
// g = |b − a| on the two pixels beside it. Canny thins to local maxima of g across the edge,
// starts edges where g > high and continues them where g > low.
// low = high = 0 chooses both from the image: high = Otsu's threshold of the
// histogram of g over all pixels (1024 bins over [0, max g]; where the
// between-class variance peaks on a run of empty bins, its middle), but at
// least 10 grey levels; low = high / 2.
// Why Otsu on g, not the median rule (thresholds at 0.67 and 1.33 of the
// median grey): the thresholds are gradient magnitudes, so they are read off
// the gradient's distribution, and a render of a 3D model (B in SPEC §6) is
// mostly flat shading and background, so g is bimodal (flat vs edge) — the
// case Otsu's split is made for — while the median grey says nothing about
// contrast (a white background puts it at 255 whatever the edges are). The
// floor keeps a nearly flat image (banding, noise) from being all edges;
// low = high / 2 is inside Canny's recommended 2:1 to 3:1 ratio.
// Throws ParameterError for an empty or inconsistent image, channels other
// than 1 or 3, blurSigma outside [0, 100], low or high outside [0, 255], or
// low > high.
std::vector<std::uint8_t> cannyFeaturePoints(const FloatImage& image, double low, double high, double blurSigma);

// Marks (sets to 1) every pixel of the width × height mask that a polyline
// passes through: the exact traversal of each segment through the pixel grid
// (Amanatides & Woo), so every pixel whose square the segment crosses, and
// the pixels of its end points, are marked, and nothing else; where a segment
// passes exactly through a pixel corner it goes on diagonally (the two
// pixels touching the corner only at that point stay unmarked). Segments are
// clipped to the image [0, width] × [0, height] first; parts outside mark
// nothing. A polyline of one point marks that point's pixel. A non-finite
// point (NaN, ±infinity: a projection that failed) breaks the polyline: the
// segments into and out of it are not drawn, the points on either side start
// new pieces. A closed line repeats its first point at the end. Pixels
// already set stay set. Throws ParameterError unless width, height >= 1 and
// mask holds width · height bytes.
void rasterizeFeatureLines(std::vector<std::uint8_t>& mask, int width, int height,
                           const std::vector<std::vector<Vec2>>& polylines);

// The field's parameters, defaults from SPEC §6 and the dissertation
// (docs/synthesis.md, "Feature field"):
struct FeatureFieldParameters {
  // Distance scale, in [0.01, 10]: the middle of the dissertation's
  // 0.1 <= w <= 0.3 ("gives good results").
  double w = 0.2;
  // φ's standard deviation, in (0, 100]: σ = 7 as in the dissertation's
  // Fig. 7.4. With w = 0.2: v = 0.61 at 35 px, 0.5 at 41 px, 0.01 at 106 px
  // from the nearest feature.
  double sigma = 7;
  // κ on features and far from them, 0 <= kappaNear <= kappaFar <= 1000.
  // At the finest level coherence wins when d(p_coh) <= (1 + κ) d(p_app):
  // 0.5 on a feature (only within 1.5× of the best match: keep the source's
  // shape), 25 far away (unless the best match is 26× closer: keep the
  // example's texture); they bracket the dissertation's global κ = 4
  // (Fig. 7.6).
  double kappaNear = 0.5;
  double kappaFar = 25;
};

// Throws ParameterError naming the first field out of range (w, sigma,
// kappaNear, kappaFar; NaN refused).
void validate(const FeatureFieldParameters& p);

struct FeatureMaps {
  std::vector<float> distance;  // chamferDistance34
  std::vector<float> v;         // featureField
  std::vector<float> kappa;     // coherenceWeights
};

// chamferDistance34, featureField and coherenceWeights of one feature mask,
// after validate(p).
FeatureMaps featureMaps(const std::vector<std::uint8_t>& features, int width, int height,
                        const FeatureFieldParameters& p);

}  // namespace photic

// View-dependent second-order lines (SPEC 2): suggestive contours,
// suggestive highlights (DeCarlo et al. 2003; DeCarlo & Rusinkiewicz 2007)
// and principal highlights. All three are zero sets of per-vertex fields
// traced with traceEdgeCrossings; their derivatives come from the same
// per-vertex gradient operator as the PELs (SPEC 1.4), so every D_x here is
// the total derivative of the sampled field, view dependence included
// (D_w κ_r by default comes from its closed form instead, DerivativeEstimate).
//
// With v = v_p (toward the viewer) and n the vertex normal:
//   w   = v - (n·v) n, |w| = sin θ, ŵ = w / |w|   (undefined where |w| ≈ 0)
//   κ_r = II(ŵ, ŵ)                                (radial curvature)
//   w'  = n × ŵ                                   (the tangent direction ⟂ w)
#pragma once
#include <vector>

#include "photic/core/Camera.h"
#include "photic/lines/LineSet.h"
#include "photic/lines/strength.h"
#include "photic/lines/workspace.h"

namespace photic {

class Geometry;

// The feature size h every trim below is measured in is rtsc's feature size
// (Geometry::featureSize()), a length of the shape's curvature, so the trims
// mean what rtsc's thresholds mean and do not change when a mesh is refined.
struct SuggestiveParameters {
  // How D_w κ_r is estimated at a vertex (docs/feature-lines.md, "Agreement
  // with rtsc"):
  //   Analytic: DeCarlo et al. 2004's closed form from the curvature
  //     derivative tensor C (Geometry::curvatureDerivatives()),
  //     D_w κ_r = C(w,w,w)/|w|² − 2 (n·v) τ_r², τ_r = II(ŵ, w'); rtsc's choice.
  //   Numeric: κ_r sampled per vertex with that vertex's ŵ and differentiated
  //     along w with the vertex gradient operator (SPEC 1.4).
  // Both are the total derivative, the variation of ŵ included.
  enum class DerivativeEstimate { Analytic, Numeric };
  DerivativeEstimate derivative = DerivativeEstimate::Analytic;
  // rtsc's trim for suggestive contours and highlights (sug_thresh,
  // sh_thresh): the line is kept where ±D_ŵ κ_r · tan θ · h² >
  // derivativeThreshold (+ for contours, − for highlights), the test
  // interpolated linearly along each face's segment, so a segment is cut
  // where the test reaches the trim. D_ŵ κ_r = D_w κ_r / |w|,
  // the derivative per unit surface length along w (units 1/length², hence
  // h²); tan θ = |w| / (n·v) weighs it toward the contour.
  double derivativeThreshold = 1e-4;
  // Principal highlights: kept where -D_{w'}D_{w'}(n·v) · h² > highlightThreshold.
  double highlightThreshold = 1e-4;
  // Front-facing test, n·v > minNdotV, on n·v interpolated like the trim's
  // test (suggestive contours and highlights: along the segment, which is
  // cut where it fails; principal highlights: at the crossing).
  double minNdotV = 0;
  // Vertices with |w| = sin θ at or below this have no defined ŵ (n parallel
  // to the view); edges whose ends read such a vertex keep no crossing.
  double minSinTheta = 1e-6;
  // Strength threshold applied after tracing (SPEC 1.4 step 7).
  StrengthThreshold threshold{StrengthThreshold::Mode::Absolute, 0.0};
};

// D_w κ_r per vertex (not per unit length: D_w = |w| D_ŵ), estimated as
// params.derivative says; NaN where it is undefined (|w| <= minSinTheta at
// the vertex, or for Numeric on its one ring).
std::vector<double> radialCurvatureDerivatives(const Geometry& geometry, const Camera& camera,
                                               const SuggestiveParameters& params = {});

// κ_r = 0, D_w κ_r > 0, n·v > 0. Strength density = h · D_ŵ κ_r tan θ
// (1/length, so a line's strength is dimensionless like a PEL's).
// `workspace` may be null (here and for suggestiveHighlights).
LineSet suggestiveContours(const Geometry& geometry, const Camera& camera, const SuggestiveParameters& params = {},
                           LineWorkspace* workspace = nullptr);

// κ_r = 0, D_w κ_r < 0, n·v > 0. Strength density = -h · D_ŵ κ_r tan θ.
LineSet suggestiveHighlights(const Geometry& geometry, const Camera& camera, const SuggestiveParameters& params = {},
                             LineWorkspace* workspace = nullptr);

// Maxima of n·v along w': D_{w'}(n·v) = 0 and D_{w'}D_{w'}(n·v) < 0, n·v > 0.
// Strength density = -h · D_{w'}D_{w'}(n·v).
LineSet principalHighlights(const Geometry& geometry, const Camera& camera, const SuggestiveParameters& params = {});

}  // namespace photic

// View-dependent second-order lines (SPEC 2): suggestive contours,
// suggestive highlights (DeCarlo et al. 2003; DeCarlo & Rusinkiewicz 2007)
// and principal highlights. All three are zero sets of per-vertex fields
// traced with traceEdgeCrossings; their derivatives come from the same
// per-vertex gradient operator as the PELs (SPEC 1.4), so every D_x here is
// the total derivative of the sampled field, view dependence included.
//
// With v = v_p (toward the viewer) and n the vertex normal:
//   w   = v - (n·v) n, |w| = sin θ, ŵ = w / |w|   (undefined where |w| ≈ 0)
//   κ_r = II(ŵ, ŵ)                                (radial curvature)
//   w'  = n × ŵ                                   (the tangent direction ⟂ w)
#pragma once
#include "photic/lighting/Camera.h"
#include "photic/lines/LineSet.h"
#include "photic/lines/strength.h"

namespace photic {

class Geometry;

// The feature size h every trim below is measured in is the mesh's mean edge
// length (Geometry::featureSize()). The trims therefore count in "per edge":
// refining a mesh by 2 at fixed shape asks for thresholds 4× smaller to keep
// the same lines.
struct SuggestiveParameters {
  // DeCarlo et al.'s trim for suggestive contours and highlights: a crossing
  // is kept where ±D_ŵ κ_r · h² > derivativeThreshold (+ for contours, − for
  // highlights). D_ŵ κ_r = D_w κ_r / |w|, the derivative per unit surface
  // length along w; it has units 1/length², hence h².
  double derivativeThreshold = 1e-4;
  // Principal highlights: kept where -D_{w'}D_{w'}(n·v) · h² > highlightThreshold.
  double highlightThreshold = 1e-4;
  // Front-facing test on the interpolated n·v at a crossing: n·v > minNdotV.
  double minNdotV = 0;
  // Vertices with |w| = sin θ at or below this have no defined ŵ (n parallel
  // to the view); edges whose ends read such a vertex keep no crossing.
  double minSinTheta = 1e-6;
  // Strength threshold applied after tracing (SPEC 1.4 step 7).
  StrengthThreshold threshold{StrengthThreshold::Mode::Absolute, 0.0};
};

// κ_r = 0, D_w κ_r > 0, n·v > 0. Strength density = h · D_ŵ κ_r (1/length,
// so a line's strength is dimensionless like a PEL's).
LineSet suggestiveContours(const Geometry& geometry, const Camera& camera, const SuggestiveParameters& params = {});

// κ_r = 0, D_w κ_r < 0, n·v > 0. Strength density = -h · D_ŵ κ_r.
LineSet suggestiveHighlights(const Geometry& geometry, const Camera& camera, const SuggestiveParameters& params = {});

// Maxima of n·v along w': D_{w'}(n·v) = 0 and D_{w'}D_{w'}(n·v) < 0, n·v > 0.
// Strength density = -h · D_{w'}D_{w'}(n·v).
LineSet principalHighlights(const Geometry& geometry, const Camera& camera, const SuggestiveParameters& params = {});

}  // namespace photic

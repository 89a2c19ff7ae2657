// Apparent ridges (Judd, Durand & Adelson 2007; SPEC 2): maxima of the
// view-dependent curvature along its principal view-dependent direction.
//
// P maps the tangent plane onto the screen plane (orthographic projection
// along v_p, the local linearisation of either camera at the vertex), and the
// view-dependent shape operator Q = S P⁻¹ measures how fast the normal turns
// per unit of screen length. With the screen identified with the tangent
// plane so that P shrinks ŵ by cos θ = n·v and keeps ŵ⊥,
//   P⁻¹ = I + (1/(n·v) - 1) ŵ ŵᵀ,  q1 = max_{|s|=1} |Q s| = √λ_max(QᵀQ),
// t1 the surface direction P⁻¹ s1 whose image is the maximiser s1 (so t1 has
// unit screen length). Apparent ridges: D_{t1} q1 = 0, D_{t1}D_{t1} q1 < 0.
#pragma once
#include "photic/core/Camera.h"
#include "photic/lines/LineSet.h"
#include "photic/lines/strength.h"

namespace photic {

class Geometry;

struct ApparentRidgeParameters {
  // Kept where (q1 · h)² > curvatureThreshold, h = Geometry::featureSize()
  // (rtsc's feature size): rtsc's ar_thresh, which it applies to q1², so the
  // same number keeps the same lines (docs/feature-lines.md).
  double curvatureThreshold = 0.1;
  // Judd et al. draw both kinds; false keeps only ridges, where the normal
  // curvature along t1 is positive (convex, outward normals), dropping valleys.
  bool includeValleys = true;
  // Vertices with |n·v| at or below this are not evaluated (P⁻¹ is singular
  // there). Back faces are evaluated with |n·v|, as near the contour the
  // lines' maxima lie between front and back vertices.
  double minNdotV = 1e-6;
  // Strength threshold applied after tracing (SPEC 1.4 step 7).
  StrengthThreshold threshold{StrengthThreshold::Mode::Absolute, 0.0};
};

// Strength density = q1 (1/length), so a line's strength is dimensionless.
LineSet apparentRidges(const Geometry& geometry, const Camera& camera, const ApparentRidgeParameters& params = {});

}  // namespace photic

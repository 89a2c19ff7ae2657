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
#include "photic/lighting/Camera.h"
#include "photic/lines/LineSet.h"
#include "photic/lines/strength.h"

namespace photic {

class Geometry;

struct ApparentRidgeParameters {
  // Kept where q1 · h > curvatureThreshold, h = the mean edge length (feature size):
  // q1 is a curvature (1/length), so q1 · h is the turn of the normal per
  // edge, seen on screen.
  double curvatureThreshold = 1e-2;
  // Judd et al. draw both kinds; false keeps only ridges, where the normal
  // curvature along t1 is positive (convex, outward normals), dropping valleys.
  bool includeValleys = true;
  // Vertices with n·v at or below this are not evaluated (q1 grows without
  // bound toward the contour, and back faces are not drawn).
  double minNdotV = 1e-3;
  // Strength threshold applied after tracing (SPEC 1.4 step 7).
  StrengthThreshold threshold{StrengthThreshold::Mode::Absolute, 0.0};
};

// Strength density = q1 (1/length), so a line's strength is dimensionless.
LineSet apparentRidges(const Geometry& geometry, const Camera& camera, const ApparentRidgeParameters& params = {});

}  // namespace photic

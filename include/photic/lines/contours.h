// Occluding contours (SPEC 2): the zero set of n·v with per-vertex normals
// (smooth contours) and the mesh edges between front- and back-facing faces.
#pragma once
#include "photic/lighting/Camera.h"
#include "photic/lines/LineSet.h"

namespace photic {

class Geometry;

// Zero crossings of d_v = n_v · v_p traced into polylines; the stored
// gradientMagnitude is 1 so that strength equals length.
LineSet smoothContours(const Geometry& geometry, const Camera& camera);

// Chains of mesh edges whose two faces face opposite ways (N_T · v_p signs
// differ). Boundary edges are not contours here.
LineSet meshContours(const Geometry& geometry, const Camera& camera);

}  // namespace photic

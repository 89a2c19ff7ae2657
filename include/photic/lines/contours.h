// Occluding contours (SPEC 2): the zero set of n·v with per-vertex normals
// (smooth contours) and the mesh edges between front- and back-facing faces.
#pragma once
#include "photic/core/Camera.h"
#include "photic/lines/LineSet.h"
#include "photic/lines/mesh_features.h"
#include "photic/lines/workspace.h"

namespace photic {

class Geometry;

struct ContourParameters {
  // rtsc's contour test (DeCarlo et al. 2003): a contour point where the
  // radial curvature κ_r is negative is a concave fold of the contour
  // generator, hidden by the surface next to it on a smooth closed surface.
  // When true, crossings where the interpolated II(w, w) (w = v_p − (n·v_p) n,
  // the sign of κ_r) is negative are dropped. Off by default: the theorem
  // holds for a closed surface with outward normals only, and on an open or
  // inside-out mesh (CGAL's head.off) it drops the visible contour instead
  // (outline coverage 34 % instead of 100 %), while visibility already hides
  // those folds on closed meshes (rtsc's drawings agree as well without it,
  // docs/feature-lines.md).
  bool radialCurvatureTest = false;
  // Contours along creases seen edge-on. The surface a mesh with creases
  // describes is piecewise smooth, and its contour generator (SPEC 2: n·v = 0)
  // includes the crease points where the tangent planes of the two sides
  // straddle the view direction: one side faces the viewer, the other away.
  // The vertex normals average the faces across a crease, so n_v·v does not
  // change sign there and the zero crossings miss that part of the outline
  // (fandisk's edge-on side, the whole outline of a cube). When true, every
  // crease edge (dihedral angle above creaseDegrees, the crease line type's
  // default angle) whose two faces face opposite ways (N_T·v_p of opposite
  // signs, the mesh contours' test) is added, chained along the creases into
  // polylines of their own whose vertices are marked alongEdge, so that
  // visibility judges them by the edge's faces as it judges creases. Off for
  // rtsc's meaning of contours (smooth only; tests/reference).
  bool onCreases = true;
  double creaseDegrees = kDefaultCreaseDegrees;
};

// Zero crossings of d_v = n_v · v_p traced into polylines, and with
// onCreases the crease edges seen edge-on after them; the stored
// gradientMagnitude is 1 so that strength equals length. Throws
// ParameterError for creaseDegrees outside (0, 180) when onCreases is set.
// `workspace` may be null.
LineSet smoothContours(const Geometry& geometry, const Camera& camera, const ContourParameters& params = {},
                       LineWorkspace* workspace = nullptr);

// Chains of mesh edges whose two faces face opposite ways (N_T · v_p signs
// differ). Boundary edges are not contours here.
LineSet meshContours(const Geometry& geometry, const Camera& camera);

}  // namespace photic

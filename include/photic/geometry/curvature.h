// Per-vertex curvature (Rusinkiewicz 2004, "Estimating curvatures and their
// derivatives on triangle meshes"; SPEC 2): a second fundamental form per
// face fitted to the differences of the vertex normals along its edges,
//
//   II_T (e_i · u_T, e_i · w_T) = ((n_head - n_tail) · u_T, (n_head - n_tail) · w_T)
//
// for the three edges e_i (least squares, 3 unknowns from 6 equations), then
// rotated into each corner's vertex frame (about N_T × n_v) and averaged with
// mixed Voronoi corner weights. With outward normals a convex surface has
// positive curvature (a sphere of radius r: 1/r).
#pragma once
#include <vector>

#include "photic/core/vec.h"

namespace photic {

struct Curvatures {
  // Shape operator in the vertex frame (u_v, w_v) of Geometry::tangentFrames():
  // [[e, f], [f, g]].
  std::vector<double> e, f, g;
  // Principal curvatures k1 >= k2 and their unit directions (tangent, d1 ⟂ d2).
  std::vector<double> k1, k2;
  std::vector<Vec3> d1, d2;

  double mean(std::size_t v) const { return 0.5 * (k1[v] + k2[v]); }
  double gaussian(std::size_t v) const { return k1[v] * k2[v]; }
};

}  // namespace photic

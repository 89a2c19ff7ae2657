// Fitting a DBSC to stroke data within a pixel tolerance (SPEC §5.4): the
// fewest control disks whose curve passes within `tolerance` of every data
// centre and radius, for the strokes of drawings (photographs' edge chains,
// feature lines, pen input).
#pragma once
#include <vector>

#include "photic/core/vec.h"
#include "photic/dbsc/bspline.h"

namespace photic {

// A DBSC of degree `degree` (or lower, below) through the data disks
// <points[k]; radii[k]> within the tolerance: with ū_k the data's chord-length
// parameters (bspline.h; closed data go round the loop, period 1),
//   |c(ū_k) - points[k]| <= tolerance  and  |r(ū_k) - radii[k]| <= tolerance
// for every k, with the fewest control disks the search finds. The search:
// counts n = p + 1, 2(p + 1), 4(p + 1), … up to the m data (n = m is
// interpolation, interpolateDisks' knots; fewer is approximateDisks'
// least squares, sparse, linear in m), then bisection between the last
// count that missed and the first that held. The error is not strictly
// monotone in n, so the count is the smallest holding one that bisection
// visits, not a proven minimum. Control radii the solve makes negative are
// set to 0 before the check (r(t) >= 0 always).
// Real strokes: consecutive centres closer than 1e-12 of the data's extent
// are one data disk (the larger radius kept); for closed data the last
// point repeating the first is dropped the same way. One data disk left: an
// open degree-1 curve of two equal control disks (outlines as that disk).
// Fewer than p + 1 points: the degree drops to m - 1. Closed data of fewer
// than 3 distinct points are fitted open. When no count holds at the degree
// (an interpolant needing negative radii, or a tolerance near rounding),
// the degree drops by one and the search runs again; degree 1 at n = m
// interpolates exactly (the control disks are the data). Long strokes
// (thousands of points) cost a few sparse solves of m rows each.
// Throws ParameterError (one line) for a NaN or infinite coordinate or
// radius, a negative radius, a tolerance not > 0 and finite, points and radii
// of different lengths, no points, or degree < 1.
DiskBSpline fitDiskBSpline(const std::vector<Vec2>& points, const std::vector<double>& radii, bool closed,
                           double tolerance, int degree = 3);

}  // namespace photic

// The pieces of DBSC construction (SPEC §5.4) shared by interpolateDisks,
// approximateDisks and fitDiskBSpline: data parameters, knot vectors, and
// the sparse solves for control disks (x, y, r) at fixed knots.
#pragma once
#include <string>
#include <vector>

#include "photic/core/vec.h"
#include "photic/dbsc/bspline.h"

namespace photic::dbsc_detail {

// ū_k (NURBS Book 9.5, 9.6), ū_0 = 0. Open: ū_{m-1} = 1. Closed: the steps
// include the closing one back to the first point and the period is 1.
// Coincident consecutive centres give a zero step: ParameterError naming
// `prefix` and the two points.
std::vector<double> dataParameters(const std::vector<Vec2>& points, Parameterization kind, bool closed,
                                   const std::string& prefix);

// Interpolation knots for m = params.size() control disks: open, averaging
// (9.8); closed, the periodic average of p consecutive parameters.
std::vector<double> interpolationKnots(const std::vector<double>& params, int degree, bool closed);

// Approximation knots for n < m control disks: (9.69), made periodic when
// closed (bspline.h).
std::vector<double> approximationKnots(const std::vector<double>& params, int degree, int n, bool closed);

// Control disks of the curve with these knots through every data disk
// (n = m, one per datum), by sparse LU. Empty when the system is singular.
std::vector<Vec3> interpolationControls(const std::vector<double>& knots, int degree, bool closed,
                                        const std::vector<double>& params, const std::vector<Vec3>& data);

// Least-squares control disks (n of them) for the data at the parameters:
// open curves interpolate the first and last datum; the normal equations are
// sparse (banded, cyclic when closed) and solved by LDLᵀ; the radii are
// fitted under r_i >= 0 (active-set NNLS) where the plain fit has a negative
// one. Empty when the system is singular.
std::vector<Vec3> leastSquaresControls(const std::vector<double>& knots, int degree, int n, bool closed,
                                       const std::vector<double>& params, const std::vector<Vec3>& data);

// The curve with these knots and controls, without validation.
DiskBSpline assemble(int degree, std::vector<double> knots, const std::vector<Vec3>& controls, bool closed);

}  // namespace photic::dbsc_detail

// Disk B-spline curves (SPEC §5.1, §5.4): a B-spline whose control points are
// disks <P_i; r_i>. A control disk is treated as the point (x, y, r) of R³, so
// evaluation, derivatives, knot insertion, degree elevation, interpolation and
// approximation act on the centre and the radius at once:
//   c(t) = Σ N_{i,p}(t) P_i   (centre curve)   r(t) = Σ N_{i,p}(t) r_i (radius)
// Algorithms follow Piegl & Tiller, "The NURBS Book" (named at each function).
// Coordinates are the drawing's (pixels, y down) but nothing here depends on it.
#pragma once
#include <cstddef>
#include <vector>

#include "photic/core/error.h"
#include "photic/core/vec.h"

namespace photic {

struct Disk {
  Vec2 centre;
  double radius = 0;
};

// A clamped, open DBSC of degree p with n control disks: knots has n + p + 1
// entries, the first p + 1 equal (a) and the last p + 1 equal (b), a < b, and
// no interior knot repeated more than p times (the curve stays continuous).
// Deformation (SPEC §5.4): moving a control disk is editing disks[i]
// (centre and/or radius) in place; the change stays local to
// [knots[i], knots[i + p + 1]). Scaling all radii is scaleRadii().
struct DiskBSpline {
  int degree = 3;
  std::vector<double> knots;
  std::vector<Disk> disks;
};

// Throws ParameterError with one line naming the first problem: degree < 1,
// fewer than degree + 1 disks, wrong knot count, NaN/infinite values, knots
// decreasing or not clamped, an interior knot of multiplicity > degree, a
// negative control radius.
void validate(const DiskBSpline& curve);

// The parameter range [a, b] = [knots[p], knots[n]].
double startParameter(const DiskBSpline& curve);
double endParameter(const DiskBSpline& curve);

// Centre and radius with their first and second derivatives in t.
struct DiskPoint {
  Vec2 centre, dcentre, ddcentre;
  double radius = 0, dradius = 0, ddradius = 0;
};

// c(t), r(t) and derivatives; t is clamped to [a, b]. At an interior knot the
// values are the limits from the right (the span [u_k, u_{k+1}) holding t).
// Validates the curve first.
DiskPoint evaluate(const DiskBSpline& curve, double t);

// A2.1 FindSpan: the k with knots[k] <= t < knots[k+1] (k = n - 1 at t = b),
// for n = knots.size() - degree - 1 basis functions; t is clamped to [a, b].
int findSpan(const std::vector<double>& knots, int degree, double t);

// A2.2 BasisFuns: the p + 1 basis functions that are nonzero on the span,
// values[j] = N_{span - p + j, p}(t).
struct BasisValues {
  int span = 0;
  std::vector<double> values;
};
BasisValues basisFunctions(const std::vector<double>& knots, int degree, double t);

// A2.3 DersBasisFuns: derivatives[k][j] = d^k/dt^k N_{span - p + j, p}(t) for
// k = 0..order (orders above the degree are zero).
struct BasisDerivatives {
  int span = 0;
  std::vector<std::vector<double>> derivatives;
};
BasisDerivatives basisDerivatives(const std::vector<double>& knots, int degree, double t, int order);

// A5.1 CurveKnotIns: insert t (a < t < b) `times` times; the curve is
// unchanged. Throws when the multiplicity would exceed the degree.
DiskBSpline insertKnot(const DiskBSpline& curve, double t, int times = 1);

// A5.9 DegreeElevateCurve: the same curve as a B-spline of degree p + by
// (every distinct knot gains `by` in multiplicity, so C^{p-k} is kept).
DiskBSpline elevateDegree(const DiskBSpline& curve, int by = 1);

// Variable offsets (SPEC §5.2, §5.4): every control radius times factor >= 0,
// so r(t) scales by the same factor.
DiskBSpline scaleRadii(const DiskBSpline& curve, double factor);

// Parameters ū_k of the data from the centres (NURBS Book 9.2.1): steps
// proportional to |Q_k - Q_{k-1}| (chord length) or to its square root
// (centripetal, Lee 1989), normalised to [0, 1].
enum class Parameterization { ChordLength, Centripetal };

// A9.1 global interpolation: a DBSC of the given degree through every
// (points[k], radii[k]) at its parameter ū_k, knots by averaging (9.8).
// Throws ParameterError for mismatched sizes, fewer than degree + 1 points,
// NaN, negative radii, coincident consecutive centres, or when the
// interpolant needs a negative control radius (radii varying too fast).
DiskBSpline interpolateDisks(const std::vector<Vec2>& points, const std::vector<double>& radii, int degree,
                             Parameterization parameterization);

// 9.4.1 least-squares approximation with `controlDisks` control disks: the
// first and last data disks are interpolated, the rest fitted in the least
// squares sense at ū_k, knots by (9.69). The centres are an unconstrained
// fit; the control radii are fitted under r_i >= 0 (Lawson-Hanson NNLS, used
// only where the plain fit has a negative one), so r(t) >= 0 always.
// controlDisks == points.size() is interpolation. Throws as interpolateDisks
// for bad data, and for controlDisks outside [degree + 1, points.size()].
DiskBSpline approximateDisks(const std::vector<Vec2>& points, const std::vector<double>& radii, int degree,
                             int controlDisks, Parameterization parameterization);

}  // namespace photic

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

// A DBSC of degree p with n control disks, open or closed.
// Open (closed = false): clamped; knots has n + p + 1 entries, the first
// p + 1 equal (a) and the last p + 1 equal (b), a < b, and no interior knot
// repeated more than p times (the curve stays continuous). t runs over [a, b].
// Closed (closed = true, SPEC §5.4 "closed curves (periodic)"): the n control
// disks are stored once and knots has n + 1 entries u_0 <= ... <= u_n with
// u_{n-1} < u_n; the period is T = u_n - u_0 and the knot sequence continues
// periodically, u_{i+kn} = u_i + kT, control disk i standing for every index
// i + kn. So c(t + T) = c(t), and the curve is C^{p-k} at every knot of
// multiplicity k, the seam u_0 ≡ u_n included (its multiplicity is the
// count of knots equal to u_0). t runs over [a, b) = [u_0, u_n), wrapped.
// Deformation (SPEC §5.4): moving a control disk is editing disks[i]
// (centre and/or radius) in place; the change stays local to
// [u_i, u_{i+p+1}) (modulo T for a closed curve). Scaling all radii is
// scaleRadii().
struct DiskBSpline {
  int degree = 3;
  std::vector<double> knots;
  std::vector<Disk> disks;
  bool closed = false;
};

// Throws ParameterError with one line naming the first problem: degree < 1,
// fewer than degree + 1 disks, wrong knot count, NaN/infinite values, knots
// decreasing, an empty parameter range, a knot of multiplicity > degree, a
// negative control radius; open curves: knots not clamped; closed curves:
// u_{n-1} = u_n (a seam knot is written as repeats of u_0). A closed curve
// needs n >= p + 1 so that no basis function's support (p + 1 knot
// intervals) wraps onto itself.
void validate(const DiskBSpline& curve);

// The parameter range: open [a, b] = [knots[p], knots[n]], closed
// [u_0, u_n] (one period; b is the same point as a).
double startParameter(const DiskBSpline& curve);
double endParameter(const DiskBSpline& curve);

// Centre and radius with their first and second derivatives in t.
struct DiskPoint {
  Vec2 centre, dcentre, ddcentre;
  double radius = 0, dradius = 0, ddradius = 0;
};

// c(t), r(t) and derivatives; t is clamped to [a, b] (open) or moved into
// [u_0, u_n) by whole periods (closed). At an interior knot the values are
// the limits from the right (the span [u_k, u_{k+1}) holding t).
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

// A5.1 CurveKnotIns: insert t `times` times; the curve is unchanged. Open:
// a < t < b. Closed: any t, wrapped into [u_0, u_n) (t = u_0 raises the
// seam's multiplicity); Boehm's insertion on the periodic sequence, control
// disk indices modulo n, so the result has n + times disks and stays closed.
// Throws when the multiplicity would exceed the degree.
DiskBSpline insertKnot(const DiskBSpline& curve, double t, int times = 1);

// A5.9 DegreeElevateCurve: the same curve as a B-spline of degree p + by
// (every distinct knot gains `by` in multiplicity, so C^{p-k} is kept).
// Open curves only: for a closed curve it throws ParameterError (elevate
// subCurve(curve, a, b), an open copy of one period, instead).
DiskBSpline elevateDegree(const DiskBSpline& curve, int by = 1);

// The curve over [t0, t1] as an open clamped DBSC of the same degree, the
// same curve exactly: t0 and t1 inserted to multiplicity p (A5.1), then the
// control disks and knots between them kept; the result's parameter runs
// over [t0, t1] (not renormalised). Open: t0 and t1 are clamped to [a, b]
// and need t0 < t1 after that. Closed: t0 is wrapped into [u_0, u_n) and the
// piece runs forward from it over L = t1 - t0 if t1 > t0, else t1 - t0 + T
// (so t1 < t0 wraps past the seam and t1 = t0 is the whole loop opened at
// t0); L must lie in (0, T]; the result's range is [t0, t0 + L], beyond u_n
// where the piece wraps. Used for dash patterns. Throws ParameterError for
// NaN or an empty range.
DiskBSpline subCurve(const DiskBSpline& curve, double t0, double t1);

// Variable offsets (SPEC §5.2, §5.4): every control radius times factor >= 0,
// so r(t) scales by the same factor.
DiskBSpline scaleRadii(const DiskBSpline& curve, double factor);

// Parameters ū_k of the data from the centres (NURBS Book 9.2.1): steps
// proportional to |Q_k - Q_{k-1}| (chord length) or to its square root
// (centripetal, Lee 1989), normalised to [0, 1].
enum class Parameterization { ChordLength, Centripetal };

// Closed data (closed = true): the points go round a loop and are listed
// once (a last point equal to the first is dropped); the steps include the
// closing one from the last point back to the first, ū_0 = 0 and the
// period is 1 (ū_m ≡ ū_0).

// A9.1 global interpolation: a DBSC of the given degree through every
// (points[k], radii[k]) at its parameter ū_k. Open: knots by averaging
// (9.8). Closed: n = m control disks and the periodic average
// u_j = (ū_j + ... + ū_{j+p-1}) / p (indices past m wrap with +1), which is
// the knots at the data for odd p and at their midpoints for even p; the
// cyclic banded system is solved by sparse LU.
// Throws ParameterError for mismatched sizes, fewer than degree + 1 points,
// NaN, negative radii, coincident consecutive centres, or when the
// interpolant needs a negative control radius (radii varying too fast).
DiskBSpline interpolateDisks(const std::vector<Vec2>& points, const std::vector<double>& radii, int degree,
                             Parameterization parameterization, bool closed = false);

// 9.4.1 least-squares approximation with `controlDisks` control disks.
// Open: the first and last data disks are interpolated, the rest fitted in
// the least squares sense at ū_k, knots by (9.69). Closed: every control
// disk is free and the knots are (9.69) made periodic, u_j = ū at the
// fractional index j·m/n (linear between data parameters), j = 0..n-1, so
// every knot span holds a data parameter. Both only while m >= 2n: with
// fewer data per disk the knots are the interpolation knots of n virtual
// parameters at evenly spaced fractional indices of the data, which stay
// well conditioned as n approaches m (where (9.69) nearly loses rank).
// Solved by the sparse normal equations (banded, cyclic when closed;
// Cholesky). The centres are an
// unconstrained fit; the control radii are fitted under r_i >= 0 (an
// active-set NNLS after Lawson-Hanson, started from the plain fit's
// positive set, used only where the plain fit has a negative control
// radius), so r(t) >= 0 always. controlDisks == points.size() is
// interpolation. Throws as interpolateDisks for bad data, and for
// controlDisks outside [degree + 1, points.size()].
DiskBSpline approximateDisks(const std::vector<Vec2>& points, const std::vector<double>& radii, int degree,
                             int controlDisks, Parameterization parameterization, bool closed = false);

}  // namespace photic

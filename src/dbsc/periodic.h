// Knot spans of open and closed DBSCs as one shape (SPEC §5.1, §5.4): the
// p + 1 control disks and 2p + 2 knots that define the curve on one span, an
// open, unclamped B-spline piece whose span p is the curve's span k. For a
// closed curve the knots come from the periodic sequence u_{i+kn} = u_i + kT
// and the disk indices wrap modulo n (bspline.h).
#pragma once
#include <vector>

#include "photic/core/vec.h"
#include "photic/dbsc/bspline.h"

namespace photic::dbsc_detail {

// The period T = u_n - u_0 of a closed curve.
inline double period(const DiskBSpline& curve) { return curve.knots.back() - curve.knots.front(); }

// u_j of the closed curve's periodic knot sequence, for any integer j.
double periodicKnot(const DiskBSpline& curve, int j);

// t moved into [u_0, u_n) by whole periods (closed curves).
double wrapParameter(const DiskBSpline& curve, double t);

// The span holding t: open, A2.1 FindSpan (t clamped to [a, b]); closed,
// the k in [0, n-1] with u_k <= t' < u_{k+1}, t' = wrapParameter(t). The
// parameter used (clamped or wrapped) is written to *used.
int spanOf(const DiskBSpline& curve, double t, double* used);

// The spans with u_k < u_{k+1}: open k = p..n-1, closed k = 0..n-1.
int firstSpan(const DiskBSpline& curve);
int spanEnd(const DiskBSpline& curve);  // one past the last span index

// The window of span k: knots[i] = u_{k-p+i} (i = 0..2p+1) and points[j] the
// control disk k-p+j as (x, y, r) (j = 0..p). Caller-sized arrays.
void spanWindow(const DiskBSpline& curve, int k, double* knots, Vec3* points);

}  // namespace photic::dbsc_detail

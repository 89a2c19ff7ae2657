// The spline fit with overshoot (SPEC 4.4): a stroke's points smoothed and
// extended past both ends, the extension running on with decaying curvature.
#pragma once
#include <vector>

#include "photic/core/vec.h"

namespace photic {

struct OvershootFit {
  std::vector<Vec2> points;  // the fitted curve on the extended grid: m before, the data's n, m after
  int before = 0, after = 0; // grid samples of overshoot at each end
};

// Solves (SᵀS + λ CᵀC) y = Sᵀ x per coordinate on a regular grid of n + mBefore
// + mAfter nodes, data x at nodes mBefore .. mBefore + n − 1 (taken as one
// grid step apart: the caller resamples at a fixed spacing), S selecting them,
// C the second differences (a banded SPD system for λ > 0 and n ≥ 2, solved
// by its LDLᵀ factor in O(n + m)). The overshoot's second differences come out
// exactly equal to their targets: 0 by default, so the overshoot continues the
// fit's last step in a straight line (the fit's curvature itself fades toward
// its free ends, so they meet smoothly); with curvatureContinuation and n ≥ 3,
// the data's first and last second differences decayed by 0.7 per node past
// the end (|C y − c|², c = 0 inside the data). Either way the nodes on the
// data are the plain smoothing of the data. λ ≥ 0 and finite, m ≥ 0, n ≥ 1,
// else ParameterError. λ = 0 keeps the data and gives the overshoot of the
// λ → 0 limit; n = 1 gives the point at every node (no direction to run on).
// points always has mBefore + n + mAfter entries.
OvershootFit fitWithOvershoot(const std::vector<Vec2>& data, int mBefore, int mAfter, double lambda,
                              bool curvatureContinuation = false);

}  // namespace photic

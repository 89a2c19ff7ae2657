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
// + mAfter nodes, data x at nodes mBefore .. mBefore + n − 1, S selecting them,
// C the second differences (a banded SPD system, solved by its Cholesky
// factor). With curvatureContinuation, the overshoot nodes' second differences
// are pulled toward those of the data's ends, extrapolated with decay
// (|C y − c|²), instead of toward zero. λ ≥ 0; n ≥ 1 (n = 1 or λ = 0 with no
// overshoot returns the data).
OvershootFit fitWithOvershoot(const std::vector<Vec2>& data, int mBefore, int mAfter, double lambda,
                              bool curvatureContinuation = false);

}  // namespace photic

// The spline fit with overshoot (SPEC 4.4; the dissertation's 5.5): a
// stroke's samples x smoothed on a regular grid that runs m nodes past each
// end, by the normal equations (SᵀS + λCᵀC) y = Sᵀx + λCᵀc of
// |S(y − x)|² + λ|Cy − c|², one solve per coordinate with one factor.
//
// Two facts about this system shape the code and its contract:
//  - Every row of C that touches an overshoot node brings in one overshoot
//    node that no row nearer the data touches, so the minimum makes those
//    rows' residuals zero: the overshoot is the fit's end extrapolated with
//    second differences exactly c (a straight extension of the fit's last
//    step when c = 0). What "decays smoothly" in the plain fit is the fitted
//    curve's own curvature, which the free end flattens over the last few
//    data nodes (the natural boundary), so the extension meets it with no
//    jump in curvature. The same fact gives the λ → 0 limit below, and it
//    means the data nodes come out as the plain smoothing of the data alone,
//    whatever m and c: continuation shapes the overshoot only. It starts
//    from the data's raw end bend, which the fit's end has flattened (on an
//    arc of curvature 0.05 at λ = 4: 0.043, 0.031, 0.015 over the last data
//    nodes, then 0.035, 0.025, … in the overshoot), so a continued overshoot
//    bends back up where it leaves the data.
//  - With λ > 0 and n ≥ 2 the matrix is SPD: yᵀAy = 0 needs Cy = 0 (y linear
//    along the grid) and y = 0 on two data nodes, so y = 0. With n = 1 the
//    slope of that line is free for every λ, so n = 1 is handled apart.
#include "photic/strokes/fit.h"

#include <cmath>
#include <string>

#include "photic/core/error.h"

namespace photic {

namespace {

// Per node i of the grid: the LDLᵀ factor's sub-diagonals L[i+1][i],
// L[i+2][i] and 1 / D[i].
struct FactorRow {
  double l1 = 0, l2 = 0, invD = 0;
};

// How fast the continued curvature fades per overshoot node. The total
// turning the continuation adds is then at most r/(1 − r) ≈ 2.3 times the
// turning of one data step, however long the overshoot, so a long overshoot
// still straightens out (the dissertation notes real overshoots approach
// straight lines), while the first nodes carry on the end's bend: 0.7² ≈ ½,
// half of it is gone two nodes out.
constexpr double kCurvatureDecay = 0.7;

// The target second differences c (SPEC 4.4, curvature continuation): row k
// of C (nodes k, k+1, k+2) gets the data's end second difference times
// r^distance, distance = how far the row's outermost node lies past the
// data's end; rows inside the data get 0 (the plain smoothing).
struct ContinuationTarget {
  int firstData = 0, lastData = 0;  // grid nodes of the data's ends
  Vec2 startBend, endBend;          // the data's first and last second differences
  bool on = false;

  Vec2 operator()(int k) const {
    if (!on) return {};
    if (k < firstData) return startBend * std::pow(kCurvatureDecay, firstData - k);
    if (k + 2 > lastData) return endBend * std::pow(kCurvatureDecay, k + 2 - lastData);
    return {};
  }
};

// The λ → 0 limit and the n = 1 case: data nodes keep the data, and every
// overshoot node follows from the row of C that brings it in, that row's
// residual set to zero (the first fact above). With one data node there is
// no direction to run on in, and every node is the point.
void extrapolate(std::vector<Vec2>& y, int first, int last, const ContinuationTarget& c) {
  const int nodes = int(y.size());
  if (first == last) {
    for (Vec2& p : y) p = y[first];
    return;
  }
  for (int k = first - 1; k >= 0; --k) y[k] = c(k) + 2.0 * y[k + 1] - y[k + 2];
  for (int k = last - 1; k + 2 < nodes; ++k) y[k + 2] = c(k) + 2.0 * y[k + 1] - y[k];
}

}  // namespace

OvershootFit fitWithOvershoot(const std::vector<Vec2>& data, int mBefore, int mAfter, double lambda,
                              bool curvatureContinuation) {
  if (data.empty()) throw ParameterError("fitWithOvershoot: a stroke needs at least one data point");
  if (mBefore < 0 || mAfter < 0)
    throw ParameterError("fitWithOvershoot: overshoot must be >= 0 nodes (got " + std::to_string(mBefore) +
                         ", " + std::to_string(mAfter) + ")");
  if (!(lambda >= 0) || !std::isfinite(lambda))
    throw ParameterError("fitWithOvershoot: lambda must be finite and >= 0");

  const int n = int(data.size());
  const int nodes = n + mBefore + mAfter;
  const int first = mBefore, last = mBefore + n - 1;
  OvershootFit fit;
  fit.before = mBefore;
  fit.after = mAfter;
  fit.points.resize(nodes);
  std::vector<Vec2>& y = fit.points;

  ContinuationTarget c;
  c.firstData = first;
  c.lastData = last;
  c.on = curvatureContinuation && n >= 3;
  if (c.on) {
    c.startBend = data[0] - 2.0 * data[1] + data[2];
    c.endBend = data[n - 3] - 2.0 * data[n - 2] + data[n - 1];
  }

  if (n == 1 || lambda == 0) {
    for (int i = 0; i < n; ++i) y[first + i] = data[i];
    extrapolate(y, first, last, c);
    return fit;
  }

  // Row k of C exists for 0 <= k <= nodes − 3. Entry (i, j) of CᵀC sums,
  // over the rows touching both nodes, the products of their weights
  // (1, −2, 1), so A is pentadiagonal and its entries follow from i alone.
  auto row = [&](int k) { return k >= 0 && k + 2 < nodes ? 1.0 : 0.0; };
  auto isData = [&](int i) { return i >= first && i <= last; };
  auto diagonal = [&](int i) { return (isData(i) ? 1.0 : 0.0) + lambda * (row(i - 2) + 4 * row(i - 1) + row(i)); };
  auto offDiagonal1 = [&](int i) { return -2.0 * lambda * (row(i - 1) + row(i)); };  // A[i][i+1]
  auto offDiagonal2 = [&](int i) { return lambda * row(i); };                        // A[i][i+2]
  // Right-hand side Sᵀx + λCᵀc at node i.
  auto rhs = [&](int i) {
    Vec2 b = isData(i) ? data[i - first] : Vec2{};
    if (c.on) b = b + lambda * (row(i - 2) * c(i - 2) - 2.0 * row(i - 1) * c(i - 1) + row(i) * c(i));
    return b;
  };

  // Banded LDLᵀ (bandwidth 2), factor and forward substitution in one sweep:
  //   D[i]      = A[i][i] − L[i][i−1]² D[i−1] − L[i][i−2]² D[i−2]
  //   L[i+1][i] = (A[i+1][i] − L[i+1][i−1] D[i−1] L[i][i−1]) / D[i]
  //   L[i+2][i] = A[i+2][i] / D[i]
  //   z[i]      = b[i] − L[i][i−1] z[i−1] − L[i][i−2] z[i−2]   (kept in y)
  // then y = L⁻ᵀ D⁻¹ z going back. The factor's rows live in a per-thread
  // buffer that only grows, so fitting many strokes allocates nothing but
  // their results.
  thread_local std::vector<FactorRow> factor;
  if (int(factor.size()) < nodes) factor.resize(nodes);
  double dPrev = 0, dPrev2 = 0;  // D[i−1], D[i−2]
  for (int i = 0; i < nodes; ++i) {
    const FactorRow up1 = i >= 1 ? factor[i - 1] : FactorRow{};  // L[i][i−1], L[i+1][i−1]
    const double up2 = i >= 2 ? factor[i - 2].l2 : 0.0;          // L[i][i−2]
    const double d = diagonal(i) - up1.l1 * up1.l1 * dPrev - up2 * up2 * dPrev2;
    factor[i] = {(offDiagonal1(i) - up1.l2 * dPrev * up1.l1) / d, offDiagonal2(i) / d, 1.0 / d};
    Vec2 z = rhs(i);
    if (i >= 1) z = z - up1.l1 * y[i - 1];
    if (i >= 2) z = z - up2 * y[i - 2];
    y[i] = z;
    dPrev2 = dPrev;
    dPrev = d;
  }
  for (int i = nodes - 1; i >= 0; --i) {
    Vec2 v = y[i] * factor[i].invD;
    if (i + 1 < nodes) v = v - factor[i].l1 * y[i + 1];
    if (i + 2 < nodes) v = v - factor[i].l2 * y[i + 2];
    y[i] = v;
  }
  return fit;
}

}  // namespace photic

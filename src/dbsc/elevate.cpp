// Degree elevation of a disk B-spline curve (SPEC §5.4: "elevate both parts"),
// Piegl & Tiller A5.9 on the lifted control points (x, y, r): split into
// Bézier segments by knot insertion, elevate each segment, and remove the
// inserted knots again so that a knot of multiplicity k ends with k + by.
#include <algorithm>
#include <string>

#include "control_points.h"
#include "photic/dbsc/bspline.h"

namespace photic {

namespace {

double binomial(int n, int k) {
  double b = 1.0;
  for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
  return b;
}

}  // namespace

DiskBSpline elevateDegree(const DiskBSpline& curve, int by) {
  validate(curve);
  if (curve.closed)
    throw ParameterError("disk B-spline: degree elevation of a closed curve is not supported (elevate subCurve(curve, a, b))");
  if (by < 0) throw ParameterError("disk B-spline: degree elevation must be non-negative, got " + std::to_string(by));
  if (by == 0) return curve;
  const int p = curve.degree, t = by, n = int(curve.disks.size()) - 1;  // n: last index, as the book
  const int m = n + p + 1, ph = p + t, ph2 = ph / 2;
  const std::vector<double>& U = curve.knots;
  const std::vector<Vec3> P = dbsc_detail::lift(curve.disks);

  // Coefficients of the Bézier degree elevation from p to ph.
  std::vector<std::vector<double>> bezalfs(ph + 1, std::vector<double>(p + 1, 0.0));
  bezalfs[0][0] = bezalfs[ph][p] = 1.0;
  for (int i = 1; i <= ph2; ++i) {
    const double inv = 1.0 / binomial(ph, i);
    for (int j = std::max(0, i - t); j <= std::min(p, i); ++j)
      bezalfs[i][j] = inv * binomial(p, j) * binomial(t, i - j);
  }
  for (int i = ph2 + 1; i <= ph - 1; ++i)
    for (int j = std::max(0, i - t); j <= std::min(p, i); ++j) bezalfs[i][j] = bezalfs[ph - i][p - j];

  // Upper bounds: every distinct knot gains t, the ends included.
  std::vector<double> Uh(U.size() + std::size_t(t) * U.size() + 1);
  std::vector<Vec3> Q(P.size() + std::size_t(t) * U.size() + 1);
  std::vector<Vec3> bpts(p + 1), ebpts(ph + 1), nextbpts(std::max(p - 1, 1));
  std::vector<double> alfs(std::max(p - 1, 1));

  int mh = ph, kind = ph + 1, r = -1, a = p, b = p + 1, cind = 1;
  double ua = U[0];
  Q[0] = P[0];
  for (int i = 0; i <= ph; ++i) Uh[i] = ua;
  for (int i = 0; i <= p; ++i) bpts[i] = P[i];
  while (b < m) {
    const int i0 = b;
    while (b < m && U[b] == U[b + 1]) ++b;
    const int mul = b - i0 + 1;
    mh += mul + t;
    const double ub = U[b];
    const int oldr = r;
    r = p - mul;
    const int lbz = oldr > 0 ? (oldr + 2) / 2 : 1;
    const int rbz = r > 0 ? ph - (r + 1) / 2 : ph;
    if (r > 0) {  // insert ub r times: bpts becomes a Bézier segment
      const double numer = ub - ua;
      for (int k = p; k > mul; --k) alfs[k - mul - 1] = numer / (U[a + k] - ua);
      for (int j = 1; j <= r; ++j) {
        const int save = r - j, s = mul + j;
        for (int k = p; k >= s; --k) bpts[k] = alfs[k - s] * bpts[k] + (1.0 - alfs[k - s]) * bpts[k - 1];
        nextbpts[save] = bpts[p];
      }
    }
    for (int i = lbz; i <= ph; ++i) {  // elevate the Bézier segment
      ebpts[i] = Vec3{};
      for (int j = std::max(0, i - t); j <= std::min(p, i); ++j) ebpts[i] += bezalfs[i][j] * bpts[j];
    }
    if (oldr > 1) {  // remove ua oldr - 1 times again
      int first = kind - 2, last = kind;
      const double den = ub - ua, bet = (ub - Uh[kind - 1]) / den;
      for (int tr = 1; tr < oldr; ++tr) {
        int i = first, j = last, kj = j - kind + 1;
        while (j - i > tr) {
          if (i < cind) {
            const double alf = (ub - Uh[i]) / (ua - Uh[i]);
            Q[i] = alf * Q[i] + (1.0 - alf) * Q[i - 1];
          }
          if (j >= lbz) {
            if (j - tr <= kind - ph + oldr) {
              const double gam = (ub - Uh[j - tr]) / den;
              ebpts[kj] = gam * ebpts[kj] + (1.0 - gam) * ebpts[kj + 1];
            } else {
              ebpts[kj] = bet * ebpts[kj] + (1.0 - bet) * ebpts[kj + 1];
            }
          }
          ++i;
          --j;
          --kj;
        }
        --first;
        ++last;
      }
    }
    if (a != p)
      for (int i = 0; i < ph - oldr; ++i) Uh[kind++] = ua;
    for (int j = lbz; j <= rbz; ++j) Q[cind++] = ebpts[j];
    if (b < m) {
      for (int j = 0; j < r; ++j) bpts[j] = nextbpts[j];
      for (int j = r; j <= p; ++j) bpts[j] = P[b - p + j];
      a = b;
      ++b;
      ua = ub;
    } else {
      for (int i = 0; i <= ph; ++i) Uh[kind + i] = ub;
    }
  }
  const int nh = mh - ph - 1;  // last control index
  Uh.resize(mh + 1);
  Q.resize(nh + 1);
  return {ph, Uh, dbsc_detail::drop(Q)};
}

}  // namespace photic

// Power-basis pieces of a DBSC (pieces.h): Bézier extraction by blossoms,
// Horner evaluation, and the no-gap test on Bernstein coefficients.
#include "pieces.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "periodic.h"

namespace photic::dbsc_detail {

namespace {

double binomial(int n, int k) {
  double b = 1.0;
  for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
  return b;
}

// The Bézier points of span p of a window (knots L, points d) as blossoms
// f(u^(p-j), v^j), u = L[p], v = L[p+1], by de Boor's recursion shared
// between them: at level r the points with j of the r arguments equal to v
// (j = 0..r) come from level r - 1's with j (argument u) or j - 1
// (argument v), Σ_r (r + 1)(p + 1 - r) steps in all. prev and cur hold
// (p + 1)² points each (index j·(p + 1) + i).
// P > 0 fixes the degree at compile time (the loops unroll); P = 0 reads it
// from `degree`.
template <int P>
void bezierPoints(int degree, const double* L, const Vec3* d, Vec3* prev, Vec3* cur, double* inverse, Vec3* out) {
  const int p = P > 0 ? P : degree, w = p + 1;
  const double u = L[p], v = L[p + 1];
  for (int i = 0; i <= p; ++i) prev[i] = d[i];
  for (int r = 1; r <= p; ++r) {
    for (int i = r; i <= p; ++i) inverse[i] = 1.0 / (L[i + p + 1 - r] - L[i]);
    for (int j = 0; j <= r; ++j) {
      const Vec3* from = prev + (j < r ? j : j - 1) * w;
      const double x = j < r ? u : v;
      Vec3* to = cur + j * w;
      for (int i = r; i <= p; ++i) {
        const double alpha = (x - L[i]) * inverse[i];
        to[i] = from[i - 1] + alpha * (from[i] - from[i - 1]);
      }
    }
    std::swap(prev, cur);
  }
  for (int j = 0; j <= p; ++j) out[j] = prev[j * w + p];
}

void bezierPoints(int p, const double* L, const Vec3* d, Vec3* prev, Vec3* cur, double* inverse, Vec3* out) {
  switch (p) {
    case 1: return bezierPoints<1>(p, L, d, prev, cur, inverse, out);
    case 2: return bezierPoints<2>(p, L, d, prev, cur, inverse, out);
    case 3: return bezierPoints<3>(p, L, d, prev, cur, inverse, out);
    default: return bezierPoints<0>(p, L, d, prev, cur, inverse, out);
  }
}

}  // namespace

void decompose(const DiskBSpline& curve, Pieces& out) {
  const int p = curve.degree, w = p + 1;
  out.degree = p;
  out.closed = curve.closed;
  out.start.clear();
  out.inverseLength.clear();
  out.smooth.clear();
  out.bezier.clear();
  out.power.clear();
  const std::size_t spans = std::size_t(spanEnd(curve) - firstSpan(curve));
  out.start.reserve(spans + 1);
  out.bezier.reserve(spans * std::size_t(w));
  out.power.reserve(spans * std::size_t(w));
  const int q = p - 1;
  if (out.tablesDegree != p) {
    // Power row j, Bézier column i: C(p, j) C(j, i) (-1)^(j-i); noGap's
    // products C(q, i) C(q, k - i), q = p - 1, row k, column i. Once per
    // degree on a reused object.
    out.powerWeights.assign(std::size_t(w * w), 0.0);
    for (int j = 0; j <= p; ++j)
      for (int i = 0; i <= j; ++i)
        out.powerWeights[std::size_t(j * w + i)] = binomial(p, j) * binomial(j, i) * ((j - i) % 2 ? -1 : 1);
    out.gapWeights.assign(std::size_t((2 * q + 1) * (q + 1)), 0.0);
    for (int kk = 0; kk <= 2 * q; ++kk)
      for (int i = std::max(0, kk - q); i <= std::min(q, kk); ++i)
        out.gapWeights[std::size_t(kk * (q + 1) + i)] = binomial(q, i) * binomial(q, kk - i);
    out.scratchKnots.resize(std::size_t(2 * w + w));
    out.scratchPoints.resize(std::size_t(w + 2 * w * w + w));
    out.tablesDegree = p;
  }
  double* L = out.scratchKnots.data();
  double* inverse = L + 2 * w;
  const double* weights = out.powerWeights.data();
  Vec3* d = out.scratchPoints.data();
  Vec3 *levels = d + w, *b = levels + 2 * w * w;
  for (int k = firstSpan(curve); k < spanEnd(curve); ++k) {
    spanWindow(curve, k, L, d);
    if (!(L[p] < L[p + 1])) continue;
    out.start.push_back(L[p]);
    out.inverseLength.push_back(1.0 / (L[p + 1] - L[p]));
    // The knot ending this span: its multiplicity from the window's right
    // half (L[p + 1] .. L[2p + 1] holds p + 1 knots from u_{k+1} on).
    int multiplicity = 1;
    while (multiplicity <= p && L[p + 1 + multiplicity] == L[p + 1]) ++multiplicity;
    out.smooth.push_back(multiplicity <= p - 2);
    bezierPoints(p, L, d, levels, levels + w * w, inverse, b);
    out.bezier.insert(out.bezier.end(), b, b + w);
    out.power.push_back(b[0]);
    for (int j = 1; j <= p; ++j) {
      Vec3 a;
      for (int i = 1; i <= j; ++i) a += weights[j * w + i] * (b[i] - b[0]);
      out.power.push_back(a);
    }
  }
  out.start.push_back(endParameter(curve));
}

Pieces decompose(const DiskBSpline& curve) {
  Pieces out;
  decompose(curve, out);
  return out;
}

double Pieces::inRange(double t) const {
  const double a = start.front(), b = start.back();
  if (!closed) return std::clamp(t, a, b);
  if (t >= a && t < b) return t;
  const double w = t - (b - a) * std::floor((t - a) / (b - a));
  return w >= a && w < b ? w : a;  // rounding at the ends of the period
}

int Pieces::find(double t) const {
  t = inRange(t);
  const int i = int(std::upper_bound(start.begin(), start.end(), t) - start.begin()) - 1;
  return std::clamp(i, 0, count() - 1);
}

bool noGap(const Pieces& pieces, int piece) {
  const int p = pieces.degree, q = p - 1;
  const Vec3* b = pieces.bezier.data() + std::size_t(piece) * std::size_t(p + 1);
  constexpr int kSmall = 16;
  if (p >= kSmall) return false;  // degrees this high take the sampled test
  Vec3 delta[kSmall];
  for (int i = 0; i < p; ++i) delta[i] = b[i + 1] - b[i];
  for (int k = 0; k <= 2 * q; ++k) {
    const double* weight = pieces.gapWeights.data() + std::size_t(k * (q + 1));
    double g = 0;
    for (int i = std::max(0, k - q); i <= std::min(q, k); ++i) {
      const Vec3 u = delta[i], v = delta[k - i];
      g += weight[i] * (u.x * v.x + u.y * v.y - u.z * v.z);
    }
    if (!(g > 0)) return false;
  }
  return true;
}

}  // namespace photic::dbsc_detail

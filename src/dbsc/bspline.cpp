// Basis functions, evaluation and validation of disk B-spline curves (SPEC
// §5.1), open and closed, after Piegl & Tiller's A2.1, A2.2 and A2.3.
#include "photic/dbsc/bspline.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "../core/number_text.h"
#include "control_points.h"
#include "periodic.h"

namespace photic {

using dbsc_detail::lift;
using detail::numberText;

namespace {

[[noreturn]] void fail(const std::string& what) { throw ParameterError("disk B-spline: " + what); }

// Multiplicity of knots[i] among knots[0..end) (sorted already): the length
// of its run of equal values.
int runLength(const std::vector<double>& knots, std::size_t i, std::size_t end) {
  std::size_t lo = i, hi = i + 1;
  while (lo > 0 && knots[lo - 1] == knots[i]) --lo;
  while (hi < end && knots[hi] == knots[i]) ++hi;
  return int(hi - lo);
}

}  // namespace

void validate(const DiskBSpline& curve) {
  const int p = curve.degree;
  if (p < 1) fail("degree must be at least 1, got " + std::to_string(p));
  const int n = int(curve.disks.size());
  if (n < p + 1)
    fail("needs at least degree+1 = " + std::to_string(p + 1) + " control disks, got " + std::to_string(n));
  const std::vector<double>& U = curve.knots;
  const int knotCount = curve.closed ? n + 1 : n + p + 1;
  if (int(U.size()) != knotCount)
    fail(std::string(curve.closed ? "a closed curve needs control disks + 1 = " : "needs control disks + degree + 1 = ") +
         std::to_string(knotCount) + " knots, got " + std::to_string(U.size()));
  for (int i = 0; i < n; ++i) {
    const Disk& d = curve.disks[i];
    if (!std::isfinite(d.centre.x) || !std::isfinite(d.centre.y) || !std::isfinite(d.radius))
      fail("non-finite value at control disk " + std::to_string(i));
    if (d.radius < 0) fail("negative radius " + numberText(d.radius) + " at control disk " + std::to_string(i));
  }
  for (std::size_t i = 0; i < U.size(); ++i) {
    if (!std::isfinite(U[i])) fail("non-finite knot at index " + std::to_string(i));
    if (i > 0 && U[i] < U[i - 1])
      fail("knots must be non-decreasing, knot " + std::to_string(i) + " = " + numberText(U[i]) + " < " + numberText(U[i - 1]));
  }
  const double a = startParameter(curve), b = endParameter(curve);
  if (!(a < b)) fail("empty parameter range [" + numberText(a) + ", " + numberText(b) + "]");
  if (curve.closed) {
    // One period's knots u_0..u_{n-1}; u_n only closes the period.
    if (!(U[n - 1] < U[n]))
      fail("closed curve: knot " + std::to_string(n - 1) + " must be below the period's end " + numberText(U[n]) +
           " (repeat the first knot for a multiple seam knot)");
    for (int i = 0; i < n; ++i)
      if (runLength(U, std::size_t(i), std::size_t(n)) > p)
        fail("knot " + numberText(U[i]) + " repeated more than degree = " + std::to_string(p) + " times");
    return;
  }
  if (runLength(U, 0, U.size()) != p + 1 || runLength(U, U.size() - 1, U.size()) != p + 1)
    fail("knots must be clamped: the first and last degree+1 = " + std::to_string(p + 1) + " knots equal");
  for (int i = p + 1; i < n; ++i)
    if (runLength(U, std::size_t(i), U.size()) > p)
      fail("interior knot " + numberText(U[i]) + " repeated more than degree = " + std::to_string(p) + " times");
}

double startParameter(const DiskBSpline& curve) {
  return curve.closed ? curve.knots.at(0) : curve.knots.at(std::size_t(curve.degree));
}
double endParameter(const DiskBSpline& curve) { return curve.knots.at(curve.disks.size()); }

namespace {

// A2.1 on a knot array of `size` entries.
int findSpanIn(const double* U, int size, int p, double t) {
  const int n = size - p - 1;  // number of basis functions
  if (t >= U[n]) {
    // t = b belongs to the last non-empty span.
    int k = n - 1;
    while (k > p && U[k] == U[k + 1]) --k;
    return k;
  }
  if (t <= U[p]) return p;
  int low = p, high = n;
  int mid = (low + high) / 2;
  while (t < U[mid] || t >= U[mid + 1]) {
    if (t < U[mid]) high = mid;
    else low = mid;
    mid = (low + high) / 2;
  }
  return mid;
}

}  // namespace

int findSpan(const std::vector<double>& U, int p, double t) { return findSpanIn(U.data(), int(U.size()), p, t); }

BasisValues basisFunctions(const std::vector<double>& U, int p, double t) {
  BasisValues out;
  out.span = findSpan(U, p, t);
  t = std::clamp(t, U[p], U[U.size() - p - 1]);
  const int i = out.span;
  std::vector<double> left(p + 1), right(p + 1);
  out.values.assign(p + 1, 0.0);
  out.values[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - U[i + 1 - j];
    right[j] = U[i + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = out.values[r] / (right[r + 1] + left[j - r]);
      out.values[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    out.values[j] = saved;
  }
  return out;
}

namespace {

// A2.3 on caller-provided scratch, so evaluation on the hot path allocates
// nothing: ndu (p+1)², a 2(p+1), left and right p+1 each; derivatives
// (order+1)(p+1), row k the k-th derivatives. Returns the span.
int basisDerivativesInto(const double* U, int size, int p, double t, int order, double* ndu, double* a,
                         double* left, double* right, double* derivatives) {
  const int span = findSpanIn(U, size, p, t);
  t = std::clamp(t, U[p], U[size - p - 1]);
  const int i = span, n = std::min(order, p), w = p + 1;
  auto N = [&](int r, int c) -> double& { return ndu[r * w + c]; };
  auto A = [&](int r, int c) -> double& { return a[r * w + c]; };
  // ndu: basis values (upper triangle) and knot differences (lower), as A2.3.
  std::fill(ndu, ndu + w * w, 0.0);
  N(0, 0) = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - U[i + 1 - j];
    right[j] = U[i + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      N(j, r) = right[r + 1] + left[j - r];
      const double temp = N(r, j - 1) / N(j, r);
      N(r, j) = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    N(j, j) = saved;
  }
  std::fill(derivatives, derivatives + (std::max(order, 0) + 1) * w, 0.0);
  for (int j = 0; j <= p; ++j) derivatives[j] = N(j, p);
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    A(0, 0) = 1.0;
    for (int k = 1; k <= n; ++k) {
      double d = 0.0;
      const int rk = r - k, pk = p - k;
      if (r >= k) {
        A(s2, 0) = A(s1, 0) / N(pk + 1, rk);
        d = A(s2, 0) * N(rk, pk);
      }
      const int j1 = rk >= -1 ? 1 : -rk, j2 = r - 1 <= pk ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        A(s2, j) = (A(s1, j) - A(s1, j - 1)) / N(pk + 1, rk + j);
        d += A(s2, j) * N(rk + j, pk);
      }
      if (r <= pk) {
        A(s2, k) = -A(s1, k - 1) / N(pk + 1, r);
        d += A(s2, k) * N(r, pk);
      }
      derivatives[k * w + r] = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;  // p! / (p - k)!
  for (int k = 1; k <= n; ++k) {
    for (int j = 0; j <= p; ++j) derivatives[k * w + j] *= factor;
    factor *= p - k;
  }
  return span;
}

// Degrees up to this evaluate on the stack.
constexpr int kStackDegree = 7;

}  // namespace

BasisDerivatives basisDerivatives(const std::vector<double>& U, int p, double t, int order) {
  const int w = p + 1, rows = std::max(order, 0) + 1;
  std::vector<double> ndu(static_cast<std::size_t>(w * w)), a(static_cast<std::size_t>(2 * w)),
      left(static_cast<std::size_t>(w)), right(static_cast<std::size_t>(w)), flat(static_cast<std::size_t>(rows * w));
  BasisDerivatives out;
  out.span = basisDerivativesInto(U.data(), int(U.size()), p, t, order, ndu.data(), a.data(), left.data(), right.data(),
                                  flat.data());
  out.derivatives.resize(std::size_t(rows));
  for (int k = 0; k < rows; ++k) out.derivatives[std::size_t(k)].assign(flat.begin() + k * w, flat.begin() + (k + 1) * w);
  return out;
}

DiskPoint dbsc_detail::evaluateValid(const DiskBSpline& curve, double t) {
  // A2.3 on the span's window (periodic.h): one code path for open and
  // closed curves, the window's span being p.
  const int p = curve.degree, w = p + 1;
  constexpr int kw = kStackDegree + 1;
  double ndu[kw * kw], a[2 * kw], left[kw], right[kw], stackDerivatives[3 * kw], stackKnots[2 * kw];
  Vec3 stackPoints[kw];
  std::vector<double> heap;  // only for degrees above kStackDegree
  std::vector<Vec3> heapPoints;
  double* derivatives = stackDerivatives;
  double* knots = stackKnots;
  Vec3* points = stackPoints;
  double used = t;
  const int span = dbsc_detail::spanOf(curve, t, &used);
  if (p > kStackDegree) {
    heap.resize(std::size_t(w * w + 2 * w + 2 * w + 3 * w + 2 * w));
    heapPoints.resize(std::size_t(w));
    knots = heap.data() + w * w + 7 * w;
    points = heapPoints.data();
  }
  dbsc_detail::spanWindow(curve, span, knots, points);
  if (p <= kStackDegree) {
    basisDerivativesInto(knots, 2 * w, p, used, 2, ndu, a, left, right, derivatives);
  } else {
    double* h = heap.data();
    derivatives = h + w * w + 4 * w;
    basisDerivativesInto(knots, 2 * w, p, used, 2, h, h + w * w, h + w * w + 2 * w, h + w * w + 3 * w, derivatives);
  }
  Vec3 d[3];
  for (int k = 0; k <= 2; ++k)
    for (int j = 0; j <= p; ++j) d[k] += derivatives[k * w + j] * points[j];
  DiskPoint out;
  out.centre = {d[0].x, d[0].y};
  out.dcentre = {d[1].x, d[1].y};
  out.ddcentre = {d[2].x, d[2].y};
  out.radius = d[0].z;
  out.dradius = d[1].z;
  out.ddradius = d[2].z;
  return out;
}

double dbsc_detail::periodicKnot(const DiskBSpline& curve, int j) {
  const int n = int(curve.disks.size());
  const int q = j >= 0 ? j / n : -((-j + n - 1) / n);  // floor(j / n)
  const int r = j - q * n;
  return curve.knots[std::size_t(r)] + q * period(curve);
}

double dbsc_detail::wrapParameter(const DiskBSpline& curve, double t) {
  const double a = curve.knots.front(), b = curve.knots.back(), T = b - a;
  if (t >= a && t < b) return t;
  double w = t - T * std::floor((t - a) / T);
  if (!(w >= a && w < b)) w = a;  // rounding at the ends of the period
  return w;
}

int dbsc_detail::spanOf(const DiskBSpline& curve, double t, double* used) {
  if (!curve.closed) {
    const std::vector<double>& U = curve.knots;
    *used = std::clamp(t, U[std::size_t(curve.degree)], U[curve.disks.size()]);
    return findSpan(U, curve.degree, t);
  }
  *used = wrapParameter(curve, t);
  const auto first = curve.knots.begin(), last = first + std::ptrdiff_t(curve.disks.size());
  return int(std::upper_bound(first, last, *used) - first) - 1;
}

int dbsc_detail::firstSpan(const DiskBSpline& curve) { return curve.closed ? 0 : curve.degree; }
int dbsc_detail::spanEnd(const DiskBSpline& curve) { return int(curve.disks.size()); }

void dbsc_detail::spanWindow(const DiskBSpline& curve, int k, double* knots, Vec3* points) {
  const int p = curve.degree, n = int(curve.disks.size());
  if (!curve.closed) {
    for (int i = 0; i <= 2 * p + 1; ++i) knots[i] = curve.knots[std::size_t(k - p + i)];
    for (int j = 0; j <= p; ++j) points[j] = lift(curve.disks[std::size_t(k - p + j)]);
    return;
  }
  for (int i = 0; i <= 2 * p + 1; ++i) knots[i] = periodicKnot(curve, k - p + i);
  for (int j = 0; j <= p; ++j) points[j] = lift(curve.disks[std::size_t(((k - p + j) % n + n) % n)]);
}

DiskPoint evaluate(const DiskBSpline& curve, double t) {
  validate(curve);
  return dbsc_detail::evaluateValid(curve, t);
}

DiskBSpline scaleRadii(const DiskBSpline& curve, double factor) {
  if (!(factor >= 0) || !std::isfinite(factor))
    fail("radius scale factor must be finite and non-negative, got " + numberText(factor));
  DiskBSpline out = curve;
  for (Disk& d : out.disks) d.radius *= factor;
  return out;
}

}  // namespace photic

// A DBSC as polynomial pieces (SPEC §5.1): one per non-empty knot span, in
// the power basis of s = (t - t_i)/(t_{i+1} - t_i) in [0, 1], built once per
// curve so that the outline's many evaluations are Horner steps instead of
// de Boor recursions. Open and closed curves alike (a closed curve's pieces
// cover one period).
#pragma once
#include <vector>

#include "photic/core/vec.h"
#include "photic/dbsc/bspline.h"

namespace photic::dbsc_detail {

struct Pieces {
  int degree = 0;
  bool closed = false;
  std::vector<double> start;   // t_i of piece i; start[count()] is the end b
  std::vector<double> inverseLength;  // 1 / (t_{i+1} - t_i)
  // smooth[i]: the curve is C² where piece i ends and piece i + 1 starts
  // (a knot of multiplicity <= p - 2 between them), so both give the same
  // c'' and r'' there.
  std::vector<char> smooth;
  std::vector<Vec3> bezier;    // (degree + 1) Bézier control points (x, y, r) per piece
  std::vector<Vec3> power;     // (degree + 1) power-basis coefficients a_0..a_p per piece
  std::vector<double> gapWeights;    // noGap's binomial products, (2p - 1) rows of p
  std::vector<double> powerWeights;  // Bézier to power basis, (p + 1)²
  int tablesDegree = -1;             // the degree the two tables are for
  int count() const { return int(start.size()) - 1; }
  // t clamped to [a, b] (open) or wrapped into [a, b) (closed).
  double inRange(double t) const;
  // The piece holding inRange(t); at an interior knot the piece starting there.
  int find(double t) const;
  // at(find(t), inRange(t)).
  DiskPoint evaluate(double t) const {
    const double u = inRange(t);
    return at(find(u), u);
  }
  // c, r and their first two t-derivatives at t on piece i (t in or near
  // [t_i, t_{i+1}]; the piece's polynomial, not wrapped).
  DiskPoint at(int piece, double t) const;
  // decompose()'s working storage, kept between calls on a reused object.
  std::vector<double> scratchKnots;
  std::vector<Vec3> scratchPoints;
};

// Horner with derivatives on the coefficients a_0..a_p at s: v = f(s),
// d1 = f'(s), d2 = f''(s) / 2, then d/dt = inv · d/ds. P > 0 fixes the
// degree at compile time (the loop unrolls); P = 0 reads it from `degree`.
template <int P>
DiskPoint horner(const Vec3* a, int degree, double s, double inv) {
  const int p = P > 0 ? P : degree;
  Vec3 v = a[p], d1, d2;
  for (int j = p - 1; j >= 0; --j) {
    d2 = d2 * s + d1;
    d1 = d1 * s + v;
    v = v * s + a[j];
  }
  d1 *= inv;
  d2 *= 2 * inv * inv;
  DiskPoint out;
  out.centre = {v.x, v.y};
  out.radius = v.z;
  out.dcentre = {d1.x, d1.y};
  out.dradius = d1.z;
  out.ddcentre = {d2.x, d2.y};
  out.ddradius = d2.z;
  return out;
}

inline DiskPoint Pieces::at(int piece, double t) const {
  const double t0 = start[std::size_t(piece)], inv = inverseLength[std::size_t(piece)];
  const double s = (t - t0) * inv;
  const Vec3* a = power.data() + std::size_t(piece) * std::size_t(degree + 1);
  switch (degree) {
    case 1: return horner<1>(a, degree, s, inv);
    case 2: return horner<2>(a, degree, s, inv);
    case 3: return horner<3>(a, degree, s, inv);
    default: return horner<0>(a, degree, s, inv);
  }
}

// Bézier extraction by blossoming: control point j of span [u_k, u_{k+1}] is
// the blossom f(u_k^(p-j), u_{k+1}^j), by de Boor's recursion on the span's
// window (periodic.h), the levels shared between the p + 1 points; then a_j = C(p, j) Σ_i (-1)^(j-i) C(j, i) (b_i - b_0)
// for j >= 1 and a_0 = b_0 (differences from b_0 keep the digits of
// coordinates far from the origin). The curve must be valid. The second form
// refills `out`, reusing its storage (the outline keeps one per thread).
Pieces decompose(const DiskBSpline& curve);
void decompose(const DiskBSpline& curve, Pieces& out);

// True when |c'|² > r'² everywhere on piece i, so every t there has both
// envelope points (envelope.h): the polynomial |c'|² - r'² of degree
// 2(p - 1) has Bernstein coefficients
//   G_k = Σ_{i+j=k} C(q,i) C(q,j) / C(2q,k) (Δx_i Δx_j + Δy_i Δy_j - Δr_i Δr_j),
// q = p - 1, Δ_i = b_{i+1} - b_i, and all G_k > 0 is sufficient.
bool noGap(const Pieces& pieces, int piece);

}  // namespace photic::dbsc_detail

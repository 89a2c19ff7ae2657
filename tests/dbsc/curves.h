// Curves and measurements shared by the DBSC tests (SPEC §5).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "photic/core/error.h"
#include "photic/dbsc/bspline.h"
#include "photic/dbsc/envelope.h"

namespace photic::test {

constexpr double kPi = 3.14159265358979323846;

inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// A cubic with uneven knots and radii that change slower than the centre
// moves (so the envelope is valid everywhere).
inline DiskBSpline sampleCurve() {
  DiskBSpline c;
  c.degree = 3;
  c.knots = {0, 0, 0, 0, 0.7, 1.5, 2.9, 4, 4, 4, 4};
  c.disks = {{{0, 0}, 0.5}, {{2, 3}, 0.8}, {{5, 3.5}, 1.2}, {{7, 0}, 0.6},
             {{10, -1}, 0.9}, {{12, 2}, 0.7}, {{14, 4}, 0.4}};
  return c;
}

// Cubic with knot 2 of multiplicity k (1..3) among the knots 1, 2, 3.
inline DiskBSpline curveWithKnot(int k) {
  DiskBSpline c;
  c.degree = 3;
  c.knots = {0, 0, 0, 0, 1};
  for (int i = 0; i < k; ++i) c.knots.push_back(2);
  for (double u : {3.0, 4.0, 4.0, 4.0, 4.0}) c.knots.push_back(u);
  // 6 + k control disks (knots: 10 + k, degree 3), k at most 3.
  const std::vector<Disk> pool = {{{0, 0}, 0.5}, {{1, 2.5}, 0.9}, {{3, 3}, 0.4}, {{4.5, 0.5}, 1.1}, {{6, -1}, 0.7},
                                  {{7.5, 1}, 0.3}, {{9, 3}, 1.0}, {{11, 2}, 0.6}, {{12.5, 0.5}, 0.8}};
  const std::size_t n = c.knots.size() - 4;
  c.disks.assign(pool.begin(), pool.begin() + std::ptrdiff_t(std::min(n, pool.size())));
  return c;
}

// A straight DBSC along x from 0 to L with the given control radii.
inline DiskBSpline straight(double length, const std::vector<double>& radii) {
  DiskBSpline c;
  c.degree = 3;
  const int n = int(radii.size());
  for (int i = 0; i < n; ++i) c.disks.push_back({{length * i / (n - 1), 0}, radii[i]});
  c.knots.assign(4, 0.0);
  for (int j = 1; j <= n - 4; ++j) c.knots.push_back(double(j) / (n - 3));
  c.knots.insert(c.knots.end(), 4, 1.0);
  return c;
}

// Derivatives 0..3 of the centre at `knot` from one side, extrapolated from
// t0 (inside the span on that side) by Taylor's formula, exact for cubics;
// the third derivative is the (constant) slope of the second over [t0, t1].
inline std::vector<Vec2> sideDerivatives(const DiskBSpline& c, double knot, double t0, double t1) {
  const DiskPoint p0 = evaluate(c, t0), p1 = evaluate(c, t1);
  const Vec2 d3 = (1.0 / (t1 - t0)) * (p1.ddcentre - p0.ddcentre);
  const double h = knot - t0;
  return {p0.centre + h * p0.dcentre + (h * h / 2) * p0.ddcentre + (h * h * h / 6) * d3,
          p0.dcentre + h * p0.ddcentre + (h * h / 2) * d3, p0.ddcentre + h * d3, d3};
}

// A closed cubic: 8 control disks round an uneven loop, uneven knots, radii
// changing slower than the centre moves (the envelope exists everywhere).
inline DiskBSpline closedCurve() {
  DiskBSpline c;
  c.degree = 3;
  c.closed = true;
  c.knots = {0, 0.6, 1.5, 2.1, 3.0, 3.4, 4.5, 5.2, 6.0};
  c.disks = {{{10, 0}, 0.8},  {{7, 6}, 1.0},   {{0, 9}, 0.6}, {{-6, 7}, 1.2},
             {{-10, 0}, 0.9}, {{-7, -6}, 0.7}, {{0, -9}, 1.1}, {{7, -7}, 0.5}};
  return c;
}

// `count` disks of radius r on the circle of radius R (counter-clockwise in
// y-up axes), starting at angle `phase`.
inline void circleData(double R, double r, int count, std::vector<Vec2>& points, std::vector<double>& radii,
                       double phase = 0) {
  for (int k = 0; k < count; ++k) {
    const double a = phase + 2 * kPi * k / count;
    points.push_back({R * std::cos(a), R * std::sin(a)});
    radii.push_back(r);
  }
}

// Closed cubic interpolation through circleData: a ring of inner radius
// R - r and outer R + r, closely.
inline DiskBSpline circleOfDisks(double R, double r, int count) {
  std::vector<Vec2> points;
  std::vector<double> radii;
  circleData(R, r, count, points, radii);
  return interpolateDisks(points, radii, 3, Parameterization::ChordLength, true);
}

inline std::vector<double> samples(double a, double b, int count) {
  std::vector<double> t;
  for (int i = 0; i < count; ++i) t.push_back(a + (b - a) * i / (count - 1));
  return t;
}

// The message of the ParameterError that f throws ("" if none).
template <class F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

// The envelope's defining conditions |x - c| = r and (x - c)·c' = -r r' at
// `count` parameters over [a, b]: the largest violations and how many t have
// envelope points.
struct EnvelopeConditions {
  double distance = 0, tangency = 0;
  int valid = 0;
};
inline EnvelopeConditions envelopeConditions(const DiskBSpline& c, int count) {
  EnvelopeConditions out;
  for (double t : samples(startParameter(c), endParameter(c), count)) {
    const DiskPoint p = evaluate(c, t);
    const EnvelopePoint e = envelopeAt(c, t);
    if (!e.valid) continue;
    ++out.valid;
    for (Vec2 x : {e.left, e.right}) {
      out.distance = std::max(out.distance, std::abs(norm(x - p.centre) - p.radius));
      out.tangency = std::max(out.tangency, std::abs(dot(x - p.centre, p.dcentre) + p.radius * p.dradius));
    }
  }
  return out;
}

}  // namespace photic::test

// Shared by the thickness and modifier tests: synthetic strokes with known
// geometry, and parameters with every scheme and modifier off, so a test
// turns on only what it checks.
#pragma once
#include <cmath>
#include <vector>

#include "photic/style/modifiers.h"
#include "photic/style/thickness.h"

namespace photic::test {

// Points from a to b at most `step` apart (both ends included).
inline std::vector<Vec2> segment(Vec2 a, Vec2 b, double step) {
  const int n = std::max(1, int(std::ceil(norm(b - a) / step)));
  std::vector<Vec2> p;
  for (int i = 0; i <= n; ++i) p.push_back(a + (b - a) * (double(i) / n));
  return p;
}

// n points on the circle of radius r round c (a closed stroke without the
// repeated first point), or the arc from angle 0 to `sweep` (open).
inline std::vector<Vec2> circle(Vec2 c, double r, int n, double sweep = 2 * M_PI, bool closed = true) {
  std::vector<Vec2> p;
  const int count = closed ? n : n + 1;
  for (int i = 0; i < count; ++i) {
    const double a = sweep * i / n;
    p.push_back(c + Vec2{r * std::cos(a), r * std::sin(a)});
  }
  return p;
}

inline double polylineLength(const std::vector<Vec2>& p, bool closed = false) {
  double L = 0;
  for (std::size_t i = 1; i < p.size(); ++i) L += norm(p[i] - p[i - 1]);
  if (closed && p.size() > 1) L += norm(p.front() - p.back());
  return L;
}

inline ThicknessInput inputOf(std::vector<Vec2> points, bool closed = false, std::uint64_t id = 7) {
  ThicknessInput in;
  in.points = std::move(points);
  in.closed = closed;
  in.id = id;
  return in;
}

// Only the constant scheme, width 2 (radius 1), no radius floor.
inline ThicknessParameters onlyConstant() {
  ThicknessParameters p;
  p.constant.width = 2;
  p.taper.enabled = false;
  p.minRadius = 0;
  return p;
}

// Every modifier off; no subdivision of the test strokes' short steps.
inline StrokeModifiers noModifiers() {
  StrokeModifiers m;
  m.spacing = 1000;
  return m;
}

// The one body an undashed input gives.
inline StrokeBody bodyOf(const ThicknessInput& in, const ThicknessParameters& p,
                         const StrokeModifiers& m = noModifiers(), const ThicknessContext& c = {}) {
  const std::vector<StrokeBody> bodies = strokeBodies({in}, p, m, c);
  return bodies.empty() ? StrokeBody{} : bodies.front();
}

}  // namespace photic::test

// Shared by the stroke benchmarks: a drawing's worth of random strokes, the
// same every run (fixed seed), so timings compare across builds.
#pragma once
#include <cmath>
#include <random>
#include <vector>

#include "photic/core/vec.h"

namespace photic::bench {

// A wandering curve: heading angle a sum of two slow sinusoids, unit steps
// along it, plus noise of ±0.3 px (the stepping the fit is there to remove).
inline std::vector<std::vector<Vec2>> randomStrokes(int count) {
  std::mt19937 rng(20240611);
  std::uniform_int_distribution<int> length(20, 200);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<std::vector<Vec2>> strokes(count);
  for (auto& s : strokes) {
    const int n = length(rng);
    const double a1 = 0.5 * u(rng), f1 = 0.02 + 0.08 * u(rng), a2 = 0.3 * u(rng), f2 = 0.1 + 0.2 * u(rng);
    const double phase = 6.28 * u(rng);
    Vec2 p{1000 * u(rng), 1000 * u(rng)};
    for (int i = 0; i < n; ++i) {
      const double heading = phase + a1 * std::sin(f1 * i) + a2 * std::sin(f2 * i);
      p = p + Vec2{std::cos(heading), std::sin(heading)};
      s.push_back(p + Vec2{0.6 * u(rng) - 0.3, 0.6 * u(rng) - 0.3});
    }
  }
  return strokes;
}

}  // namespace photic::bench

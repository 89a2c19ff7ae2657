// Gaussian pyramids of the synthesis stage (SPEC §6: "Gaussian pyramids of A,
// A′, B; synthesise B′ coarse to fine").
#pragma once
#include <vector>

#include "photic/synthesis/image.h"

namespace photic {

// Level 0 is `image`; level k + 1 holds every second pixel (in x and y) of
// level k blurred by the binomial kernel [1 4 6 4 1] / 16, separable, borders
// clamped: ⌈w / 2⌉ × ⌈h / 2⌉ pixels. `levels` >= 1.
std::vector<FloatImage> gaussianPyramid(const FloatImage& image, int levels);

// The most levels whose coarsest image keeps its shorter side >= minSide
// pixels, at least 1, at most maxLevels.
int automaticLevels(int width, int height, int minSide = 32, int maxLevels = 5);

// The largest number of levels a width × height image can have: 1 + ⌊log2
// of its shorter side⌋ (a 1-pixel coarsest level).
int maximumLevels(int width, int height);

}  // namespace photic

// A first isovalue for a volume the user has not looked at yet: Otsu's
// threshold (Otsu 1979), the level that best splits the samples into two
// classes (background and tissue, air and bone), which is where a CT or MRI
// volume's outer surface usually lies.
#pragma once
#include "photic/volume/volume.h"

namespace photic {

// The value between two histogram bins (of `bins` over valueRange) that
// maximises the between-class variance w0 w1 (μ0 − μ1)²; the range's middle
// for a constant volume. Strictly inside the range.
double otsuIsovalue(const Volume& volume, int bins = 256);

}  // namespace photic

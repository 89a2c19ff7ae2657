#include "photic/volume/isovalue.h"

#include <vector>

namespace photic {

double otsuIsovalue(const Volume& volume, int bins) {
  const ValueRange range = valueRange(volume);
  const std::vector<std::size_t> h = valueHistogram(volume, bins);
  const double width = (double(range.max) - double(range.min)) / double(bins);
  if (!(width > 0)) return 0.5 * (double(range.min) + double(range.max));
  double total = 0, sum = 0;
  for (int b = 0; b < bins; ++b) {
    total += double(h[b]);
    sum += double(h[b]) * b;
  }
  // Cut after bin b: class 0 holds bins 0..b, class 1 the rest.
  double w0 = 0, sum0 = 0, best = -1;
  int cut = bins / 2 - 1;
  for (int b = 0; b + 1 < bins; ++b) {
    w0 += double(h[b]);
    sum0 += double(h[b]) * b;
    const double w1 = total - w0;
    if (w0 == 0 || w1 == 0) continue;
    const double d = sum0 / w0 - (sum - sum0) / w1;
    const double between = w0 * w1 * d * d;
    if (between > best) best = between, cut = b;
  }
  return double(range.min) + width * (cut + 1);
}

}  // namespace photic

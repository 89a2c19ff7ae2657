// Comparing two registered line drawings (same camera, same image size) in
// the manner of Cole et al. 2008: for every line pixel of one drawing, how far
// is the nearest line pixel of the other? See docs/compare.md.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "photic/core/RasterImage.h"

namespace photic {

// Which pixels count as "line". An image where every pixel is fully opaque is
// read by luminance (lines are dark on a light paper); an image with any
// non-opaque pixel is read by alpha (lines are opaque on a transparent
// background), because its colour under alpha 0 carries no meaning.
struct LineRule {
  double luminanceThreshold = 0.5;  // line: Rec. 709 luminance in [0,1] below this
  double alphaThreshold = 0.5;      // line: alpha in [0,1] above this
};

struct LineMask {
  int width = 0, height = 0;
  std::vector<std::uint8_t> line;  // 1 = line pixel, row-major from the top-left
  bool byAlpha = false;            // which half of the rule was applied
  std::size_t count() const;
};

LineMask lineMask(const RasterImage& image, const LineRule& rule = {});

// Squared distance used for "no line pixel anywhere" (an empty mask).
inline constexpr std::int64_t kNoLinePixel = std::numeric_limits<std::int64_t>::max();

// Exact squared Euclidean distance from every pixel to the nearest line pixel
// of `mask` (0 on line pixels), kNoLinePixel everywhere if the mask is empty.
// Felzenszwalb & Huttenlocher's lower envelope of parabolas, once along the
// columns and once along the rows: O(width * height), integer arithmetic only.
std::vector<std::int64_t> squaredDistanceTransform(const LineMask& mask);

// The radii of the "within" figures, in pixels (3 is the headline figure).
inline constexpr std::array<int, 6> kWithinRadii{0, 1, 2, 3, 5, 10};

// Distances from the line pixels of one drawing ("from") to those of the other ("to").
struct DirectedDistances {
  std::size_t linePixels = 0;    // line pixels of "from": the population measured
  std::size_t targetPixels = 0;  // line pixels of "to"
  // histogram[d]: line pixels whose distance rounds to d pixels; the last bin
  // also holds every larger distance. All zero when either drawing is empty.
  std::vector<std::size_t> histogram;
  // Percentage (0..100) of line pixels at an exact Euclidean distance <= r,
  // one per kWithinRadii. Undefined (nullopt) when either drawing has no line
  // pixels: there is nothing to measure, or nothing to measure against.
  std::array<std::optional<double>, kWithinRadii.size()> within{};
  std::optional<double> meanDistance;
  bool defined() const { return linePixels > 0 && targetPixels > 0; }
};

// `maxBin` >= 1 is the index of the overflow bin (histogram.size() == maxBin + 1).
DirectedDistances directedDistances(const LineMask& from, const LineMask& to, int maxBin);

struct CompareOptions {
  LineRule rule;
  int maxBin = 20;
};

struct Comparison {
  std::string nameA, nameB;
  int width = 0, height = 0;
  int maxBin = 20;
  LineRule rule;
  bool aByAlpha = false, bByAlpha = false;
  DirectedDistances aToB;  // precision of A measured against B
  DirectedDistances bToA;  // recall: how much of B that A reproduces
};

// Throws InputError naming both images when their sizes differ, and
// ParameterError for thresholds outside (0, 1] or maxBin outside [1, 100000].
Comparison compareDrawings(const RasterImage& a, const std::string& nameA, const RasterImage& b,
                           const std::string& nameB, const CompareOptions& options = {});
// Reads both PNGs (readPng), then compareDrawings with the paths as names.
Comparison compareFiles(const std::string& pathA, const std::string& pathB, const CompareOptions& options = {});

// {"a_to_b": {"within": {"0": %, ..., "10": %}, "histogram": [...],
//  "line_pixels": N, ...}, "b_to_a": {...}, ...}; undefined figures are null.
std::string comparisonJson(const Comparison& comparison);
// A fixed-width table, one row per direction; undefined figures read "n/a".
std::string comparisonTable(const Comparison& comparison);
// One line per drawing without line pixels (empty when both have some).
std::vector<std::string> comparisonWarnings(const Comparison& comparison);

}  // namespace photic

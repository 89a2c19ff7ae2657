// The strokes stage's enumerations by name (strokes.h), one table each, read
// both ways, so the scene file, photic-render and the GUI agree.
#include <array>
#include <utility>

#include "photic/core/error.h"
#include "photic/strokes/strokes.h"

namespace photic {

namespace {

template <class Enum, std::size_t N>
using Names = std::array<std::pair<Enum, const char*>, N>;

constexpr Names<Segmentation, 2> kSegmentation{{{Segmentation::NormalizedCuts, "ncut"},
                                                {Segmentation::CurvatureBreaks, "curvature-breaks"}}};
constexpr Names<AffinityMeasure, 2> kAffinity{{{AffinityMeasure::CircularArc, "arc"}, {AffinityMeasure::Figure8, "figure8"}}};
constexpr Names<Discretization, 2> kDiscretization{{{Discretization::Rotation, "rotation"}, {Discretization::KMeans, "kmeans"}}};
constexpr Names<StrokeOrder, 3> kOrder{{{StrokeOrder::Segmentation, "segmentation"},
                                        {StrokeOrder::Depth, "depth"},
                                        {StrokeOrder::Length, "length"}}};

template <class Enum, std::size_t N>
std::string nameOf(const Names<Enum, N>& names, Enum value) {
  for (const auto& [v, n] : names)
    if (v == value) return n;
  return "?";
}

template <class Enum, std::size_t N>
Enum valueOf(const Names<Enum, N>& names, const std::string& s, const char* what) {
  std::string expected;
  for (const auto& [v, n] : names) {
    if (s == n) return v;
    expected += (expected.empty() ? "" : ", ") + std::string(n);
  }
  throw ParameterError(std::string("unknown ") + what + " '" + s + "' (expected " + expected + ")");
}

}  // namespace

std::string toString(Segmentation s) { return nameOf(kSegmentation, s); }
std::string toString(AffinityMeasure m) { return nameOf(kAffinity, m); }
std::string toString(Discretization d) { return nameOf(kDiscretization, d); }
std::string toString(StrokeOrder o) { return nameOf(kOrder, o); }
Segmentation segmentationFromString(const std::string& s) { return valueOf(kSegmentation, s, "segmentation"); }
AffinityMeasure affinityMeasureFromString(const std::string& s) { return valueOf(kAffinity, s, "affinity"); }
Discretization discretizationFromString(const std::string& s) { return valueOf(kDiscretization, s, "discretization"); }
StrokeOrder strokeOrderFromString(const std::string& s) { return valueOf(kOrder, s, "stroke order"); }

}  // namespace photic

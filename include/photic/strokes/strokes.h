// The strokes stage (SPEC 4): visible projected lines → samples → affinities
// → normalized cuts at several K (one eigendecomposition) or curvature breaks
// → runs contiguous along a line → spline fit with overshoot → StrokeSet.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "photic/core/vec.h"
#include "photic/lines/LineSet.h"
#include "photic/strokes/affinity.h"
#include "photic/strokes/ncut.h"
#include "photic/strokes/samples.h"

namespace photic {

enum class Segmentation { NormalizedCuts, CurvatureBreaks };
// Freestyle's stroke sorting: the order strokes are drawn in (later on top).
enum class StrokeOrder { Segmentation, Depth, Length };

struct StrokeParameters {
  bool enabled = false;
  Segmentation segmentation = Segmentation::NormalizedCuts;
  AffinityParameters affinity;
  Discretization discretization = Discretization::Rotation;
  // K per level, coarse to fine, for a drawing of referenceSamples samples or
  // more; a drawing of n < referenceSamples samples gets K · n /
  // referenceSamples (always at least 1 and at most n / minSamplesPerStroke),
  // so a small model is not cut into slivers. Larger drawings keep K: their
  // clusters are then split into more strokes by the runs along each line.
  std::vector<int> levels{60, 70, 80, 90};
  int referenceSamples = 2000;
  int minSamplesPerStroke = 4;
  double spacing = 2;          // pixels between samples at 1024 px of output width; scales with the width
  double tangentRadius = 4;    // pixels (same scaling)
  double lambda = 4;           // smoothing of the fit (SPEC 4.4)
  double overshoot = 6;        // pixels: the most a stroke runs past each end (random per stroke in [0, this])
  bool curvatureContinuation = false;  // off: the overshoot runs on straight from the fit (docs/strokes.md)
  double perturbation = 0.4;   // pixels: random offset of the fitted curve, smooth along it
  std::uint64_t seed = 1;
  double minLength = 6;        // pixels: shorter strokes are dropped (Freestyle's length filter)
  StrokeOrder order = StrokeOrder::Segmentation;
  int sketchyRounds = 1;       // Freestyle's "sketchy" chaining: each stroke drawn this many times, jittered
  double opacity = 0.7;        // per stroke
  bool colorByStroke = false;  // each stroke its own hue, to see the segmentation
  // Which line types are cut into strokes (empty: every enabled type).
  std::vector<LineType> types;
  // Curvature breaks (the baseline): window in samples, least turning angle in degrees.
  int breakWindow = 4;
  double breakAngleDegrees = 30;

  bool operator==(const StrokeParameters&) const = default;
};

struct Stroke {
  std::vector<Vec2> points;       // the fitted curve, overshoot included
  std::vector<double> parameter;  // per point, arc length from the curve's start (pixels)
  std::vector<double> depth, gradientMagnitude;  // per point (overshoot: the nearest data point's)
  int level = 0;                  // index into the levels used
  LineType type = LineType::Pel;
  int source = -1;                // the input line it came from
  double strength = 0;
  int round = 0;                  // sketchy round (0 = the first drawing of it)
  bool closed = false;            // a whole closed line: the last point joins the first
};

struct StrokeLevelStats {
  int K = 0;         // asked for (after scaling)
  int clusters = 0;  // that got samples
  int strokes = 0;
};

struct StrokeStats {
  std::size_t samples = 0, affinityEntries = 0, strokes = 0;
  std::vector<StrokeLevelStats> levels;
  int components = 0;
  std::vector<std::string> warnings;  // e.g. K clamped to the sample count
  double samplingMs = 0, affinityMs = 0, eigensolveMs = 0, discretizationMs = 0, fitMs = 0;
};

struct StrokeSet {
  std::vector<Stroke> strokes;
  std::vector<int> levelK;  // the K of each level (CurvatureBreaks: one level, K = 0)
};

// The names the scene file, photic-render and the GUI use: "ncut" /
// "curvature-breaks", "arc" / "figure8", "rotation" / "kmeans",
// "segmentation" / "depth" / "length". The parsers throw ParameterError
// listing the names they accept.
std::string toString(Segmentation s);
std::string toString(AffinityMeasure m);
std::string toString(Discretization d);
std::string toString(StrokeOrder o);
Segmentation segmentationFromString(const std::string& s);
AffinityMeasure affinityMeasureFromString(const std::string& s);
Discretization discretizationFromString(const std::string& s);
StrokeOrder strokeOrderFromString(const std::string& s);

// Whether `type` is cut into strokes: params.types lists it, or is empty.
bool cutsIntoStrokes(const StrokeParameters& params, LineType type);

// The K of each level for n samples (the rule in StrokeParameters::levels).
std::vector<int> scaledLevels(const StrokeParameters& params, std::size_t samples);

// Checks every parameter; throws ParameterError naming the field.
void validateStrokeParameters(const StrokeParameters& params);

// The largest K a level may ask for.
inline constexpr int kMaxStrokeLevel = 1000;

// The warning a cancelled run ends its StrokeStats::warnings with.
inline constexpr const char* kStrokesCancelled = "strokes: cancelled";

// The stage. `widthPixels` is the output width the lines are projected at
// (the spacings above scale by it / 1024). `progress`, when given, is called
// with a fraction in [0, 1] and returns false to cancel (then the result is
// empty and stats.warnings says so).
StrokeSet sketchStrokes(const std::vector<StrokeInputLine>& lines, const StrokeParameters& params, int widthPixels,
                        StrokeStats* stats = nullptr, const std::function<bool(double)>* progress = nullptr);

}  // namespace photic

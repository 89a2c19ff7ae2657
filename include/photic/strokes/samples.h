// Samples of the visible, projected lines at a fixed screen spacing, each with
// an undirected unit tangent (SPEC 4.1): what the strokes stage segments.
#pragma once
#include <cstdint>
#include <vector>

#include "photic/core/vec.h"
#include "photic/lines/LineSet.h"

namespace photic {

// One visible piece of a line, in pixels (origin top-left, y down), with what
// later stages need per point to weight and order strokes. A piece is
// continuous: a gap or a visibility change starts a new piece.
struct StrokeInputLine {
  LineType type = LineType::Pel;
  std::vector<Vec2> points;
  std::vector<double> depth;              // per point: distance to the eye (working units)
  std::vector<double> gradientMagnitude;  // per point: the line's density there (|∇f| for PELs)
  double strength = 0;                    // the whole source line's strength
  int source = -1;                        // index of the source polyline in its LineSet
  bool closed = false;
};

struct StrokeSample {
  Vec2 position;
  Vec2 tangent;  // unit; undirected (its sign carries no meaning)
  double depth = 0, gradientMagnitude = 0;
  double arcLength = 0;  // pixels along the input line to this sample
};

// The samples of every input line, line after line: line r owns samples
// start[r] .. start[r+1]-1, in order along it. Lines shorter than one
// spacing get no samples (start[r] == start[r+1]).
struct SampleSet {
  std::vector<StrokeSample> samples;
  std::vector<int> start{0};
  std::vector<int> line;  // per sample: the index r of its input line
  std::size_t size() const { return samples.size(); }
  std::size_t lineCount() const { return start.size() - 1; }
};

// Resamples every line at arc-length spacing `spacing` (pixels, > 0): samples
// at s = 0, spacing, 2·spacing, … (a closed line wraps round without a
// duplicate of its first sample). A sample's tangent is the principal
// direction of the line's points within `tangentRadius` pixels of arc length
// on either side (a least-squares line fit, so noise of a pixel does not turn
// it), never reaching past the line's ends. Non-finite points are skipped
// (the line runs on from the previous finite point); a missing depth or
// gradientMagnitude value reads as 0. Throws ParameterError on a spacing or
// radius that is not finite and positive.
SampleSet resampleLines(const std::vector<StrokeInputLine>& lines, double spacing, double tangentRadius);

}  // namespace photic

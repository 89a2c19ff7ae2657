// From labels to strokes: runs of samples that are contiguous along one input
// line and share a label (SPEC 4.3, the last step), and the baseline the
// dissertation compares against, breaks at curvature maxima (SPEC 4.5).
#pragma once
#include <vector>

#include "photic/strokes/samples.h"

namespace photic {

// Samples first .. first + count − 1 of one input line, taken with wrap-round
// on a closed line (first + count may pass the line's end).
struct SampleRun {
  int line = 0;
  int first = 0;  // index into SampleSet::samples
  int count = 0;
};

// Every maximal run of consecutive samples of one line with equal labels; on a
// closed line a run may wrap past its end, and a closed line with one label is
// one run. Runs in sample order of their first sample. ParameterError if
// labels.size() != samples.size() or closed.size() != lineCount().
std::vector<SampleRun> contiguousRuns(const SampleSet& samples, const std::vector<int>& labels,
                                      const std::vector<bool>& closed);

// The baseline: each line cut where the turning angle over ±window samples
// (between the directed chords p[i] − p[i−window] and p[i+window] − p[i]) has
// a local maximum above minAngle (radians), the cuts at least `window` samples
// apart (kept greedily, sharpest first); a cut sample starts the run after it.
// Open lines are measured only where both chords fit; closed lines wrap, and
// one with a single cut is one run starting there. ParameterError if
// window < 1, minAngle is not finite or closed.size() != lineCount().
std::vector<SampleRun> curvatureBreakRuns(const SampleSet& samples, const std::vector<bool>& closed, int window,
                                          double minAngle);

}  // namespace photic

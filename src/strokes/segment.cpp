// From labels to strokes (SPEC 4.3, last paragraph: a stroke never jumps a
// gap, so a cluster is split into runs contiguous along one line) and the
// baseline strokes the dissertation compares against (SPEC 4.5: lines broken
// at curvature maxima). Both cut each line at a sorted list of sample
// indices and share the step from cuts to runs.
#include "photic/strokes/segment.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "photic/core/error.h"

namespace photic {

namespace {

void checkClosed(const SampleSet& samples, const std::vector<bool>& closed, const char* who) {
  if (closed.size() != samples.lineCount())
    throw ParameterError(std::string(who) + ": " + std::to_string(closed.size()) + " closed flags for " +
                         std::to_string(samples.lineCount()) + " lines");
}

// The runs of line r, whose samples are start .. start + count − 1, cut
// before each of `cuts` (offsets into the line, increasing, none 0 on an
// open line). On a closed line the piece after the last cut wraps round to
// the first cut, and with no cut the whole loop is one run; a cut at 0 on a
// closed line means the wrap is clean.
void appendRuns(std::vector<SampleRun>& runs, int r, int start, int count, const std::vector<int>& cuts,
                bool closed) {
  if (count == 0) return;
  if (cuts.empty()) {
    runs.push_back({r, start, count});
    return;
  }
  if (!closed) {
    int from = 0;
    for (int cut : cuts) {
      runs.push_back({r, start + from, cut - from});
      from = cut;
    }
    runs.push_back({r, start + from, count - from});
    return;
  }
  for (std::size_t j = 0; j + 1 < cuts.size(); ++j) runs.push_back({r, start + cuts[j], cuts[j + 1] - cuts[j]});
  // From the last cut round past the line's end to the first: it starts
  // latest, so it comes last in sample order.
  runs.push_back({r, start + cuts.back(), count - cuts.back() + cuts.front()});
}

// Turning angle of the curve at offset i of a line of `count` points: the
// angle between the chords p[i] − p[i−w] and p[i+w] − p[i] (directed, so a
// hairpin turns by π), indices taken round the loop on a closed line.
double turningAngle(const StrokeSample* p, int count, int i, int w) {
  auto at = [&](int k) { return p[(k % count + count) % count].position; };
  const Vec2 a = at(i) - at(i - w), b = at(i + w) - at(i);
  const double cross = a.x * b.y - a.y * b.x;
  return std::atan2(std::abs(cross), dot(a, b));
}

}  // namespace

std::vector<SampleRun> contiguousRuns(const SampleSet& samples, const std::vector<int>& labels,
                                      const std::vector<bool>& closed) {
  if (labels.size() != samples.size())
    throw ParameterError("contiguousRuns: " + std::to_string(labels.size()) + " labels for " +
                         std::to_string(samples.size()) + " samples");
  checkClosed(samples, closed, "contiguousRuns");
  std::vector<SampleRun> runs;
  std::vector<int> cuts;
  for (std::size_t r = 0; r < samples.lineCount(); ++r) {
    const int start = samples.start[r], count = samples.start[r + 1] - start;
    const int* label = labels.data() + start;
    cuts.clear();
    for (int i = 1; i < count; ++i)
      if (label[i] != label[i - 1]) cuts.push_back(i);
    // On a loop the last and first samples are neighbours too: if their
    // labels differ the loop's start is itself a cut, else the first and
    // last pieces are one run across it.
    if (closed[r] && count > 1 && !cuts.empty() && label[0] != label[count - 1]) cuts.insert(cuts.begin(), 0);
    appendRuns(runs, int(r), start, count, cuts, closed[r]);
  }
  return runs;
}

std::vector<SampleRun> curvatureBreakRuns(const SampleSet& samples, const std::vector<bool>& closed, int window,
                                          double minAngle) {
  if (window < 1) throw ParameterError("curvatureBreakRuns: window must be >= 1 sample");
  if (!std::isfinite(minAngle)) throw ParameterError("curvatureBreakRuns: minAngle must be finite");
  checkClosed(samples, closed, "curvatureBreakRuns");
  std::vector<SampleRun> runs;
  std::vector<double> angle;
  std::vector<int> candidates, cuts;
  std::vector<char> blocked;
  for (std::size_t r = 0; r < samples.lineCount(); ++r) {
    const int start = samples.start[r], count = samples.start[r + 1] - start;
    const bool loop = closed[r];
    const StrokeSample* p = samples.samples.data() + start;
    cuts.clear();
    // The angle needs both chords: on an open line only offsets window ..
    // count − 1 − window have it; a loop shorter than 2·window + 1 samples
    // has chords that meet round the back and no meaningful turning.
    const int lo = loop ? 0 : window, hi = loop ? count - 1 : count - 1 - window;
    if (count >= 2 * window + 1) {
      angle.assign(count, 0.0);
      for (int i = lo; i <= hi; ++i) angle[i] = turningAngle(p, count, i, window);
      // Local maxima above minAngle; a neighbour outside the measured range
      // does not compete. Ties (a corner between two samples) pass both,
      // and the spacing rule below keeps one.
      candidates.clear();
      for (int i = lo; i <= hi; ++i) {
        const bool hasPrev = loop || i > lo, hasNext = loop || i < hi;
        const int prev = (i - 1 + count) % count, next = (i + 1) % count;
        if (angle[i] > minAngle && (!hasPrev || angle[i] >= angle[prev]) && (!hasNext || angle[i] >= angle[next]))
          candidates.push_back(i);
      }
      // Greedy by decreasing angle, each kept cut blocking the offsets less
      // than `window` from it (round the loop on a closed line), so the
      // sharpest corner of a cluster of maxima wins.
      std::stable_sort(candidates.begin(), candidates.end(), [&](int a, int b) { return angle[a] > angle[b]; });
      blocked.assign(count, 0);
      for (int i : candidates) {
        if (blocked[i]) continue;
        cuts.push_back(i);
        for (int k = i - window + 1; k <= i + window - 1; ++k)
          if (loop || (k >= 0 && k < count)) blocked[(k + count) % count] = 1;
      }
      std::sort(cuts.begin(), cuts.end());
    }
    // A loop cut once is one run that starts at its cut; appendRuns' wrap
    // piece is that run.
    appendRuns(runs, int(r), start, count, cuts, loop);
  }
  return runs;
}

}  // namespace photic

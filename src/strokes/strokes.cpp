// The strokes stage (SPEC 4): samples → affinities → normalized cuts at every
// level from one eigendecomposition (or the curvature-break baseline) → runs
// contiguous along a line → spline fit with overshoot → jitter → StrokeSet.
//
// Every length of StrokeParameters is in pixels of a drawing 1024 pixels
// wide and scales with the output width, so an export at any --size holds the
// same strokes as the preview, only scaled (docs/strokes.md).
#include "photic/strokes/strokes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "../core/parallel.h"
#include "checks.h"
#include "photic/core/error.h"
#include "photic/strokes/fit.h"
#include "photic/strokes/segment.h"

namespace photic {

namespace {

constexpr double kReferenceWidth = 1024;

// splitmix64: a stateless mix, so a stroke's random numbers depend only on the
// seed and the stroke's place (level, run, round), not on what ran before it.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Uniform numbers in [0, 1) for one stroke drawing, from a 53-bit draw (the
// standard distributions' algorithms may differ between library versions;
// the scene's seed promises the same bytes).
class StrokeRandom {
 public:
  StrokeRandom(std::uint64_t seed, int level, int run, int round)
      : state_(mix(mix(mix(seed) ^ std::uint64_t(level)) ^ std::uint64_t(run)) ^ std::uint64_t(round) * 0x632be59bd9b4e019ull) {}
  double uniform() {
    state_ = mix(state_);
    return double(state_ >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

void require(bool ok, const std::string& what) {
  if (!ok) throw ParameterError("strokes: " + what);
}


using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// The run's data points (wrapping on a closed line) with their samples.
std::vector<int> runSamples(const SampleSet& samples, const SampleRun& run) {
  const int first = samples.start[run.line], count = samples.start[run.line + 1] - first;
  std::vector<int> idx(run.count);
  for (int k = 0; k < run.count; ++k) idx[k] = first + (run.first - first + k) % count;
  return idx;
}

// A smooth offset along the curve's normal of at most `amplitude` pixels: two
// sines of random wavelength (40–160 px) and phase, as a hand's slow wander.
void perturb(std::vector<Vec2>& p, double amplitude, StrokeRandom& random) {
  if (amplitude <= 0 || p.size() < 2) return;
  const double a1 = random.uniform() * 2 - 1, a2 = random.uniform() * 2 - 1;
  const double l1 = 40 + 120 * random.uniform(), l2 = 40 + 120 * random.uniform();
  const double f1 = 2 * M_PI * random.uniform(), f2 = 2 * M_PI * random.uniform();
  std::vector<Vec2> out = p;
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i > 0) s += norm(p[i] - p[i - 1]);
    const Vec2 d = p[std::min(i + 1, p.size() - 1)] - p[i > 0 ? i - 1 : 0];
    const double len = norm(d);
    if (!(len > 0)) continue;
    const Vec2 n{-d.y / len, d.x / len};
    const double o = 0.5 * amplitude * (a1 * std::sin(2 * M_PI * s / l1 + f1) + a2 * std::sin(2 * M_PI * s / l2 + f2));
    out[i] = p[i] + n * o;
  }
  p = std::move(out);
}

// A whole closed line as one stroke: fitted with the data continued round
// the loop past both ends, the middle kept, so the smoothing has no ends and
// the stroke closes on itself (drawn closed, without overshoot).
OvershootFit fitLoop(const std::vector<Vec2>& loop, double lambda) {
  const int n = int(loop.size()), pad = std::min(n, 16);
  std::vector<Vec2> wrapped;
  wrapped.reserve(n + 2 * pad);
  for (int k = -pad; k < n + pad; ++k) wrapped.push_back(loop[((k % n) + n) % n]);
  OvershootFit fit = fitWithOvershoot(wrapped, 0, 0, lambda);
  fit.points = std::vector<Vec2>(fit.points.begin() + pad, fit.points.begin() + pad + n);
  return fit;
}

double polylineLength(const std::vector<Vec2>& p) {
  double L = 0;
  for (std::size_t i = 1; i < p.size(); ++i) L += norm(p[i] - p[i - 1]);
  return L;
}

struct Scaled {
  double spacing, tangentRadius, overshoot, perturbation, minLength;
  AffinityParameters affinity;
};

Scaled scaledLengths(const StrokeParameters& params, int widthPixels) {
  const double s = widthPixels / kReferenceWidth;
  Scaled out{params.spacing * s, params.tangentRadius * s, params.overshoot * s, params.perturbation * s,
             params.minLength * s, params.affinity};
  out.affinity.sigma *= s;
  out.affinity.radius *= s;
  return out;
}

}  // namespace

void validateStrokeParameters(const StrokeParameters& p) {
  detail::requirePositive(p.affinity.sigma, "sigma");
  detail::requireNonNegative(p.affinity.alpha, "alpha");
  detail::requirePositive(p.affinity.radius, "radius");
  require(!p.levels.empty(), "the level list is empty");
  // More than a thousand strokes per level is no sketch, and the
  // eigensolve grows with K² (docs/strokes.md).
  for (int K : p.levels)
    require(K >= 1 && K <= kMaxStrokeLevel, "every level K must be in 1.." + std::to_string(kMaxStrokeLevel) +
                                                " (got " + std::to_string(K) + ")");
  require(p.referenceSamples >= 1, "reference samples must be >= 1");
  require(p.minSamplesPerStroke >= 2, "min samples per stroke must be >= 2");
  detail::requirePositive(p.spacing, "spacing");
  detail::requirePositive(p.tangentRadius, "tangent radius");
  detail::requireNonNegative(p.lambda, "lambda");
  detail::requireNonNegative(p.overshoot, "overshoot");
  detail::requireNonNegative(p.perturbation, "perturbation");
  detail::requireNonNegative(p.minLength, "min length");
  require(p.sketchyRounds >= 1 && p.sketchyRounds <= 16, "sketchy rounds must be in 1..16");
  require(p.opacity >= 0 && p.opacity <= 1, "opacity must be in [0, 1] (got " + detail::numberText(p.opacity) + ")");
  require(p.breakWindow >= 1, "break window must be >= 1");
  require(std::isfinite(p.breakAngleDegrees) && p.breakAngleDegrees > 0 && p.breakAngleDegrees < 180,
          "break angle must be in (0, 180) degrees");
}

bool cutsIntoStrokes(const StrokeParameters& params, LineType type) {
  return params.types.empty() || std::find(params.types.begin(), params.types.end(), type) != params.types.end();
}

std::vector<int> scaledLevels(const StrokeParameters& params, std::size_t samples) {
  std::vector<int> out;
  const double n = double(samples);
  const int most = std::max<int>(1, int(n / params.minSamplesPerStroke));
  for (int K : params.levels)
    out.push_back(std::clamp(int(std::lround(K * std::min(1.0, n / params.referenceSamples))), 1, most));
  return out;
}

StrokeSet sketchStrokes(const std::vector<StrokeInputLine>& lines, const StrokeParameters& params, int widthPixels,
                        StrokeStats* stats, const std::function<bool(double)>* progress) {
  validateStrokeParameters(params);
  require(widthPixels >= 1, "the output width must be >= 1");
  StrokeStats local;
  StrokeStats& st = stats ? *stats : local;
  st = {};
  auto proceed = [&](double fraction) {
    if (!progress || (*progress)(fraction)) return true;
    st.warnings.push_back(kStrokesCancelled);
    return false;
  };
  const Scaled len = scaledLengths(params, widthPixels);

  auto t = Clock::now();
  const SampleSet samples = resampleLines(lines, len.spacing, len.tangentRadius);
  st.samplingMs = msSince(t);
  st.samples = samples.size();
  std::vector<bool> closed(lines.size());
  for (std::size_t r = 0; r < lines.size(); ++r) closed[r] = lines[r].closed;

  StrokeSet out;
  if (samples.size() == 0 || !proceed(0.05)) return out;

  // The runs of each level.
  std::vector<std::vector<SampleRun>> levels;
  if (params.segmentation == Segmentation::CurvatureBreaks) {
    levels.push_back(curvatureBreakRuns(samples, closed, params.breakWindow, params.breakAngleDegrees * M_PI / 180));
    out.levelK = {0};
    st.levels.push_back({0, 0, 0});
  } else {
    t = Clock::now();
    const SparseAffinity W = affinityMatrix(samples, len.affinity);
    st.affinityMs = msSince(t);
    st.affinityEntries = W.nonZeros();
    if (!proceed(0.15)) return {};
    out.levelK = scaledLevels(params, samples.size());
    for (std::size_t l = 0; l < params.levels.size(); ++l) {
      const double asked = params.levels[l] * std::min(1.0, double(samples.size()) / params.referenceSamples);
      if (std::lround(asked) > out.levelK[l])
        st.warnings.push_back("strokes: level " + std::to_string(params.levels[l]) + " scaled to " +
                              std::to_string(std::lround(asked)) + " is more than " + std::to_string(samples.size()) +
                              " samples allow; clamped to " + std::to_string(out.levelK[l]));
    }
    // One eigendecomposition at the largest K serves every level (SPEC 4.3,
    // successive approximation).
    const int largest = *std::max_element(out.levelK.begin(), out.levelK.end());
    t = Clock::now();
    const SpectralEmbedding embedding = spectralEmbedding(W, largest);
    st.eigensolveMs = msSince(t);
    st.components = embedding.components;
    if (!proceed(0.6)) return {};
    t = Clock::now();
    // The levels are independent problems on the same embedding, each
    // deterministic on its own: run side by side, the labels do not depend
    // on the thread count.
    std::vector<std::vector<int>> labels(out.levelK.size());
    detail::parallelFor(labels.size(), 1, [&](std::size_t l) {
      labels[l] = discretize(embedding, out.levelK[l], params.discretization, params.seed);
    });
    if (!proceed(0.9)) return {};
    for (std::size_t l = 0; l < labels.size(); ++l) {
      levels.push_back(contiguousRuns(samples, labels[l], closed));
      const int clusters = labels[l].empty() ? 0 : *std::max_element(labels[l].begin(), labels[l].end()) + 1;
      st.levels.push_back({out.levelK[l], clusters, 0});
    }
    st.discretizationMs = msSince(t);
  }

  t = Clock::now();
  const int maxOvershoot = int(std::floor(len.overshoot / len.spacing));
  for (std::size_t l = 0; l < levels.size(); ++l) {
    for (std::size_t r = 0; r < levels[l].size(); ++r) {
      const SampleRun& run = levels[l][r];
      if (run.count < 2) continue;
      const StrokeInputLine& in = lines[run.line];
      const int lineSamples = samples.start[run.line + 1] - samples.start[run.line];
      const bool wholeLoop = in.closed && run.count == lineSamples;
      const std::vector<int> idx = runSamples(samples, run);
      std::vector<Vec2> data(idx.size());
      for (std::size_t k = 0; k < idx.size(); ++k) data[k] = samples.samples[idx[k]].position;
      if (polylineLength(data) + (wholeLoop ? norm(data.back() - data.front()) : 0) < len.minLength) continue;
      for (int round = 0; round < params.sketchyRounds; ++round) {
        StrokeRandom random(params.seed, int(l), int(r), round);
        const int before = wholeLoop ? 0 : int(std::lround(random.uniform() * maxOvershoot));
        const int after = wholeLoop ? 0 : int(std::lround(random.uniform() * maxOvershoot));
        OvershootFit fit = wholeLoop ? fitLoop(data, params.lambda)
                                     : fitWithOvershoot(data, before, after, params.lambda, params.curvatureContinuation);
        perturb(fit.points, len.perturbation * (round == 0 ? 1.0 : 2.0), random);
        Stroke s;
        s.points = std::move(fit.points);
        s.parameter.resize(s.points.size());
        s.depth.resize(s.points.size());
        s.gradientMagnitude.resize(s.points.size());
        double arc = 0;
        for (std::size_t k = 0; k < s.points.size(); ++k) {
          if (k > 0) arc += norm(s.points[k] - s.points[k - 1]);
          s.parameter[k] = arc;
          // Overshoot nodes take the attributes of the data end they extend.
          const int d = std::clamp(int(k) - fit.before, 0, int(idx.size()) - 1);
          s.depth[k] = samples.samples[idx[d]].depth;
          s.gradientMagnitude[k] = samples.samples[idx[d]].gradientMagnitude;
        }
        s.closed = wholeLoop;
        s.level = int(l);
        s.type = in.type;
        s.source = in.source;
        s.strength = in.strength;
        s.round = round;
        out.strokes.push_back(std::move(s));
        if (round == 0) ++st.levels[l].strokes;
      }
    }
  }
  st.fitMs = msSince(t);

  auto meanDepth = [](const Stroke& s) {
    return s.depth.empty() ? 0.0 : std::accumulate(s.depth.begin(), s.depth.end(), 0.0) / double(s.depth.size());
  };
  // Freestyle's sorting: later strokes are drawn on top. By depth the far
  // ones first, by length the long ones first (the short marks stay visible).
  if (params.order == StrokeOrder::Depth)
    std::stable_sort(out.strokes.begin(), out.strokes.end(), [&](const Stroke& a, const Stroke& b) {
      return a.level != b.level ? a.level < b.level : meanDepth(a) > meanDepth(b);
    });
  else if (params.order == StrokeOrder::Length)
    std::stable_sort(out.strokes.begin(), out.strokes.end(), [](const Stroke& a, const Stroke& b) {
      return a.level != b.level ? a.level < b.level : a.parameter.back() > b.parameter.back();
    });
  st.strokes = out.strokes.size();
  if (progress) (*progress)(1.0);
  return out;
}

}  // namespace photic

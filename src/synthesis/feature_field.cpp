// The feature field (feature_field.h, SPEC §6): the 3-4 chamfer distance,
// v = φ(w d), κ(v), Canny feature points and feature lines drawn into a mask.
#include "photic/synthesis/feature_field.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>

#include "../core/number_text.h"
#include "../core/opencv_lock.h"
#include "../core/parallel.h"
#include "photic/core/error.h"

namespace photic {

namespace {

using detail::numberText;

// Elementwise passes run in chunks of this many pixels: large enough that a
// task's overhead is small against its exp() calls.
constexpr std::size_t kChunk = 16384;

// The automatic high threshold is never below this g (grey levels, header):
// a sharp step of 10 of 255 grey levels, about 4% contrast; below it banding
// and noise of a nearly flat image would all become features.
constexpr double kMinAutomaticHigh = 10;
// Automatic low threshold = high · this (Canny's 2:1 ratio).
constexpr double kAutomaticLowRatio = 0.5;
// Bins of the histogram of g that Otsu's threshold is read from.
constexpr int kOtsuBins = 1024;

// ParameterError "<what>: <name> must be in [lo, hi] (got v)"; `openLow`
// writes and tests (lo, hi]. NaN is always refused.
void requireIn(const char* what, const char* name, double v, double lo, double hi, bool openLow = false) {
  const bool ok = openLow ? (v > lo && v <= hi) : (v >= lo && v <= hi);
  if (!ok)
    throw ParameterError(std::string(what) + ": " + name + " must be in " + (openLow ? "(" : "[") + numberText(lo) +
                         ", " + numberText(hi) + "] (got " + numberText(v) + ")");
}

// ParameterError unless the mask is width × height bytes with both >= 1.
void requireMask(const char* what, const char* name, std::size_t size, int width, int height) {
  if (width < 1 || height < 1)
    throw ParameterError(std::string(what) + ": image size must be at least 1x1 (got " + std::to_string(width) + "x" +
                         std::to_string(height) + ")");
  const std::size_t n = std::size_t(width) * std::size_t(height);
  if (size != n)
    throw ParameterError(std::string(what) + ": " + name + " holds " + std::to_string(size) + " values for " +
                         std::to_string(width) + "x" + std::to_string(height) + " = " + std::to_string(n) + " pixels");
}

// body(i) for every i < n, in chunks of kChunk; each i is written once.
template <class F>
void forEachPixel(std::size_t n, F&& body) {
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  detail::parallelFor(chunks, 1, [&](std::size_t c) {
    const std::size_t end = std::min(n, (c + 1) * kChunk);
    for (std::size_t i = c * kChunk; i < end; ++i) body(i);
  });
}

// ---- the 3-4 chamfer --------------------------------------------------------

// Borgefors' integer weights of an axial and a diagonal step. The sums are
// kept in floats: integers below 2^24 are exact in a float, and +infinity
// (no feature reached yet) stays infinite when a step is added, so the
// passes need neither a sentinel nor overflow checks.
constexpr float kAxial = 3, kDiagonal = 4;
// Weight sums stay below 4 · max(width, height) <= 2^24 up to this side.
constexpr int kMaxExactSide = 1 << 22;

// One pass over a row given the row `prior` already done in this pass
// (above in the forward pass, below in the backward one; nullptr for the
// first): d ← min(d, prior[x−1] + 4, prior[x] + 3, prior[x+1] + 4), then
// along the row in the pass's direction d[x] ← min(d[x], d[x ∓ 1] + 3).
// Taking the prior row first for the whole row and then running along it
// gives the same minima as the pixel-by-pixel raster order: the prior row is
// final either way, and the neighbour along the row is read after its own
// update in both. The first and last pixels are taken apart so that the
// loop over the prior row has no branch (and vectorises).
void chamferRow(float* row, const float* prior, int width, bool forward) {
  if (prior) {
    if (width == 1) {
      row[0] = std::min(row[0], prior[0] + kAxial);
    } else {
      row[0] = std::min(row[0], std::min(prior[0] + kAxial, prior[1] + kDiagonal));
      for (int x = 1; x + 1 < width; ++x)
        row[x] = std::min(row[x], std::min(prior[x] + kAxial, std::min(prior[x - 1], prior[x + 1]) + kDiagonal));
      const int last = width - 1;
      row[last] = std::min(row[last], std::min(prior[last] + kAxial, prior[last - 1] + kDiagonal));
    }
  }
  if (forward)
    for (int x = 1; x < width; ++x) row[x] = std::min(row[x], row[x - 1] + kAxial);
  else
    for (int x = width - 2; x >= 0; --x) row[x] = std::min(row[x], row[x + 1] + kAxial);
}

// ---- Canny ------------------------------------------------------------------

// Otsu's threshold of g: with the histogram of g in kOtsuBins bins over
// [0, max g], the upper edge of the bin k that maximises the between-class
// variance ω₀ ω₁ (μ₀ − μ₁)² of the classes "bins <= k" and "bins > k". Empty
// bins between the classes leave it unchanged, so it can peak on a run of
// bins (a sharp synthetic edge: g is 0 or one value); the middle of the run
// is taken, the split halfway between the classes. 0 when g is 0 everywhere.
double otsuThreshold(const std::vector<float>& g) {
  const float top = *std::max_element(g.begin(), g.end());
  if (!(top > 0)) return 0;
  std::vector<double> count(kOtsuBins, 0.0);
  const double toBin = kOtsuBins / double(top);
  for (float value : g) count[std::size_t(std::min(kOtsuBins - 1, int(value * toBin)))] += 1;
  double total = 0, moment = 0;
  for (int k = 0; k < kOtsuBins; ++k) {
    total += count[std::size_t(k)];
    moment += k * count[std::size_t(k)];
  }
  double below = 0, belowMoment = 0, best = -1;
  int first = 0, last = 0;  // the run of bins where the variance peaks
  for (int k = 0; k + 1 < kOtsuBins; ++k) {
    below += count[std::size_t(k)];
    belowMoment += k * count[std::size_t(k)];
    const double above = total - below;
    if (below == 0 || above == 0) continue;
    const double gap = belowMoment / below - (moment - belowMoment) / above;
    const double between = below * above * gap * gap;
    if (between > best) {
      best = between;
      first = last = k;
    } else if (between == best && last == k - 1) {
      last = k;  // an empty bin: the same sums, bit for bit
    }
  }
  return ((first + last) / 2 + 1) / toBin;
}

// ---- feature lines ----------------------------------------------------------

bool isFinite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

struct Mask {
  std::vector<std::uint8_t>& bytes;
  int width, height;
  void mark(long long ix, long long iy) const {
    if (ix >= 0 && iy >= 0 && ix < width && iy < height)
      bytes[std::size_t(iy) * std::size_t(width) + std::size_t(ix)] = 1;
  }
  void markPoint(Vec2 p) const {
    if (p.x >= 0 && p.y >= 0 && p.x < width && p.y < height) mark((long long)p.x, (long long)p.y);
  }
};

// Cohen–Sutherland: moves each end of a → b that lies outside [0, width] ×
// [0, height] onto the boundary line it is beyond, along the segment, until
// both are inside (true) or both beyond one boundary (false: nothing of the
// segment is inside). The new coordinate is computed from the end and the
// segment's slope, not from a parameter t along it, so far-away ends (a
// projection near the eye plane gives 1e300) lose no precision inside the
// image. A move that overflows leaves nothing to draw.
bool clipSegment(Vec2& a, Vec2& b, double width, double height) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const auto outside = [&](Vec2 p) {
    return (p.x < 0 ? 1 : 0) | (p.x > width ? 2 : 0) | (p.y < 0 ? 4 : 0) | (p.y > height ? 8 : 0);
  };
  int codeA = outside(a), codeB = outside(b);
  // Each move puts an end on a boundary; rounding may leave it a hair outside
  // another, so a few more moves than the four boundaries are allowed.
  for (int move = 0; move < 8; ++move) {
    if (!(codeA | codeB)) return true;
    if (codeA & codeB) return false;
    Vec2& p = codeA ? a : b;
    const int code = codeA ? codeA : codeB;
    if (code & 3) {
      const double x = (code & 1) ? 0 : width;
      p = {x, p.y + (x - p.x) * (dy / dx)};  // dx != 0: the ends are on both sides of x
    } else {
      const double y = (code & 4) ? 0 : height;
      p = {p.x + (y - p.y) * (dx / dy), y};
    }
    if (!isFinite(p)) return false;
    (codeA ? codeA : codeB) = outside(p);
  }
  // Still a hair outside after the moves: the rectangle is closed.
  a = {std::clamp(a.x, 0.0, width), std::clamp(a.y, 0.0, height)};
  b = {std::clamp(b.x, 0.0, width), std::clamp(b.y, 0.0, height)};
  return true;
}

// Amanatides & Woo's walk from a's pixel to b's, one pixel boundary at a
// time: at each step the boundary the segment meets first (the smaller
// parameter t along it) is crossed; both at once at a corner. t is computed
// afresh from a at every step rather than accumulated, so a segment through
// a corner meets both boundaries at the same rounded t. The walk never
// passes the end pixel on either axis, so it ends after |Δi| + |Δj| steps at
// most whatever the rounding.
void walkSegment(const Mask& mask, Vec2 a, Vec2 b) {
  if (!clipSegment(a, b, mask.width, mask.height)) return;
  long long ix = (long long)std::floor(a.x), iy = (long long)std::floor(a.y);
  const long long jx = (long long)std::floor(b.x), jy = (long long)std::floor(b.y);
  const double dx = b.x - a.x, dy = b.y - a.y;
  const int sx = dx > 0 ? 1 : (dx < 0 ? -1 : 0), sy = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  mask.mark(ix, iy);
  while (ix != jx || iy != jy) {
    bool stepX = ix != jx, stepY = iy != jy;
    if (stepX && stepY) {
      // Parameter of the next vertical and horizontal boundary.
      const double tx = (double(sx > 0 ? ix + 1 : ix) - a.x) / dx;
      const double ty = (double(sy > 0 ? iy + 1 : iy) - a.y) / dy;
      if (tx < ty)
        stepY = false;
      else if (ty < tx)
        stepX = false;
    }
    if (stepX) ix += sx;
    if (stepY) iy += sy;
    mask.mark(ix, iy);
  }
}

}  // namespace

std::vector<float> chamferDistance34(const std::vector<std::uint8_t>& features, int width, int height) {
  requireMask("chamferDistance34", "features", features.size(), width, height);
  if (std::max(width, height) > kMaxExactSide)
    throw ParameterError("chamferDistance34: image size " + std::to_string(width) + "x" + std::to_string(height) +
                         " has a side above " + std::to_string(kMaxExactSide) +
                         " px, where weight sums lose exactness");
  const std::size_t n = features.size(), w = std::size_t(width);
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> d(n);
  for (std::size_t i = 0; i < n; ++i) d[i] = features[i] ? 0.0f : inf;
  // Forward: every path whose steps all go right, down-right, down or
  // down-left. Backward: left, up-left, up, up-right. A cheapest path can be
  // reordered so that its forward steps come first (the steps commute and
  // the path stays in the bounding box of its ends, so inside the image);
  // hence the two passes give the exact minimum over all paths (Borgefors).
  // Each row depends on the one before, so the passes run serially.
  for (int y = 0; y < height; ++y)
    chamferRow(d.data() + std::size_t(y) * w, y > 0 ? d.data() + std::size_t(y - 1) * w : nullptr, width, true);
  for (int y = height - 1; y >= 0; --y)
    chamferRow(d.data() + std::size_t(y) * w, y + 1 < height ? d.data() + std::size_t(y + 1) * w : nullptr, width,
               false);
  // Weight sums to pixels; infinity stays (no feature anywhere).
  forEachPixel(n, [&](std::size_t i) { d[i] = float(double(d[i]) / double(kAxial)); });
  return d;
}

std::vector<float> featureField(const std::vector<float>& distance, double w, double sigma) {
  requireIn("featureField", "w", w, 0.01, 10);
  requireIn("featureField", "sigma", sigma, 0, 100, true);
  for (std::size_t i = 0; i < distance.size(); ++i)
    if (!(distance[i] >= 0))
      throw ParameterError("featureField: distance[" + std::to_string(i) + "] must be >= 0 (got " +
                           numberText(distance[i]) + ")");
  // exp(−(w d)² / (2σ²)) = exp(−c d²) with c = w² / (2σ²); exp(−∞) = 0 takes
  // care of d = +infinity, but it is written out so that no inf · 0 can
  // appear.
  const double c = w * w / (2 * sigma * sigma);
  std::vector<float> v(distance.size());
  forEachPixel(v.size(), [&](std::size_t i) {
    const double d = distance[i];
    v[i] = std::isinf(d) ? 0.0f : float(std::exp(-c * d * d));
  });
  return v;
}

std::vector<float> coherenceWeights(const std::vector<float>& v, double kappaNear, double kappaFar) {
  requireIn("coherenceWeights", "kappaNear", kappaNear, 0, 1000);
  requireIn("coherenceWeights", "kappaFar", kappaFar, kappaNear, 1000);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!(v[i] >= 0 && v[i] <= 1))
      throw ParameterError("coherenceWeights: v[" + std::to_string(i) + "] must be in [0, 1] (got " + numberText(v[i]) +
                           ")");
  std::vector<float> kappa(v.size());
  forEachPixel(v.size(), [&](std::size_t i) { kappa[i] = float(kappaFar + (kappaNear - kappaFar) * double(v[i])); });
  return kappa;
}

std::vector<std::uint8_t> cannyFeaturePoints(const FloatImage& image, double low, double high, double blurSigma) {
  if (image.width < 1 || image.height < 1 || (image.channels != 1 && image.channels != 3) ||
      image.data.size() != std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.channels))
    throw ParameterError("cannyFeaturePoints: image " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + " with " + std::to_string(image.channels) + " channels and " +
                         std::to_string(image.data.size()) + " samples is not a 1- or 3-channel image");
  requireIn("cannyFeaturePoints", "blurSigma", blurSigma, 0, 100);
  requireIn("cannyFeaturePoints", "low", low, 0, 255);
  requireIn("cannyFeaturePoints", "high", high, 0, 255);
  if (low > high)
    throw ParameterError("cannyFeaturePoints: low must not exceed high (got " + numberText(low) + " > " +
                         numberText(high) + ")");
  FloatImage y = luminanceOf(image);
  for (float& s : y.data) s = s >= 0 ? std::min(s, 1.0f) : 0.0f;  // NaN fails s >= 0

  cv::Mat edges;
  {
    // One caller into OpenCV at a time (core/opencv_lock.h: the BLAS it
    // loads is not safe with concurrent callers); its own parallel loops
    // inside a call give the same pixels for any thread count.
    const std::lock_guard<std::mutex> lock(detail::openCvMutex());
    const cv::Mat luminance(y.height, y.width, CV_32FC1, y.data.data());
    cv::Mat blurred = luminance;
    if (blurSigma > 0) cv::GaussianBlur(luminance, blurred, cv::Size(0, 0), blurSigma, blurSigma, cv::BORDER_REPLICATE);
    cv::Mat grey, dx, dy;
    blurred.convertTo(grey, CV_8U, 255.0);  // rounds and saturates
    // 16-bit Sobel responses, at most 4 · 255 per component, and g = |∇| / 4.
    cv::Sobel(grey, dx, CV_16S, 1, 0, 3, 1, 0, cv::BORDER_REPLICATE);
    cv::Sobel(grey, dy, CV_16S, 0, 1, 3, 1, 0, cv::BORDER_REPLICATE);
    if (low == 0 && high == 0) {
      std::vector<float> g(std::size_t(y.width) * std::size_t(y.height));
      for (int r = 0; r < y.height; ++r) {
        const std::int16_t* gx = dx.ptr<std::int16_t>(r);
        const std::int16_t* gy = dy.ptr<std::int16_t>(r);
        float* out = g.data() + std::size_t(r) * std::size_t(y.width);
        for (int x = 0; x < y.width; ++x) out[x] = 0.25f * std::sqrt(float(gx[x] * gx[x] + gy[x] * gy[x]));
      }
      high = std::max(otsuThreshold(g), kMinAutomaticHigh);
      low = kAutomaticLowRatio * high;
    }
    // Canny compares the unscaled Sobel magnitude: thresholds times 4.
    cv::Canny(dx, dy, edges, 4 * low, 4 * high, true);
  }
  std::vector<std::uint8_t> mask(std::size_t(y.width) * std::size_t(y.height));
  for (int r = 0; r < y.height; ++r) {
    const std::uint8_t* e = edges.ptr<std::uint8_t>(r);
    std::uint8_t* out = mask.data() + std::size_t(r) * std::size_t(y.width);
    for (int x = 0; x < y.width; ++x) out[x] = e[x] ? 1 : 0;
  }
  return mask;
}

void rasterizeFeatureLines(std::vector<std::uint8_t>& mask, int width, int height,
                           const std::vector<std::vector<Vec2>>& polylines) {
  requireMask("rasterizeFeatureLines", "mask", mask.size(), width, height);
  const Mask m{mask, width, height};
  for (const std::vector<Vec2>& line : polylines) {
    bool joined = false;  // the previous point is finite: draw the segment to it
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (!isFinite(line[i])) {
        joined = false;
        continue;
      }
      if (joined)
        walkSegment(m, line[i - 1], line[i]);
      else
        m.markPoint(line[i]);  // a piece's first point, alone if the piece ends here
      joined = true;
    }
  }
}

void validate(const FeatureFieldParameters& p) {
  requireIn("feature field", "w", p.w, 0.01, 10);
  requireIn("feature field", "sigma", p.sigma, 0, 100, true);
  requireIn("feature field", "kappaNear", p.kappaNear, 0, 1000);
  requireIn("feature field", "kappaFar", p.kappaFar, p.kappaNear, 1000);
}

FeatureMaps featureMaps(const std::vector<std::uint8_t>& features, int width, int height,
                        const FeatureFieldParameters& p) {
  validate(p);
  FeatureMaps maps;
  maps.distance = chamferDistance34(features, width, height);
  maps.v = featureField(maps.distance, p.w, p.sigma);
  maps.kappa = coherenceWeights(maps.v, p.kappaNear, p.kappaFar);
  return maps;
}

}  // namespace photic

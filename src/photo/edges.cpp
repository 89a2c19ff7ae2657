// edgeChains (edges.h): luminance, blur, gradient and Canny through OpenCV,
// then the pixels linked (link_chains.cpp), their strengths, and the
// smoothing of the points.
#include "photic/photo/edges.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "../core/number_text.h"
#include "link_chains.h"
#include "opencv_images.h"
#include "photic/core/error.h"

namespace photic {

namespace {

// Sobel components (divided by 8, so |∂Y| <= 1/2) are handed to Canny as
// 16-bit integers scaled by this: 16000 at most, and an L2 magnitude below
// 32767, where OpenCV clamps thresholds.
constexpr double kCannyScale = 32000;
// The automatic high threshold never goes below this g: a contrast of about
// 0.07 blurred by the default σ; below it a nearly flat image (sensor noise,
// JPEG blocks) would be drawn as edges.
constexpr double kMinAutomaticHigh = 0.02;
// How far along a chain its direction is read at a junction or a gap end
// (px at 1024 width); never less than 3 pixels.
constexpr double kTangentPixels = 8;
// The smallest gap linkGaps bridges at any size: one missing pixel, diagonal.
constexpr double kMinGapPixels = 2.9;

void requireFinite(double v, const char* field, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi)
    throw ParameterError(std::string("edge parameter ") + field + " must be a number in [" + detail::numberText(lo) +
                         ", " + detail::numberText(hi) + "] (got " + detail::numberText(v) + ")");
}

// Otsu's threshold of the values: the level t maximising the between-class
// variance w0 w1 (m0 − m1)² of the two classes below and above it, on a
// histogram of 1024 bins over [0, max].
double otsuThreshold(const cv::Mat& g) {
  double maxValue = 0;
  cv::minMaxLoc(g, nullptr, &maxValue);
  if (!(maxValue > 0)) return 0;
  constexpr int kBins = 1024;
  std::vector<double> histogram(kBins, 0);
  const float toBin = float(kBins / maxValue);
  for (int y = 0; y < g.rows; ++y) {
    const float* row = g.ptr<float>(y);
    for (int x = 0; x < g.cols; ++x) ++histogram[std::size_t(std::min(kBins - 1, int(row[x] * toBin)))];
  }
  const double total = double(g.rows) * g.cols;
  double sumAll = 0;
  for (int i = 0; i < kBins; ++i) sumAll += i * histogram[std::size_t(i)];
  double w0 = 0, sum0 = 0, best = -1;
  int bestBin = 0;
  for (int i = 0; i < kBins - 1; ++i) {
    w0 += histogram[std::size_t(i)];
    sum0 += i * histogram[std::size_t(i)];
    const double w1 = total - w0;
    if (w0 == 0 || w1 == 0) continue;
    const double d = sum0 / w0 - (sumAll - sum0) / w1;
    const double between = w0 * w1 * d * d;
    if (between > best) {
      best = between;
      bestBin = i;
    }
  }
  return (bestBin + 1) * maxValue / kBins;
}

// The q-quantile of values (nearest rank); 0 for none.
double quantile(std::vector<float> values, double q) {
  if (values.empty()) return 0;
  const std::size_t k = std::min(values.size() - 1, std::size_t(q * double(values.size())));
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
  return values[k];
}

// `passes` rounds of p_i ← (p_{i−1} + 2 p_i + p_{i+1}) / 4; an open chain
// keeps its two ends, a closed one wraps round.
void smoothPoints(std::vector<Vec2>& p, bool closed, int passes) {
  const std::size_t n = p.size();
  if (n < 3) return;
  std::vector<Vec2> next(p);
  const auto filter = [](Vec2 a, Vec2 b, Vec2 c) { return (a + 2.0 * b + c) * 0.25; };
  for (int pass = 0; pass < passes; ++pass) {
    for (std::size_t i = 1; i + 1 < n; ++i) next[i] = filter(p[i - 1], p[i], p[i + 1]);
    if (closed) {
      next[0] = filter(p[n - 1], p[0], p[1]);
      next[n - 1] = filter(p[n - 2], p[n - 1], p[0]);
    }
    std::swap(p, next);
  }
}

}  // namespace

void validate(const EdgeParameters& p) {
  requireFinite(p.blurSigma, "blurSigma", 0, 100);
  requireFinite(p.lowThreshold, "lowThreshold", 0, 10);
  requireFinite(p.highThreshold, "highThreshold", 0, 10);
  if (p.lowThreshold > 0 && p.highThreshold > 0 && p.lowThreshold > p.highThreshold)
    throw ParameterError("edge parameter lowThreshold must not exceed highThreshold (got " +
                         detail::numberText(p.lowThreshold) + " > " + detail::numberText(p.highThreshold) + ")");
  requireFinite(p.lowRatio, "lowRatio", 0, 1);
  if (p.minChainPixels < 1)
    throw ParameterError("edge parameter minChainPixels must be at least 1 (got " + std::to_string(p.minChainPixels) +
                         ")");
  requireFinite(p.smoothing, "smoothing", 0, 100);
  requireFinite(p.continuationDegrees, "continuationDegrees", 0, 180);
  requireFinite(p.gapPixels, "gapPixels", 0, 100);
}

std::vector<EdgeChain> edgeChains(const RasterImage& image, const EdgeParameters& params) {
  validate(params);
  detail::checkImage(image, "edgeChains");
  const double s = image.width / 1024.0;
  const cv::Mat luminance = detail::luminanceOverWhite(image);

  // g = s |∇Y| (edges.h) and Canny's map. OpenCV runs under its lock.
  cv::Mat g, edges;
  {
    const std::lock_guard<std::mutex> lock(detail::openCvMutex());
    cv::Mat blurred = luminance;
    if (params.blurSigma > 0)
      cv::GaussianBlur(luminance, blurred, cv::Size(0, 0), params.blurSigma * s, params.blurSigma * s,
                       cv::BORDER_REPLICATE);
    cv::Mat dx, dy;
    cv::Sobel(blurred, dx, CV_32F, 1, 0, 3, 1.0 / 8, 0, cv::BORDER_REPLICATE);
    cv::Sobel(blurred, dy, CV_32F, 0, 1, 3, 1.0 / 8, 0, cv::BORDER_REPLICATE);
    cv::magnitude(dx, dy, g);
    g *= s;
    double high = params.highThreshold, low = params.lowThreshold;
    if (high == 0) high = std::max({otsuThreshold(g), kMinAutomaticHigh, low});
    if (low == 0) low = params.lowRatio * high;
    cv::Mat dx16, dy16;
    dx.convertTo(dx16, CV_16S, kCannyScale);
    dy.convertTo(dy16, CV_16S, kCannyScale);
    const auto cannyUnits = [&](double t) { return std::min(32767.0, t / s * kCannyScale); };
    cv::Canny(dx16, dy16, edges, cannyUnits(low), cannyUnits(high), true);
  }

  std::vector<std::uint8_t> mask(std::size_t(image.width) * std::size_t(image.height));
  std::vector<float> edgeG;
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* e = edges.ptr<std::uint8_t>(y);
    const float* gy = g.ptr<float>(y);
    for (int x = 0; x < image.width; ++x)
      if (e[x]) {
        mask[std::size_t(y) * std::size_t(image.width) + std::size_t(x)] = 1;
        edgeG.push_back(gy[x]);
      }
  }
  const double reference = quantile(std::move(edgeG), 0.95);

  detail::LinkParameters link;
  link.minChainPixels = std::max(2, int(std::lround(params.minChainPixels * s)));
  link.tangentPixels = std::max(3, int(std::lround(kTangentPixels * s)));
  link.maxTurnDegrees = params.continuationDegrees;
  link.linkGaps = params.linkGaps;
  link.gapPixels = std::max(kMinGapPixels, params.gapPixels * s);
  const int passes = int(std::lround(2 * (params.smoothing * s) * (params.smoothing * s)));

  std::vector<EdgeChain> out;
  auto linked = detail::linkEdgePixels(mask, image.width, image.height, link);
  for (const detail::PixelChain& c : linked) {
    EdgeChain chain;
    chain.closed = c.closed;
    chain.points.reserve(c.pixels.size());
    chain.strength.reserve(c.pixels.size());
    for (int px : c.pixels) {
      const int x = px % image.width, y = px / image.width;
      chain.points.emplace_back(x + 0.5, y + 0.5);
      const double v = reference > 0 ? g.at<float>(y, x) / reference : 0;
      chain.strength.push_back(std::clamp(v, 0.0, 1.0));
    }
    smoothPoints(chain.points, chain.closed, passes);
    out.push_back(std::move(chain));
  }
  return out;
}

}  // namespace photic

// exampleSource (example_source.h): A from A′ by edge-preserving smoothing
// (SPEC §6), Perona–Malik diffusion of our own or OpenCV's domain transform.
#include "photic/synthesis/example_source.h"

#include <opencv2/photo.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "../core/number_text.h"
#include "../core/opencv_lock.h"
#include "../core/parallel.h"
#include "photic/core/error.h"

namespace photic {

namespace {

using detail::numberText;

[[noreturn]] void refuse(const std::string& what) { throw ParameterError("example source: " + what); }

void requireRange(double v, const char* field, double lo, double hi, bool openLow) {
  if (!std::isfinite(v) || v > hi || (openLow ? v <= lo : v < lo))
    refuse(std::string(field) + " must be in " + (openLow ? "(" : "[") + numberText(lo) + ", " + numberText(hi) +
           "] (got " + numberText(v) + ")");
}

void checkParameters(const ExampleSourceParameters& p) {
  if (p.method != ExampleSmoothing::Diffusion && p.method != ExampleSmoothing::DomainTransform)
    refuse("method " + std::to_string(int(p.method)) + " is not a smoothing method");
  if (p.iterations < 1 || p.iterations > 2000)
    refuse("iterations must be in [1, 2000] (got " + std::to_string(p.iterations) + ")");
  requireRange(p.timeStep, "timeStep", 0, 0.25, true);
  requireRange(p.kappa, "kappa", 0, 1, true);
  requireRange(p.strokeScale, "strokeScale", 0, 64, true);
  requireRange(p.sigmaS, "sigmaS", 0, 200, true);
  requireRange(p.sigmaR, "sigmaR", 0, 1, true);
}

void checkImage(const FloatImage& im) {
  const std::string size = std::to_string(im.width) + "x" + std::to_string(im.height);
  if (im.width < 1 || im.height < 1) refuse("aPrime is empty (" + size + ")");
  if (im.channels != 1 && im.channels != 3)
    refuse("aPrime has " + std::to_string(im.channels) + " channels (expected 1 or 3)");
  if (im.data.size() != std::size_t(im.width) * std::size_t(im.height) * std::size_t(im.channels))
    refuse("aPrime holds " + std::to_string(im.data.size()) + " samples for " + size + "x" +
           std::to_string(im.channels));
}

// Separable Gaussian blur of a one-channel w × h image, σ in pixels, the
// border clamped, into buffers allocated once per diffusion. Each pass
// accumulates whole rows tap by tap (contiguous, so the compiler vectorises
// it); each output row is written by one task.
class GaussianBlur {
 public:
  GaussianBlur(int w, int h, double sigma)
      : w_(w), h_(h), r_(std::max(1, int(std::ceil(3 * sigma)))), kernel_(std::size_t(2 * r_ + 1)),
        padded_(std::size_t(h) * std::size_t(w + 2 * r_)), tmp_(std::size_t(w) * std::size_t(h)) {
    double sum = 0;
    for (int k = -r_; k <= r_; ++k)
      sum += kernel_[std::size_t(k + r_)] = float(std::exp(-0.5 * k * k / (sigma * sigma)));
    for (float& k : kernel_) k = float(k / sum);
  }

  void operator()(const std::vector<float>& in, std::vector<float>& out) {
    const std::size_t pw = std::size_t(w_ + 2 * r_), w = std::size_t(w_);
    detail::parallelFor(std::size_t(h_), 8, [&](std::size_t y) {
      float* pad = &padded_[y * pw];
      const float* src = &in[y * w];
      for (int x = -r_; x < w_ + r_; ++x) pad[x + r_] = src[std::clamp(x, 0, w_ - 1)];
      float* dst = &tmp_[y * w];
      std::fill(dst, dst + w, 0.0f);
      for (int k = 0; k <= 2 * r_; ++k) {
        const float kk = kernel_[std::size_t(k)];
        const float* s = pad + k;
        for (std::size_t x = 0; x < w; ++x) dst[x] += kk * s[x];
      }
    });
    detail::parallelFor(std::size_t(h_), 8, [&](std::size_t y) {
      float* dst = &out[y * w];
      std::fill(dst, dst + w, 0.0f);
      for (int k = -r_; k <= r_; ++k) {
        const float kk = kernel_[std::size_t(k + r_)];
        const float* s = &tmp_[std::size_t(std::clamp(int(y) + k, 0, h_ - 1)) * w];
        for (std::size_t x = 0; x < w; ++x) dst[x] += kk * s[x];
      }
    });
  }

 private:
  int w_, h_, r_;
  std::vector<float> kernel_, padded_, tmp_;
};

// Perona–Malik with the conductance g(s) = exp(−(s/κ)²) of s = |∇(G_σ * I)|
// at the midpoint of each pixel pair (Catté et al.'s regularisation):
// hatching strokes a few pixels apart average out in G_σ * I, so their own
// steep edges do not stop the flow and the strokes melt into their tone,
// while a shape edge between two tones stays steep after the blur and keeps
// g ≈ 0 across it. For colour, s² is the mean over the channels, so an edge
// between two colours of one luminance (a teal ball on red paper) holds as
// well, and a grey image flows the same in one channel or three; all
// channels flow through the same conductances. Explicit 4-neighbour steps,
// no flux across the image border.
FloatImage diffuse(const FloatImage& aPrime, const ExampleSourceParameters& p) {
  const int w = aPrime.width, h = aPrime.height, c = aPrime.channels;
  const std::size_t n = std::size_t(w) * std::size_t(h);
  FloatImage cur = aPrime, next = aPrime;
  std::vector<float> plane(n), east(n, 0), south(n, 0);
  std::vector<std::vector<float>> smooth(static_cast<std::size_t>(c), std::vector<float>(n));
  GaussianBlur blur(w, h, p.strokeScale);
  const float invKappa2 = float(1 / (p.kappa * p.kappa * c));
  const float step = float(p.timeStep);
  for (int it = 0; it < p.iterations; ++it) {
    for (int k = 0; k < c; ++k) {
      for (std::size_t i = 0; i < n; ++i) plane[i] = cur.data[i * std::size_t(c) + std::size_t(k)];
      blur(plane, smooth[std::size_t(k)]);
    }
    // east[i]: conductance between (x, y) and (x + 1, y); south[i]: and
    // (x, y + 1); the gradient across each pair is read at its midpoint.
    detail::parallelFor(std::size_t(h), 8, [&](std::size_t yy) {
      const int y = int(yy);
      float* e = &east[yy * std::size_t(w)];
      float* so = &south[yy * std::size_t(w)];
      std::fill(e, e + w, 0.0f);
      std::fill(so, so + w, 0.0f);
      for (int k = 0; k < c; ++k) {
        const std::vector<float>& s = smooth[std::size_t(k)];
        const auto row = [&](int r) { return &s[std::size_t(std::clamp(r, 0, h - 1)) * std::size_t(w)]; };
        const float *up = row(y - 1), *mid = row(y), *down = row(y + 1);
        for (int x = 0; x + 1 < w; ++x) {
          const float gx = mid[x + 1] - mid[x];
          const float gy = 0.25f * (down[x] - up[x] + down[x + 1] - up[x + 1]);
          e[x] += gx * gx + gy * gy;
        }
        if (y + 1 < h)
          for (int x = 0; x < w; ++x) {
            const int xl = std::max(x - 1, 0), xr = std::min(x + 1, w - 1);
            const float gy = down[x] - mid[x];
            const float gx = 0.25f * (mid[xr] - mid[xl] + down[xr] - down[xl]);
            so[x] += gx * gx + gy * gy;
          }
      }
      for (int x = 0; x < w; ++x) {
        e[x] = std::exp(-e[x] * invKappa2);
        so[x] = std::exp(-so[x] * invKappa2);
      }
    });
    detail::parallelFor(std::size_t(h), 8, [&](std::size_t yy) {
      const int y = int(yy);
      for (int x = 0; x < w; ++x) {
        const std::size_t i = yy * std::size_t(w) + std::size_t(x);
        const float ge = x + 1 < w ? east[i] : 0, gw = x > 0 ? east[i - 1] : 0;
        const float gs = y + 1 < h ? south[i] : 0, gn = y > 0 ? south[i - std::size_t(w)] : 0;
        for (int k = 0; k < c; ++k) {
          const std::size_t j = i * std::size_t(c) + std::size_t(k);
          const float v = cur.data[j];
          float flow = 0;
          if (ge > 0) flow += ge * (cur.data[j + std::size_t(c)] - v);
          if (gw > 0) flow += gw * (cur.data[j - std::size_t(c)] - v);
          if (gs > 0) flow += gs * (cur.data[j + std::size_t(w) * std::size_t(c)] - v);
          if (gn > 0) flow += gn * (cur.data[j - std::size_t(w) * std::size_t(c)] - v);
          next.data[j] = v + step * flow;
        }
      }
    });
    std::swap(cur, next);
  }
  return cur;
}

// cv::edgePreservingFilter wants 8-bit BGR: A′ is quantised to 256 levels
// on the way in (one more reason it is not the default).
FloatImage domainTransform(const FloatImage& aPrime, const ExampleSourceParameters& p) {
  const int w = aPrime.width, h = aPrime.height, c = aPrime.channels;
  cv::Mat bgr(h, w, CV_8UC3), out;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < 3; ++k) {
        const float v = aPrime.at(x, y, c == 1 ? 0 : 2 - k);
        bgr.at<cv::Vec3b>(y, x)[k] = std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
      }
  {
    const std::lock_guard<std::mutex> lock(detail::openCvMutex());  // src/core/opencv_lock.h: one caller at a time
    cv::edgePreservingFilter(bgr, out, p.normalizedConvolution ? cv::NORMCONV_FILTER : cv::RECURS_FILTER,
                             float(p.sigmaS), float(p.sigmaR));
  }
  FloatImage result(w, h, c);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const cv::Vec3b& v = out.at<cv::Vec3b>(y, x);
      if (c == 1) result.at(x, y) = (0.2126f * v[2] + 0.7152f * v[1] + 0.0722f * v[0]) / 255.0f;
      else
        for (int k = 0; k < 3; ++k) result.at(x, y, k) = v[2 - k] / 255.0f;
    }
  return result;
}

}  // namespace

FloatImage exampleSource(const FloatImage& aPrime, const ExampleSourceParameters& p) {
  checkParameters(p);
  checkImage(aPrime);
  return p.method == ExampleSmoothing::Diffusion ? diffuse(aPrime, p) : domainTransform(aPrime, p);
}

}  // namespace photic

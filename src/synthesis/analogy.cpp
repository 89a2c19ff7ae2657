// Image analogies with a per-pixel coherence weight and a feature-weighted
// distance (SPEC §6; the method in analogy.h's header comment).
#include "photic/synthesis/analogy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>
#include <string>

#include "../core/number_text.h"
#include "../core/parallel.h"
#include "ann_search.h"
#include "photic/core/error.h"
#include "photic/synthesis/pyramid.h"

namespace photic {

namespace {

using synthesis_detail::FeatureIndex;
using synthesis_detail::Pca;

// One channel of one level, read with clamped coordinates.
struct Plane {
  int w = 0, h = 0;
  std::vector<float> v;
  float at(int x, int y) const { return v[std::size_t(std::clamp(y, 0, h - 1)) * std::size_t(w) + std::size_t(std::clamp(x, 0, w - 1))]; }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < w && y < h; }
};

Plane planeOf(const FloatImage& im) { return {im.width, im.height, luminanceOf(im).data}; }

// A square window of offsets with Gaussian weights g = exp(−|o|² / 2σ²),
// σ = n / 4; `causal` marks the offsets synthesised before the centre in
// scan-line order (the rows above, the pixels to the left).
struct Window {
  int n = 0;
  std::vector<int> dx, dy;
  std::vector<float> g, rootG;
  std::vector<char> causal;
};

Window makeWindow(int n) {
  Window w;
  w.n = n;
  const int r = n / 2;
  const double sigma = n / 4.0;
  for (int y = -r; y <= r; ++y)
    for (int x = -r; x <= r; ++x) {
      const double g = std::exp(-(x * x + y * y) / (2 * sigma * sigma));
      w.dx.push_back(x), w.dy.push_back(y);
      w.g.push_back(float(g)), w.rootG.push_back(float(std::sqrt(g)));
      w.causal.push_back(y < 0 || (y == 0 && x < 0));
    }
  return w;
}

// The images one side (A or B) of a level shows the matching: unfiltered
// and filtered at this level and the coarser one (null at the coarsest).
struct Side {
  const Plane* src = nullptr;
  const Plane* filtered = nullptr;
  const Plane* coarseSrc = nullptr;
  const Plane* coarseFiltered = nullptr;
};

int annDims(const Window& fine, bool coarse) { return fine.n * fine.n + (coarse ? 18 : 0); }

// The features that do not depend on this level's B′: √g-weighted, so that
// their Euclidean distance is the Gaussian-weighted one.
void annFeature(const Side& s, const Window& fine, const Window& coarse, int x, int y, float* out) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < fine.g.size(); ++i) out[k++] = fine.rootG[i] * s.src->at(x + fine.dx[i], y + fine.dy[i]);
  if (!s.coarseSrc) return;
  const int cx = x / 2, cy = y / 2;
  for (std::size_t i = 0; i < coarse.g.size(); ++i) {
    out[k++] = coarse.rootG[i] * s.coarseSrc->at(cx + coarse.dx[i], cy + coarse.dy[i]);
    out[k++] = coarse.rootG[i] * s.coarseFiltered->at(cx + coarse.dx[i], cy + coarse.dy[i]);
  }
}

struct Matcher {
  Side a, b;
  const Window* fine;
  const Window* coarse;
  const Plane* weight = nullptr;  // v of B at this level, null: w = 1
  double floor = 0;

  float w(int x, int y) const { return weight ? std::max(weight->at(x, y), float(floor)) : 1.0f; }

  // d(p, q) of analogy.h: every term of the full feature; the causal terms
  // only where q + o lies in B (B′ there is made), the others clamped.
  double distance(int px, int py, int qx, int qy) const {
    double d = 0;
    for (std::size_t i = 0; i < fine->g.size(); ++i) {
      const int ox = fine->dx[i], oy = fine->dy[i];
      const double gw = fine->g[i] * w(qx + ox, qy + oy);
      const double e = a.src->at(px + ox, py + oy) - b.src->at(qx + ox, qy + oy);
      double sum = e * e;
      if (fine->causal[i] && b.filtered->inside(qx + ox, qy + oy)) {
        const double f = a.filtered->at(px + ox, py + oy) - b.filtered->at(qx + ox, qy + oy);
        sum += f * f;
      }
      d += gw * sum;
    }
    if (!a.coarseSrc) return d;
    const int acx = px / 2, acy = py / 2, bcx = qx / 2, bcy = qy / 2;
    for (std::size_t i = 0; i < coarse->g.size(); ++i) {
      const int ox = coarse->dx[i], oy = coarse->dy[i];
      const double gw = coarse->g[i] * w(qx + 2 * ox, qy + 2 * oy);
      const double e = a.coarseSrc->at(acx + ox, acy + oy) - b.coarseSrc->at(bcx + ox, bcy + oy);
      const double f = a.coarseFiltered->at(acx + ox, acy + oy) - b.coarseFiltered->at(bcx + ox, bcy + oy);
      d += gw * (e * e + f * f);
    }
    return d;
  }
};

// Hertzmann §3.4: A's luminance (and A′'s, by the same map) shifted and
// scaled to B's mean and standard deviation.
void remapLuminance(Plane& a, Plane& aPrime, const Plane& b) {
  const auto stats = [](const Plane& p) {
    double s = 0, s2 = 0;
    for (float x : p.v) s += x, s2 += double(x) * x;
    const double n = double(p.v.size()), mean = s / n;
    return std::pair{mean, std::sqrt(std::max(0.0, s2 / n - mean * mean))};
  };
  const auto [ma, sa] = stats(a);
  const auto [mb, sb] = stats(b);
  const double scale = sa > 1e-6 ? sb / sa : 1;
  for (Plane* p : {&a, &aPrime})
    for (float& x : p->v) x = float((x - ma) * scale + mb);
}

std::vector<Plane> planes(const std::vector<FloatImage>& pyramid) {
  std::vector<Plane> out;
  for (const FloatImage& im : pyramid) out.push_back(planeOf(im));
  return out;
}

FloatImage floatPlane(const std::vector<float>& v, int w, int h) {
  FloatImage im(w, h, 1);
  im.data = v;
  return im;
}

}  // namespace

void validate(const AnalogyParameters& p) {
  if (p.levels < 0 || p.levels > 12) throw ParameterError("analogy levels: " + std::to_string(p.levels) + " (must be 0 (automatic) or 1..12)");
  if (p.neighbourhood < 3 || p.neighbourhood > 11 || p.neighbourhood % 2 == 0)
    throw ParameterError("analogy neighbourhood: " + std::to_string(p.neighbourhood) + " (must be odd, 3..11)");
  if (!(p.kappa >= 0 && p.kappa <= 1000))
    throw ParameterError("analogy kappa: " + detail::numberText(p.kappa) + " (must be in [0, 1000])");
  if (!(p.distanceFloor >= 0 && p.distanceFloor <= 1))
    throw ParameterError("analogy distance floor: " + detail::numberText(p.distanceFloor) + " (must be in [0, 1])");
  if (p.pcaDimensions < 0 || p.pcaDimensions > 64)
    throw ParameterError("analogy PCA dimensions: " + std::to_string(p.pcaDimensions) + " (must be in 0..64)");
  if (p.annCandidates < 1 || p.annCandidates > 32)
    throw ParameterError("analogy ANN candidates: " + std::to_string(p.annCandidates) + " (must be in 1..32)");
  if (p.annStride < 1 || p.annStride > 4)
    throw ParameterError("analogy ANN stride: " + std::to_string(p.annStride) + " (must be in 1..4)");
  if (!(p.annEpsilon >= 0 && p.annEpsilon <= 100))
    throw ParameterError("analogy ANN epsilon: " + detail::numberText(p.annEpsilon) + " (must be in [0, 100])");
}

AnalogyResult imageAnalogy(const FloatImage& a, const FloatImage& aPrime, const FloatImage& b,
                           const AnalogyParameters& params, const FeatureGuide* guide,
                           const std::function<bool(double)>* progress) {
  validate(params);
  for (const auto& [im, name] : {std::pair{&a, "A"}, {&aPrime, "A'"}, {&b, "B"}})
    if (im->empty() || (im->channels != 1 && im->channels != 3) ||
        im->data.size() != std::size_t(im->width) * std::size_t(im->height) * std::size_t(im->channels))
      throw ParameterError(std::string("analogy: image ") + name + " is empty or not 1 or 3 channels");
  if (a.width != aPrime.width || a.height != aPrime.height)
    throw ParameterError("analogy: A is " + std::to_string(a.width) + " x " + std::to_string(a.height) + " but A' is " +
                         std::to_string(aPrime.width) + " x " + std::to_string(aPrime.height) + " (must be equal)");
  const std::size_t bPixels = std::size_t(b.width) * std::size_t(b.height);
  const bool guided = guide && !guide->v.empty();
  if (guide && (guide->v.size() != (guided ? bPixels : 0) || guide->kappa.size() != guide->v.size()))
    throw ParameterError("analogy: the feature guide has " + std::to_string(guide->v.size()) + " and " +
                         std::to_string(guide->kappa.size()) + " values for B's " + std::to_string(bPixels) + " pixels");
  const int smallest = std::min(maximumLevels(a.width, a.height), maximumLevels(b.width, b.height));
  if (params.levels > smallest)
    throw ParameterError("analogy levels: " + std::to_string(params.levels) + " (must be <= " + std::to_string(smallest) +
                         " for these image sizes: 1 + log2 of the shorter side)");
  const int levels = params.levels > 0 ? params.levels
                                       : std::min(automaticLevels(a.width, a.height), automaticLevels(b.width, b.height));

  Plane aFine = planeOf(a), apFine = planeOf(aPrime);
  const Plane bFine = planeOf(b);
  if (params.remapLuminance) remapLuminance(aFine, apFine, bFine);
  const std::vector<Plane> A = planes(gaussianPyramid(floatPlane(aFine.v, a.width, a.height), levels));
  const std::vector<Plane> Ap = planes(gaussianPyramid(floatPlane(apFine.v, a.width, a.height), levels));
  const std::vector<Plane> B = planes(gaussianPyramid(floatPlane(bFine.v, b.width, b.height), levels));
  std::vector<Plane> V, K;
  if (guided) {
    V = planes(gaussianPyramid(floatPlane(guide->v, b.width, b.height), levels));
    K = planes(gaussianPyramid(floatPlane(guide->kappa, b.width, b.height), levels));
  }

  const Window fine = makeWindow(params.neighbourhood), coarse = makeWindow(3);
  AnalogyResult result;
  result.stats.levels = levels;
  double total = 0, done = 0;
  for (const Plane& p : B) total += double(p.v.size());
  std::vector<std::int32_t> coarserSource;
  Plane coarserBp;
  for (int k = levels - 1; k >= 0; --k) {
    const auto start = std::chrono::steady_clock::now();
    const Plane &Ak = A[std::size_t(k)], &Apk = Ap[std::size_t(k)], &Bk = B[std::size_t(k)];
    const bool hasCoarse = k + 1 < levels;
    Plane Bp{Bk.w, Bk.h, std::vector<float>(Bk.v.size(), 0.0f)};
    Matcher m;
    m.a = {&Ak, &Apk, hasCoarse ? &A[std::size_t(k) + 1] : nullptr, hasCoarse ? &Ap[std::size_t(k) + 1] : nullptr};
    m.b = {&Bk, &Bp, hasCoarse ? &B[std::size_t(k) + 1] : nullptr, hasCoarse ? &coarserBp : nullptr};
    m.fine = &fine;
    m.coarse = &coarse;
    m.weight = guided ? &V[std::size_t(k)] : nullptr;
    m.floor = params.distanceFloor;

    // The approximate candidates of every pixel of the level, on all threads.
    const int dims = annDims(fine, hasCoarse);
    const std::size_t aCount = Ak.v.size();
    const std::size_t sampleStep = std::max<std::size_t>(1, aCount / 20000);
    std::vector<float> sample;
    std::vector<float> f(static_cast<std::size_t>(dims));
    for (std::size_t i = 0; i < aCount; i += sampleStep) {
      annFeature(m.a, fine, coarse, int(i % std::size_t(Ak.w)), int(i / std::size_t(Ak.w)), f.data());
      sample.insert(sample.end(), f.begin(), f.end());
    }
    const Pca pca = synthesis_detail::fitPca(sample, dims, params.pcaDimensions);
    const int reduced = pca.outputDims;
    std::vector<float> points(aCount * std::size_t(reduced));
    detail::parallelFor(std::size_t(Ak.h), 4, [&](std::size_t y) {
      std::vector<float> in(static_cast<std::size_t>(dims));
      for (int x = 0; x < Ak.w; ++x) {
        annFeature(m.a, fine, coarse, x, int(y), in.data());
        pca.project(in.data(), &points[(y * std::size_t(Ak.w) + std::size_t(x)) * std::size_t(reduced)]);
      }
    });
    // Equal features are kept once (the first in scan-line order): a blank
    // background makes thousands of equal points, which a kd-tree cannot
    // split, so every query landing there would scan them all.
    std::vector<std::int32_t> pixelOf;
    {
      std::vector<float> unique;
      std::unordered_map<std::uint64_t, std::vector<std::int32_t>> seen;
      const std::size_t d = std::size_t(reduced);
      for (std::size_t i = 0; i < aCount; ++i) {
        const float* f0 = &points[i * d];
        std::uint64_t h = 1469598103934665603ull;
        for (std::size_t c = 0; c < d; ++c) {
          std::uint32_t bits;
          std::memcpy(&bits, &f0[c], sizeof bits);
          h = (h ^ bits) * 1099511628211ull;
        }
        std::vector<std::int32_t>& bucket = seen[h];
        bool duplicate = false;
        for (std::int32_t u : bucket)
          if (std::equal(f0, f0 + d, &unique[std::size_t(u) * d])) {
            duplicate = true;
            break;
          }
        if (duplicate) continue;
        bucket.push_back(std::int32_t(pixelOf.size()));
        pixelOf.push_back(std::int32_t(i));
        unique.insert(unique.end(), f0, f0 + d);
      }
      points = std::move(unique);
    }
    const FeatureIndex index(std::move(points), reduced);
    // Queried at every `stride`-th pixel in x and y; the pixels between take
    // the candidates of the query point at or before them, shifted by their
    // offset from it (the neighbour's match continued, as coherence does).
    const int kNear = params.annCandidates, stride = params.annStride;
    const int gw = (Bk.w + stride - 1) / stride, gh = (Bk.h + stride - 1) / stride;
    std::vector<std::int32_t> near(std::size_t(gw) * std::size_t(gh) * std::size_t(kNear), -1);
    detail::parallelFor(std::size_t(gh), 2, [&](std::size_t gy) {
      std::vector<float> in(static_cast<std::size_t>(dims)), q(static_cast<std::size_t>(reduced));
      for (int gx = 0; gx < gw; ++gx) {
        annFeature(m.b, fine, coarse, gx * stride, int(gy) * stride, in.data());
        pca.project(in.data(), q.data());
        std::int32_t* found = &near[(gy * std::size_t(gw) + std::size_t(gx)) * std::size_t(kNear)];
        const int n = index.nearest(q.data(), kNear, float(params.annEpsilon), found);
        for (int c = 0; c < n; ++c) found[c] = pixelOf[std::size_t(found[c])];
      }
    });

    // Scan-line order: each pixel chooses between its best approximate
    // candidate and its coherence candidate.
    std::vector<std::int32_t> source(Bk.v.size(), 0);
    std::size_t coherent = 0;
    const double levelFactor = std::ldexp(1.0, -k);
    std::vector<std::int32_t> seen;
    for (int y = 0; y < Bk.h; ++y) {
      for (int x = 0; x < Bk.w; ++x) {
        const std::size_t qi = std::size_t(y) * std::size_t(Bk.w) + std::size_t(x);
        double dApp = std::numeric_limits<double>::infinity();
        std::int32_t pApp = 0;
        const int gx = x / stride, gy = y / stride, ox = x - gx * stride, oy = y - gy * stride;
        for (int c = 0; c < kNear; ++c) {
          const std::int32_t p = near[(std::size_t(gy) * std::size_t(gw) + std::size_t(gx)) * std::size_t(kNear) + std::size_t(c)];
          if (p < 0) continue;
          const int px = std::min(p % Ak.w + ox, Ak.w - 1), py = std::min(p / Ak.w + oy, Ak.h - 1);
          const double d = m.distance(px, py, x, y);
          if (d < dApp) dApp = d, pApp = py * Ak.w + px;
        }
        double dCoh = std::numeric_limits<double>::infinity();
        std::int32_t pCoh = -1;
        seen.clear();
        for (std::size_t i = 0; i < fine.g.size(); ++i) {
          if (!fine.causal[i]) continue;
          const int rx = x + fine.dx[i], ry = y + fine.dy[i];
          if (!Bk.inside(rx, ry)) continue;
          const std::int32_t s = source[std::size_t(ry) * std::size_t(Bk.w) + std::size_t(rx)];
          const int sx = s % Ak.w - fine.dx[i], sy = s / Ak.w - fine.dy[i];
          if (!Ak.inside(sx, sy)) continue;
          const std::int32_t p = sy * Ak.w + sx;
          if (std::find(seen.begin(), seen.end(), p) != seen.end()) continue;
          seen.push_back(p);
          const double d = m.distance(sx, sy, x, y);
          if (d < dCoh) dCoh = d, pCoh = p;
        }
        const double kappa = guided ? K[std::size_t(k)].v[qi] : params.kappa;
        const bool takeCoherent = pCoh >= 0 && dCoh <= dApp * (1 + levelFactor * kappa);
        const std::int32_t chosen = takeCoherent ? pCoh : pApp;
        coherent += takeCoherent;
        source[qi] = chosen;
        Bp.v[qi] = Apk.v[std::size_t(chosen)];
      }
      done += Bk.w;
      if (progress && *progress && !(*progress)(done / total)) {
        result.stats.cancelled = true;
        return result;
      }
    }
    result.stats.levelMs.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (k == 0) {
      result.stats.coherent = coherent;
      result.stats.approximate = source.size() - coherent;
    }
    coarserSource = std::move(source);
    coarserBp = std::move(Bp);
  }

  // B′ at the finest level: A′'s own samples at the chosen sources.
  const int channels = params.mode == ColourMode::Colour ? aPrime.channels : 1;
  const FloatImage& from = params.mode == ColourMode::Colour ? aPrime : luminanceOf(aPrime);
  FloatImage out(b.width, b.height, channels);
  for (std::size_t q = 0; q < coarserSource.size(); ++q)
    for (int c = 0; c < channels; ++c)
      out.data[q * std::size_t(channels) + std::size_t(c)] =
          from.data[std::size_t(coarserSource[q]) * std::size_t(from.channels) + std::size_t(c)];
  result.bPrime = std::move(out);
  result.source = std::move(coarserSource);
  return result;
}

}  // namespace photic

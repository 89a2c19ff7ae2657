// Paper height fields (SPEC §5.6: "paper is a height field, procedural or
// from an image"), their sampling and the paper background image.
#include "photic/style/paper.h"

#include <algorithm>
#include <cmath>

#include "../core/number_text.h"
#include "../core/parallel.h"
#include "noise.h"
#include "photic/core/error.h"
#include "style_util.h"

namespace photic {

namespace {

using detail::numberText;
using namespace style_detail;

constexpr double kPi = 3.14159265358979323846;

// Maps the 0.5th and 99.5th percentiles of v to 0 and 1 and clamps, so a
// few outlying texels (dust on a scan, a fibre crossing) do not squash the
// rest of the grain into a narrow band.
void normalise(std::vector<float>& v) {
  if (v.empty()) return;
  std::vector<float> sorted = v;
  const std::size_t lo = sorted.size() / 200, hi = sorted.size() - 1 - sorted.size() / 200;
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(lo), sorted.end());
  const float a = sorted[lo];
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(hi), sorted.end());
  const float b = sorted[hi];
  for (float& x : v) x = b > a ? std::clamp((x - a) / (b - a), 0.0f, 1.0f) : 1.0f;
}

// Fibres: thin ridges (or, one in three, grooves) along gently curving
// paths, stamped with a Gaussian profile and wrapped round the tile; each
// texel keeps the strongest fibre over it.
void addFibres(std::vector<float>& field, int n, double perThousand, std::uint64_t seed) {
  const auto count = std::int64_t(perThousand * double(n) * double(n) / 1000.0);
  std::vector<float> fibre(field.size(), 0.0f);
  for (std::int64_t f = 0; f < count; ++f) {
    const std::uint64_t fs = hashOf(seed, f);
    Vec2 p{hash01(fs, 0) * n, hash01(fs, 1) * n};
    double angle = hash01(fs, 2) * 2 * kPi;
    const double length = 8 + 32 * hash01(fs, 3), bend = (hash01(fs, 4) - 0.5) * 0.08;
    const double amplitude = (hash01(fs, 5) < 1.0 / 3 ? -0.6 : 1.0) * (0.5 + 0.5 * hash01(fs, 6));
    for (double s = 0; s < length; s += 0.5) {
      const double taper = std::sin(kPi * s / length);
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
          const int x = int(std::floor(p.x)) + dx, y = int(std::floor(p.y)) + dy;
          const double d2 = (x + 0.5 - p.x) * (x + 0.5 - p.x) + (y + 0.5 - p.y) * (y + 0.5 - p.y);
          const double v = amplitude * taper * std::exp(-d2 / (2 * 0.45 * 0.45));
          float& cell = fibre[std::size_t(((y % n) + n) % n) * std::size_t(n) + std::size_t(((x % n) + n) % n)];
          if (std::abs(v) > std::abs(cell)) cell = float(v);
        }
      angle += bend;
      p = p + Vec2{0.5 * std::cos(angle), 0.5 * std::sin(angle)};
    }
  }
  for (std::size_t i = 0; i < field.size(); ++i) field[i] += 0.35f * fibre[i];
}

Paper withHeights(int width, int height, std::vector<float> heights, double roughness, double grainShading) {
  Paper paper;
  paper.width = width;
  paper.height = height;
  paper.heights = std::move(heights);
  for (float& h : paper.heights) h = float(1 - roughness * (1 - double(h)));
  paper.grainShading = grainShading;
  return paper;
}

}  // namespace

PaperParameters paperParameters(const std::string& kind) {
  if (kind == "smooth") return {0.3, 1.0, 0.5, 512};
  if (kind == "medium") return {0.6, 1.5, 1.0, 512};
  if (kind == "rough") return {1.0, 2.0, 1.5, 512};
  throw ParameterError("paper kind: unknown '" + kind + "' (expected one of smooth, medium, rough)");
}

Paper proceduralPaper(const PaperParameters& params, std::uint64_t seed) {
  if (!(params.roughness >= 0 && params.roughness <= 1))
    throw ParameterError("paper roughness: " + numberText(params.roughness) + " (must be in [0, 1])");
  if (!(params.grain > 0 && params.grain <= 64))
    throw ParameterError("paper grain: " + numberText(params.grain) + " (must be in (0, 64] texels)");
  if (!(params.fibres >= 0 && params.fibres <= 100))
    throw ParameterError("paper fibres: " + numberText(params.fibres) + " (must be in [0, 100] per 1000 texels)");
  if (params.size < 8 || params.size > 4096)
    throw ParameterError("paper size: " + std::to_string(params.size) + " (must be in [8, 4096])");
  const int n = params.size;
  // Octaves of the tooth (cells grain · 2^k), a domain warp so the bumps are
  // not lattice-shaped, and streaks stretched along x (the felt's
  // direction, as in laid and mould-made papers).
  constexpr double kAmplitude[] = {1.0, 0.7, 0.35, 0.15};
  const auto periodOf = [&](double cell) { return std::max<std::int64_t>(1, std::llround(n / cell)); };
  const std::int64_t warpPeriod = periodOf(params.grain * 6), streakX = periodOf(params.grain * 12),
                     streakY = periodOf(params.grain * 1.5);
  const PeriodicValueNoise warpX(hashOf(seed, 10), warpPeriod, warpPeriod), warpY(hashOf(seed, 11), warpPeriod, warpPeriod);
  const PeriodicValueNoise streaks(hashOf(seed, 12), streakX, streakY);
  std::vector<PeriodicValueNoise> octaves;
  double frequency[4];
  for (int k = 0; k < 4; ++k) {
    // A whole number of lattice cells per tile, so the octave wraps.
    const std::int64_t period = periodOf(params.grain * double(1 << k));
    octaves.emplace_back(hashOf(seed, k), period, period);
    frequency[k] = double(period) / n;
  }
  std::vector<float> field(std::size_t(n) * std::size_t(n));
  detail::parallelFor(std::size_t(n), 8, [&](std::size_t row) {
    const double y = double(row) + 0.5;
    for (int column = 0; column < n; ++column) {
      const double x = column + 0.5;
      const double wf = double(warpPeriod) / n;
      const double wx = x + params.grain * 2 * (warpX(x * wf, y * wf) - 0.5);
      const double wy = y + params.grain * 2 * (warpY(x * wf, y * wf) - 0.5);
      double sum = 0;
      for (int k = 0; k < 4; ++k)
        sum += kAmplitude[k] * octaves[std::size_t(k)](wx * frequency[k], wy * frequency[k]);
      const double streak = streaks(wx * double(streakX) / n, wy * double(streakY) / n);
      field[row * std::size_t(n) + std::size_t(column)] = float(sum + 0.45 * streak);
    }
  });
  normalise(field);
  addFibres(field, n, params.fibres, hashOf(seed, 1000));
  normalise(field);
  // Paper is mostly plateau with pits, not symmetric bumps: skew the
  // heights up (the median goes from about 0.5 to 0.6).
  for (float& h : field) h = std::pow(h, 0.7f);
  return withHeights(n, n, std::move(field), params.roughness, 0.03 + 0.05 * params.roughness);
}

Paper proceduralPaper(const std::string& kind, std::uint64_t seed) {
  return proceduralPaper(paperParameters(kind), seed);
}

Paper paperFromImage(const RasterImage& image, double roughness) {
  if (image.width < 1 || image.height < 1)
    throw ParameterError("paper image: size " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                         " (must be at least 1 x 1)");
  const std::size_t count = std::size_t(image.width) * std::size_t(image.height);
  if (image.rgba.size() != 4 * count)
    throw ParameterError("paper image: " + std::to_string(image.rgba.size()) + " bytes for " +
                         std::to_string(image.width) + " x " + std::to_string(image.height) + " (expected " +
                         std::to_string(4 * count) + ")");
  if (!(roughness >= 0 && roughness <= 1))
    throw ParameterError("paper roughness: " + numberText(roughness) + " (must be in [0, 1])");
  std::vector<float> field(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* p = &image.rgba[4 * i];
    field[i] = float((0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0);
  }
  normalise(field);
  return withHeights(image.width, image.height, std::move(field), roughness, 0.03 + 0.05 * roughness);
}

double paperHeight(const Paper& paper, double x, double y) {
  if (paper.width < 1 || paper.height < 1 || paper.heights.empty()) return 1;
  if (!std::isfinite(x) || !std::isfinite(y)) return 1;
  // Far coordinates wrap first, so the texel index fits an integer.
  if (!(std::abs(x) < 1e15)) x = std::fmod(x, double(paper.width));
  if (!(std::abs(y) < 1e15)) y = std::fmod(y, double(paper.height));
  const double fx = std::floor(x), fy = std::floor(y);
  const auto wrap = [](std::int64_t k, int n) { return std::size_t(((k % n) + n) % n); };
  const std::size_t x0 = wrap(std::int64_t(fx), paper.width), x1 = wrap(std::int64_t(fx) + 1, paper.width);
  const std::size_t y0 = wrap(std::int64_t(fy), paper.height), y1 = wrap(std::int64_t(fy) + 1, paper.height);
  const std::size_t w = std::size_t(paper.width);
  const double u = x - fx, v = y - fy;
  const double top = lerp(paper.heights[y0 * w + x0], paper.heights[y0 * w + x1], u);
  const double bottom = lerp(paper.heights[y1 * w + x0], paper.heights[y1 * w + x1], u);
  return lerp(top, bottom, v);
}

double paperHeightAtPixel(const Paper& paper, int px, int py, double scale) {
  return paperHeight(paper, (px + 0.5) / scale - 0.5, (py + 0.5) / scale - 0.5);
}

RasterImage paperImage(const Paper& paper, int width, int height, double scale) {
  validatePaper(paper);
  checkImageSize("paper image", width, height);
  if (!(scale > 0 && std::isfinite(scale)))
    throw ParameterError("paper image scale: " + numberText(scale) + " (must be > 0 and finite)");
  RasterImage out;
  out.width = width;
  out.height = height;
  out.rgba.resize(std::size_t(width) * std::size_t(height) * 4);
  detail::parallelFor(std::size_t(height), 16, [&](std::size_t y) {
    for (int x = 0; x < width; ++x) {
      const double shade = 1 - paper.grainShading * (1 - paperHeightAtPixel(paper, x, int(y), scale));
      std::uint8_t* p = &out.rgba[(y * std::size_t(width) + std::size_t(x)) * 4];
      p[0] = toByte(paper.reflectance.x * shade);
      p[1] = toByte(paper.reflectance.y * shade);
      p[2] = toByte(paper.reflectance.z * shade);
      p[3] = 255;
    }
  });
  return out;
}

void validatePaper(const Paper& paper, const std::string& what) {
  if (paper.width < 1 || paper.height < 1)
    throw ParameterError(what + ": size " + std::to_string(paper.width) + " x " + std::to_string(paper.height) +
                         " (must be at least 1 x 1)");
  if (paper.heights.size() != std::size_t(paper.width) * std::size_t(paper.height))
    throw ParameterError(what + ": " + std::to_string(paper.heights.size()) + " heights for " +
                         std::to_string(paper.width) + " x " + std::to_string(paper.height) + " texels");
  for (float h : paper.heights)
    if (!(h >= 0 && h <= 1)) throw ParameterError(what + ": height " + numberText(h) + " (must be in [0, 1])");
  for (double c : {paper.reflectance.x, paper.reflectance.y, paper.reflectance.z})
    if (!(c >= 0 && c <= 1)) throw ParameterError(what + " reflectance: " + numberText(c) + " (must be in [0, 1])");
  if (!(paper.grainShading >= 0 && paper.grainShading <= 1))
    throw ParameterError(what + " grainShading: " + numberText(paper.grainShading) + " (must be in [0, 1])");
}

}  // namespace photic

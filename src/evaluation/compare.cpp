#include "photic/evaluation/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "photic/core/error.h"
#include "photic/output/writers.h"  // readPng (compareFiles)

namespace photic {

namespace {
std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }
}  // namespace

std::size_t LineMask::count() const { return static_cast<std::size_t>(std::count(line.begin(), line.end(), 1)); }

LineMask lineMask(const RasterImage& image, const LineRule& rule) {
  LineMask mask;
  mask.width = image.width;
  mask.height = image.height;
  const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
  if (image.width < 0 || image.height < 0 || image.rgba.size() != pixels * 4)
    throw ParameterError("lineMask: " + sizeText(image.width, image.height) + " image holds " +
                         std::to_string(image.rgba.size()) + " bytes instead of width * height * 4");
  mask.line.assign(pixels, 0);
  for (std::size_t i = 0; i < pixels; ++i)
    if (image.rgba[i * 4 + 3] != 255) {
      mask.byAlpha = true;
      break;
    }
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint8_t* p = image.rgba.data() + i * 4;
    bool line;
    if (mask.byAlpha) {
      line = p[3] / 255.0 > rule.alphaThreshold;
    } else {
      // Luma of the stored (gamma-encoded) values: what a reader of the PNG
      // sees as dark, independent of any colour management.
      const double luma = (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
      line = luma < rule.luminanceThreshold;
    }
    mask.line[i] = line ? 1 : 0;
  }
  return mask;
}

namespace {

// Lower envelope of the parabolas y = (x - q)^2 + f[q] over the samples with a
// finite f, evaluated at every integer x in [0, n). The breakpoints between
// consecutive parabolas are kept as exact fractions num/den (den > 0; den == 0
// stands for minus infinity), so no rounding can pick the wrong parabola.
// Magnitudes stay below 2^51 for images up to 65536 pixels a side.
class Envelope {
 public:
  void run(const std::int64_t* f, int n, std::int64_t* out) {
    apex_.resize(n);
    num_.resize(n);
    den_.resize(n);
    int k = -1;
    for (int q = 0; q < n; ++q) {
      if (f[q] == kNoLinePixel) continue;
      std::int64_t sNum = 0, sDen = 0;
      while (k >= 0) {
        const std::int64_t v = apex_[k];
        sNum = (f[q] + std::int64_t{q} * q) - (f[v] + v * v);
        sDen = 2 * (q - v);
        // The newest parabola on the stack is hidden if the new one already
        // undercuts it where it would have begun to be the lowest.
        if (den_[k] != 0 && sNum * den_[k] <= num_[k] * sDen) --k;
        else break;
      }
      ++k;
      apex_[k] = q;
      num_[k] = k == 0 ? 0 : sNum;
      den_[k] = k == 0 ? 0 : sDen;
    }
    if (k < 0) {
      std::fill(out, out + n, kNoLinePixel);
      return;
    }
    int j = 0;
    for (int x = 0; x < n; ++x) {
      while (j < k && std::int64_t{x} * den_[j + 1] > num_[j + 1]) ++j;
      const std::int64_t dx = x - apex_[j];
      out[x] = dx * dx + f[apex_[j]];
    }
  }

 private:
  std::vector<std::int64_t> apex_, num_, den_;
};

int roundedDistance(std::int64_t d2) {
  // round(sqrt(d2)) exactly: r is the largest integer with r - 1/2 <= sqrt(d2).
  // A square root of an integer is never exactly halfway, so there are no ties.
  std::int64_t r = std::llround(std::sqrt(static_cast<double>(d2)));
  while ((2 * r + 1) * (2 * r + 1) <= 4 * d2) ++r;
  while (r > 0 && (2 * r - 1) * (2 * r - 1) > 4 * d2) --r;
  return static_cast<int>(std::min<std::int64_t>(r, std::numeric_limits<int>::max()));
}

std::string ruleText(bool byAlpha, const LineRule& rule) {
  char buf[64];
  if (byAlpha) std::snprintf(buf, sizeof buf, "opaque pixels (alpha > %g)", rule.alphaThreshold);
  else std::snprintf(buf, sizeof buf, "dark pixels (luminance < %g)", rule.luminanceThreshold);
  return buf;
}

}  // namespace

std::vector<std::int64_t> squaredDistanceTransform(const LineMask& mask) {
  const int w = mask.width, h = mask.height;
  const std::size_t pixels = static_cast<std::size_t>(w) * h;
  std::vector<std::int64_t> out(pixels);
  if (pixels == 0) return out;
  Envelope envelope;
  // Pass 1, down every column: squared distance to the nearest line pixel of
  // the same column. Columns are gathered into a buffer for cache locality.
  std::vector<std::int64_t> f(h), g(h);
  for (int x = 0; x < w; ++x) {
    for (int y = 0; y < h; ++y) f[y] = mask.line[static_cast<std::size_t>(y) * w + x] ? 0 : kNoLinePixel;
    envelope.run(f.data(), h, g.data());
    for (int y = 0; y < h; ++y) out[static_cast<std::size_t>(y) * w + x] = g[y];
  }
  // Pass 2, along every row: the column results are the parabola heights.
  std::vector<std::int64_t> row(w);
  for (int y = 0; y < h; ++y) {
    std::int64_t* r = out.data() + static_cast<std::size_t>(y) * w;
    std::copy(r, r + w, row.begin());
    envelope.run(row.data(), w, r);
  }
  return out;
}

DirectedDistances directedDistances(const LineMask& from, const LineMask& to, int maxBin) {
  if (from.width != to.width || from.height != to.height)
    throw ParameterError("directedDistances: masks of different sizes (" + sizeText(from.width, from.height) +
                         " and " + sizeText(to.width, to.height) + ")");
  if (maxBin < 1) throw ParameterError("directedDistances: maxBin must be >= 1 (got " + std::to_string(maxBin) + ")");
  DirectedDistances d;
  d.linePixels = from.count();
  d.targetPixels = to.count();
  d.histogram.assign(static_cast<std::size_t>(maxBin) + 1, 0);
  if (!d.defined()) return d;

  const std::vector<std::int64_t> dt = squaredDistanceTransform(to);
  std::array<std::size_t, kWithinRadii.size()> inside{};
  double sum = 0;
  for (std::size_t i = 0; i < from.line.size(); ++i) {
    if (!from.line[i]) continue;
    const std::int64_t d2 = dt[i];
    ++d.histogram[std::min(roundedDistance(d2), maxBin)];
    // "Within r" compares the exact distance, so a diagonal neighbour (sqrt 2)
    // is within 2 px but not within 1 px.
    for (std::size_t k = 0; k < kWithinRadii.size(); ++k)
      if (d2 <= std::int64_t{kWithinRadii[k]} * kWithinRadii[k]) ++inside[k];
    sum += std::sqrt(static_cast<double>(d2));
  }
  const double n = static_cast<double>(d.linePixels);
  for (std::size_t k = 0; k < kWithinRadii.size(); ++k) d.within[k] = 100.0 * static_cast<double>(inside[k]) / n;
  d.meanDistance = sum / n;
  return d;
}

Comparison compareDrawings(const RasterImage& a, const std::string& nameA, const RasterImage& b,
                           const std::string& nameB, const CompareOptions& options) {
  const LineRule& rule = options.rule;
  if (!(rule.luminanceThreshold > 0 && rule.luminanceThreshold <= 1))
    throw ParameterError("luminance threshold must be in (0, 1] (got " + std::to_string(rule.luminanceThreshold) + ")");
  if (!(rule.alphaThreshold >= 0 && rule.alphaThreshold < 1))
    throw ParameterError("alpha threshold must be in [0, 1) (got " + std::to_string(rule.alphaThreshold) + ")");
  if (options.maxBin < 1 || options.maxBin > 100000)
    throw ParameterError("histogram maximum bin must be in [1, 100000] (got " + std::to_string(options.maxBin) + ")");
  if (a.width != b.width || a.height != b.height)
    throw InputError(nameA + " and " + nameB + ": different image sizes (" + sizeText(a.width, a.height) + " and " +
                     sizeText(b.width, b.height) + "); registered drawings must have the same size");

  Comparison c;
  c.nameA = nameA;
  c.nameB = nameB;
  c.width = a.width;
  c.height = a.height;
  c.maxBin = options.maxBin;
  c.rule = rule;
  const LineMask ma = lineMask(a, rule), mb = lineMask(b, rule);
  c.aByAlpha = ma.byAlpha;
  c.bByAlpha = mb.byAlpha;
  c.aToB = directedDistances(ma, mb, options.maxBin);
  c.bToA = directedDistances(mb, ma, options.maxBin);
  return c;
}

Comparison compareFiles(const std::string& pathA, const std::string& pathB, const CompareOptions& options) {
  const RasterImage a = readPng(pathA);
  const RasterImage b = readPng(pathB);
  return compareDrawings(a, pathA, b, pathB, options);
}

std::string comparisonJson(const Comparison& c) {
  using ojson = nlohmann::ordered_json;
  auto direction = [](const DirectedDistances& d) {
    ojson within = ojson::object();
    for (std::size_t k = 0; k < kWithinRadii.size(); ++k)
      within[std::to_string(kWithinRadii[k])] = d.within[k] ? ojson(*d.within[k]) : ojson(nullptr);
    ojson j = ojson::object();
    j["within"] = within;
    j["histogram"] = d.histogram;
    j["line_pixels"] = d.linePixels;
    j["target_line_pixels"] = d.targetPixels;
    j["mean_distance"] = d.meanDistance ? ojson(*d.meanDistance) : ojson(nullptr);
    return j;
  };
  auto drawing = [&](const std::string& name, bool byAlpha, std::size_t pixels) {
    ojson j = ojson::object();
    j["file"] = name;
    j["line_rule"] = byAlpha ? "alpha" : "luminance";
    j["line_pixels"] = pixels;
    return j;
  };
  ojson j = ojson::object();
  j["a_to_b"] = direction(c.aToB);
  j["b_to_a"] = direction(c.bToA);
  j["a"] = drawing(c.nameA, c.aByAlpha, c.aToB.linePixels);
  j["b"] = drawing(c.nameB, c.bByAlpha, c.bToA.linePixels);
  j["width"] = c.width;
  j["height"] = c.height;
  j["luminance_threshold"] = c.rule.luminanceThreshold;
  j["alpha_threshold"] = c.rule.alphaThreshold;
  j["max_bin"] = c.maxBin;
  return j.dump(2) + "\n";
}

std::string comparisonTable(const Comparison& c) {
  std::string t;
  char buf[256];
  t += "A: " + c.nameA + ", line pixels = " + ruleText(c.aByAlpha, c.rule) + "\n";
  t += "B: " + c.nameB + ", line pixels = " + ruleText(c.bByAlpha, c.rule) + "\n";
  t += "image size " + sizeText(c.width, c.height) + "; share of line pixels within r px of the other drawing\n\n";
  std::snprintf(buf, sizeof buf, "%-18s %12s", "direction", "line pixels");
  t += buf;
  for (int r : kWithinRadii) {
    std::snprintf(buf, sizeof buf, " %8s", ("<=" + std::to_string(r) + " px").c_str());
    t += buf;
  }
  t += "\n";
  auto row = [&](const char* label, const DirectedDistances& d) {
    std::snprintf(buf, sizeof buf, "%-18s %12zu", label, d.linePixels);
    t += buf;
    for (const auto& w : d.within) {
      if (w) std::snprintf(buf, sizeof buf, " %7.2f%%", *w);
      else std::snprintf(buf, sizeof buf, " %8s", "n/a");
      t += buf;
    }
    t += "\n";
  };
  row("A -> B (precision)", c.aToB);
  row("B -> A (recall)", c.bToA);
  return t;
}

std::vector<std::string> comparisonWarnings(const Comparison& c) {
  std::vector<std::string> w;
  auto check = [&](const std::string& name, bool byAlpha, std::size_t pixels) {
    if (pixels == 0)
      w.push_back(name + ": no line pixels (no " + ruleText(byAlpha, c.rule) +
                  "); the percentages of both directions are undefined (n/a, null in JSON)");
  };
  check(c.nameA, c.aByAlpha, c.aToB.linePixels);
  check(c.nameB, c.bByAlpha, c.bToA.linePixels);
  return w;
}

}  // namespace photic

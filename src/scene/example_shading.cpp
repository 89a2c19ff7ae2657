// Shading learned from an example in the pipeline (example_shading.h; SPEC
// §6, docs/synthesis.md).
#include "photic/scene/example_shading.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "photic/core/error.h"
#include "photic/output/Drawing.h"
#include "photic/photo/photograph.h"
#include "photic/synthesis/analogy.h"
#include "photic/synthesis/example_source.h"
#include "photic/synthesis/feature_field.h"
#include "photic/synthesis/quilting.h"

namespace photic {

namespace {

double msSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// B′ covers the model only: B's alpha (0 off the model, partial on its
// antialiased rim) carried over, so the drawing's background shows round it
// as it does round a plain shaded render.
RasterImage withAlphaOf(RasterImage image, const RasterImage& b) {
  for (std::size_t i = 3; i < image.rgba.size() && i < b.rgba.size(); i += 4) image.rgba[i] = b.rgba[i];
  return image;
}

// The feature pixels (the visible lines rasterised, Canny edges of B) and
// the maps v and κ of the feature-guided method.
FeatureMaps guideMaps(const FloatImage& B, const std::vector<std::vector<Vec2>>& lines,
                      const SceneShadingExample& example, std::vector<std::uint8_t>& mask) {
  mask.assign(std::size_t(B.width) * std::size_t(B.height), 0);
  if (example.features != ExampleFeatures::Edges) rasterizeFeatureLines(mask, B.width, B.height, lines);
  // The user's own lines, given at a 1024-pixel width, count whatever the source.
  std::vector<std::vector<Vec2>> drawn = example.featureLines;
  for (auto& line : drawn)
    for (Vec2& p : line) p = p * (B.width / 1024.0);
  rasterizeFeatureLines(mask, B.width, B.height, drawn);
  if (example.features != ExampleFeatures::Lines) {
    const std::vector<std::uint8_t> edges = cannyFeaturePoints(B, 0, 0, 1.0);
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] |= edges[i];
  }
  // w is for distances in pixels of a 1024-pixel-wide drawing.
  FeatureFieldParameters f;
  f.w = example.w * 1024.0 / B.width;
  f.sigma = example.sigma;
  f.kappaNear = example.kappaNear;
  f.kappaFar = example.kappaFar;
  return featureMaps(mask, B.width, B.height, f);
}

RasterImage greyImage(int w, int h, const std::function<double(std::size_t)>& value) {
  RasterImage im;
  im.width = w, im.height = h;
  im.rgba.resize(std::size_t(w) * std::size_t(h) * 4);
  for (std::size_t i = 0; i < std::size_t(w) * std::size_t(h); ++i) {
    const auto g = std::uint8_t(std::lround(std::clamp(value(i), 0.0, 1.0) * 255));
    im.rgba[4 * i] = im.rgba[4 * i + 1] = im.rgba[4 * i + 2] = g;
    im.rgba[4 * i + 3] = 255;
  }
  return im;
}

}  // namespace

ExampleMaps exampleFeatureMaps(const RasterImage& b, const std::vector<std::vector<Vec2>>& lines,
                               const SceneShadingExample& example) {
  const FloatImage B = toFloatImage(b, ColourMode::Luminance);
  std::vector<std::uint8_t> mask;
  const FeatureMaps maps = guideMaps(B, lines, example, mask);
  const double span = std::max(1e-9, example.kappaFar - example.kappaNear);
  ExampleMaps out;
  out.features = greyImage(b.width, b.height, [&](std::size_t i) { return mask[i] ? 0.0 : 1.0; });
  out.v = greyImage(b.width, b.height, [&](std::size_t i) { return maps.v[i]; });
  out.kappa = greyImage(b.width, b.height, [&](std::size_t i) { return (maps.kappa[i] - example.kappaNear) / span; });
  return out;
}

ExamplePair readExamplePair(const SceneShadingExample& example) {
  const ColourMode mode = example.colour ? ColourMode::Colour : ColourMode::Luminance;
  ExamplePair pair;
  pair.aPrime = toFloatImage(readPhotograph(example.style), mode);
  if (!example.source.empty()) {
    pair.a = toFloatImage(readPhotograph(example.source), mode);
    if (pair.a.width != pair.aPrime.width || pair.a.height != pair.aPrime.height)
      throw ParameterError("shading example: the source " + example.source + " is " + std::to_string(pair.a.width) +
                           " x " + std::to_string(pair.a.height) + " but the style " + example.style + " is " +
                           std::to_string(pair.aPrime.width) + " x " + std::to_string(pair.aPrime.height) +
                           " (they must be the same size)");
  } else {
    pair.a = exampleSource(pair.aPrime);
  }
  return pair;
}

bool exampleReadsLines(const SceneShadingExample& example) {
  return example.method == ExampleMethod::FeatureGuided && example.features != ExampleFeatures::Edges;
}

std::filesystem::file_time_type exampleFileTime(const std::string& path) {
  std::error_code ec;
  const auto t = path.empty() ? std::filesystem::file_time_type{} : std::filesystem::last_write_time(path, ec);
  return ec ? std::filesystem::file_time_type{} : t;
}

std::shared_ptr<const ExamplePair> ExamplePairCache::get(const SceneShadingExample& example) {
  const Key key{example.style, example.source, example.colour, exampleFileTime(example.style),
                exampleFileTime(example.source)};
  if (key_ != key) {
    pair_ = std::make_shared<const ExamplePair>(readExamplePair(example));
    key_ = key;
  }
  return pair_;
}

std::vector<std::vector<Vec2>> visibleFeatureLines(const Frame& frame, double scale) {
  std::vector<std::vector<Vec2>> out;
  for (const FrameLines& fl : frame.lines) {
    if (!fl.split) continue;
    for (const Polyline2D& p : projectPolylines(fl.split->visible, frame.projector)) {
      std::vector<Vec2> points = p.points;
      for (Vec2& q : points) q = q * scale;
      if (p.closed && !points.empty()) points.push_back(points.front());
      out.push_back(std::move(points));
    }
  }
  if (frame.strokes)
    for (const Stroke& s : frame.strokes->strokes) {
      std::vector<Vec2> points = s.points;
      for (Vec2& q : points) q = q * scale;
      out.push_back(std::move(points));
    }
  return out;
}

RasterImage exampleShading(const RasterImage& b, const std::vector<std::vector<Vec2>>& lines, const ExamplePair& pair,
                           const SceneShadingExample& example, ExampleStats* stats,
                           const std::function<bool(double)>* progress) {
  ExampleStats local;
  ExampleStats& st = stats ? *stats : local;
  st = {};
  st.method = toString(example.method);
  const ColourMode mode = example.colour ? ColourMode::Colour : ColourMode::Luminance;
  const FloatImage B = toFloatImage(b, mode);
  if (example.method == ExampleMethod::Quilting) {
    const auto t = std::chrono::steady_clock::now();
    QuiltingParameters q;
    q.patch = example.patch;
    q.seed = example.seed;
    const FloatImage out = imageQuilting(pair.a, pair.aPrime, B, q);
    st.synthesisMs = msSince(t);
    return withAlphaOf(toRasterImage(out), b);
  }
  AnalogyParameters p;
  p.levels = example.levels;
  p.neighbourhood = example.neighbourhood;
  p.kappa = example.kappa;
  p.mode = mode;
  p.remapLuminance = example.remapLuminance;
  FeatureGuide guide;
  if (example.method == ExampleMethod::FeatureGuided) {
    const auto t = std::chrono::steady_clock::now();
    std::vector<std::uint8_t> mask;
    FeatureMaps maps = guideMaps(B, lines, example, mask);
    for (std::uint8_t m : mask) st.featurePixels += m != 0;
    guide.v = std::move(maps.v);
    guide.kappa = std::move(maps.kappa);
    st.featuresMs = msSince(t);
  }
  const auto t = std::chrono::steady_clock::now();
  const AnalogyResult r =
      imageAnalogy(pair.a, pair.aPrime, B, p, example.method == ExampleMethod::FeatureGuided ? &guide : nullptr, progress);
  st.synthesisMs = msSince(t);
  st.levels = r.stats.levels;
  st.levelMs = r.stats.levelMs;
  st.coherent = r.stats.coherent;
  st.approximate = r.stats.approximate;
  st.cancelled = r.stats.cancelled;
  if (r.stats.cancelled) return {};
  return withAlphaOf(toRasterImage(r.bPrime), b);
}

}  // namespace photic

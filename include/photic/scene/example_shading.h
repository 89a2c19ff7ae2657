// Shading learned from an example (docs/synthesis.md, SPEC §6) in the 3D
// pipeline: B is the scene's shaded render at the output size, the feature
// field comes from the model's own visible lines (projected exactly) and/or
// Canny edges of B, and B′ replaces B as the drawing's underlay, under the
// lines and strokes. The render session runs it as a cached stage
// ("example"); the GUI's preview worker calls the same functions at a
// reduced size.
#pragma once
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "photic/core/RasterImage.h"
#include "photic/core/vec.h"
#include "photic/scene/Scene.h"
#include "photic/scene/frame.h"
#include "photic/synthesis/image.h"

namespace photic {

struct ExampleStats {
  std::string method;
  int levels = 0;
  std::vector<double> levelMs;        // per pyramid level, coarsest first (analogy methods)
  std::size_t coherent = 0, approximate = 0;  // finest-level candidate choices (analogy methods)
  std::size_t featurePixels = 0;      // pixels of B marked as features
  double featuresMs = 0, synthesisMs = 0;
  bool cancelled = false;
};

// A and A′ as the synthesis reads them: A′ from example.style, A from
// example.source or, without one, A′ smoothed (exampleSource). Throws
// InputError naming a file that is missing or no image, ParameterError for
// A and A′ of different sizes.
struct ExamplePair {
  FloatImage a, aPrime;
};
ExamplePair readExamplePair(const SceneShadingExample& example);

// readExamplePair kept while the example's files (paths, modification
// times) and colour mode stay: decoding, and smoothing A from a sourceless
// A′, take hundreds of milliseconds a preview or a re-render need not pay
// again. Safe to call from one thread at a time per cache.
class ExamplePairCache {
 public:
  std::shared_ptr<const ExamplePair> get(const SceneShadingExample& example);

 private:
  struct Key {
    std::string style, source;
    bool colour = true;
    std::filesystem::file_time_type styleTime{}, sourceTime{};
    bool operator==(const Key&) const = default;
  };
  std::optional<Key> key_;
  std::shared_ptr<const ExamplePair> pair_;
};
// A file's modification time, or the epoch for "" or a file that is not there.
std::filesystem::file_time_type exampleFileTime(const std::string& path);

// Whether the example's features read the frame's lines (and so B′ must be
// made again when they change): the feature-guided method without "edges" only.
bool exampleReadsLines(const SceneShadingExample& example);

// The frame's visible lines of every drawn type, in pixels of the frame's
// projector scaled by `scale` (1: the output size).
std::vector<std::vector<Vec2>> visibleFeatureLines(const Frame& frame, double scale = 1);

// The feature-guided method's maps for B, as images of B's size: the
// feature pixels (black on white), v (white = 1) and κ (white = kappaFar,
// black = kappaNear) — to see where the shape and where the style is kept.
struct ExampleMaps {
  RasterImage features, v, kappa;
};
ExampleMaps exampleFeatureMaps(const RasterImage& b, const std::vector<std::vector<Vec2>>& lines,
                               const SceneShadingExample& example);

// B′ for B (RGBA, drawn over white paper where transparent), with B's alpha:
// it covers what B covers (the model). `lines` are the
// feature lines in B's pixels (read when example.features has lines).
// `progress` (optional) gets the fraction done and returns false to cancel:
// the result is then empty and stats->cancelled set.
RasterImage exampleShading(const RasterImage& b, const std::vector<std::vector<Vec2>>& lines, const ExamplePair& pair,
                           const SceneShadingExample& example, ExampleStats* stats = nullptr,
                           const std::function<bool(double)>* progress = nullptr);

}  // namespace photic

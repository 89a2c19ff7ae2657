// from_image/<width>/<source>: edgeChains (docs/photo.md) on a photograph
// resized to 512, 1024 and 2048 px wide, default parameters: grey, blur,
// Canny, linking, smoothing. pencil_sketch_baseline/<width>/<source>:
// cv::pencilSketch (OpenCV's defaults) on the same image in the same run,
// the baseline the issue compares with. Reading and resizing are outside the
// timing. Sources: china.jpg and flower.jpg of Debian's python3-sklearn
// (CC-BY 2.0 Flickr photographs, docs/photo.md), or of the folder
// PHOTIC_PHOTO_DIR names; where they are missing,
// "synthetic", an image made here (shapes, gradients and noise, fixed
// seed). Counters: chains and points per image.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "photic/photo/edges.h"
#include "photic/photo/pencil_sketch.h"
#include "photic/photo/photograph.h"
#include "photic/scene/photo_drawing.h"

using namespace photic;

namespace {

// Where the photographs are: PHOTIC_PHOTO_DIR, or Debian's python3-sklearn.
std::string photoFolder() {
  const char* dir = std::getenv("PHOTIC_PHOTO_DIR");
  return dir ? dir : "/usr/lib/python3/dist-packages/sklearn/datasets/images";
}
constexpr int kWidths[] = {512, 1024, 2048};

// A stand-in photograph at width × (2/3 width): a diagonal gradient, a few
// discs and bars of other greys and colours, and noise of ±6 levels.
RasterImage syntheticPhotograph(int width) {
  const int height = width * 2 / 3;
  RasterImage image;
  image.width = width;
  image.height = height;
  image.rgba.resize(std::size_t(width) * std::size_t(height) * 4);
  std::mt19937 rng(1024);
  std::uniform_real_distribution<double> u(0, 1);
  struct Disc {
    double x, y, r, c[3];
  };
  std::vector<Disc> discs;
  for (int i = 0; i < 24; ++i)
    discs.push_back({u(rng) * width, u(rng) * height, (0.02 + 0.1 * u(rng)) * width, {u(rng), u(rng), u(rng)}});
  std::uniform_int_distribution<int> noise(-6, 6);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double c[3] = {0.3 + 0.5 * x / width, 0.4 + 0.4 * y / height, 0.6};
      for (const Disc& d : discs)
        if (std::hypot(x - d.x, y - d.y) < d.r)
          for (int k = 0; k < 3; ++k) c[k] = d.c[k];
      if ((x / (width / 16)) % 5 == 2 && y > height / 2)  // bars in the lower half
        for (double& v : c) v *= 0.5;
      std::uint8_t* p = image.rgba.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
      for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(std::clamp(int(std::lround(255 * c[k])) + noise(rng), 0, 255));
      p[3] = 255;
    }
  return image;
}

// The photographs found, by source name; the synthetic image when none is.
std::vector<std::string> sources() {
  std::vector<std::string> found;
  for (const char* name : {"china", "flower"})
    if (std::filesystem::is_regular_file(photoFolder() + "/" + name + ".jpg")) found.push_back(name);
  if (found.empty()) found.push_back("synthetic");
  return found;
}

const RasterImage& photograph(const std::string& source, int width) {
  static std::map<std::pair<std::string, int>, RasterImage> cache;
  auto it = cache.find({source, width});
  if (it != cache.end()) return it->second;
  RasterImage image = source == "synthetic"
                          ? syntheticPhotograph(width)
                          : resizePhotograph(readPhotograph(photoFolder() + "/" + source + ".jpg"), width);
  return cache.emplace(std::pair{source, width}, std::move(image)).first->second;
}

void BM_from_image(benchmark::State& state, std::string source, int width) {
  const RasterImage& image = photograph(source, width);
  std::size_t chains = 0, points = 0;
  for (auto _ : state) {
    const std::vector<EdgeChain> c = edgeChains(image);
    chains = c.size();
    points = 0;
    for (const EdgeChain& e : c) points += e.points.size();
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["chains"] = double(chains);
  state.counters["points"] = double(points);
  state.counters["height"] = double(image.height);
}

// The whole photograph-to-pencil drawing (photic-render --from-image): edge
// chains, DBSC bodies (taper, width 2.5 px at 1024), pencil HB on medium
// paper, composed into a Drawing: what the issue compares with pencilSketch.
void BM_from_image_pencil(benchmark::State& state, std::string source, int width) {
  const RasterImage& image = photograph(source, width);
  Scene scene;
  scene.output.width = image.width;
  scene.output.height = image.height;
  scene.style.enabled = true;
  scene.style.medium = Medium::Pencil;
  std::size_t bodies = 0;
  for (auto _ : state) {
    const RenderResult r = drawPhotograph(image, scene, EdgeParameters{});
    bodies = r.style ? r.style->bodies : 0;
    benchmark::DoNotOptimize(r.drawing.layers.data());
  }
  state.counters["bodies"] = double(bodies);
}

void BM_pencil_sketch_baseline(benchmark::State& state, std::string source, int width) {
  const RasterImage& image = photograph(source, width);
  for (auto _ : state) {
    const RasterImage sketch = pencilSketchBaseline(image);
    benchmark::DoNotOptimize(sketch.rgba.data());
  }
  state.counters["height"] = double(image.height);
}

const int registered = [] {
  for (const std::string& source : sources())
    for (int width : kWidths) {
      const std::string label = "/" + std::to_string(width) + "/" + source;
      benchmark::RegisterBenchmark(("from_image" + label).c_str(), BM_from_image, source, width)
          ->Unit(benchmark::kMillisecond)->MinTime(0.3)->Repetitions(5)->ReportAggregatesOnly(true);
      benchmark::RegisterBenchmark(("from_image_pencil" + label).c_str(), BM_from_image_pencil, source, width)
          ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true);
      // Seconds per call at 2048 px: one call per repetition.
      benchmark::RegisterBenchmark(("pencil_sketch_baseline" + label).c_str(), BM_pencil_sketch_baseline, source,
                                   width)
          ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true);
    }
  return 0;
}();

}  // namespace

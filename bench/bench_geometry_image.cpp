// geometry_image/<model>/<N>: the geometry image construction of SPEC §1.6
// (docs/geometry-images.md) on the bundled bunny and nefertiti at N = 256,
// 512 and 1024: disk charts, margins, least-squares conformal maps and the
// resampling, from a Geometry whose topology and normals are computed once
// outside the timing. Run from the repository root. Counters: the charts
// and the texels of their grids.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "photic/geometry/Geometry.h"
#include "photic/mesh/load.h"

using namespace photic;

namespace {

void BM_geometry_image(benchmark::State& state, const std::string& path) {
  const Geometry geometry(loadMesh(path).mesh);
  GeometryImageOptions options;
  options.resolution = int(state.range(0));
  const auto& topology = geometry.topology();
  const auto& faceNormals = geometry.faceNormals();
  const auto& vertexNormals = geometry.vertexNormals();
  GeometryImage image;
  for (auto _ : state) {
    image = geometryImage(geometry.mesh(), topology, faceNormals, vertexNormals, options);
    benchmark::DoNotOptimize(image.charts.data());
  }
  double texels = 0;
  for (const GeometryImageChart& chart : image.charts) texels += double(chart.width) * chart.height;
  state.counters["charts"] = double(image.charts.size());
  state.counters["texels"] = texels;
}

const int registered = [] {
  for (const char* model : {"bunny", "nefertiti"})
    benchmark::RegisterBenchmark((std::string("geometry_image/") + model).c_str(), BM_geometry_image,
                                 std::string("assets/meshes/") + model + ".obj")
        ->Arg(256)
        ->Arg(512)
        ->Arg(1024)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3)
        ->UseRealTime();
  return 0;
}();

}  // namespace

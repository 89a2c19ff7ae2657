// geometry_image/<model>/<N>: the geometry image construction of SPEC §1.6
// (docs/geometry-images.md) on the bundled bunny and nefertiti at N = 256,
// 512 and 1024: disk charts, margins, least-squares conformal maps and the
// resampling, from a Geometry whose topology and normals are computed once
// outside the timing. Run from the repository root. Counters: the charts
// and the texels of their grids.
// grid_pel_frame/<model>/<N>: one frame of geometry-image PELs (the image
// built once, outside the timing), the camera orbiting a degree per frame;
// issue 12's goal: N = 512 within the mesh PEL frame of bunny_s1
// (pel_frame/bunny_s1) in the same run.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "photic/core/Camera.h"
#include "photic/geometry/Geometry.h"
#include "photic/lighting/illumination.h"
#include "photic/lines/extract.h"
#include "photic/lines/pel_geometry_image.h"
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

void BM_grid_pel_frame(benchmark::State& state, const std::string& path) {
  const Geometry geometry(loadMesh(path).mesh);
  const GeometryImage& image = geometry.geometryImage(int(state.range(0)));
  const PreparedLights lights = prepareLights(geometry, LightRig{});
  PelParameters params;
  params.threshold = kDefaultPelThreshold;
  int frame = 0;
  std::size_t vertices = 0;
  for (auto _ : state) {
    const Camera camera = orbitCamera(geometry.boundingCenter(), 20.0 + frame++ % 360, 15.0,
                                      framingDistance(geometry.boundingRadius(), 30.0));
    const LineSet lines = photicExtremumLinesOnGeometryImage(geometry, image, lights, camera, params);
    vertices = lines.vertexCount();
    benchmark::DoNotOptimize(lines.lines.data());
  }
  double texels = 0;
  for (const GeometryImageChart& chart : image.charts) texels += double(chart.width) * chart.height;
  state.counters["texels"] = texels;
  state.counters["line_vertices"] = double(vertices);
}

const int registered = [] {
  for (const char* model : {"bunny", "nefertiti"})
    benchmark::RegisterBenchmark((std::string("grid_pel_frame/") + model).c_str(), BM_grid_pel_frame,
                                 std::string("assets/meshes/") + model + ".obj")
        ->Arg(256)
        ->Arg(512)
        ->Arg(1024)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(0.5)
        ->Repetitions(3)
        ->ReportAggregatesOnly(true)
        ->UseRealTime();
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

// isosurface/sphere/N: marching cubes (SPEC §1.7, docs/volumes.md) on an N³
// sampled sphere field, v = 0.4 N − |x − c| in voxel units with the centre
// off the grid's symmetry planes, at the level 0: a closed surface of about
// 3 N² faces, the size of a CT bone surface at that resolution. The volume is
// made once, outside the timing. Goal: the 256³ extraction well under a
// second on one core. Counters: the mesh's vertices and faces.
// volume_surface/<volume>: what a new isovalue costs before its lines: read
// the file (assets/volumes), extract the surface at the isovalue, clean and
// reorder it, build its Geometry with every precomputed quantity the frame
// reads; then volume_pel_frame/<volume>: one PEL frame on that surface.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include <string>

#include "photic/core/Camera.h"
#include "photic/geometry/Geometry.h"
#include "photic/lighting/illumination.h"
#include "photic/lines/extract.h"
#include "photic/lines/pel.h"
#include "photic/mesh/load.h"
#include "photic/mesh/reorder.h"
#include "photic/volume/isosurface.h"

using namespace photic;

namespace {

Volume sphereVolume(int n) {
  Volume v;
  v.dims = {n, n, n};
  v.values.resize(v.voxelCount());
  const double c = 0.5 * n + 0.137, r = 0.4 * n;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) v.values[v.index(i, j, k)] = float(r - std::hypot(i - c, j - c, k - c));
  return v;
}

void BM_isosurface_sphere(benchmark::State& state) {
  const Volume v = sphereVolume(int(state.range(0)));
  TriMesh m;
  for (auto _ : state) {
    m = isosurface(v, 0.0);
    benchmark::DoNotOptimize(m.faces.data());
  }
  state.counters["vertices"] = double(m.positions.size());
  state.counters["faces"] = double(m.faces.size());
}

struct VolumeCase {
  const char* name;
  const char* file;
  double isovalue;
  int smoothing;
};
constexpr VolumeCase kVolumes[] = {{"skull", "assets/volumes/skull_2.9.inr", 2.9, 10},
                                   {"head_mr", "assets/volumes/HeadMRVolume.mhd", 40, 20}};

std::unique_ptr<Geometry> surfaceGeometry(const VolumeCase& c) {
  const Volume v = readVolume(c.file);
  const TriMesh world = isosurface(v, c.isovalue, {1, c.smoothing});
  PolygonSoup soup;
  soup.positions = world.positions;
  soup.triangles = world.faces;
  MeshCleanOptions clean;
  clean.weldCoincidentVertices = false;
  TriMesh mesh = cleanPolygonSoup(soup, c.file, clean);
  reorderForLocality(mesh);
  applyTransform(mesh, unitSphereTransform(mesh));
  auto g = std::make_unique<Geometry>(std::move(mesh));
  // The quantities a PEL frame reads, as RenderSession::prepare builds them.
  g->topology();
  g->vertexNormals();
  g->tangentFrames();
  g->vertexAreas();
  g->vertexGradient();
  return g;
}

void BM_volume_surface(benchmark::State& state, VolumeCase c) {
  std::size_t faces = 0;
  for (auto _ : state) {
    const auto g = surfaceGeometry(c);
    faces = g->faceCount();
    benchmark::DoNotOptimize(g.get());
  }
  state.counters["faces"] = double(faces);
}

void BM_volume_pel_frame(benchmark::State& state, VolumeCase c) {
  const auto g = surfaceGeometry(c);
  const PreparedLights lights = prepareLights(*g, LightRig{});
  PelParameters params;
  params.threshold = kDefaultPelThreshold;
  PelWorkspace ws;
  int frame = 0;
  for (auto _ : state) {
    const Camera camera =
        orbitCamera(g->boundingCenter(), 20.0 + frame++ % 360, 15.0, framingDistance(g->boundingRadius(), 30.0));
    const LineSet lines = photicExtremumLines(*g, lights, camera, params, &ws);
    benchmark::DoNotOptimize(lines.lines.data());
  }
  state.counters["faces"] = double(g->faceCount());
}

const int registered = [] {
  for (const VolumeCase& c : kVolumes) {
    benchmark::RegisterBenchmark((std::string("volume_surface/") + c.name).c_str(), BM_volume_surface, c)
        ->Unit(benchmark::kMillisecond)->Iterations(3)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime();
    benchmark::RegisterBenchmark((std::string("volume_pel_frame/") + c.name).c_str(), BM_volume_pel_frame, c)
        ->Unit(benchmark::kMillisecond)->MinTime(0.3)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime();
  }
  benchmark::RegisterBenchmark("isosurface/sphere", BM_isosurface_sphere)
      ->Arg(64)
      ->Arg(128)
      ->Arg(256)
      ->Unit(benchmark::kMillisecond)
      ->MinTime(0.3)
      ->Repetitions(5)
      ->ReportAggregatesOnly(true)
      ->UseRealTime();
  return 0;
}();

}  // namespace

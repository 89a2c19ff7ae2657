// isosurface/sphere/N: marching cubes (SPEC §1.7, docs/volumes.md) on an N³
// sampled sphere field, v = 0.4 N − |x − c| in voxel units with the centre
// off the grid's symmetry planes, at the level 0: a closed surface of about
// 3 N² faces, the size of a CT bone surface at that resolution. The volume is
// made once, outside the timing. Goal: the 256³ extraction well under a
// second on one core. Counters: the mesh's vertices and faces.
#include <benchmark/benchmark.h>

#include <cmath>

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

const int registered = [] {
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

// photic-bench: per-frame and precompute timings on the bundled models.
// Run from the repository root with no arguments (models from assets/meshes;
// bunny_s1 / bunny_s2 are made once by Loop subdivision and cached as binary
// PLY in the system temporary folder, so their precompute includes a real load).
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <tbb/global_control.h>

#include <cstdlib>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "photic/core/memory.h"
#include "photic/geometry/Geometry.h"
#include "photic/lines/contours.h"
#include "photic/lines/extract.h"
#include "photic/lines/pel.h"
#include "photic/mesh/load.h"
#include "photic/mesh/subdivide.h"
#include "photic/scene/pipeline.h"
#include "photic/visibility/visibility.h"

namespace fs = std::filesystem;
using namespace photic;

namespace {

fs::path findAsset(const std::string& name) {
  for (const fs::path dir : {"assets/meshes", "tests/data", "../assets/meshes", "../../assets/meshes"})
    if (fs::exists(dir / name)) return dir / name;
  throw std::runtime_error("cannot find " + name + " (run photic-bench from the repository root)");
}

void writeBinaryPly(const TriMesh& m, const fs::path& path) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\nelement vertex " << m.positions.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.faces.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const Vec3& p : m.positions) {
      const float xyz[3] = {float(p.x), float(p.y), float(p.z)};
      out.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
    }
    for (const auto& f : m.faces) {
      const unsigned char n = 3;
      out.write(reinterpret_cast<const char*>(&n), 1);
      out.write(reinterpret_cast<const char*>(f.data()), 3 * sizeof(int));
    }
  }
  fs::rename(tmp, path);
}

// The mesh file of a benchmark model.
fs::path modelPath(const std::string& model) {
  if (model == "bunny") return findAsset("bunny.obj");
  if (model == "nefertiti") return findAsset("nefertiti.obj");
  const int rounds = model == "bunny_s1" ? 1 : 2;
  const fs::path dir = fs::temp_directory_path() / "photic-bench";
  fs::create_directories(dir);
  const fs::path path = dir / (model + ".ply");
  if (!fs::exists(path)) {
    MeshLoadOptions raw;
    raw.normalize = false;
    writeBinaryPly(loopSubdivide(loadMesh(findAsset("bunny.obj").string(), raw).mesh, rounds), path);
  }
  return path;
}

// Everything computed once per mesh, as the application does.
void precompute(const Geometry& g) {
  g.topology();
  g.vertexNormals();
  g.tangentFrames();
  g.vertexAreas();
  g.vertexGradient();
  g.meanEdgeLength();
}

struct Model {
  std::unique_ptr<Geometry> geometry;
  std::unique_ptr<OcclusionTester> occlusion;
  PreparedLights lights;
};

Model& model(const std::string& name) {
  static std::map<std::string, Model> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  Model m;
  m.geometry = std::make_unique<Geometry>(loadMesh(modelPath(name).string()).mesh);
  precompute(*m.geometry);
  m.geometry->curvatureDerivatives();  // the curvature lines' own precompute
  m.occlusion = std::make_unique<OcclusionTester>(m.geometry->mesh());
  m.lights = prepareLights(*m.geometry, LightRig{});
  return cache.emplace(name, std::move(m)).first->second;
}

Camera view(int frame, const Geometry& g) {
  // A new view each frame: the camera orbits by one degree per frame.
  return orbitCamera(g.boundingCenter(), 20.0 + frame % 360, 15.0, framingDistance(g.boundingRadius(), 30.0));
}

PelParameters benchParameters() {
  PelParameters p;
  p.threshold = parseStrengthThreshold("p50");
  return p;
}

double peakRssMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

void BM_precompute(benchmark::State& state, std::string name) {
  const std::string path = modelPath(name).string();
  for (auto _ : state) {
    Geometry g(loadMesh(path).mesh);
    precompute(g);
    benchmark::DoNotOptimize(g.vertexGradient().coefficient.data());
  }
  state.counters["peak_rss_MiB"] = peakRssMiB();
}

void BM_pel_frame(benchmark::State& state, std::string name) {
  Model& m = model(name);
  PelWorkspace ws;
  const PelParameters params = benchParameters();
  int frame = 0;
  std::size_t vertices = 0;
  PelWorkspace::Timings sum;
  for (auto _ : state) {
    const LineSet lines = photicExtremumLines(*m.geometry, m.lights, view(frame++, *m.geometry), params, &ws);
    vertices = lines.vertexCount();
    benchmark::DoNotOptimize(lines.lines.data());
    sum.illumination += ws.timings.illumination;
    sum.derivatives += ws.timings.derivatives;
    sum.crossings += ws.timings.crossings;
    sum.tracing += ws.timings.tracing;
  }
  // Where a frame goes (mean ms per frame).
  const double n = double(std::max<std::int64_t>(1, state.iterations()));
  state.counters["f_ms"] = sum.illumination / n;
  state.counters["derivatives_ms"] = sum.derivatives / n;
  state.counters["crossings_ms"] = sum.crossings / n;
  state.counters["tracing_ms"] = sum.tracing / n;
  state.counters["faces"] = double(m.geometry->faceCount());
  state.counters["line_vertices"] = double(vertices);
  // For the bytes-per-frame estimate (docs/performance.md, issue 8).
  state.counters["vertices"] = double(m.geometry->vertexCount());
  state.counters["edges"] = double(m.geometry->topology().edgeCount());
  state.counters["gradient_entries"] = double(m.geometry->vertexGradient().column.size());
}

void BM_visibility(benchmark::State& state, std::string name) {
  Model& m = model(name);
  const Camera cam = view(0, *m.geometry);
  const LineSet lines = photicExtremumLines(*m.geometry, m.lights, cam, benchParameters());
  for (auto _ : state) {
    const VisibleLines v = splitByVisibility(lines, *m.occlusion, cam, m.geometry->meanEdgeLength());
    benchmark::DoNotOptimize(v.visible.data());
  }
  state.counters["line_vertices"] = double(lines.vertexCount());
}

void BM_contours_frame(benchmark::State& state, std::string name) {
  Model& m = model(name);
  int frame = 0;
  LineWorkspace workspace;
  for (auto _ : state) {
    const LineSet c = smoothContours(*m.geometry, view(frame++, *m.geometry), {}, &workspace);
    benchmark::DoNotOptimize(c.lines.data());
  }
}

// What rtsc draws per frame by default: smooth contours and suggestive
// contours for one orbiting view, each with the scene's default trim.
void BM_c_sc_frame(benchmark::State& state, std::string name) {
  Model& m = model(name);
  LineParameters contours, suggestive;
  contours.trim = defaultTrim(LineType::Contour);
  suggestive.trim = defaultTrim(LineType::SuggestiveContour);
  int frame = 0;
  std::size_t vertices = 0;
  LineWorkspace workspace;  // as a render session keeps it
  for (auto _ : state) {
    const Camera cam = view(frame++, *m.geometry);
    const LineSet c = extractLines(LineType::Contour, *m.geometry, m.lights, cam, contours, &workspace);
    const LineSet sc = extractLines(LineType::SuggestiveContour, *m.geometry, m.lights, cam, suggestive, &workspace);
    vertices = c.vertexCount() + sc.vertexCount();
    benchmark::DoNotOptimize(c.lines.data());
    benchmark::DoNotOptimize(sc.lines.data());
  }
  state.counters["line_vertices"] = double(vertices);
}

// A frame benchmark with one worker thread, as photic-render --threads 1 runs
// (tbb::global_control, scoped to the benchmark), to compare thread for
// thread with rtsc (issue 8, point 7).
template <void (*Bench)(benchmark::State&, std::string)>
void oneThread(benchmark::State& state, std::string name) {
  const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  Bench(state, std::move(name));
}

// One view-dependent line type per frame through the registry, with the
// scene's default trim and no strength threshold (what the extraction costs).
void BM_lines_frame(benchmark::State& state, std::string name, LineType type) {
  Model& m = model(name);
  LineParameters params;
  params.trim = defaultTrim(type);
  int frame = 0;
  std::size_t vertices = 0;
  for (auto _ : state) {
    const LineSet lines = extractLines(type, *m.geometry, m.lights, view(frame++, *m.geometry), params);
    vertices = lines.vertexCount();
    benchmark::DoNotOptimize(lines.lines.data());
  }
  state.counters["line_vertices"] = double(vertices);
}

// Curvatures (Rusinkiewicz 2004) and their derivative tensor on a mesh whose
// other geometry is already cached: the extra precompute the classic
// feature lines ask for.
void BM_curvature_precompute(benchmark::State& state, std::string name) {
  const TriMesh mesh = model(name).geometry->mesh();
  for (auto _ : state) {
    state.PauseTiming();
    auto g = std::make_unique<Geometry>(mesh);
    precompute(*g);
    state.ResumeTiming();
    benchmark::DoNotOptimize(g->curvatureDerivatives().a.data());
    state.PauseTiming();
    g.reset();
    state.ResumeTiming();
  }
}

// What the GUI's core does per frame: RenderSession::render of the default
// scene (PELs + contours, visibility, projection) at the GUI's view size,
// the orbit turning a degree per frame. Counters: the stages' mean ms.
void BM_session_frame(benchmark::State& state, std::string name) {
  Scene scene;
  scene.mesh.path = modelPath(name).string();
  scene.output.width = 920;
  scene.output.height = 754;
  RenderSession session;
  session.render(scene);  // load, geometry, BVH: not part of a frame
  std::map<std::string, double> sum;
  int frame = 0;
  for (auto _ : state) {
    scene.camera.view = OrbitView{20.0 + frame++ % 360, 15, 0};
    const RenderResult r = session.render(scene);
    for (const auto& [stage, ms] : r.timingsMs) sum[stage] += ms;
    benchmark::DoNotOptimize(r.drawing.layers.data());
  }
  const double n = double(std::max<std::int64_t>(1, state.iterations()));
  for (const char* stage : {"lights", "pel", "contours", "visibility", "projection"})
    state.counters[std::string(stage) + "_ms"] = sum[stage] / n;
}

// A style-only edit (a colour, a width) in an interactive session: the kept
// frame is recomposed, nothing is extracted or tested again (issue 8's goal:
// a new Drawing in <= 1 ms on nefertiti).
void BM_restyle(benchmark::State& state, std::string name) {
  Scene scene;
  scene.mesh.path = modelPath(name).string();
  scene.output.width = 920;
  scene.output.height = 754;
  scene.camera.view = OrbitView{20, 15, 0};
  RenderSession session;
  session.render(scene);
  int frame = 0;
  for (auto _ : state) {
    LineTypeSettings& pel = scene.lineType(LineType::Pel);
    pel.visible.color = frame % 2 ? "#000000" : "#203040";
    pel.visible.width = 1.0 + 0.1 * (frame++ % 5);
    const RenderResult r = session.render(scene);
    if (r.cachedStages.empty()) state.SkipWithError("nothing was reused");
    benchmark::DoNotOptimize(r.drawing.layers.data());
  }
}

void BM_occlusion_build(benchmark::State& state, std::string name) {
  Model& m = model(name);
  for (auto _ : state) {
    OcclusionTester t(m.geometry->mesh());
    benchmark::DoNotOptimize(&t);
  }
}

constexpr LineType kViewDependent[] = {LineType::SuggestiveContour, LineType::SuggestiveHighlight,
                                       LineType::PrincipalHighlight, LineType::ApparentRidge, LineType::Isophote,
                                       LineType::MeshContour};

const char* kModels[] = {"bunny", "nefertiti", "bunny_s1", "bunny_s2"};

using Bench = void (*)(benchmark::State&, std::string);

// A frame benchmark as it runs (all threads) and its one-thread variant
// ("pel_frame/bunny" and "pel_frame_t1/bunny").
void registerFrame(const std::string& label, Bench all, Bench one, const char* name, double minTime) {
  for (const auto& [suffix, fn] : {std::pair{"", all}, std::pair{"_t1", one}})
    benchmark::RegisterBenchmark((label + suffix + "/" + name).c_str(), fn, std::string(name))
        ->Unit(benchmark::kMillisecond)->MinTime(minTime)->Repetitions(5)->ReportAggregatesOnly(true);
}

int registerAll() {
  for (const char* name : kModels) {
    registerFrame("pel_frame", BM_pel_frame, oneThread<BM_pel_frame>, name, 0.5);
    benchmark::RegisterBenchmark((std::string("visibility/") + name).c_str(), BM_visibility, std::string(name))
        ->Unit(benchmark::kMillisecond)->MinTime(0.5)->Repetitions(5)->ReportAggregatesOnly(true);
    registerFrame("contours_frame", BM_contours_frame, oneThread<BM_contours_frame>, name, 0.3);
    registerFrame("c_sc_frame", BM_c_sc_frame, oneThread<BM_c_sc_frame>, name, 0.3);
    benchmark::RegisterBenchmark((std::string("occlusion_build/") + name).c_str(), BM_occlusion_build,
                                 std::string(name))
        ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
    benchmark::RegisterBenchmark((std::string("precompute/") + name).c_str(), BM_precompute, std::string(name))
        ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true);
    benchmark::RegisterBenchmark((std::string("session_frame/") + name).c_str(), BM_session_frame, std::string(name))
        ->Unit(benchmark::kMillisecond)->MinTime(0.5)->Repetitions(5)->ReportAggregatesOnly(true);
    benchmark::RegisterBenchmark((std::string("restyle/") + name).c_str(), BM_restyle, std::string(name))
        ->Unit(benchmark::kMillisecond)->MinTime(0.3)->Repetitions(5)->ReportAggregatesOnly(true);
    benchmark::RegisterBenchmark((std::string("curvature_precompute/") + name).c_str(), BM_curvature_precompute,
                                 std::string(name))
        ->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true);
    for (LineType type : kViewDependent)
      benchmark::RegisterBenchmark(("lines_frame/" + toString(type) + "/" + name).c_str(), BM_lines_frame,
                                   std::string(name), type)
          ->Unit(benchmark::kMillisecond)->MinTime(0.3)->Repetitions(5)->ReportAggregatesOnly(true);
  }
  return 0;
}
const int registered = registerAll();

}  // namespace

int main(int argc, char** argv) {
  // As photic-render does; PHOTIC_BENCH_PLAIN_MALLOC=1 measures glibc's defaults.
  if (!std::getenv("PHOTIC_BENCH_PLAIN_MALLOC")) tuneAllocatorForLargeArrays();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

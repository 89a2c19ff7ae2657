// photic-render: the command-line shell of the pipeline. Reads a mesh or a
// scene file, applies the flags on top, renders and writes SVG/PNG/PDF outputs.
// Exit codes: 0 success, 1 bad input (files), 2 bad usage (flags).
// CLI11 lives only in this translation unit (its header is slow to compile).
#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "photic/core/error.h"
#include "photic/core/memory.h"
#include "photic/output/writers.h"
#include "photic/scene/comparison.h"
#include "photic/scene/empty_drawing.h"
#include "photic/scene/light_design.h"
#include "photic/scene/pipeline.h"
#include "photic/scene/scene_io.h"
#include "parse.h"
#include "stroke_flags.h"
#include "style_flags.h"
#include "render_flags.h"

namespace fs = std::filesystem;
using namespace photic;
using namespace photic::cli;

namespace {

constexpr const char* kProgram = "photic-render";

const char* kFooter = R"(
INPUT is a mesh (.obj .off .ply .stl .om) or a scene file (.json); the flags
override the scene's values. The format of each -o comes from its extension
(.svg, .png or .pdf); -o may be given several times. A PDF page is the image
size at --dpi pixels per inch (default 96, the SVG's CSS pixel).

--light SPEC adds an auxiliary light (the flag may repeat; any --light replaces
the scene's auxiliary lights). SPEC is a type followed by key=value pairs,
separated by spaces, coordinates in the model's own units:
  'spot pos=0.5,1,2 region=0.1,0.2,0,0.3 intensity=1.2 atten=1,0,0 cutoff=40'
  'point pos=X,Y,Z region=CX,CY,CZ,R'
  'directional dir=X,Y,Z region=CX,CY,CZ,R'
  region=CX,CY,CZ,R   the vertices inside this sphere (required; or
                      vertices=I,J,... for explicit vertex indices)
  pos=X,Y,Z           light position (spot, point)
  dir=X,Y,Z           spot axis (default: toward the region) or the
                      direction a directional light travels
  intensity=K         default 1
  atten=KC,KL,KQ      1/(KC + KL d + KQ d^2), d in units of the bounding
                      radius; default 1,0,0
  cutoff=DEGREES      spot half-angle; default 0 = just cover the region

--optimize-light 'TYPE GOAL region=CX,CY,CZ,R [intensity=K] [atten=KC,KL,KQ]'
adds a light placed by the optimiser (SPEC 1.3, docs/optimal-light.md):
TYPE spot, point or directional; GOAL add-detail (maximise the region's
shading contrast) or remove-lines (minimise it); region as for --light (or
vertices=I,J,...). The light is placed on a shell around the region's centroid,
on its front side, and stored in the scene like any other light.

Exit codes: 0 success, 1 bad input file, 2 bad usage. See docs/cli.md.)";


// The line-type names and their trims, for --help.
std::string lineTypeHelp() {
  std::string names, trims;
  for (LineType t : sceneLineTypes()) {
    names += (names.empty() ? "" : ",") + toString(t);
    if (hasTrim(t)) {
      std::ostringstream d;
      d << defaultTrim(t);
      trims += "  " + toString(t) + ": " + trimMeaning(t) + " (default " + d.str() + ")\n";
    }
  }
  return "\nLine types (--lines, --trim, --threshold):\n  " + names + "\nTrims:\n" + trims;
}

}  // namespace

namespace photic::cli {

// Fails before any rendering when an output cannot be written at all.
void checkOutputFolder(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw InputError(path + ": output folder '" + parent.string() + "' does not exist");
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory");
}

void warn(const std::string& message) { std::cerr << kProgram << ": warning: " << oneLine(message) << "\n"; }

// Every -o, then --save-scene and --stats: each written atomically.
void writeOutputs(const Flags& f, const std::vector<Format>& formats, double dpi, const Scene& scene,
                  RenderResult& result) {
  for (std::size_t i = 0; i < f.outputs.size(); ++i) {
    const auto start = std::chrono::steady_clock::now();
    if (formats[i] == Format::Svg) writeSvg(result.drawing, f.outputs[i]);
    else if (formats[i] == Format::Pdf) writePdf(result.drawing, f.outputs[i], dpi, scene.output.background);
    else writePng(result.drawing, f.outputs[i], scene.output.background);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    result.addTiming(formats[i] == Format::Svg ? "svg" : formats[i] == Format::Pdf ? "pdf" : "png", ms);
    std::cout << "wrote " << f.outputs[i] << "\n";
  }
  if (!f.saveScene.empty()) {
    saveScene(scene, f.saveScene);
    std::cout << "wrote " << f.saveScene << "\n";
  }
  if (!f.stats.empty()) {
    writeStats(result, f.stats);
    std::cout << "wrote " << f.stats << "\n";
  }
}

}  // namespace photic::cli

namespace {

int run(int argc, char** argv) {
  CLI::App app{"Draws Photic Extremum Lines and contours of a 3D mesh as SVG, PNG and PDF."};
  app.footer(lineTypeHelp() + kFooter);
  Flags f;
  app.add_option("INPUT", f.input,
                 "mesh (.obj .off .ply .stl .om), volume (.nii .nii.gz .mhd .mha .vti .vtk .inr .raw) or scene (.json)");
  app.add_option("-o,--output", f.outputs, "output file, .svg, .png or .pdf (repeatable)")->required();
  app.add_option("--dpi", f.dpi, "pixels per inch of .pdf outputs: the page is the image size at this resolution "
                                 "(default 96)");
  app.add_option("--size", f.size, "image size WIDTHxHEIGHT in pixels (default 1024x1024)");
  auto* view = app.add_option("--view", f.view, "orbit camera AZIMUTH,ELEVATION[,DISTANCE] in degrees; "
                                                 "DISTANCE in bounding radii, 0 = frame the model");
  auto* eye = app.add_option("--eye", f.eye, "camera position X,Y,Z (model coordinates)");
  app.add_option("--target", f.target, "point looked at X,Y,Z (default: the bounding centre)");
  app.add_option("--up", f.up, "camera up vector X,Y,Z (default 0,1,0)");
  auto* fov = app.add_option("--fov", f.fov, "perspective, vertical field of view in degrees (default 30)");
  auto* ortho = app.add_option("--ortho", f.ortho, "orthographic, HEIGHT of the view in model units");
  view->excludes(eye);
  fov->excludes(ortho);
  app.add_option("--lines", f.lines, "line types to draw, comma-separated (default pel,contours,boundaries; names below)");
  app.add_option("--threshold", f.thresholds, "strength threshold of a line type TYPE=VALUE or TYPE=pPERCENTILE (repeatable)");
  app.add_option("--trim", f.trims, "the trim of a line type TYPE=VALUE (repeatable; meanings below)");
  app.add_option("--isophote-levels", f.isophoteLevels, "isophote levels L1,L2,... of f in [-1, 1]");
  app.add_option("--contours-on-creases", f.contoursOnCreases,
                 "on or off: contours also along creases seen edge-on, one face toward the viewer (default on)");
  app.add_option("--gim-resolution", f.gimResolution,
                 "pel-gim: the geometry image's resolution N, its texels about N x N (default 0: 3 sqrt(vertices), "
                 "clamped to 128..2048)");
  app.add_option("--shading", f.shading, "shaded model under the lines: lambert, toon, gooch, hemisphere, flat or none");
  app.add_option("--pel-threshold", f.pelThreshold, "PEL strength threshold: VALUE or pPERCENTILE (default " +
                                                        toString(kDefaultPelThreshold) + ")");
  app.add_flag("--smooth-normals{auto}", f.smooth,
               "bilateral normal smoothing; --smooth-normals=RADIUS in model units (default: automatic)");
  app.add_option("--smooth-curvatures", f.smoothCurvatures,
                 "Gaussian smoothing of curvatures before the curvature lines, SIGMA in mean edge lengths (0 = off)");
  app.add_option("--light", f.lights, "auxiliary light SPEC (repeatable, see below)");
  app.add_option("--optimize-light", f.optimizeLights,
                 "add an auxiliary light placed by the optimiser: 'TYPE GOAL region=CX,CY,CZ,R' (repeatable, see below)");
  app.add_flag("--hidden", f.hidden, "also draw hidden lines (dashed grey, below the visible ones)");
  app.add_option("--background", f.background, "PNG background: white or transparent (default white)");
  app.add_option("--threads", f.threads, "worker threads (default: all cores)")->check(CLI::Range(1, 4096));
  app.add_flag("--reject-non-manifold", f.rejectNonManifold, "fail on non-manifold input instead of splitting it");
  app.add_flag("--no-weld", f.noWeld,
               "keep vertices that share a position apart (separate patches stay open, their seams boundaries)");
  app.add_flag("--compare", f.compare,
               "write a comparison sheet instead: the shaded model and each line type side by side, labelled "
               "(PNG only; --size is the size of one panel, default 512x512)");
  app.add_option("--stats", f.stats, "write render statistics (JSON) to FILE");
  app.add_flag("--strokes", f.strokes.strokes,
               "cut the visible lines into sketchy strokes by normalized cuts (docs/strokes.md)")->group("Strokes");
  for (const StrokeFlagInfo& info : strokeFlagTable())
    app.add_option(info.name, f.strokes.*(info.value), info.help)->group("Strokes");
  app.add_flag("--color-strokes", f.strokes.colorStrokes, "each stroke its own colour, to see the segmentation")
      ->group("Strokes");
  app.add_flag("--stroke-layers-per-type", f.strokes.layersPerType,
               "one SVG layer per level and source line type")->group("Strokes");
  app.add_flag("--style", f.style.style,
               "draw lines and strokes as disk B-spline bodies in a medium (docs/style.md)")->group("Style");
  for (const StyleFlagInfo& info : styleFlagTable())
    app.add_option(info.name, f.style.*(info.value), info.help)->group("Style");
  app.add_flag("--no-paper", f.style.noPaper, "media: leave the paper out of the background")->group("Style");
  app.add_flag("--media-in-svg", f.style.mediaInSvg, "media layers also as raster layers in the SVG")->group("Style");
  for (const ExampleFlagInfo& info : exampleFlagTable())
    app.add_option(info.name, f.example.*(info.value), info.help)->group("Shading from an example");
  app.add_flag("--example-luminance", f.example.luminance, "B' in the example's luminance, not its colours")
      ->group("Shading from an example");
  app.add_flag("--example-remap", f.example.remap,
               "remap A's luminance to B's mean and deviation (for an example unlike the render, e.g. a photograph)")
      ->group("Shading from an example");
  app.add_option("--example-maps", f.exampleMaps,
                 "also write the feature pixels, v and kappa of the feature-guided method as PREFIX-features.png, "
                 "PREFIX-v.png, PREFIX-kappa.png")
      ->group("Shading from an example");
  addVolumeFlags(app, f.volume);
  app.add_option("--save-scene", f.saveScene, "write the scene as rendered (JSON) to FILE");
  app.add_option("--from-image", f.fromImage,
                 "draw a photograph (PNG, JPEG, TIFF ...) instead of a mesh: its edges as DBSC strokes, in pencil "
                 "unless --medium says otherwise (INPUT, if given, is a scene .json whose strokes and style apply)")
      ->group("Photographs");
  app.add_option("--edge-blur", f.edgeBlur, "Gaussian blur before Canny, px at 1024 (default 2)")->group("Photographs");
  app.add_option("--edge-thresholds", f.edgeThresholds,
                 "Canny hysteresis LOW,HIGH of the gradient (default: automatic from the image)")->group("Photographs");
  app.add_option("--min-chain", f.minChain, "edge chains shorter than this many pixels are dropped (default 32)")
      ->group("Photographs");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }

  const bool fromImage = app.count("--from-image") > 0;
  if (f.input.empty() && !fromImage) throw UsageError("INPUT is required (a mesh or a scene .json), or --from-image");
  if (fromImage && !f.input.empty() && lower(fs::path(f.input).extension().string()) != ".json")
    throw UsageError("--from-image: INPUT must be a scene .json (its strokes and style apply), got " + f.input);
  if (!fromImage)
    for (const char* flag : {"--edge-blur", "--edge-thresholds", "--min-chain"})
      if (app.count(flag)) throw UsageError(std::string(flag) + ": needs --from-image");
  std::vector<Format> formats;
  for (const auto& out : f.outputs) {
    const std::string ext = lower(fs::path(out).extension().string());
    if (ext == ".svg") formats.push_back(Format::Svg);
    else if (ext == ".png") formats.push_back(Format::Png);
    else if (ext == ".pdf") formats.push_back(Format::Pdf);
    else throw UsageError("-o " + out + ": unknown output format '" + ext + "' (expected .svg, .png or .pdf)");
    if (f.compare && formats.back() != Format::Png)
      throw UsageError("-o " + out + ": a comparison sheet (--compare) is written as .png only");
  }
  if (f.compare && !f.stats.empty()) throw UsageError("--stats: not available with --compare");
  const double dpi = app.count("--dpi") ? pdfDpi(f.dpi) : kDefaultPdfDpi;
  const bool pdf = std::find(formats.begin(), formats.end(), Format::Pdf) != formats.end();
  if (app.count("--dpi") && !pdf) warn("--dpi sets the page size of .pdf outputs only; no -o names a .pdf");
  // The page must be one PDF readers open: checked with the flags' size
  // before reading the input, and again with a scene file's.
  const auto checkPdfPage = [&](const Scene& s) {
    if (!pdf) return;
    try {
      validatePdfPage(s.output.width, s.output.height, dpi);
    } catch (const ParameterError& e) {
      throw UsageError(std::string("--dpi: ") + e.what());
    }
  };

  // Flags are checked against a scratch scene first, so a bad flag is a usage
  // error (2) whatever state the input file is in.
  {
    Scene scratch;
    scratch.mesh.path = f.input;
    // --from-image draws in a style; a scene file may have its style on, so
    // style flags with one are checked again once the file is read.
    const bool sceneFile = lower(fs::path(f.input).extension().string()) == ".json";
    scratch.style.enabled = fromImage || sceneFile;
    if (sceneFile) scratch.shading.example.style = f.input;  // the file may name an example
    if (sceneFile) scratch.volume.path = f.input;              // ... or hold a volume
    // A scene file may hold the look_at camera that --target alone adjusts;
    // that combination is checked again once the file is read.
    if (app.count("--target") || app.count("--up")) scratch.camera.view = LookAtView{};
    applyFlags(f, app, scratch);
    checkPdfPage(scratch);
  }

  std::unique_ptr<tbb::global_control> threads;
  if (f.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, f.threads);

  for (const auto& out : f.outputs) checkOutputFolder(out);
  if (!f.stats.empty()) checkOutputFolder(f.stats);
  if (!f.saveScene.empty()) checkOutputFolder(f.saveScene);

  if (fromImage) return drawFromImage(f, app, formats, dpi);

  Scene scene;
  if (lower(fs::path(f.input).extension().string()) == ".json") {
    scene = loadScene(f.input);
  } else if (!isVolumeInput(f.input)) {
    scene.mesh.path = f.input;
  }
  applyFlags(f, app, scene);
  resolveAutoIsovalues(scene);
  checkPdfPage(scene);
  const bool autoTarget = app.count("--eye") > 0 && app.count("--target") == 0;
  if (!autoTarget) {
    try {
      validateScene(scene);
    } catch (const ParameterError& e) {
      throw UsageError(e.what());
    }
  }

  RenderSession session;
  try {
    session.prepare(scene);
  } catch (const ParameterError& e) {
    // An --iso value that misses the volume's data is a bad flag.
    if (app.count("--iso")) throw UsageError(std::string("--iso: ") + e.what());
    throw;
  }
  for (const auto& w : session.mesh().report.warnings(session.mesh().path)) warn(w);
  if (autoTarget) {
    auto& l = std::get<LookAtView>(scene.camera.view);
    l.target = session.mesh().transform.center;
    if (l.eye == l.target) throw UsageError("--eye: the eye is at the bounding centre; give --target");
    try {
      validateScene(scene);
    } catch (const ParameterError& e) {
      throw UsageError(e.what());
    }
  }

  // Optimised lights (SPEC 1.3) join the scene as ordinary lights, so a saved
  // scene re-renders without optimising again.
  for (const auto& text : f.optimizeLights) {
    const OptimizeLightSpec spec = parseOptimizeLight(text);
    DesignOptions options;
    options.search.intensity = spec.intensity;
    options.search.kc = spec.kc, options.search.kl = spec.kl, options.search.kq = spec.kq;
    const auto start = std::chrono::steady_clock::now();
    DesignedLight d;
    try {
      d = designLight(session.geometry(), session.mesh().transform, regionVertices(session, scene, spec.region),
                      spec.type, spec.goal, designViewOf(session, scene), {}, nullptr, options);
    } catch (const ParameterError& e) {
      throw ParameterError("--optimize-light '" + text + "': " + e.what());
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    d.light.region = spec.region;  // keep the region as the user wrote it
    d.light.name = toString(spec.goal) + " " + std::to_string(scene.lights.auxiliary.size() + 1);
    scene.lights.auxiliary.push_back(d.light);
    std::ostringstream msg;
    msg << "optimised " << toString(spec.type) << " light (" << toString(spec.goal) << ") at " << d.light.position.x
        << "," << d.light.position.y << "," << d.light.position.z << ": E = " << d.energy << " after "
        << d.evaluations << " evaluations; visible PEL length in the region " << d.lengthBefore << " -> "
        << d.lengthAfter << " px (" << d.judged << " lights judged), " << ms << " ms";
    std::cout << msg.str() << "\n";
  }

  if (f.compare) {
    if (scene.volume.enabled()) throw UsageError("--compare: not available for a volume");
    ComparisonSheetOptions options;
    options.panelWidth = app.count("--size") ? scene.output.width : 512;
    options.panelHeight = app.count("--size") ? scene.output.height : 512;
    const RasterImage sheet = renderComparisonSheet(session, scene, options);
    for (const auto& out : f.outputs) {
      writePng(sheet, out);
      std::cout << "wrote " << out << "\n";
    }
    if (!f.saveScene.empty()) {
      saveScene(scene, f.saveScene);
      std::cout << "wrote " << f.saveScene << "\n";
    }
    return 0;
  }

  RenderResult result = session.render(scene);
  // The drawing was made as asked (exit 0), but a blank page must not pass in
  // silence: one line saying why and what to try.
  if (const auto hint = emptyDrawingHint(scene, result, session.mesh())) warn(*hint);
  writeOutputs(f, formats, dpi, scene, result);
  if (!f.exampleMaps.empty()) writeExampleMaps(session, scene, f.exampleMaps);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  auto error = [](const std::string& message, int code) {
    std::cerr << kProgram << ": error: " << oneLine(message) << "\n";
    return code;
  };
  tuneAllocatorForLargeArrays();
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    return error(e.what(), 2);
  } catch (const std::exception& e) {
    // InputError, and ParameterError from values that do not fit the mesh
    // (a light region holding no vertex): bad input, not bad usage.
    return error(e.what(), 1);
  } catch (...) {
    return error("unexpected internal error", 1);
  }
}

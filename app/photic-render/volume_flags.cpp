#include "volume_flags.h"

#include <cmath>
#include <limits>

#include "parse.h"
#include "photic/volume/isovalue.h"
#include "photic/volume/volume.h"

namespace photic::cli {

bool isVolumeInput(const std::string& input) { return volumeFormatOf(input).has_value(); }

namespace {

// VALUE[:TYPES]: the isovalue and, optionally, the line types it is drawn with.
SceneSurface parseIso(const std::string& text, const LineSettings& lines) {
  const std::string flag = "--iso " + text;
  const auto colon = text.find(':');
  SceneSurface s;
  const std::string value = text.substr(0, colon);
  // "auto": Otsu's threshold of the volume, filled in by resolveAutoIsovalues.
  s.isovalue = value == "auto" ? std::numeric_limits<double>::quiet_NaN() : number(value, flag);
  s.lines = lines;
  if (colon != std::string::npos) {
    for (LineTypeSettings& l : s.lines) l.enabled = false;
    for (const std::string& name : split(text.substr(colon + 1), ','))
      s.lineType(named(name, flag.c_str(), lineTypeFromString)).enabled = true;
  }
  return s;
}

RawVolumeHeader rawHeader(const VolumeFlags& f, const std::function<bool(const char*)>& given) {
  RawVolumeHeader raw;
  if (!given("--raw-dims")) throw UsageError("a .raw volume needs --raw-dims XxYxZ (and --raw-type, default uint8)");
  const auto d = split(f.rawDims, 'x');
  if (d.size() != 3) throw UsageError("--raw-dims: expected XxYxZ, e.g. 64x64x32 (got '" + f.rawDims + "')");
  for (int a = 0; a < 3; ++a) raw.dims[a] = wholeNumber(d[a], "--raw-dims", 1, 1 << 16);
  if (given("--raw-type")) raw.sampleType = f.rawType;
  if (given("--raw-spacing")) {
    raw.spacing = vec3(f.rawSpacing, "--raw-spacing");
    if (!(raw.spacing.x > 0 && raw.spacing.y > 0 && raw.spacing.z > 0))
      throw UsageError("--raw-spacing: every spacing must be > 0 (got " + f.rawSpacing + ")");
  }
  if (given("--raw-header")) raw.headerBytes = std::size_t(wholeNumber(f.rawHeader, "--raw-header", 0, 1 << 30));
  raw.bigEndian = f.rawBigEndian;
  return raw;
}

}  // namespace

void addVolumeFlags(CLI::App& app, VolumeFlags& f) {
  app.add_option("--iso", f.isos,
                 "an isosurface of the volume INPUT: VALUE[:TYPES] (VALUE a number or auto: Otsu's threshold), drawn with TYPES (comma-separated) or the "
                 "--lines types; repeatable, later surfaces on top, the last one the focus (docs/volumes.md)")
      ->group("Volumes");
  app.add_option("--iso-smooth", f.smooth, "Taubin smoothing passes on every isosurface (default 0)")
      ->group("Volumes");
  app.add_option("--iso-step", f.step, "sample every STEP-th voxel, 1..16 (default 1)")->group("Volumes");
  app.add_option("--raw-dims", f.rawDims, "a .raw volume's size XxYxZ in voxels")->group("Volumes");
  app.add_option("--raw-type", f.rawType,
                 "a .raw volume's samples: uint8 int8 uint16 int16 uint32 int32 float32 float64 (default uint8)")
      ->group("Volumes");
  app.add_option("--raw-spacing", f.rawSpacing, "a .raw volume's voxel size X,Y,Z (default 1,1,1)")
      ->group("Volumes");
  app.add_option("--raw-header", f.rawHeader, "bytes to skip at the start of a .raw volume (default 0)")
      ->group("Volumes");
  app.add_flag("--raw-big-endian", f.rawBigEndian, "a .raw volume's samples are big-endian")->group("Volumes");
}

void applyVolumeFlags(const VolumeFlags& f, const std::string& input, const std::function<bool(const char*)>& given,
                      Scene& scene) {
  const bool volumeInput = isVolumeInput(input);
  const bool raw = volumeInput && *volumeFormatOf(input) == VolumeFormat::Raw;
  for (const char* flag : {"--raw-dims", "--raw-type", "--raw-spacing", "--raw-header", "--raw-big-endian"})
    if (given(flag) && !raw) throw UsageError(std::string(flag) + ": needs a .raw volume as INPUT");
  if (volumeInput) {
    scene.volume.path = input;
    scene.mesh.path.clear();
    if (raw) scene.volume.raw = rawHeader(f, given);
    if (f.isos.empty()) throw UsageError("INPUT " + input + " is a volume: give at least one --iso VALUE[:TYPES]");
  }
  if (!scene.volume.enabled()) {
    for (const char* flag : {"--iso", "--iso-smooth", "--iso-step"})
      if (given(flag)) throw UsageError(std::string(flag) + ": needs a volume as INPUT (or a scene with one)");
    return;
  }
  if (!f.isos.empty()) {
    scene.volume.surfaces.clear();
    for (const std::string& text : f.isos) scene.volume.surfaces.push_back(parseIso(text, scene.lines));
  }
  if (given("--iso-smooth")) {
    const int passes = wholeNumber(f.smooth, "--iso-smooth", 0, 1000);
    for (SceneSurface& s : scene.volume.surfaces) s.smoothing = passes;
  }
  if (given("--iso-step")) scene.volume.step = wholeNumber(f.step, "--iso-step", 1, 16);
}

void resolveAutoIsovalues(Scene& scene) {
  bool any = false;
  for (const SceneSurface& s : scene.volume.surfaces) any = any || std::isnan(s.isovalue);
  if (!any) return;
  const double iso = otsuIsovalue(readVolume(scene.volume.path, scene.volume.raw));
  for (SceneSurface& s : scene.volume.surfaces)
    if (std::isnan(s.isovalue)) s.isovalue = iso;
}

}  // namespace photic::cli

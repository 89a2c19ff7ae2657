// The scene file's "volume" section (docs/volumes.md): the volume file, how
// to read a header-less .raw, the sampling step and the isosurfaces, each
// with a "lines" object read and written as the scene's own.
#include "json_reader.h"
#include "photic/scene/Scene.h"

namespace photic::detail {

namespace {

void readRaw(Reader& parent, RawVolumeHeader& raw) {
  const json* j = parent.find("raw");
  if (!j) return;
  Reader r(*j, parent.field("raw"), parent.file());
  if (const json* d = r.find("dims")) {
    if (!d->is_array() || d->size() != 3) r.fail(r.field("dims") + " must be three integers [x, y, z]");
    for (int a = 0; a < 3; ++a) raw.dims[a] = r.toInteger((*d)[a], r.field("dims") + "[" + std::to_string(a) + "]");
  }
  r.string("type", raw.sampleType);
  r.vec3("spacing", raw.spacing);
  r.boolean("big_endian", raw.bigEndian);
  int header = int(raw.headerBytes);
  r.integer("header_bytes", header);
  if (header < 0) r.fail(r.field("header_bytes") + " must be >= 0 (got " + std::to_string(header) + ")");
  raw.headerBytes = std::size_t(header);
  r.finish();
}

}  // namespace

void readVolume(Reader& root, SceneVolume& volume) {
  const json* j = root.find("volume");
  if (!j) return;
  Reader r(*j, "volume", root.file());
  if (!r.has("path")) r.fail("volume.path is required");
  r.string("path", volume.path);
  if (r.has("raw")) {
    volume.raw = RawVolumeHeader{};
    readRaw(r, *volume.raw);
  }
  r.integer("step", volume.step);
  const json* surfaces = r.find("surfaces");
  if (!surfaces || !surfaces->is_array()) r.fail("volume.surfaces must be an array of isosurfaces");
  volume.surfaces.clear();
  for (std::size_t i = 0; i < surfaces->size(); ++i) {
    Reader rs((*surfaces)[i], "volume.surfaces[" + std::to_string(i) + "]", root.file());
    SceneSurface& s = volume.surfaces.emplace_back();
    if (!rs.has("isovalue")) rs.fail(rs.field("isovalue") + " is required");
    rs.string("name", s.name);
    rs.number("isovalue", s.isovalue);
    rs.integer("smoothing", s.smoothing);
    readLines(rs, s.lines);
    rs.finish();
  }
  r.finish();
}

ojson volumeJson(const SceneVolume& volume) {
  ojson j;
  j["path"] = volume.path;
  if (volume.raw) {
    const RawVolumeHeader& raw = *volume.raw;
    j["raw"] = {{"dims", {raw.dims[0], raw.dims[1], raw.dims[2]}},
                {"type", raw.sampleType},
                {"spacing", {raw.spacing.x, raw.spacing.y, raw.spacing.z}},
                {"big_endian", raw.bigEndian},
                {"header_bytes", raw.headerBytes}};
  }
  j["step"] = volume.step;
  ojson surfaces = ojson::array();
  for (const SceneSurface& s : volume.surfaces)
    surfaces.push_back({{"name", s.name}, {"isovalue", s.isovalue}, {"smoothing", s.smoothing}, {"lines", linesJson(s.lines)}});
  j["surfaces"] = surfaces;
  return j;
}

}  // namespace photic::detail

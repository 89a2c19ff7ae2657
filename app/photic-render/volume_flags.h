// photic-render's volume flags (docs/cli.md, "Volumes"): a volume file as
// INPUT, its isosurfaces (--iso VALUE[:TYPES], repeatable) and how to read a
// header-less .raw; how they land in the scene's volume section.
#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

#include "photic/scene/Scene.h"

namespace photic::cli {

struct VolumeFlags {
  std::vector<std::string> isos;
  std::string smooth, step, rawDims, rawType, rawSpacing, rawHeader;
  bool rawBigEndian = false;
};

// Registers the flags (group "Volumes") into `f`.
void addVolumeFlags(CLI::App& app, VolumeFlags& f);

// Whether INPUT names a volume file (by its extension).
bool isVolumeInput(const std::string& input);

// A volume INPUT becomes scene.volume.path; each --iso a surface drawn with
// the scene's line types after the line flags (--lines, --threshold, ...),
// or with TYPES only when given. With a scene file, --iso replaces its
// surfaces. Throws UsageError naming the flag: a bad value, --iso without a
// volume, a volume without --iso, raw flags without a .raw input.
void applyVolumeFlags(const VolumeFlags& f, const std::string& input, const std::function<bool(const char*)>& given,
                      Scene& scene);

// --iso auto: each such surface at the volume's Otsu threshold
// (volume/isovalue.h); reads the volume. Throws InputError for the file.
void resolveAutoIsovalues(Scene& scene);

}  // namespace photic::cli

// Scene files: JSON with a top-level {"photic_scene": 1, ...}. The format is
// described in docs/scene-format.md. Unknown keys are errors (a typo must
// never be silently ignored); missing keys take the defaults of Scene().
#pragma once
#include <string>

#include "photic/scene/Scene.h"

namespace photic {

// Reads and validates a scene file. The mesh path stored in the file is
// relative to the file's folder; the returned scene holds it resolved (usable
// from the current directory). Throws InputError("<path>: <problem>") for a
// missing, empty, unparsable or truncated file, wrong types, unknown keys or
// enum strings, non-finite numbers and out-of-range values.
Scene loadScene(const std::string& path);

// Writes the scene atomically, with the mesh path relative to the scene
// file's folder whenever one can be formed. save(load(x)) reproduces x.
void saveScene(const Scene& scene, const std::string& path);

// The JSON text of a scene. `baseDir` is the folder the mesh path is made
// relative to ("" keeps the path as it is).
std::string toJson(const Scene& scene, const std::string& baseDir = "");

// Parses scene JSON; `name` prefixes error messages, a relative mesh path is
// resolved against `baseDir` ("" keeps it as written). Throws InputError.
Scene fromJson(const std::string& text, const std::string& name, const std::string& baseDir = "");

}  // namespace photic

// What the strokes benchmarks start from: the visible lines of a bundled
// model's default drawing (pel, contours, boundaries, default view), as the
// strokes stage receives them.
#pragma once
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "photic/scene/pipeline.h"

namespace photic::bench {

inline std::string meshPath(const std::string& name) {
  for (const char* dir : {"assets/meshes", "../assets/meshes", "../../assets/meshes"})
    if (std::filesystem::exists(std::string(dir) + "/" + name + ".obj")) return std::string(dir) + "/" + name + ".obj";
  throw std::runtime_error("cannot find " + name + ".obj (run photic-bench from the repository root)");
}

// The default drawing's stroke input at `width` × `width` pixels.
inline std::vector<StrokeInputLine> defaultDrawingLines(const std::string& name, int width = 1024) {
  Scene scene;
  scene.mesh.path = meshPath(name);
  scene.output.width = scene.output.height = width;
  RenderSession session;
  return strokeInputs(*session.render(scene).frame, StrokeParameters{});
}

}  // namespace photic::bench

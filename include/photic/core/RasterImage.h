// An 8-bit RGBA image: what the render stage produces (shading), the output
// stage composites (Drawing::underlay) and rasterises to, and the evaluation
// stage compares. It lives in core so that each of them can hand it on
// without including a later stage (docs/architecture.md, "Stage order").
#pragma once
#include <cstdint>
#include <vector>

namespace photic {

// 8-bit RGBA, row-major from the top-left, straight (not premultiplied) alpha.
struct RasterImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

// What an image shows where nothing is drawn: render's shading and output's
// rasteriser both take it.
enum class Background { White, Transparent };

}  // namespace photic

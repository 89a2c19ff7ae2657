// An 8-bit RGBA image: what the render stage produces (shading), the output
// stage composites (Drawing::underlay) and rasterises to, and the evaluation
// stage compares. It lives in core so that each of them can hand it on
// without including a later stage (docs/architecture.md, "Stage order").
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace photic {

// 8-bit RGBA, row-major from the top-left, straight (not premultiplied) alpha.
struct RasterImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

// The RGBA image of pixels stored as `channels` interleaved 8-bit samples, as
// image readers hand them over: with c colour channels (every channel but
// `alphaChannel`), c = 1 or 2 is grey (the first sample spread to R, G, B),
// c >= 3 is RGB from the first three colour samples; alpha is sample
// `alphaChannel`, or 255 (opaque) where alphaChannel < 0. `samples` holds
// width * height * channels values, row-major from the top-left. Shared by
// the readers of output (readPng) and photo (readPhotograph), so a file reads
// to the same pixels through either.
RasterImage rasterFromChannels(const std::uint8_t* samples, int width, int height, int channels, int alphaChannel);

// What an image shows where nothing is drawn: render's shading and output's
// rasteriser both take it.
enum class Background { White, Transparent };

}  // namespace photic

// Photographs in: the first step of `photic-render --from-image` (docs/photo.md).
// Reading goes through OpenImageIO, so any format it reads (PNG, JPEG, TIFF,
// OpenEXR, …) is accepted; resizing through OpenCV (kept out of this header).
#pragma once
#include <cstdint>
#include <string>

#include "photic/core/RasterImage.h"

namespace photic {

// The most pixels (width · height) a photograph may have: 2^28, 1 GiB as RGBA.
inline constexpr std::uint64_t kMaxPhotographPixels = std::uint64_t{1} << 28;

// The first image of the file as 8-bit straight-alpha RGBA (grey spread to
// RGB, no alpha = opaque; samples of other depths converted by OpenImageIO),
// turned upright when the file says how it was taken (EXIF/TIFF Orientation).
// Throws InputError with one line "<path>: <problem>" for a missing path, a
// folder, an empty file, a file that is not an image OpenImageIO can read,
// zero size, more than kMaxPhotographPixels, a PNG whose chunks run past
// the end of the file, and damaged data (a decoder error or warning, e.g. a
// JPEG cut short).
RasterImage readPhotograph(const std::string& path);

// The image scaled to `width` pixels wide, height in proportion (at least 1):
// area averaging when shrinking, bicubic when enlarging (cv::resize). Throws
// ParameterError for width < 1 or > 65536, a result of more than
// kMaxPhotographPixels, or an inconsistent image.
RasterImage resizePhotograph(const RasterImage& image, int width);

}  // namespace photic

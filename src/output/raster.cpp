#include <cairo.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "photic/core/atomic_file.h"
#include "photic/core/error.h"
#include "photic/output/writers.h"
#include "cairo_paint.h"

namespace photic {

namespace {
using detail::CairoContext;
using detail::CairoSurface;
using detail::checkImage;
using detail::kMaxRasterSide;

std::uint8_t unpremultiply(std::uint32_t value, std::uint32_t alpha) {
  if (alpha == 0) return 0;
  return static_cast<std::uint8_t>(std::min<std::uint32_t>(255, (value * 255 + alpha / 2) / alpha));
}

// Walks the PNG chunk list (signature, then length/type/data/CRC records up to
// IEND) without decoding. A truncated file is reported here: libpng's own
// end-of-file path jumps out of OpenImageIO 2.4's read callback with longjmp,
// which leaks the error string and gives a vaguer message.
std::string pngStructureProblem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open for reading";
  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  unsigned char head[8];
  if (!in.read(reinterpret_cast<char*>(head), 8) || std::memcmp(head, signature, 8) != 0)
    return "not a PNG file (bad signature)";
  in.seekg(0, std::ios::end);
  const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
  std::uint64_t pos = 8;
  while (true) {
    if (pos + 8 > size) return "truncated PNG file (no IEND chunk)";
    in.seekg(static_cast<std::streamoff>(pos));
    if (!in.read(reinterpret_cast<char*>(head), 8)) return "cannot read the PNG file";
    const std::uint64_t length = (std::uint64_t{head[0]} << 24) | (head[1] << 16) | (head[2] << 8) | head[3];
    pos += 8 + length + 4;  // header, data, CRC
    if (pos > size) return "truncated PNG file (a chunk runs past the end)";
    if (std::memcmp(head + 4, "IEND", 4) == 0) return {};
  }
}

}  // namespace

RasterImage rasterize(const Drawing& drawing, Background background) {
  validateDrawing(drawing);
  if (drawing.width > kMaxRasterSide || drawing.height > kMaxRasterSide)
    throw ParameterError("drawing size " + std::to_string(drawing.width) + "x" + std::to_string(drawing.height) +
                         ": width and height must be in 1.." + std::to_string(kMaxRasterSide));
  CairoSurface surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, drawing.width, drawing.height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw ParameterError("drawing size " + std::to_string(drawing.width) + "x" + std::to_string(drawing.height) +
                         ": cannot create the image (" +
                         cairo_status_to_string(cairo_surface_status(surface.get())) + ")");
  {
    CairoContext context(cairo_create(surface.get()));
    detail::paintDrawing(context.get(), drawing, background);
  }
  cairo_surface_flush(surface.get());

  // Cairo's ARGB32 is premultiplied, one native-endian 32-bit word per pixel;
  // RasterImage promises straight RGBA bytes.
  RasterImage image;
  image.width = drawing.width;
  image.height = drawing.height;
  image.rgba.resize(static_cast<std::size_t>(image.width) * image.height * 4);
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  std::uint8_t* out = image.rgba.data();
  for (int y = 0; y < image.height; ++y) {
    const unsigned char* row = data + static_cast<std::ptrdiff_t>(y) * stride;
    for (int x = 0; x < image.width; ++x, out += 4) {
      std::uint32_t px;
      std::memcpy(&px, row + 4 * x, 4);
      const std::uint32_t a = px >> 24;
      out[0] = unpremultiply((px >> 16) & 0xff, a);
      out[1] = unpremultiply((px >> 8) & 0xff, a);
      out[2] = unpremultiply(px & 0xff, a);
      out[3] = static_cast<std::uint8_t>(a);
    }
  }
  return image;
}

void writePng(const RasterImage& image, const std::string& path) {
  checkImage(image);
  writeFileAtomically(path, [&](const std::string& tmp) {
    auto out = OIIO::ImageOutput::create("png");
    if (!out) throw std::runtime_error("no PNG encoder (" + OIIO::geterror() + ")");
    OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
    // Without this OIIO takes the pixels as premultiplied and divides by alpha.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!out->open(tmp, spec)) throw std::runtime_error("cannot write PNG (" + out->geterror() + ")");
    const bool written = out->write_image(OIIO::TypeDesc::UINT8, image.rgba.data());
    const bool closed = out->close();
    if (!written || !closed) throw std::runtime_error("cannot write PNG (" + out->geterror() + ")");
  });
}

std::vector<std::uint8_t> encodePng(const RasterImage& image) {
  checkImage(image);
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput proxy(bytes);
  auto out = OIIO::ImageOutput::create("png");
  if (!out) throw std::runtime_error("no PNG encoder (" + OIIO::geterror() + ")");
  OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);  // as writePng: the bytes are straight alpha
  if (!out->set_ioproxy(&proxy) || !out->open("memory.png", spec))
    throw std::runtime_error("cannot encode PNG (" + out->geterror() + ")");
  const bool written = out->write_image(OIIO::TypeDesc::UINT8, image.rgba.data());
  const bool closed = out->close();
  if (!written || !closed) throw std::runtime_error("cannot encode PNG (" + out->geterror() + ")");
  return {bytes.begin(), bytes.end()};
}

void writePng(const Drawing& drawing, const std::string& path, Background background) {
  writePng(rasterize(drawing, background), path);
}

RasterImage readPng(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": no such file");
  if (const std::string problem = pngStructureProblem(path); !problem.empty()) throw InputError(path + ": " + problem);
  // Created as the PNG reader (not by probing), so a file of another format
  // is reported as "not a PNG" rather than read.
  auto in = OIIO::ImageInput::create("png");
  if (!in) throw InputError(path + ": no PNG decoder (" + OIIO::geterror() + ")");
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // keep the stored straight alpha
  OIIO::ImageSpec spec;
  if (!in->open(path, spec, config)) throw InputError(path + ": not a readable PNG file (" + in->geterror() + ")");
  const int channels = spec.nchannels;
  if (spec.width < 1 || spec.height < 1 || spec.width > (1 << 16) || spec.height > (1 << 16) || channels < 1 ||
      channels > 4)
    throw InputError(path + ": unsupported PNG (" + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                     ", " + std::to_string(channels) + " channels)");
  const std::size_t pixels = static_cast<std::size_t>(spec.width) * spec.height;
  std::vector<std::uint8_t> stored(pixels * channels);
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, stored.data()))
    throw InputError(path + ": corrupt PNG data (" + in->geterror() + ")");
  in->close();

  RasterImage image;
  image.width = spec.width;
  image.height = spec.height;
  image.rgba.resize(pixels * 4);
  // Grey (+alpha) is spread to RGB; a missing alpha channel means opaque.
  const bool grey = channels <= 2;
  const bool hasAlpha = channels == 2 || channels == 4;
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint8_t* s = stored.data() + i * channels;
    std::uint8_t* d = image.rgba.data() + i * 4;
    d[0] = s[0];
    d[1] = grey ? s[0] : s[1];
    d[2] = grey ? s[0] : s[2];
    d[3] = hasAlpha ? s[channels - 1] : 255;
  }
  return image;
}

}  // namespace photic

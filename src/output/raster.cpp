#include <cairo.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "photic/core/atomic_file.h"
#include "photic/core/error.h"
#include "photic/output/writers.h"

namespace photic {

namespace {
constexpr int kMaxRasterSide = 16384;
// Cairo stores coordinates as 24.8 fixed point (about ±8.4 million pixels) and
// silently wraps beyond that; projected lines close to the near plane can get
// there, so they are cut to this square first (far outside any image).
constexpr double kCairoSafeBound = 1 << 21;

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

bool insideBound(Vec2 p) { return std::abs(p.x) <= kCairoSafeBound && std::abs(p.y) <= kCairoSafeBound; }

// Liang–Barsky: the parameter range [t0, t1] of a + t (b - a) inside the safe
// square; false when the segment misses it.
bool clipSegment(Vec2 a, Vec2 b, double& t0, double& t1) {
  t0 = 0;
  t1 = 1;
  const Vec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x + kCairoSafeBound, kCairoSafeBound - a.x, a.y + kCairoSafeBound,
                       kCairoSafeBound - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  return t0 <= t1;
}

// One stroked path: its points and its arc length from the polyline's start,
// which becomes the dash offset so cut pieces keep the dash phase of the SVG.
struct Piece {
  std::vector<Vec2> points;
  double startLength = 0;
};

std::vector<Piece> clipToSafeBound(const Polyline2D& line) {
  std::vector<Piece> pieces;
  Piece current;
  const auto flush = [&] {
    if (current.points.size() >= 2) pieces.push_back(std::move(current));
    current = Piece{};
  };
  const std::size_t n = line.points.size();
  const std::size_t segments = line.closed ? n : n - 1;
  double length = 0;
  for (std::size_t k = 0; k < segments; ++k) {
    const Vec2 a = line.points[k], b = line.points[(k + 1) % n];
    const double segLength = norm(b - a);
    double t0, t1;
    if (!clipSegment(a, b, t0, t1)) {
      flush();
    } else {
      if (current.points.empty() || t0 > 0) {
        flush();
        current.points.push_back(a + (b - a) * t0);
        current.startLength = length + t0 * segLength;
      }
      current.points.push_back(a + (b - a) * t1);
      if (t1 < 1) flush();
    }
    length += segLength;
  }
  flush();
  return pieces;
}

void strokePath(cairo_t* cr, const std::vector<Vec2>& points, bool close) {
  cairo_new_path(cr);
  cairo_move_to(cr, points[0].x, points[0].y);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x, points[i].y);
  if (close) cairo_close_path(cr);
  cairo_stroke(cr);
}

void drawLayer(cairo_t* cr, const DrawingLayer& layer) {
  const LineStyle& style = layer.style;
  if (style.width <= 0 || style.opacity <= 0) return;
  const Rgb layerColor = parseColor(style.color);
  cairo_set_source_rgba(cr, layerColor.r, layerColor.g, layerColor.b, style.opacity);
  cairo_set_line_width(cr, style.width);
  const DashPattern pattern = dashPattern(style);
  const double dashes[2] = {pattern.on, pattern.off};
  // Each polyline is stroked on its own, as SVG strokes each element: where
  // two lines of a translucent layer cross, the overlap is darker in both.
  for (const Polyline2D& line : layer.polylines) {
    if (line.points.size() < 2) continue;
    const Rgb c = line.color.empty() ? layerColor : parseColor(line.color);
    if (line.opacity != 1.0) cairo_set_source_rgba(cr, c.r, c.g, c.b, style.opacity * line.opacity);
    else cairo_set_source_rgba(cr, c.r, c.g, c.b, style.opacity);
    const bool safe = std::all_of(line.points.begin(), line.points.end(), insideBound);
    if (safe) {
      if (style.dashed) cairo_set_dash(cr, dashes, 2, 0);
      strokePath(cr, line.points, line.closed);
      continue;
    }
    for (const Piece& piece : clipToSafeBound(line)) {
      if (style.dashed) cairo_set_dash(cr, dashes, 2, piece.startLength);
      strokePath(cr, piece.points, false);
    }
  }
  cairo_set_dash(cr, nullptr, 0, 0);
}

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

void checkImage(const RasterImage& image);

// Paints the straight-alpha underlay over what is there, stretched over the
// whole drawing. At equal sizes the nearest filter maps every pixel onto
// itself, so shading and lines register exactly and nothing is resampled.
void paintUnderlay(cairo_t* cr, const RasterImage& underlay, int width, int height) {
  checkImage(underlay);
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, underlay.width, underlay.height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw ParameterError(std::string("underlay could not be prepared: ") +
                         cairo_status_to_string(cairo_surface_status(surface.get())));
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  const std::uint8_t* in = underlay.rgba.data();
  const auto premultiply = [](std::uint32_t v, std::uint32_t a) { return (v * a + 127) / 255; };
  for (int y = 0; y < underlay.height; ++y) {
    unsigned char* row = data + static_cast<std::ptrdiff_t>(y) * stride;
    for (int x = 0; x < underlay.width; ++x, in += 4) {
      const std::uint32_t a = in[3];
      const std::uint32_t px = (a << 24) | (premultiply(in[0], a) << 16) | (premultiply(in[1], a) << 8) |
                               premultiply(in[2], a);
      std::memcpy(row + 4 * x, &px, 4);
    }
  }
  cairo_surface_mark_dirty(surface.get());

  cairo_save(cr);
  const bool sameSize = underlay.width == width && underlay.height == height;
  cairo_scale(cr, static_cast<double>(width) / underlay.width, static_cast<double>(height) / underlay.height);
  cairo_set_source_surface(cr, surface.get(), 0, 0);
  cairo_pattern_t* pattern = cairo_get_source(cr);
  cairo_pattern_set_filter(pattern, sameSize ? CAIRO_FILTER_NEAREST : CAIRO_FILTER_GOOD);
  // Without padding a stretched image fades toward transparent at its border.
  cairo_pattern_set_extend(pattern, CAIRO_EXTEND_PAD);
  cairo_rectangle(cr, 0, 0, underlay.width, underlay.height);
  cairo_fill(cr);
  cairo_restore(cr);
}

void checkImage(const RasterImage& image) {
  if (image.width < 1 || image.height < 1 || image.width > kMaxRasterSide || image.height > kMaxRasterSide)
    throw ParameterError("image size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                         ": width and height must be in 1.." + std::to_string(kMaxRasterSide));
  if (image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw ParameterError("image of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                         " pixels holds " + std::to_string(image.rgba.size()) + " bytes instead of 4 per pixel");
}
}  // namespace

RasterImage rasterize(const Drawing& drawing, Background background) {
  validateDrawing(drawing);
  if (drawing.width > kMaxRasterSide || drawing.height > kMaxRasterSide)
    throw ParameterError("drawing size " + std::to_string(drawing.width) + "x" + std::to_string(drawing.height) +
                         ": width and height must be in 1.." + std::to_string(kMaxRasterSide));
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, drawing.width, drawing.height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw ParameterError("drawing size " + std::to_string(drawing.width) + "x" + std::to_string(drawing.height) +
                         ": cannot create the image (" +
                         cairo_status_to_string(cairo_surface_status(surface.get())) + ")");
  std::unique_ptr<cairo_t, ContextDeleter> context(cairo_create(surface.get()));
  cairo_t* cr = context.get();

  cairo_set_operator(cr, background == Background::White ? CAIRO_OPERATOR_SOURCE : CAIRO_OPERATOR_CLEAR);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
  if (drawing.underlay) paintUnderlay(cr, *drawing.underlay, drawing.width, drawing.height);
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_GRAY);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const DrawingLayer& layer : drawing.layers) drawLayer(cr, layer);
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
    throw ParameterError(std::string("drawing could not be rendered: ") + cairo_status_to_string(cairo_status(cr)));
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

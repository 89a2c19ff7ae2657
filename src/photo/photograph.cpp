// readPhotograph (OpenImageIO) and resizePhotograph (OpenCV).
#include "photic/photo/photograph.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../core/png_structure.h"
#include "opencv_images.h"
#include "photic/core/error.h"

namespace photic {

namespace {

// OpenImageIO's messages can span lines; ours are one line (core/error.h).
std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ';');
  while (!text.empty() && (text.back() == ';' || text.back() == ' ')) text.pop_back();
  return text;
}

std::string inParentheses(const std::string& detail) {
  const std::string d = oneLine(detail);
  return d.empty() ? std::string() : " (" + d + ")";
}

[[noreturn]] void refuse(const std::string& path, const std::string& problem) {
  throw InputError(path + ": " + problem);
}

// The file as a path that exists, is a regular file, can be opened and has
// bytes; what OpenImageIO would otherwise report less plainly.
void checkFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) refuse(path, "no such file");
  if (fs::is_directory(status)) refuse(path, "a folder, not an image file");
  if (!fs::is_regular_file(status)) refuse(path, "not a regular file");
  if (!std::ifstream(path, std::ios::binary)) refuse(path, "cannot open for reading");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) refuse(path, "cannot read its size (" + ec.message() + ")");
  if (size == 0) refuse(path, "empty file (0 bytes)");
}

// The RGBA pixels turned as the file's Orientation (EXIF/TIFF, 1..8) says
// the picture is to be shown; 1 (or none) leaves them as stored.
RasterImage upright(RasterImage image, int orientation) {
  if (orientation <= 1 || orientation > 8) return image;
  OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
  spec.attribute("Orientation", orientation);
  const OIIO::ImageBuf stored(spec, image.rgba.data());
  const OIIO::ImageBuf turned = OIIO::ImageBufAlgo::reorient(stored);
  RasterImage out;
  out.width = turned.spec().width;
  out.height = turned.spec().height;
  out.rgba.resize(image.rgba.size());
  turned.get_pixels(turned.roi(), OIIO::TypeDesc::UINT8, out.rgba.data());
  return out;
}

}  // namespace

RasterImage readPhotograph(const std::string& path) {
  checkFile(path);
  if (detail::hasPngSignature(path))
    if (const std::string problem = detail::pngChunkProblem(path); !problem.empty()) refuse(path, problem);
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // keep straight alpha as stored (RasterImage's convention)
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) refuse(path, "not an image file OpenImageIO can read" + inParentheses(OIIO::geterror()));
  const OIIO::ImageSpec spec = in->spec();
  const std::string size = std::to_string(spec.width) + "x" + std::to_string(spec.height);
  if (spec.deep) refuse(path, "a deep image (samples per pixel vary), not a photograph");
  if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1)
    refuse(path, "zero-size image (" + size + ", " + std::to_string(spec.nchannels) + " channels)");
  const std::uint64_t pixels = std::uint64_t(spec.width) * std::uint64_t(spec.height);
  if (pixels > kMaxPhotographPixels)
    refuse(path, "image too large (" + size + " = " + std::to_string(pixels) + " pixels; the limit is 2^28 = " +
                     std::to_string(kMaxPhotographPixels) + ")");
  // Colour and alpha are among the first four channels of any photograph;
  // extra channels (depth, masks) are not read.
  const int channels = std::min(spec.nchannels, 4);
  const int alpha = spec.alpha_channel < channels ? spec.alpha_channel : -1;
  std::vector<std::uint8_t> stored(pixels * std::uint64_t(channels));
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, stored.data()))
    refuse(path, "damaged image data" + inParentheses(in->geterror()));
  // Decoders report some damage (a JPEG cut short) as a warning and fill the
  // rest with grey, which would draw as an edge across the photograph.
  if (const std::string warning = in->geterror(); !warning.empty())
    refuse(path, "damaged image data" + inParentheses(warning));
  in->close();
  return upright(rasterFromChannels(stored.data(), spec.width, spec.height, channels, alpha),
                 spec.get_int_attribute("Orientation", 1));
}

RasterImage resizePhotograph(const RasterImage& image, int width) {
  detail::checkImage(image, "resizePhotograph");
  if (width < 1 || width > 65536)
    throw ParameterError("resizePhotograph: width must be in [1, 65536] (got " + std::to_string(width) + ")");
  const double scaledHeight = std::max(1.0, std::round(double(image.height) * width / image.width));
  if (scaledHeight * width > double(kMaxPhotographPixels))
    throw ParameterError("resizePhotograph: " + std::to_string(width) +
                         " px wide, the image would have more than 2^28 pixels");
  const int height = int(scaledHeight);
  if (width == image.width && height == image.height) return image;
  const cv::Mat stored(image.height, image.width, CV_8UC4, const_cast<std::uint8_t*>(image.rgba.data()));
  cv::Mat resized;
  {
    const std::lock_guard<std::mutex> lock(detail::openCvMutex());
    cv::resize(stored, resized, cv::Size(width, height), 0, 0, width < image.width ? cv::INTER_AREA : cv::INTER_CUBIC);
  }
  return detail::rasterFromMat(resized);
}

}  // namespace photic

// readVolume: the checks every file gets, then the reader of its format
// (readers.h); and the value statistics the GUI's isovalue field shows.
#include "photic/volume/volume.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "photic/core/error.h"
#include "readers.h"
#include "samples.h"

namespace photic {

namespace fs = std::filesystem;
using volume_io::fail;

ValueRange valueRange(const Volume& volume) {
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (float v : volume.values)
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (lo > hi) return {};
  return {lo, hi};
}

std::vector<std::size_t> valueHistogram(const Volume& volume, int bins) {
  if (bins < 1) throw ParameterError("value histogram: bins must be at least 1, not " + std::to_string(bins));
  std::vector<std::size_t> counts(std::size_t(bins), 0);
  const ValueRange r = valueRange(volume);
  // In double, so that a range near float's limits still divides finitely.
  const double width = double(r.max) - double(r.min);
  for (float v : volume.values) {
    if (!std::isfinite(v)) continue;
    std::size_t b = 0;
    if (width > 0) b = std::min(std::size_t(bins - 1), std::size_t((double(v) - r.min) / width * bins));
    ++counts[b];
  }
  return counts;
}

namespace {

struct Extension {
  const char* suffix;
  VolumeFormat format;
};
// Longest first, so ".nii.gz" is not taken for ".gz".
constexpr Extension kExtensions[] = {
    {".nii.gz", VolumeFormat::Nifti}, {".inr.gz", VolumeFormat::Inrimage}, {".nii", VolumeFormat::Nifti},
    {".mhd", VolumeFormat::MetaImage}, {".mha", VolumeFormat::MetaImage}, {".vti", VolumeFormat::VtkImage},
    {".vtk", VolumeFormat::VtkLegacy}, {".inr", VolumeFormat::Inrimage},  {".raw", VolumeFormat::Raw},
};

std::string supportedList() {
  std::string out;
  for (const Extension& e : kExtensions) {
    if (!out.empty()) out += ' ';
    out += e.suffix;
  }
  return out;
}

}  // namespace

std::optional<VolumeFormat> volumeFormatOf(const std::string& path) {
  const std::string name = volume_io::lower(fs::path(path).filename().string());
  for (const Extension& e : kExtensions) {
    const std::string_view s = e.suffix;
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) return e.format;
  }
  return std::nullopt;
}

Volume readVolume(const std::string& path, const std::optional<RawVolumeHeader>& raw) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) fail(path, "file not found");
  if (fs::is_directory(st)) fail(path, "is a directory, not a volume file");
  if (!fs::is_regular_file(st)) fail(path, "is not a regular file");
  const std::optional<VolumeFormat> format = volumeFormatOf(path);
  if (!format) {
    const std::string ext = fs::path(path).extension().string();
    fail(path, "unknown volume format '" + ext + "' (supported: " + supportedList() + ")");
  }
  if (*format == VolumeFormat::Raw && !raw)
    fail(path, "a .raw file has no header: its dims and sample type must be given (RawVolumeHeader)");
  if (fs::file_size(path, ec) == 0 && !ec) fail(path, "file is empty");

  Volume v;
  if (*format == VolumeFormat::Nifti) {
    v = volume_io::readNifti(path);
  } else {
    const std::string bytes = volume_io::readFileBytes(path);
    switch (*format) {
      case VolumeFormat::MetaImage: v = volume_io::readMetaImage(path, bytes); break;
      case VolumeFormat::VtkImage: v = volume_io::readVtkImage(path, bytes); break;
      case VolumeFormat::VtkLegacy: v = volume_io::readVtkLegacy(path, bytes); break;
      case VolumeFormat::Inrimage: v = volume_io::readInrimage(path, bytes); break;
      case VolumeFormat::Raw: v = volume_io::readRaw(path, bytes, *raw); break;
      case VolumeFormat::Nifti: break;
    }
  }
  v.path = path;
  return v;
}

}  // namespace photic

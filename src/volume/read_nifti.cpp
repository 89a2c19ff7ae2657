// NIfTI-1 and NIfTI-2 (.nii, .nii.gz) through nifticlib, the reference
// implementation (docs/dependencies.md): it tells the versions and byte
// orders apart, inflates .nii.gz and swaps the samples to native order.
//
// What we add: its failures become InputErrors (it returns NULL and prints,
// it never exits: libnifti2 calls no exit or abort), a truncated .nii is
// named with its sizes before nifticlib reads it, and the grid follows the
// standard's order of preference: the sform when sform_code > 0, else the
// qform when qform_code > 0, else pixdim alone (the standard's method 1).
// The chosen 4×4 matrix's columns give each axis's direction (unit) and the
// spacing (its length), its last column the origin. scl_slope/scl_inter
// scale the samples when the slope is non-zero (the standard: 0 means none).
#include <nifti2_io.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>

#include "readers.h"
#include "samples.h"

namespace photic::volume_io {

namespace {

// nifticlib keeps its options in globals; one reader at a time.
std::mutex niftiMutex;

struct FreeImage {
  void operator()(nifti_image* image) const { nifti_image_free(image); }
};

std::optional<SampleType> niftiType(int datatype) {
  switch (datatype) {
    case DT_UINT8: return SampleType::UInt8;
    case DT_INT8: return SampleType::Int8;
    case DT_UINT16: return SampleType::UInt16;
    case DT_INT16: return SampleType::Int16;
    case DT_UINT32: return SampleType::UInt32;
    case DT_INT32: return SampleType::Int32;
    case DT_FLOAT32: return SampleType::Float32;
    case DT_FLOAT64: return SampleType::Float64;
    default: return std::nullopt;
  }
}

void readOrientation(const std::string& path, const nifti_image& image, Volume& v) {
  if (image.sform_code <= 0 && image.qform_code <= 0) {
    v.spacing = {image.dx, image.dy, image.dz};
    return;
  }
  const nifti_dmat44& m = image.sform_code > 0 ? image.sto_xyz : image.qto_xyz;
  double length[3];
  for (int a = 0; a < 3; ++a) {
    const Vec3 column{m.m[0][a], m.m[1][a], m.m[2][a]};
    length[a] = std::sqrt(column.x * column.x + column.y * column.y + column.z * column.z);
    if (!std::isfinite(length[a]) || length[a] <= 0)
      fail(path, std::string("degenerate ") + (image.sform_code > 0 ? "sform" : "qform") +
                     ": a column of its matrix is zero or not finite");
    v.axes[a] = column * (1.0 / length[a]);
  }
  v.spacing = {length[0], length[1], length[2]};
  v.origin = {m.m[0][3], m.m[1][3], m.m[2][3]};
}

}  // namespace

Volume readNifti(const std::string& path) {
  std::lock_guard lock(niftiMutex);
  nifti_set_debug_level(0);
  std::unique_ptr<nifti_image, FreeImage> image(nifti_image_read(path.c_str(), 0));
  if (!image) fail(path, "not a readable NIfTI-1 or NIfTI-2 file (bad or truncated header)");

  const std::int64_t ndim = image->dim[0];
  if (ndim < 1 || ndim > 7) fail(path, "bad NIfTI header: dim[0] = " + std::to_string(ndim));
  for (int d = 4; d <= ndim; ++d)
    if (image->dim[d] > 1)
      fail(path, std::to_string(ndim) + "D image (dim[" + std::to_string(d) + "] = " + std::to_string(image->dim[d]) +
                     "): only 3D volumes are read");
  Volume v;
  for (int a = 0; a < 3; ++a) {
    const std::int64_t n = a < ndim ? image->dim[a + 1] : 1;
    if (n < 1 || n > (std::int64_t(1) << 30)) fail(path, "bad NIfTI header: dim[" + std::to_string(a + 1) + "] = " + std::to_string(n));
    v.dims[a] = int(n);
  }
  const std::optional<SampleType> type = niftiType(image->datatype);
  if (!type)
    fail(path, std::string("unsupported NIfTI datatype ") + nifti_datatype_string(image->datatype) +
                   " (supported: UINT8 INT8 UINT16 INT16 UINT32 INT32 FLOAT32 FLOAT64)");
  readOrientation(path, *image, v);
  checkGrid(path, v);

  const std::size_t count = v.voxelCount();
  const std::size_t expected = count * std::size_t(sampleSize(*type));
  char magic[2] = {};
  std::ifstream(path, std::ios::binary).read(magic, 2);
  if (!isGzip(std::string_view(magic, 2))) {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    const auto offset = std::uintmax_t(std::max<std::int64_t>(image->iname_offset, 0));
    if (!ec && size < offset + expected)
      fail(path, "truncated: expected " + std::to_string(expected) + " bytes of data, found " +
                     std::to_string(size > offset ? size - offset : 0));
  }
  if (nifti_image_load(image.get()) < 0 || !image->data)
    fail(path, "truncated or damaged image data: expected " + std::to_string(expected) + " bytes of data");

  const std::string_view bytes(static_cast<const char*>(image->data), expected);
  v.values = decodeSamples(bytes, *type, std::endian::native == std::endian::big, count);
  const double slope = image->scl_slope, inter = image->scl_inter;
  if (slope != 0 && std::isfinite(slope) && std::isfinite(inter) && !(slope == 1 && inter == 0))
    for (float& x : v.values) x = toFloat(x * slope + inter);
  v.sampleType = sampleTypeName(*type);
  return v;
}

}  // namespace photic::volume_io

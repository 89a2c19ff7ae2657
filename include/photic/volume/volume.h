// A scalar field sampled on a regular 3D grid (CT, MRI, simulation output),
// as the readers hand it on to the isosurface (docs/volumes.md, SPEC §1.7).
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "photic/core/vec.h"

namespace photic {

// Values with x (i) varying fastest, then y (j), then z (k). The world
// position of voxel (i, j, k) is origin + i sx a_i + j sy a_j + k sz a_k,
// with spacing (sx, sy, sz) and the unit axis directions a (the file's
// orientation: NIfTI's qform/sform, MetaImage's TransformMatrix, ...).
struct Volume {
  std::array<int, 3> dims{0, 0, 0};
  Vec3 spacing{1, 1, 1};
  Vec3 origin{0, 0, 0};
  std::array<Vec3, 3> axes{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  std::vector<float> values;  // dims[0] * dims[1] * dims[2], the stored samples (scaled as the file says)
  std::string path;           // where it was read from (named in errors)
  std::string sampleType;     // as stored in the file: "uint8", "int16", "float32", ...

  std::size_t index(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(dims[0]) * (std::size_t(j) + std::size_t(dims[1]) * std::size_t(k));
  }
  float at(int i, int j, int k) const { return values[index(i, j, k)]; }
  // World position of the (fractional) grid point (i, j, k).
  Vec3 worldPosition(double i, double j, double k) const {
    return origin + axes[0] * (i * spacing.x) + axes[1] * (j * spacing.y) + axes[2] * (k * spacing.z);
  }
  std::size_t voxelCount() const { return std::size_t(dims[0]) * std::size_t(dims[1]) * std::size_t(dims[2]); }
};

// The smallest and largest finite sample.
struct ValueRange {
  float min = 0, max = 0;
};
ValueRange valueRange(const Volume& volume);

// Counts of the finite samples in `bins` equal bins over valueRange (the
// GUI's isovalue histogram).
std::vector<std::size_t> valueHistogram(const Volume& volume, int bins);

enum class VolumeFormat {
  Nifti,      // .nii, .nii.gz (NIfTI-1 and NIfTI-2, through nifticlib)
  MetaImage,  // .mhd (header + separate data file), .mha (header + data in one)
  VtkImage,   // .vti, VTK XML ImageData (raw, base64, zlib-compressed)
  VtkLegacy,  // .vtk, legacy STRUCTURED_POINTS (ASCII or BINARY)
  Inrimage,   // .inr, INRIMAGE-4 (256-byte text header)
  Raw,        // .raw: no header; a RawVolumeHeader says what the bytes are
};
// By extension (case-insensitive, ".nii.gz" included); nullopt if none fits.
std::optional<VolumeFormat> volumeFormatOf(const std::string& path);

// What a header-less .raw file holds.
struct RawVolumeHeader {
  std::array<int, 3> dims{0, 0, 0};
  std::string sampleType = "uint8";  // uint8 int8 uint16 int16 uint32 int32 float32 float64
  Vec3 spacing{1, 1, 1};
  bool bigEndian = false;
  std::size_t headerBytes = 0;  // bytes to skip at the start

  bool operator==(const RawVolumeHeader&) const = default;
};

// Reads a volume file. `raw` is required for .raw and ignored otherwise.
// Throws InputError "PATH: problem" (missing, empty, truncated data, header
// and size mismatch, unsupported sample type, non-finite spacing, ...).
Volume readVolume(const std::string& path, const std::optional<RawVolumeHeader>& raw = std::nullopt);

}  // namespace photic

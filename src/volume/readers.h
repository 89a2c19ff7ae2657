// The volume readers behind readVolume (internal to the volume module). Each
// reads one format, checks the grid (samples.h: checkGrid) and throws
// InputError "PATH: problem" on anything it cannot read (docs/volumes.md).
#pragma once
#include <string>
#include <string_view>

#include "photic/volume/volume.h"

namespace photic::volume_io {

// nifticlib reads the file itself (it inflates .nii.gz on its own).
Volume readNifti(const std::string& path);
// The header's bytes; a .mhd's data file is read relative to `path`.
Volume readMetaImage(const std::string& path, std::string_view bytes);
Volume readVtkImage(const std::string& path, std::string_view bytes);
Volume readVtkLegacy(const std::string& path, std::string_view bytes);
Volume readInrimage(const std::string& path, std::string_view bytes);
Volume readRaw(const std::string& path, std::string_view bytes, const RawVolumeHeader& header);

}  // namespace photic::volume_io
